"""Long work releases the GIL, reports progress and stops on Ctrl-C or an exception from the callback."""
import concurrent.futures
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

import stride
from conftest import REPO, SAMPLE_MAPS, without

MAPS = sorted(SAMPLE_MAPS.glob("*.json"))[:8]


def corridor_doc(path):
    return without(stride.build_corridor(stride.load_scene(str(path))).to_json(), "timing_ms")


def test_threads_give_the_same_corridors():
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(corridor_doc, MAPS))
    assert parallel == [corridor_doc(p) for p in MAPS]


def test_the_gil_is_released_during_a_plan():
    scene = stride.load_scene(str(SAMPLE_MAPS / "rect-30-000.json"))
    corridor = stride.build_corridor(scene)
    ticks = []
    done = threading.Event()

    def count():  # pure Python: runs only while the plan does not hold the GIL
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    t0 = time.perf_counter()
    stride.plan(scene, corridor)
    t1 = time.perf_counter()
    done.set()
    t.join()
    during = [x for x in ticks if t0 < x < t1]
    # Holding the GIL, the plan would leave the counter no tick at all; the margin allows for a loaded machine.
    assert t1 - t0 > 0.2 and len(during) >= max(20, 0.1 * (t1 - t0) / 0.0011)


def test_progress_is_reported_and_its_exception_ends_the_work():
    scene = stride.load_scene(str(SAMPLE_MAPS / "rect-30-000.json"))
    corridor = stride.build_corridor(scene)
    seen = []
    stride.plan(scene, corridor, progress=lambda label, done, total: seen.append((label, done)))
    assert seen and seen[0][0] == "plan: steps" and seen[-1][1] > seen[0][1]

    class Stop(Exception):
        pass

    def stop(label, done, total):
        if done > 20:
            raise Stop()

    with pytest.raises(Stop):
        stride.plan(scene, corridor, progress=stop)


def test_ctrl_c_ends_a_digit_run_cleanly(tmp_path):
    script = textwrap.dedent(f"""
        import stride, sys
        scene = stride.load_scene({str(REPO / 'scenes' / 'fig7.json')!r})
        c = stride.build_corridor(scene)
        print("running", flush=True)
        try:
            stride.run_digit(scene, c, video={str(tmp_path / 'v.mp4')!r})
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(5)
    """)
    env = dict(os.environ, PYTHONPATH=os.environ.get("PYTHONPATH", str(REPO / "build" / "python")))
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=env)
    assert p.stdout.readline().strip() == "running"
    time.sleep(3)
    t0 = time.perf_counter()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)
    assert p.returncode == 5, err
    assert "interrupted" in out and time.perf_counter() - t0 < 5
    assert not (tmp_path / "v.mp4").exists()  # the video is written atomically: nothing half-written


def long_seed_path_options(method):
    """Options under which the seed path of a sample map searches for minutes: RRT* with 10^8 iterations, Theta*
    on a 1 cm grid (25 million cells on the 50 m map)."""
    o = stride.CorridorPipelineOptions()
    if method == "rrtstar":
        o.seed_path.method = stride.SeedPathMethod.rrtstar
        o.seed_path.iterations = o.seed_path.max_iterations = 100_000_000
    else:
        o.seed_path.method = stride.SeedPathMethod.thetastar
        o.seed_path.grid.grid_cell = o.seed_path.grid.min_grid_cell = 0.01
    return o


def test_the_seed_path_search_reports_progress():
    scene = stride.load_scene(str(SAMPLE_MAPS / "rect-30-000.json"))
    for method in ("rrtstar", "thetastar"):
        o = long_seed_path_options(method)
        o.seed_path.iterations = 20_000
        o.seed_path.grid.grid_cell = o.seed_path.grid.min_grid_cell = 0.05
        seen = []
        stride.build_corridor(scene, o, progress=lambda label, done, total: seen.append((label, done)))
        searched = [done for label, done in seen if label == "corridor: seed path"]
        assert searched and searched == sorted(searched) and searched[-1] > 0, method


@pytest.mark.parametrize("method", ["rrtstar", "thetastar"])
def test_ctrl_c_ends_a_seed_path_search_cleanly(method):
    script = textwrap.dedent(f"""
        import stride, sys, time
        from test_threads import long_seed_path_options
        scene = stride.load_scene({str(SAMPLE_MAPS / 'rect-30-000.json')!r})
        o = long_seed_path_options({method!r})
        print("running", flush=True)
        try:
            stride.build_corridor(scene, o)
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(5)
    """)
    path = [os.path.dirname(__file__), os.environ.get("PYTHONPATH", str(REPO / "build" / "python"))]
    p = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=dict(os.environ, PYTHONPATH=os.pathsep.join(path)))
    assert p.stdout.readline().strip() == "running"
    time.sleep(1.5)
    t0 = time.perf_counter()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 5, err
    assert "interrupted" in out and time.perf_counter() - t0 < 2
