"""examples/python/gear5d_design.py, the design study of the gear5d gear,
runs with a non-interactive matplotlib backend, writes its figures, and its
answers equal the command line's (critical speeds, damping needed) and each
other's (the Hopf points of the continuation are the critical speeds; the
limit cycles of the map lie where the damping is below the damping
needed)."""
import importlib.util
import os

import numpy as np
import pytest

from conftest import assert_same, run_cli

EXAMPLE = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "examples", "python", "gear5d_design.py")


@pytest.fixture(scope="module")
def answers(tmp_path_factory):
    pytest.importorskip("matplotlib")
    os.environ["MPLBACKEND"] = "Agg"
    spec = importlib.util.spec_from_file_location("gear5d_design", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    out = tmp_path_factory.mktemp("design")
    return out, mod.study(str(out), coarse=True)


def test_figures_are_written(answers):
    out, _ = answers
    for name in ("critical_damping.png", "amplitude_map.png", "bifurcation.png"):
        data = (out / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10000, name


def test_critical_speeds_and_damping_needed_equal_cli(answers):
    _, a = answers
    header, rows = run_cli("critical", "--model", "gear5d", "--range", "V=0:200")
    assert len(rows) == len(a["critical_speeds"]) == 3
    for row, v, change in zip(rows, a["critical_speeds"], a["critical_changes"]):
        assert_same(header[:1], row[:1], [v])
        assert row[header.index("change")] == change
    header, rows = run_cli("critical", "--model", "gear5d", "--solve", "k_psi=0:2000",
                           "--require-stable", "V=2:100")
    d = dict(zip(header, rows[0]))
    assert_same(["k_psi", "critical_V"], [d["k_psi"], d["critical_V"]],
                [a["damping_needed"], a["damping_needed_at_speed"]])
    assert_same(["k_psi"], [rows[1][header.index("k_psi")]], [a["damping_most"]])


def test_hopf_points_are_the_critical_speeds(answers):
    _, a = answers
    inside = a["critical_speeds"][(a["critical_speeds"] > 2) & (a["critical_speeds"] < 100)]
    assert np.allclose(np.sort(a["hopf_speeds"]), inside, rtol=0, atol=1e-6)
    assert (a["hopf_l1"] < 0).all()  # supercritical: stable cycles are born


def test_cycles_only_below_the_damping_needed(answers):
    _, a = answers
    amp, k = a["map_amplitude"], a["map_damping"]
    cycling = np.nan_to_num(amp) > 1e-3
    assert cycling.any() and not cycling[:, k > a["damping_needed"]].any()
