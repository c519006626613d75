"""The Digit run from Python equals `stride run -o` (its report, the timings aside) and `--plots`' trace."""
import csv

import numpy as np
import pytest

import stride
from conftest import load_json, without

TIMINGS = ("real_time_factor", "qp_solve_us", "mpc_solve_ms", "plots")


def short_scene(tmp_path):
    """A 3.5 m walk past one box: about 15 s simulated."""
    s = stride.Scene()
    s.name = "short"
    s.workspace = [[0, 0], [6, 4]]
    s.start, s.goal = (1, 2), (4.5, 2.3)
    s.add_obstacle([[2.4, 0], [3.2, 0], [3.2, 1.3], [2.4, 1.3]])
    path = tmp_path / "short.json"
    s.save(str(path))
    return s, path


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("run")
    scene, path = short_scene(tmp)
    py = stride.run_digit(scene, stride.build_corridor(scene), scene_path=str(path))
    return scene, path, py, tmp


def test_report_equals_the_clis(cli, runs):
    scene, path, py, tmp = runs
    cli("run", path, "-o", tmp / "report.json", "--plots", tmp / "p", "-q")
    want = load_json(tmp / "report.json")
    assert py.reached and want["outcome"] == "reached"
    got = py.report
    assert without(got, *TIMINGS) == without(want, *TIMINGS)
    assert got["qp_solve_us"]["count"] == want["qp_solve_us"]["count"]

    with open(str(tmp / "p_trace.csv")) as f:
        rows = list(csv.reader(f))
    assert tuple(rows[0]) == stride.DigitRunResult.trace_columns
    want_trace = np.array(rows[1:], dtype=float)
    assert py.trace.shape == want_trace.shape and py.trace.shape[1] == 8
    np.testing.assert_allclose(py.trace, want_trace, rtol=1e-5, atol=1e-6)  # the CSV has 6 digits


def test_trace_is_400_hz(runs):
    _, _, py, _ = runs
    t = py.trace[:, 0]
    np.testing.assert_allclose(np.diff(t), 1 / 400, atol=1e-9)
    assert t[-1] == pytest.approx(py.time, abs=0.01)


def test_push_is_applied_and_reported(runs):
    scene, path, py, _ = runs
    o = stride.DigitRunOptions()
    o.pushes = [stride.Push(t=4.0, duration=0.1, force=(0, 40, 0))]
    pushed = stride.run_digit(scene, stride.build_corridor(scene), o, scene_path=str(path))
    assert [p["t"] for p in pushed.report["pushes"]] == [4.0]
    # the push moves the COM sideways (row of t = 4.3 s)
    i = int(np.searchsorted(py.trace[:, 0], 4.3))
    assert abs(pushed.trace[i, 2] - py.trace[i, 2]) > 0.005


def test_schedules_are_the_benchs():
    a = stride.push_schedules(1, 3)
    assert len(a) == 3 and all(p.duration == 0.1 and np.all(np.abs(p.force) <= 50) for p in a[0])
    assert [p.t for p in stride.push_schedules(1, 3)[2]] == [p.t for p in a[2]]
