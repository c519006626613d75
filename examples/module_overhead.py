#!/usr/bin/env python3
"""The measurements of docs/RESULTS.md, "Python module": what calling the library from Python costs.

    PYTHONPATH=build/python python3 examples/module_overhead.py --cli build/app/stride

1. The corridor builder on the sample maps: per map, the wall time of stride.build_corridor (seed path + Algorithm
   1, from Python) against the library's own timing of the same call (seed_path_ms + corridor_ms), and against
   `stride bench corridor --repeat 1` (its seed path + corridor ms per map), all in one run.
2. The 24-map corridor study (examples/corridor_study.py's work: corridor and exact union area per map) with 1 and 4
   threads, alternated --rounds times.
3. A Digit run of scenes/fig7.json from Python (stride.run_digit) against `stride run` (wall clock of each).
"""
import argparse
import concurrent.futures
import csv
import pathlib
import statistics
import subprocess
import tempfile
import time

import stride

REPO = pathlib.Path(__file__).resolve().parents[1]
MAPS = sorted((REPO / "tests" / "data" / "maps-sample").glob("*.json"))


def corridor_overhead(cli):
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([cli, "bench", "corridor", "--maps", str(MAPS[0].parent), "--repeat", "1", "--csv",
                        f"{tmp}/b.csv"], check=True, capture_output=True)
        with open(f"{tmp}/b.csv") as f:
            bench = {r["map"]: float(r["seed_path_ms"]) + float(r["corridor_ms"]) for r in csv.DictReader(f)}
    wall, own, cli_ms = [], [], []
    for path in MAPS:
        scene = stride.load_scene(str(path))
        t0 = time.perf_counter()
        c = stride.build_corridor(scene)
        wall.append(1000 * (time.perf_counter() - t0))
        own.append(c.seed_path_ms + c.corridor_ms)
        cli_ms.append(bench[scene.name])
    m = statistics.median
    print(f"corridor per map, {len(MAPS)} sample maps: Python wall median {m(wall):.2f} ms, the library's own timing "
          f"of the same calls {m(own):.2f} ms (overhead {100 * (sum(wall) / sum(own) - 1):.2f} % of the total, "
          f"median per map {100 * m([w / o - 1 for w, o in zip(wall, own)]):.2f} %); stride bench corridor "
          f"{m(cli_ms):.2f} ms (Python / bench, totals: {sum(wall) / sum(cli_ms):.3f})")


def study(path):
    c = stride.build_corridor(stride.load_scene(str(path)))
    return c.union_area()


def threads(rounds):
    times = {1: [], 4: []}
    for _ in range(rounds):
        for jobs in (1, 4):
            t0 = time.perf_counter()
            with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
                list(pool.map(study, MAPS))
            times[jobs].append(time.perf_counter() - t0)
    m = statistics.median
    print(f"corridor study, {len(MAPS)} maps, {rounds} rounds: 1 thread median {m(times[1]):.2f} s "
          f"({', '.join(f'{t:.2f}' for t in times[1])}), 4 threads {m(times[4]):.2f} s "
          f"({', '.join(f'{t:.2f}' for t in times[4])}); ratio {m(times[4]) / m(times[1]):.2f}")


def digit(cli):
    scene_path = REPO / "scenes" / "fig7.json"
    t0 = time.perf_counter()
    p = subprocess.run([cli, "run", str(scene_path), "-q"], capture_output=True)
    cli_s = time.perf_counter() - t0
    scene = stride.load_scene(str(scene_path))
    t0 = time.perf_counter()
    run = stride.run_digit(scene, stride.build_corridor(scene))
    py_s = time.perf_counter() - t0
    print(f"Digit on fig7: stride run {cli_s:.1f} s (exit {p.returncode}), Python {py_s:.1f} s ({run.outcome} after "
          f"{run.time:.1f} s, real-time factor {run.report['real_time_factor']:.2f}); Python / CLI {py_s / cli_s:.3f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", default=str(REPO / "build" / "app" / "stride"))
    ap.add_argument("--rounds", type=int, default=3, help="rounds of the thread comparison")
    ap.add_argument("--skip-digit", action="store_true")
    a = ap.parse_args()
    corridor_overhead(a.cli)
    threads(a.rounds)
    if not a.skip_digit:
        digit(a.cli)


if __name__ == "__main__":
    main()
