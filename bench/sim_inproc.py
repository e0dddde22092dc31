#!/usr/bin/python3
"""The simulation benchmark inside one Python process: shimmy's library
(through ctypes on bench/sim_inproc.c's module) against scipy's solve_ivp
DOP853 with the same tolerances and samples (sim_scipy.py), imports and
loading excluded from both timings.

    sim_inproc.py MODULE.so [--previous-seconds S] [--repeat-c N] [--repeat-py N]

Prints the time per run of each and the ratio; with --previous-seconds (a
previous build's time per run of the same simulation, measured in-process
by its bench_sim in the same run), its ratio against the same scipy time.
"""
import argparse
import ctypes
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402
import sim_scipy  # noqa: E402


def load(path):
    lib = ctypes.CDLL(os.path.abspath(path))
    fn = lib.shm_bench_simulate
    fn.restype = ctypes.c_double
    fn.argtypes = [ctypes.c_char_p, ctypes.c_long, ctypes.POINTER(ctypes.c_double)]
    return fn


def time_shimmy(fn, repeat):
    final = (ctypes.c_double * 3)()
    fn(b"taylor", 3, final)  # warm up: first-touch of pages, caches
    best = min(fn(b"taylor", repeat, final) for _ in range(5))
    if best < 0:
        raise SystemExit("sim_inproc: the library's simulation failed")
    return best, list(final)


def time_scipy(repeat):
    t_eval = np.linspace(0.0, 4.0, 4001)
    best = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        sol = solve_ivp(sim_scipy.rhs, (0.0, 4.0), [0.01, 0.0, 0.0], method="DOP853",
                        t_eval=t_eval, rtol=1e-8, atol=1e-10)
        dt = time.perf_counter() - t0
        best = dt if best is None else min(best, dt)
    return best, sol.y[:, -1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("module")
    ap.add_argument("--previous-seconds", type=float)
    ap.add_argument("--repeat-c", type=int, default=200)
    ap.add_argument("--repeat-py", type=int, default=5)
    a = ap.parse_args()
    cur = load(a.module)
    t_py, y_py = time_scipy(a.repeat_py)
    t_c, y_c = time_shimmy(cur, a.repeat_c)
    gap = max(abs(y_c[i] - y_py[i]) for i in range(3))
    print("scipy DOP853   %.4f s per run" % t_py)
    print("shimmy taylor  %.3f ms per run   ratio %.0fx   (final states differ by %.2g)"
          % (1e3 * t_c, t_py / t_c, gap))
    if a.previous_seconds:
        t_p = a.previous_seconds
        print("previous build %.3f ms per run   ratio %.0fx   (this build / previous: %.3f)"
              % (1e3 * t_p, t_py / t_p, t_c / t_p))
    return 0


if __name__ == "__main__":
    sys.exit(main())
