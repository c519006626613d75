"""Scenes: load, save, build in code, validate with the CLI's messages."""
import json

import numpy as np
import pytest

import stride
from conftest import REPO


def test_load_save_round_trip(tmp_path):
    s = stride.load_scene(str(REPO / "scenes" / "fig7.json"))
    assert len(s.static_obstacles) > 0 and len(s.moving_obstacles) > 0
    assert all(v.ndim == 2 and v.shape[1] == 2 for v in s.static_obstacles)
    s.save(str(tmp_path / "copy.json"))
    assert stride.load_scene(str(tmp_path / "copy.json")) == s
    assert json.loads(s.to_json())["format"] == "sc-scene/1"


def test_scene_built_in_code_equals_its_file(tmp_path):
    s = stride.Scene()
    s.name = "code"
    s.workspace = [[0, 0], [10, 10]]
    s.start, s.goal = (1, 1), (9, 9)
    s.add_obstacle(np.array([[4, 4], [6, 4], [6, 6], [4, 6]]))
    s.add_moving_obstacle((0.3, 0.3), [[0, 2, 8, 0], [10, 8, 2, 0]], loop="pingpong")
    s.validate()
    s.save(str(tmp_path / "code.json"))
    back = stride.load_scene(str(tmp_path / "code.json"))
    assert back == s
    np.testing.assert_array_equal(back.static_obstacles[0], [[4, 4], [6, 4], [6, 6], [4, 6]])
    assert back.moving_obstacles[0].loop == "pingpong"
    assert back.moving_obstacles[0].pose_at(5) == pytest.approx((5, 5, 0))


def test_bad_scene_raises_input_error_with_the_clis_message(cli, tmp_path):
    s = stride.load_scene(str(REPO / "scenes" / "empty.json"))
    s.add_obstacle([[4, 4], [4, 6], [6, 6], [6, 4]])  # clockwise
    bad = tmp_path / "bad.json"
    bad.write_text(s.to_json())
    with pytest.raises(stride.InputError) as e:
        stride.load_scene(str(bad))
    assert isinstance(e.value, ValueError) and isinstance(e.value, stride.Error)
    assert e.value.file == str(bad) and "static_obstacles[0]" in e.value.field
    p = cli("corridor", bad, check=False)
    assert p.returncode == 2
    assert p.stderr.strip() == "error: " + str(e.value)


def test_bad_input_never_crashes():
    with pytest.raises(stride.InputError):
        stride.parse_scene("{not json")
    with pytest.raises(ValueError):
        stride.Scene().add_obstacle(np.zeros((3, 3)))
    s = stride.Scene()
    s.start = (-5, 0)
    with pytest.raises(stride.InputError, match="start"):
        stride.build_corridor(s)
    with pytest.raises(ValueError, match="loop"):
        stride.MovingObstacle((1, 1), [[0, 0, 0, 0]], loop="sometimes")


def test_generated_map_is_the_gen_maps_one(cli, tmp_path):
    cli("gen-maps", "--out", tmp_path, "--types", "rect", "--counts", "30", "--per-type", "1", "--seed", "3")
    files = sorted(tmp_path.glob("*.json"))
    assert len(files) == 1
    assert stride.generate_map("rect", 30, 0, 3) == stride.load_scene(str(files[0]))


@pytest.mark.parametrize("family,motion", [("crossing", None), ("traffic", None), ("traffic", "headon")])
def test_generated_rooms_are_the_gen_maps_ones(cli, tmp_path, family, motion):
    extra = ["--motion", motion] if motion else []
    cli("gen-maps", "--out", tmp_path, "--family", family, "--types", "random", "--per-type", "2", "--seed", "4",
        *extra)
    files = sorted(tmp_path.glob("*.json"))
    assert len(files) == 2
    for i, f in enumerate(files):
        if family == "crossing":
            assert stride.generate_crossing_scene(i, 4) == stride.load_scene(str(f))
        else:
            assert stride.generate_traffic_scene(i, 4, motion or "random") == stride.load_scene(str(f))
    with pytest.raises(ValueError, match="motion"):
        stride.generate_traffic_scene(0, 4, "zigzag")
