"""The examples run (with their small defaults) in under two minutes each and write their table and figure."""
import os
import subprocess
import sys
import time

import pytest

from conftest import REPO


@pytest.mark.parametrize("script,args,outputs", [
    ("corridor_study.py", [], ["corridor_study.csv", "corridor_study.png"]),
    ("horizon_sweep.py", ["--jobs", "2"], ["horizon_sweep.csv", "horizon_sweep.png"]),
    ("digit_push.py", [], ["digit_push.png", "digit_push_report.json"]),
])
def test_example_runs(tmp_path, script, args, outputs):
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, str(REPO / "examples" / script), "--out", str(tmp_path), *args],
                       capture_output=True, text=True, timeout=180, env=dict(os.environ, MPLBACKEND="Agg"))
    wall = time.perf_counter() - t0
    assert p.returncode == 0, p.stderr
    for name in outputs:
        assert (tmp_path / name).stat().st_size > 0
    assert wall < 120, f"{script} took {wall:.0f} s"
    print(p.stdout)
