"""stride.read_bench_items reads what the CLI benches store with --items, field for field as the CLI reports it;
stride.bench_corridor_map measures a map as `stride bench corridor` does."""
import concurrent.futures
import csv
import math
import shutil

import numpy as np
import pytest

import stride
from conftest import SAMPLE_MAPS, load_json, without

MAPS = ["poly-30-000.json", "poly-60-001.json", "rect-30-000.json"]  # the bench sorts them by name


@pytest.fixture
def maps(tmp_path):
    d = tmp_path / "maps"
    d.mkdir()
    for name in MAPS:
        shutil.copy(SAMPLE_MAPS / name, d / name)
    return d


def bench_corridor(cli, maps, items, *extra):
    cli("bench", "corridor", "--maps", maps, "--items", items, "--repeat", "1", "-q", *extra)


def test_items_equal_the_files_and_the_cli_table(cli, maps, tmp_path):
    items_dir, table = tmp_path / "items", tmp_path / "maps.csv"
    bench_corridor(cli, maps, items_dir, "--csv", table)
    items = stride.read_bench_items(items_dir)
    assert items.bench == "corridor" and len(items) == len(MAPS) and items.done == len(MAPS)
    assert items.missing == [] and items.folders == [str(items_dir)]
    assert items.key == load_json(items_dir / "item-00000.json")["key"] and items.key["items"] == len(MAPS)
    for i, result in enumerate(items.results):
        assert result == load_json(items_dir / f"item-{i:05d}.json")["result"]
    # The CLI's per-map CSV, column for column, at the CSV's precision.
    with open(table) as f:
        rows = list(csv.DictReader(f))
    fields = {"obstacles": "obstacles", "polytopes": "polytopes", "iris_calls": "iris_calls",
              "thin_overlaps": "thin_overlaps", "ok": "ok", "exact_valid": "exact_ok",
              "seed_path_ms": "seed_ms", "corridor_ms": "corridor_ms", "union_area_m2": "union_area",
              "min_overlap_radius_m": "min_overlap"}
    assert [r["map"] for r in rows] == [r["name"] for r in items.results] == [m[:-5] for m in MAPS]
    for column, field in fields.items():
        ours = items.column(field)
        assert ours.dtype == np.float64 and ours.shape == (len(MAPS),)
        np.testing.assert_allclose(ours, [float(r[column]) for r in rows], rtol=0, atol=1e-3, err_msg=column)
    assert [r["problem"] for r in rows] == [r["exact_problem"] for r in items.results]


def test_shards_give_done_and_missing_items(cli, maps, tmp_path):
    first, second = tmp_path / "shard1", tmp_path / "shard2"
    bench_corridor(cli, maps, first, "--shard", "1/2")
    half = stride.read_bench_items([first])
    assert half.done == 2 and half.missing == [1] and half.results[1] is None
    assert math.isnan(half.column("union_area")[1]) and not np.isnan(half.column("union_area")[[0, 2]]).any()
    bench_corridor(cli, maps, second, "--shard", "2/2")
    both = stride.read_bench_items([first, second])
    assert both.done == 3 and both.missing == [] and both.folders == [str(first), str(second)]
    assert both.results[0] == half.results[0] and both.results[1]["name"] == MAPS[1][:-5]
    assert repr(both) == "BenchItems('corridor', 3 of 3 done)"


def test_bad_folders_raise_the_clis_message(cli, maps, tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    for bad in (tmp_path / "nothing-here", empty):
        cli_error = cli("bench", "merge", bad, check=False).stderr.strip()
        with pytest.raises(stride.InputError) as e:
            stride.read_bench_items([bad])
        assert cli_error == "error: " + str(e.value)
    items_dir = tmp_path / "items"
    bench_corridor(cli, maps, items_dir)
    other = tmp_path / "other"
    bench_corridor(cli, maps, other, "--seed", "2")
    with pytest.raises(stride.InputError, match="items of another bench or other options"):
        stride.read_bench_items([items_dir, other])
    with pytest.raises(stride.InputError, match="not a number"):
        stride.read_bench_items(items_dir).column("name")
    with pytest.raises(stride.InputError, match="no item of bench \"corridor\" has this field"):
        stride.read_bench_items(items_dir).column("no_such_field")


def test_a_map_measured_from_python_is_the_clis_item_but_the_timings(cli, maps, tmp_path):
    timings = ("seed_ms", "corridor_ms", "liu_ms", "liu_cloud_ms")
    for methods, liu_bbox in (("iris", None), ("iris,liu", 1.5)):
        items_dir = tmp_path / methods
        extra = ["--methods", methods, "--seed", "3"] + (["--liu-bbox", liu_bbox] if liu_bbox else [])
        bench_corridor(cli, maps, items_dir, *extra)
        o = stride.CorridorPipelineOptions()
        o.seed_path.seed = 3
        if liu_bbox:
            o.liu.local_bbox = [liu_bbox, liu_bbox]
        for name, want in zip(MAPS, stride.read_bench_items(items_dir).results):
            got = stride.bench_corridor_map(maps / name, o, liu="liu" in methods, repeat=1)
            assert without(got, *timings) == without(want, *timings), (methods, name)
            assert got["liu_run"] == ("liu" in methods) and got["seed_ms"] > 0
    # Without the GIL: a thread pool measures the same rows.
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        rows = list(pool.map(lambda name: stride.bench_corridor_map(maps / name, repeat=1), MAPS))
    alone = [stride.bench_corridor_map(maps / name, repeat=1) for name in MAPS]
    assert [without(r, *timings) for r in rows] == [without(r, *timings) for r in alone]
    with pytest.raises(stride.InputError):
        stride.bench_corridor_map(tmp_path / "no-such-map.json")
