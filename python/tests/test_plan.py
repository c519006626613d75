"""The LIP plan from Python equals `stride plan -o` field for field (the solve times aside)."""
import numpy as np
import pytest

import stride
from conftest import REPO, SAMPLE_MAPS, load_json, without


def strip_times(doc):
    doc = without(doc, "timing_ms")
    doc["steps"] = [without(s, "solve_ms") for s in doc["steps"]]
    doc["corridor"] = without(doc["corridor"], "timing_ms")
    doc["replans"] = [without(e, "ms") for e in doc.get("replans", [])]
    return doc


@pytest.mark.parametrize("scene_path,flags", [
    (REPO / "scenes" / "fig7.json", []),
    (SAMPLE_MAPS / "rect-30-000.json", ["--horizon", "2"]),
    (SAMPLE_MAPS / "poly-40-001.json", ["--push", "0.2", "--push-seed", "3", "--replan"]),
], ids=["fig7", "rect-30-N2", "poly-40-push-replan"])
def test_plan_equals_the_clis(cli, tmp_path, scene_path, flags):
    out = tmp_path / "plan.json"
    p = cli("plan", scene_path, "-o", out, "-q", *flags, check=False)
    assert p.returncode in (0, 3), p.stderr
    want = load_json(out)
    scene = stride.load_scene(str(scene_path))
    o = stride.SequentialMpcOptions()
    push = push_seed = 0
    if "--horizon" in flags:
        o.mpc.N = int(flags[flags.index("--horizon") + 1])
    if "--push" in flags:
        push, push_seed = float(flags[flags.index("--push") + 1]), int(flags[flags.index("--push-seed") + 1])
    o.replan.enabled = "--replan" in flags
    got = stride.plan(scene, stride.build_corridor(scene), o, push=push, push_seed=push_seed or 1)
    assert strip_times(got.to_json()) == strip_times(want)
    steps = want["steps"]
    assert got.status == want["status"] and len(got) == len(steps)
    np.testing.assert_array_equal(got.x, [s["x"] for s in steps])
    np.testing.assert_array_equal(got.footholds, [s["foot"][:2] for s in steps])
    np.testing.assert_array_equal(got.headings, [s["foot"][2] for s in steps])
    np.testing.assert_array_equal(got.mpc_index, [s["mpc_index"] for s in steps])
    assert got.clearance["min_static_clearance"] == want["min_static_clearance"]


def test_per_step_arrays():
    scene = stride.load_scene(str(REPO / "scenes" / "fig7.json"))
    plan = stride.plan(scene, stride.build_corridor(scene))
    n = len(plan)
    assert plan.reached and n > 10
    assert plan.x.shape == (n, 5) and plan.u.shape == (n, 3) and plan.dcm.shape == (n, 2)
    omega = np.sqrt(plan.options.lip.g / plan.options.lip.H)
    np.testing.assert_allclose(plan.dcm[:, 0], plan.x[:, 0] + plan.x[:, 1] / omega)
    assert np.all(plan.solve_ms > 0) and set(plan.sides) == {"left", "right"}
    c = plan.step_clearances()
    assert c.shape == (n, 2) and np.all(c >= 0)
    # The smallest per-step clearance is the plan's (both along the continuous path, to the same tolerance).
    assert c[:, 0].min() == pytest.approx(plan.clearance["min_static_clearance"], abs=1e-4)


def test_bad_options_raise_the_clis_problem(cli):
    scene = stride.load_scene(str(REPO / "scenes" / "empty.json"))
    o = stride.SequentialMpcOptions()
    o.mpc.N = 0
    with pytest.raises(stride.InputError) as e:
        stride.plan(scene, stride.build_corridor(scene), o)
    p = cli("plan", REPO / "scenes" / "empty.json", "--horizon", 0, check=False)
    assert p.returncode == 2 and e.value.problem in p.stderr
