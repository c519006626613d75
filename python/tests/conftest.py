"""Shared fixtures: the repository, the CLI (build/app/stride, or $STRIDE_CLI as ctest sets it) and a runner."""
import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
SAMPLE_MAPS = REPO / "tests" / "data" / "maps-sample"


def cli_path():
    return os.environ.get("STRIDE_CLI", str(REPO / "build" / "app" / "stride"))


@pytest.fixture
def cli():
    """cli(*args) runs the stride CLI and returns the CompletedProcess (text)."""
    def run(*args, check=True):
        p = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True, timeout=600)
        if check and p.returncode != 0:
            raise AssertionError(f"stride {' '.join(map(str, args))}: exit {p.returncode}\n{p.stderr}")
        return p
    return run


def load_json(path):
    with open(path) as f:
        return json.load(f)


def without(doc, *keys):
    """The dict without the keys (timings, which differ from run to run)."""
    return {k: v for k, v in doc.items() if k not in keys}
