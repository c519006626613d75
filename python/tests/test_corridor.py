"""The corridor from Python equals `stride corridor -o` field for field (the timing aside)."""
import csv

import numpy as np
import pytest

import stride
from conftest import REPO, SAMPLE_MAPS, load_json, without

SCENES = [REPO / "scenes" / "fig7.json", SAMPLE_MAPS / "poly-60-000.json", SAMPLE_MAPS / "rotrect-30-001.json"]


@pytest.mark.parametrize("scene_path", SCENES, ids=lambda p: p.stem)
def test_corridor_equals_the_clis(cli, tmp_path, scene_path):
    out = tmp_path / "corridor.json"
    cli("corridor", scene_path, "-o", out, "-q")
    want = load_json(out)
    got = stride.build_corridor(stride.load_scene(str(scene_path)))
    assert got.ok
    assert without(got.to_json(), "timing_ms") == without(want, "timing_ms")
    # The arrays are the document's numbers.
    assert len(got.polytopes) == len(want["polytopes"])
    for p, w in zip(got.polytopes, want["polytopes"]):
        np.testing.assert_array_equal(p.A, w["P"])
        np.testing.assert_array_equal(p.b, w["b"])
        np.testing.assert_array_equal(p.vertices, w["vertices"])
        np.testing.assert_array_equal(p.seed, w["seed"])
    np.testing.assert_array_equal(got.waypoints, want["waypoints"])
    np.testing.assert_array_equal(got.overlap_radius, want["overlap_radius"])
    np.testing.assert_array_equal(got.seed_path, want["seed_path"])


def test_options_change_the_corridor_as_the_cli_flags_do(cli, tmp_path):
    scene_path = SAMPLE_MAPS / "rect-40-000.json"
    out = tmp_path / "c.json"
    cli("corridor", scene_path, "-o", out, "-q", "--seed", 5, "--seed-path", "thetastar", "--min-overlap", 0.1)
    o = stride.CorridorPipelineOptions()
    o.seed_path.seed = 5
    o.seed_path.method = stride.SeedPathMethod.thetastar
    o.corridor.min_overlap_radius = 0.1
    got = stride.build_corridor(stride.load_scene(str(scene_path)), o)
    assert without(got.to_json(), "timing_ms") == without(load_json(out), "timing_ms")
    default = stride.build_corridor(stride.load_scene(str(scene_path)))
    assert without(default.to_json(), "timing_ms") != without(got.to_json(), "timing_ms")


def test_trace_equals_the_clis(cli, tmp_path):
    scene_path = SAMPLE_MAPS / "poly-30-000.json"
    cli("corridor", scene_path, "--trace", tmp_path / "t.json", "-q")
    got = stride.build_corridor(stride.load_scene(str(scene_path)), trace=True)
    assert got.trace == load_json(tmp_path / "t.json")["events"]
    assert {e["type"] for e in got.trace} >= {"seed_path", "iris_iteration", "polytope", "chain"}
    got.save_trace(str(tmp_path / "mine.json"))
    assert load_json(tmp_path / "mine.json") == load_json(tmp_path / "t.json")
    assert stride.build_corridor(stride.load_scene(str(scene_path))).trace is None


def test_polytopes_contain_their_waypoints():
    c = stride.build_corridor(stride.load_scene(str(REPO / "scenes" / "fig7.json")))
    for i, w in enumerate(c.waypoints[:-1]):
        for p in (c.polytopes[i], c.polytopes[i + 1]):
            assert np.all(p.A @ w <= p.b + 1e-9)
    assert all(p.area > 0 for p in c.polytopes)


def test_failure_is_a_result_with_its_reason():
    s = stride.Scene()
    s.name = "walled"
    s.start, s.goal = (1, 1), (9, 9)
    s.add_obstacle([[4, 0], [5, 0], [5, 10], [4, 10]])
    o = stride.CorridorPipelineOptions()
    o.seed_path.method = stride.SeedPathMethod.thetastar  # proves the goal unreachable
    r = stride.build_corridor(s, o)
    assert not r.ok and r.reason
    with pytest.raises(stride.Error, match="no corridor"):
        r.to_json()


def test_per_map_results_equal_the_benchs(cli, tmp_path):
    """`stride bench corridor`'s per-map row: polytopes, IRIS calls, exact union area, thin overlaps, exact validity."""
    cli("bench", "corridor", "--maps", SAMPLE_MAPS, "--repeat", 1, "--csv", tmp_path / "b.csv")
    with open(str(tmp_path / "b.csv")) as f:
        rows = {r["map"]: r for r in csv.DictReader(f)}
    for path in sorted(SAMPLE_MAPS.glob("*.json"))[::6]:
        c = stride.build_corridor(stride.load_scene(str(path)))
        row = rows[path.stem]
        assert int(row["polytopes"]) == len(c) and int(row["iris_calls"]) == c.iris_calls
        assert float(row["union_area_m2"]) == pytest.approx(c.union_area(), abs=5e-4)  # the CSV's %.3f
        assert float(row["min_overlap_radius_m"]) == pytest.approx(min(c.overlap_radius), abs=5e-5)  # %.4f
        assert int(row["thin_overlaps"]) == len(c.thin_overlaps)
        check = c.check_exact()
        assert check["ok"] and row["exact_valid"] == "1"
