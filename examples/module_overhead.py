#!/usr/bin/env python3
"""The measurements of docs/RESULTS.md, "Python module": what calling the library from Python costs.

    PYTHONPATH=build/python python3 examples/module_overhead.py --cli build/app/stride

1. The corridor builder on the sample maps: per map, the wall time of stride.build_corridor (seed path + Algorithm
   1, from Python) against the library's own timing of the same call (seed_path_ms + corridor_ms), and against
   `stride bench corridor --repeat 1` (its seed path + corridor ms per map), alternated --rounds times.
2. The 24-map corridor study (examples/corridor_study.py's work: corridor and exact union area per map) with 1 and 4
   threads and with 4 processes (no GIL to share: what the machine's cores allow), alternated --rounds times.
3. A Digit run of scenes/fig7.json from Python (stride.run_digit) against `stride run` (wall clock of each),
   alternated --digit-rounds times.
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


def corridor_overhead(cli, rounds):
    """Per map and round: the Python wall time, the library's own timing of that call, the bench's time."""
    m = statistics.median
    wall, own, bench_ms = [], [], []
    scenes = [stride.load_scene(str(p)) for p in MAPS]
    for _ in range(rounds):
        with tempfile.TemporaryDirectory() as tmp:
            subprocess.run([cli, "bench", "corridor", "--maps", str(MAPS[0].parent), "--repeat", "1", "--csv",
                            f"{tmp}/b.csv"], check=True, capture_output=True)
            with open(f"{tmp}/b.csv") as f:
                bench = {r["map"]: float(r["seed_path_ms"]) + float(r["corridor_ms"]) for r in csv.DictReader(f)}
        for scene in scenes:
            t0 = time.perf_counter()
            c = stride.build_corridor(scene)
            wall.append(1000 * (time.perf_counter() - t0))
            own.append(c.seed_path_ms + c.corridor_ms)
            bench_ms.append(bench[scene.name])
    print(f"corridor per map, {len(MAPS)} sample maps x {rounds} rounds: Python wall median {m(wall):.2f} ms, the "
          f"library's own timing of the same calls {m(own):.2f} ms (overhead: total "
          f"{100 * (sum(wall) / sum(own) - 1):.2f} %, median per call "
          f"{100 * m([w / o - 1 for w, o in zip(wall, own)]):.2f} %); stride bench corridor median "
          f"{m(bench_ms):.2f} ms (Python wall / bench: totals {sum(wall) / sum(bench_ms):.3f}, medians "
          f"{m(wall) / m(bench_ms):.3f})")


def study(path):
    c = stride.build_corridor(stride.load_scene(str(path)))
    return c.union_area()


def threads(rounds):
    pools = {"1 thread": lambda: concurrent.futures.ThreadPoolExecutor(1),
             "4 threads": lambda: concurrent.futures.ThreadPoolExecutor(4),
             "4 processes": lambda: concurrent.futures.ProcessPoolExecutor(4)}
    times = {k: [] for k in pools}
    for _ in range(rounds):
        for name, pool in pools.items():
            with pool() as p:
                list(p.map(study, MAPS[:4]))  # start the workers (processes import stride) before the clock
                t0 = time.perf_counter()
                list(p.map(study, MAPS))
                times[name].append(time.perf_counter() - t0)
    m = statistics.median
    print(f"corridor study, {len(MAPS)} maps, {rounds} rounds, median (runs): " +
          "; ".join(f"{k} {m(v):.2f} s ({', '.join(f'{t:.2f}' for t in v)})" for k, v in times.items()) +
          f"; 4 threads / 1 thread {m(times['4 threads']) / m(times['1 thread']):.2f}, 4 processes / 1 thread "
          f"{m(times['4 processes']) / m(times['1 thread']):.2f}")


def digit(cli, rounds):
    scene_path = REPO / "scenes" / "fig7.json"
    cli_s, py_s = [], []
    for _ in range(rounds):
        t0 = time.perf_counter()
        subprocess.run([cli, "run", str(scene_path), "-q"], check=True)
        cli_s.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        scene = stride.load_scene(str(scene_path))
        run = stride.run_digit(scene, stride.build_corridor(scene))
        py_s.append(time.perf_counter() - t0)
    m = statistics.median
    print(f"Digit on fig7 ({run.outcome} after {run.time:.1f} s), {rounds} rounds: stride run median {m(cli_s):.1f} s "
          f"({', '.join(f'{t:.1f}' for t in cli_s)}), Python {m(py_s):.1f} s ({', '.join(f'{t:.1f}' for t in py_s)}); "
          f"Python / CLI {m(py_s) / m(cli_s):.3f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cli", default=str(REPO / "build" / "app" / "stride"))
    ap.add_argument("--rounds", type=int, default=3, help="rounds of the corridor and thread comparisons")
    ap.add_argument("--digit-rounds", type=int, default=3, help="rounds of the Digit comparison (0: skip)")
    a = ap.parse_args()
    corridor_overhead(a.cli, a.rounds)
    threads(a.rounds)
    if a.digit_rounds:
        digit(a.cli, a.digit_rounds)


if __name__ == "__main__":
    main()
