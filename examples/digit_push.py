#!/usr/bin/env python3
"""Digit walks a scene's corridor and is pushed at a chosen time; its COM tracking error (COM minus the LIP
reference) is plotted against time with the push marked (as the paper's Fig. 7(b)-(c)).

    PYTHONPATH=build/python python3 examples/digit_push.py --push-time 20 --force 0,40,0 --out push

Writes OUT/digit_push.png and OUT/digit_push_report.json (the report of `stride run -o`).
"""
import argparse
import os
import pathlib

import numpy as np

import stride

REPO = pathlib.Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", default=str(REPO / "scenes" / "fig7.json"), help="scene file")
    ap.add_argument("--push-time", type=float, default=20.0, help="s")
    ap.add_argument("--force", default="0,40,0", help="N, world frame: fx,fy,fz")
    ap.add_argument("--duration", type=float, default=0.1, help="s")
    ap.add_argument("--out", default="digit_push", help="output folder")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    scene = stride.load_scene(a.scene)
    corridor = stride.build_corridor(scene)
    options = stride.DigitRunOptions()
    options.pushes = [stride.Push(t=a.push_time, duration=a.duration,
                                  force=[float(f) for f in a.force.split(",")])]
    run = stride.run_digit(scene, corridor, options, scene_path=a.scene)
    run.save_report(os.path.join(a.out, "digit_push_report.json"))
    cols = {c: i for i, c in enumerate(stride.DigitRunResult.trace_columns)}
    tr = run.trace[run.trace[:, cols["phase"]] != 0]  # walking (no LIP reference while standing)
    err = tr[:, [cols["com_x"], cols["com_y"], cols["com_z"]]] - tr[:, [cols["ref_x"], cols["ref_y"], cols["ref_z"]]]
    norm = 1000 * np.linalg.norm(err, axis=1)
    after = tr[:, 0] >= a.push_time
    print(f"{scene.name}: {run.outcome} after {run.time:.1f} s; tracking error max {norm.max():.1f} mm, "
          f"after the push max {norm[after].max() if after.any() else 0:.1f} mm")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 3.2))
    for k, name in enumerate("xyz"):
        ax.plot(tr[:, 0], 1000 * err[:, k], lw=0.8, label=f"e_{name}")
    ax.plot(tr[:, 0], norm, "k", lw=1, label="|e|")
    ax.axvspan(a.push_time, a.push_time + a.duration, color="r", alpha=0.3, label=f"push {a.force} N")
    ax.set_xlabel("t (s)"), ax.set_ylabel("COM tracking error (mm)"), ax.legend(ncol=5, fontsize=8)
    ax.set_title(f"Digit on {scene.name}: {run.outcome}")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "digit_push.png"), dpi=100)
    print(f"wrote {a.out}/digit_push.png, {a.out}/digit_push_report.json")


if __name__ == "__main__":
    main()
