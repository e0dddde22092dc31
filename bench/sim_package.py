#!/usr/bin/python3
"""The 4 s simulation from Python through the shimmy package, against
scipy's solve_ivp DOP853 and against the C library's own time for the same
call, all in one process (imports and loading excluded):

    PYTHONPATH=build/python bench/sim_package.py build/bench/libbench_inproc.so

  package   shimmy.simulate(Gear("somieski"), t_end=4, dt=1e-3,
            init={"psi": 0.01}): 4001 samples of states and outputs into numpy
  C         shm_bench_history (sim_inproc.c): the same shm_simulate_history
            call from C, the package's floor
  scipy     sim_scipy.rhs with DOP853, the same tolerances and samples

Each time is the best of several batches (the package's and C's
alternating), as wall time (perf_counter) and
CPU time of the process (process_time); the package's overhead is its time
over C's. On a shared machine the CPU times are the steadier measure."""
import argparse
import ctypes
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import shimmy  # noqa: E402
import sim_scipy  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402


def best(fns, repeat, batches=7):
    """For each fn of the dict fns, min over batches of (wall, cpu) seconds
    per call; the batches of the different fns alternate, so that a change of
    the machine's load falls on all of them."""
    times = {name: ([], []) for name in fns}
    for fn in fns.values():
        fn()
    for _ in range(batches):
        for name, fn in fns.items():
            w, c = time.perf_counter(), time.process_time()
            for _ in range(repeat):
                fn()
            times[name][0].append((time.perf_counter() - w) / repeat)
            times[name][1].append((time.process_time() - c) / repeat)
    return {name: (min(w), min(c)) for name, (w, c) in times.items()}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("module", help="build/bench/libbench_inproc.so")
    ap.add_argument("--repeat", type=int, default=100)
    ap.add_argument("--repeat-py", type=int, default=3)
    a = ap.parse_args()
    c_hist = ctypes.CDLL(os.path.abspath(a.module)).shm_bench_history
    c_hist.restype = ctypes.c_double
    c_hist.argtypes = [ctypes.c_long, ctypes.POINTER(ctypes.c_double)]
    final = (ctypes.c_double * 3)()
    gear = shimmy.Gear("somieski")
    sim = shimmy.simulate(gear, t_end=4, dt=1e-3, init={"psi": 0.01})
    if c_hist(1, final) < 0 or list(final) != list(sim.states[-1]):
        raise SystemExit("sim_package: the package and the C call disagree")
    t_eval = np.linspace(0.0, 4.0, 4001)
    res = best({"package": lambda: shimmy.simulate(gear, t_end=4, dt=1e-3, init={"psi": 0.01}),
                "C": lambda: c_hist(1, final)}, a.repeat, batches=15)
    res.update(best({"scipy": lambda: solve_ivp(
        sim_scipy.rhs, (0.0, 4.0), [0.01, 0.0, 0.0], method="DOP853", t_eval=t_eval, rtol=1e-8,
        atol=1e-10)}, a.repeat_py, batches=3))
    for name, (w, c) in res.items():
        print("%-8s %9.3f ms wall  %9.3f ms CPU per run" % (name, 1e3 * w, 1e3 * c))
    (pw, pc), (cw, cc), sc = res["package"], res["C"], res["scipy"][1]
    print("package over C: %+.1f %% wall, %+.1f %% CPU; scipy / package: %.0fx CPU"
          % (100 * (pw / cw - 1), 100 * (pc / cc - 1), sc / pc))
    return 0


if __name__ == "__main__":
    sys.exit(main())
