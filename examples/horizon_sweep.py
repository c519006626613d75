#!/usr/bin/env python3
"""Sweep of the MPC horizon N (as the paper's Fig. 5): the LIP plan's success rate and solve time per step for
N = 2..5 on the same maps and corridors.

    PYTHONPATH=build/python python3 examples/horizon_sweep.py --out sweep                  # 4 sample maps
    PYTHONPATH=build/python python3 examples/horizon_sweep.py --limit 24 --jobs 2 --out sweep

Each map's corridor is built once (stride.build_corridor); stride.plan runs with options.mpc.N = N in --jobs
threads. Writes OUT/horizon_sweep.csv and OUT/horizon_sweep.png.
"""
import argparse
import concurrent.futures
import csv
import os
import pathlib

import numpy as np

import stride

REPO = pathlib.Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--maps", default=str(REPO / "tests" / "data" / "maps-sample"), help="folder of scene files")
    ap.add_argument("--limit", type=int, default=4, help="maps used (every k-th of the folder's, sorted)")
    ap.add_argument("--horizons", default="2,3,4,5", help="values of N")
    ap.add_argument("--jobs", type=int, default=os.cpu_count(), help="threads")
    ap.add_argument("--out", default="horizon_sweep", help="output folder")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    files = sorted(pathlib.Path(a.maps).glob("*.json"))
    files = files[::max(1, len(files) // a.limit)][:a.limit]
    scenes = [stride.load_scene(str(f)) for f in files]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        corridors = list(pool.map(stride.build_corridor, scenes))
    horizons = [int(n) for n in a.horizons.split(",")]

    def run(job):
        n, scene, corridor = job
        o = stride.SequentialMpcOptions()
        o.mpc.N = n
        p = stride.plan(scene, corridor, o)
        return {"N": n, "map": scene.name, "status": p.status, "steps": len(p), "solve_ms": p.solve_ms}

    jobs = [(n, s, c) for n in horizons for s, c in zip(scenes, corridors) if c.ok]
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(run, jobs))

    with open(os.path.join(a.out, "horizon_sweep.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["N", "map", "status", "steps", "solve_ms_p50", "solve_ms_p90"])
        for r in results:
            w.writerow([r["N"], r["map"], r["status"], r["steps"], np.median(r["solve_ms"]),
                        np.percentile(r["solve_ms"], 90)])
    print(f"{len(scenes)} maps ({sum(c.ok for c in corridors)} with a corridor)")
    print(f"{'N':>2} {'reached':>8} {'solve ms p50':>12} {'p90':>7}")
    rows = []
    for n in horizons:
        rs = [r for r in results if r["N"] == n]
        ms = np.concatenate([r["solve_ms"] for r in rs])
        rate = 100 * sum(r["status"] == "reached" for r in rs) / len(rs)
        rows.append((n, rate, np.median(ms), np.percentile(ms, 90)))
        print(f"{n:>2} {rate:>7.1f}% {rows[-1][2]:>12.3f} {rows[-1][3]:>7.3f}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.5))
    ax1.bar([str(r[0]) for r in rows], [r[1] for r in rows], color="tab:green")
    ax1.set_xlabel("horizon N"), ax1.set_ylabel("reached (%)"), ax1.set_ylim(0, 105)
    ax2.plot([r[0] for r in rows], [r[2] for r in rows], "o-", label="median")
    ax2.plot([r[0] for r in rows], [r[3] for r in rows], "s--", label="p90")
    ax2.set_xlabel("horizon N"), ax2.set_ylabel("solve time per step (ms)"), ax2.legend()
    fig.suptitle(f"Sequential MPC on {len(scenes)} maps (cf. Fig. 5)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "horizon_sweep.png"), dpi=100)
    print(f"wrote {a.out}/horizon_sweep.csv, {a.out}/horizon_sweep.png")


if __name__ == "__main__":
    main()
