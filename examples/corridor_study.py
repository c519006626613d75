#!/usr/bin/env python3
"""Corridor study over generated maps (as the paper's Fig. 4): the safe corridor's union area and construction
time against the obstacle count, as a table and a Matplotlib figure; each corridor checked exactly (CGAL), as
`stride bench corridor` does.

    PYTHONPATH=build/python python3 examples/corridor_study.py --out study            # 8 generated maps
    PYTHONPATH=build/python python3 examples/corridor_study.py --maps tests/data/maps-sample --jobs 4 --out study

Without --maps it generates --per-count maps of each type and obstacle count (stride.generate_map, the maps of
`stride gen-maps`) into OUT/maps. Corridors are built in --jobs threads (stride.build_corridor releases the GIL).
Writes OUT/corridor_study.csv and OUT/corridor_study.png.
"""
import argparse
import concurrent.futures
import csv
import os
import pathlib
import statistics
import time

import stride


def generate(out, types, counts, per_count, seed):
    folder = pathlib.Path(out) / "maps"
    folder.mkdir(parents=True, exist_ok=True)
    for t in types:
        for n in counts:
            for i in range(per_count):
                s = stride.generate_map(t, n, i, seed)
                s.save(str(folder / f"{s.name}.json"))
    return folder


def study(path):
    scene = stride.load_scene(str(path))
    t0 = time.perf_counter()
    c = stride.build_corridor(scene)
    wall_ms = 1000 * (time.perf_counter() - t0)
    row = {"map": path.stem, "obstacles": len(scene.static_obstacles), "ok": c.ok, "wall_ms": wall_ms,
           "seed_path_ms": c.seed_path_ms, "corridor_ms": c.corridor_ms, "polytopes": len(c) if c.ok else 0,
           "union_area": c.union_area() if c.ok else 0.0, "exactly_valid": c.ok and c.check_exact()["ok"]}
    return row


def p90(v):
    v = sorted(v)
    return v[min(len(v) - 1, round(0.9 * (len(v) - 1)))]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--maps", help="folder of scene files (default: generate them)")
    ap.add_argument("--out", default="corridor_study", help="output folder")
    ap.add_argument("--types", default="rect,poly", help="generated map types (rect, rotrect, poly)")
    ap.add_argument("--counts", default="30,60", help="generated obstacle counts")
    ap.add_argument("--per-count", type=int, default=2, help="generated maps per type and count")
    ap.add_argument("--seed", type=int, default=1, help="map generator seed")
    ap.add_argument("--jobs", type=int, default=os.cpu_count(), help="threads")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    folder = pathlib.Path(a.maps) if a.maps else generate(a.out, a.types.split(","),
                                                          [int(n) for n in a.counts.split(",")], a.per_count, a.seed)
    maps = sorted(folder.glob("*.json"))
    t0 = time.perf_counter()
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        rows = list(pool.map(study, maps))
    total = time.perf_counter() - t0

    with open(os.path.join(a.out, "corridor_study.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    counts = sorted({r["obstacles"] for r in rows})
    print(f"{len(maps)} maps in {total:.2f} s with {a.jobs} threads")
    print(f"{'obstacles':>9} {'maps':>4} {'ok':>3} {'exact':>5} {'polytopes':>9} {'area m2':>9} "
          f"{'corridor ms p50':>15} {'p90':>7} {'seed path ms p50':>16}")
    table = []
    for n in counts:
        rs = [r for r in rows if r["obstacles"] == n]
        ok = [r for r in rs if r["ok"]]
        area = statistics.median(r["union_area"] for r in ok) if ok else 0
        ms = [r["corridor_ms"] for r in ok] or [0]
        table.append((n, area, statistics.median(ms), p90(ms)))
        exact = sum(r["exactly_valid"] for r in rs)
        print(f"{n:>9} {len(rs):>4} {len(ok):>3} {exact:>5} "
              f"{statistics.median([r['polytopes'] for r in ok] or [0]):>9} {area:>9.1f} "
              f"{statistics.median(ms):>15.2f} {p90(ms):>7.2f} "
              f"{statistics.median([r['seed_path_ms'] for r in ok] or [0]):>16.2f}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.5))
    ax1.bar([str(n) for n, *_ in table], [t[1] for t in table], color="tab:blue")
    ax1.set_xlabel("obstacles"), ax1.set_ylabel("corridor union area (m²), median")
    ax2.bar([str(n) for n, *_ in table], [t[2] for t in table], color="tab:orange", label="median")
    ax2.errorbar([str(n) for n, *_ in table], [t[2] for t in table],
                 yerr=[[0] * len(table), [t[3] - t[2] for t in table]], fmt="none", ecolor="k", label="p90")
    ax2.set_xlabel("obstacles"), ax2.set_ylabel("Algorithm 1 time (ms)"), ax2.legend()
    fig.suptitle(f"Safe corridors on {len(maps)} maps (cf. Fig. 4)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "corridor_study.png"), dpi=100)
    print(f"wrote {a.out}/corridor_study.csv, {a.out}/corridor_study.png")


if __name__ == "__main__":
    main()
