"""Renders through the CLI's path: the same PNG as `stride render`, videos of plans and of the construction."""
import concurrent.futures
import time

import numpy as np
import pytest

import stride
from conftest import REPO, SAMPLE_MAPS

SIZE = stride.RenderOptions(width=320, height=240)


def test_png_equals_the_clis(cli, tmp_path):
    scene_path = SAMPLE_MAPS / "rect-30-000.json"
    cli("render", scene_path, "--corridor", "--png", tmp_path / "cli.png", "--size", "320x240")
    scene = stride.load_scene(str(scene_path))
    img = stride.render_png(scene, str(tmp_path / "py.png"), corridor=stride.build_corridor(scene), render=SIZE)
    assert img.shape == (240, 320, 3) and img.dtype.name == "uint8" and img.std() > 10
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()


def test_plan_frame_equals_the_clis(cli, tmp_path):
    # The CLI draws the plan file of the Python plan (the HUD shows the step's solve time, which differs between
    # two plans of the same scene).
    scene_path = REPO / "scenes" / "fig7.json"
    scene = stride.load_scene(str(scene_path))
    plan = stride.plan(scene, stride.build_corridor(scene))
    plan.save(str(tmp_path / "plan.json"))
    cli("render", scene_path, "--plan", tmp_path / "plan.json", "--at", 10, "--png", tmp_path / "cli.png",
        "--size", "320x240")
    stride.render_png(scene, str(tmp_path / "py.png"), plan=plan, at=10, render=SIZE)
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()


def test_videos(tmp_path):
    scene = stride.load_scene(str(SAMPLE_MAPS / "poly-30-001.json"))
    traced = stride.build_corridor(scene, trace=True)
    small = stride.RenderOptions(width=160, height=120, fps=10)
    frames = stride.render_corridor_video(scene, traced, str(tmp_path / "build.mp4"), small)
    assert frames > 10 and (tmp_path / "build.mp4").stat().st_size > 1000
    scene = stride.load_scene(str(REPO / "scenes" / "fig7.json"))
    plan = stride.plan(scene, stride.build_corridor(scene))
    seen = []
    frames = stride.render_plan_video(plan, str(tmp_path / "plan.mp4"), small,
                                      progress=lambda label, done, total: seen.append((done, total)))
    assert frames == seen[-1][0] == seen[-1][1]
    assert (tmp_path / "plan.mp4").stat().st_size > 1000


def test_threads_render_at_once_and_draw_the_same(tmp_path):
    # Pictures on two threads and two corridor videos on two more: the same pixels and bytes as one at a time, and
    # the videos' frames are drawn at the same time (their progress reports interleave).
    scenes = [stride.load_scene(str(SAMPLE_MAPS / n)) for n in ("rect-30-000.json", "poly-30-001.json")]
    corridors = [stride.build_corridor(s) for s in scenes]
    alone = [stride.render_png(s, corridor=c, render=SIZE) for s, c in zip(scenes, corridors)]
    traced = stride.build_corridor(scenes[1], trace=True)
    small = stride.RenderOptions(width=160, height=120, fps=10)
    reports = {0: [], 1: []}

    def video(i):
        def progress(label, done, total):
            reports[i].append(time.perf_counter())
        return stride.render_corridor_video(scenes[1], traced, str(tmp_path / f"v{i}.mp4"), small, progress)

    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        videos = [pool.submit(video, i) for i in (0, 1)]
        together = list(pool.map(lambda i: stride.render_png(scenes[i], corridor=corridors[i], render=SIZE), (0, 1)))
        frames = [v.result() for v in videos]
    for a, b in zip(alone, together):
        np.testing.assert_array_equal(a, b)
    assert frames[0] == frames[1] == stride.render_corridor_video(scenes[1], traced, str(tmp_path / "w.mp4"), small)
    assert (tmp_path / "v0.mp4").read_bytes() == (tmp_path / "v1.mp4").read_bytes() == (tmp_path / "w.mp4").read_bytes()
    first, second = sorted((reports[0], reports[1]))
    assert len(first) >= 3 and second[0] < first[-1], "the videos were rendered one after the other"


def test_bad_render_input(tmp_path):
    scene = stride.load_scene(str(REPO / "scenes" / "empty.json"))
    with pytest.raises(stride.InputError, match="size"):
        stride.render_png(scene, render=stride.RenderOptions(width=15))
    with pytest.raises(stride.InputError, match="camera"):
        stride.render_png(scene, render=stride.RenderOptions(camera="side"))
    with pytest.raises(stride.InputError, match="trace"):
        stride.render_corridor_video(scene, stride.build_corridor(scene), str(tmp_path / "x.mp4"))
    with pytest.raises(stride.InputError):
        stride.render_png(scene, "/nonexistent-folder/x.png")
