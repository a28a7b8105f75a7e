"""What the Python package's tests share: the build tree's commands (their
paths from ctest's environment, tests/python/CMakeLists.txt) and readers of
the files they write."""

import csv
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("TFSERVO_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
DATA_DIR = os.path.join(os.path.dirname(__file__), "data")


def command(name):
    """The path of a tfservo command of the build tree (TFSERVO_RUN, TFSERVO_CAMPAIGN)."""
    path = os.environ.get(name)
    if not path:
        pytest.fail(name + " is not set: run the Python tests through ctest")
    return path


def run_cli(args, **kwargs):
    result = subprocess.run(args, capture_output=True, text=True, **kwargs)
    assert result.returncode == 0, result.stderr
    return result


def read_trace(path):
    """trace.csv as {column: list of cells}, numbers as Python floats (exact:
    the file writes 17 significant digits)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, cells = rows[0], rows[1:]
    columns = {}
    for i, name in enumerate(header):
        values = [r[i] for r in cells]
        columns[name] = values if name == "status" else [float(v) for v in values]
    return columns


def read_json(path):
    with open(path) as f:
        return json.load(f)


def read_runs_jsonl(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]
