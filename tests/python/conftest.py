"""Shared helpers of the Python package's tests: the command line to compare
with (SHIMMY_CLI, set by CTest beside PYTHONPATH=build/python) and its CSV."""
import csv
import io
import math
import os
import subprocess

import pytest


def cli_path():
    path = os.environ.get("SHIMMY_CLI")
    if not path:
        pytest.skip("SHIMMY_CLI (the shimmy command line) is not set")
    return path


def run_cli(*args):
    """Run `shimmy ARGS --out -` and return the CSV's header and rows (lists of
    strings), '#' lines left out."""
    p = subprocess.run([cli_path(), *args, "--out", "-"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    lines = [ln for ln in p.stdout.splitlines() if not ln.startswith("#")]
    rows = list(csv.reader(io.StringIO("\n".join(lines))))
    return rows[0], rows[1:]


def same(cell, value):
    """A CSV cell and a Python value are the same number, bit for bit (the
    CSV holds the shortest text that reads back as the double, but for the
    sign of zero, see below); an empty
    cell stands for NaN, "none" or an empty text."""
    if cell == "":
        return value is None or (isinstance(value, str) and value == "") or \
            (isinstance(value, float) and math.isnan(value))
    try:
        x = float(cell)
    except ValueError:
        return cell == str(value)
    v = float(value)
    # A "-0" cell must be -0.0; a "0" cell may stand for either zero (the
    # CSV writer may print -0.0 as 0).
    return x == v and (cell.lstrip()[:1] != "-" or math.copysign(1, v) < 0)


def assert_same(header, row, values):
    bad = [(h, c, v) for h, c, v in zip(header, row, values) if not same(c, v)]
    assert not bad and len(row) == len(values), (bad, row, values)
