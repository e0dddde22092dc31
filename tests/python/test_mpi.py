"""The package across MPI ranks: outside mpirun one rank; under
`mpirun -n 2`, rank 0's eig sweep and limit-cycle map are those of the
command line in one process, value for value (when the library is built
with MPI and mpirun is on PATH)."""
import os
import shutil
import subprocess
import sys
import textwrap

import pytest

import shimmy
from conftest import cli_path, run_cli, same

SCRIPT = textwrap.dedent("""
    import sys
    import shimmy
    size = shimmy.mpi_init()
    g = shimmy.Gear("somieski", k=-20)
    ev = shimmy.eig(g, sweep=["V=5:85:17", "e=-0.5:0.5:5"], threads=1)
    lc = shimmy.limit_cycles(g, sweep=["V=30:80:6", "k=-30:-10:3"], start="large", threads=1)
    if shimmy.mpi_rank() == 0:
        print(size)
        print(" ".join(repr(float(x)) for x in ev.max_re.ravel(order="F")))
        print(" ".join(repr(float(x)) for x in lc.section_amp.ravel(order="F")))
    shimmy.mpi_finalize()
""")


def test_one_rank_outside_mpirun():
    assert shimmy.mpi_init() == 1
    assert shimmy.mpi_rank() == 0 and shimmy.mpi_size() == 1
    shimmy.mpi_finalize()


def test_under_mpirun():
    if not shimmy.mpi_available() or not shutil.which("mpirun"):
        pytest.skip("no MPI build or no mpirun")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    p = subprocess.run(["mpirun", "--oversubscribe", "-n", "2", sys.executable, "-c", SCRIPT],
                       capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    size, max_re, amp = p.stdout.split("\n")[:3]
    assert size == "2"
    head, rows = run_cli("eig", "--set", "k=-20", "--sweep", "V=5:85:17", "--sweep",
                         "e=-0.5:0.5:5")
    col = head.index("max_re")
    assert len(rows) == 85
    assert all(same(r[col], float(v)) for r, v in zip(rows, max_re.split()))
    head, rows = run_cli("limit-cycle", "--set", "k=-20", "--sweep", "V=30:80:6", "--sweep",
                         "k=-30:-10:3", "--start", "large")
    col = head.index("psi_amp")
    assert len(rows) == 18
    assert all(same(r[col], float(v)) for r, v in zip(rows, amp.split()))
