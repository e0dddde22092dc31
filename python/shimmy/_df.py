"""_df.py: shimmy.describing_function, the limit cycles the harmonic balance
predicts with describing functions (shimmy/study_df.h), as `shimmy df`
computes them."""
from dataclasses import dataclass

import numpy as np

from ._errors import ComputationError, InputError
from ._lib import Control, ffi, lib, message, pystr, raise_error
from ._result import Result
from ._simulate import ode_settings
from ._sweep import Sweeps, c_array, grid


@dataclass
class DescribingFunction(Result):
    """Predicted limit cycles on a grid of shape `shape` (the sweeps', then
    the family's number of values; () for one point). axes: [(name, values)]
    in display units, the family last. Per point n_cycles (int, 0 .. 8);
    per point and cycle (last axis of length max(n_cycles), ascending in
    amplitude, NaN / False past n_cycles): amplitude (of the first law's
    input, `input` in `input_unit`, e.g. rad), omega [rad/s], stable (bool:
    a slightly larger amplitude decays) and state_amp (shape + (cycles,
    n_states), the states' units). With compare_sim, per point and start
    (small, large): sim_amplitude (of the measured output `sim_output`),
    sim_omega [rad/s] (NaN unless a cycle), sim_outcome. table_amp (n_table,)
    and table_exact, table_fit (n_laws, n_table): the describing functions
    at the base parameters, exact and fitted (NaN where undefined)."""
    axes: list
    input: str
    input_unit: str
    n_cycles: np.ndarray
    amplitude: np.ndarray
    omega: np.ndarray
    stable: np.ndarray
    state_amp: np.ndarray
    state_names: tuple
    sim_output: str
    sim_amplitude: np.ndarray
    sim_omega: np.ndarray
    sim_outcome: np.ndarray
    table_amp: np.ndarray
    table_exact: np.ndarray
    table_fit: np.ndarray

    @property
    def shape(self):
        return self.n_cycles.shape

    def columns(self):
        """One row per predicted cycle (as the CSV; with compare_sim a
        point without a cycle has a row of cycle 0)."""
        cols = {name: [] for name, _ in self.axes}
        for f in ("cycle", "amplitude", "omega", "stable"):
            cols[f] = []
        for s in self.state_names:
            cols[s + "_amp"] = []
        sim = self.sim_amplitude is not None
        if sim:
            for st in ("small", "large"):
                for f in ("amplitude", "omega", "outcome"):
                    cols["sim_%s_%s" % (st, f)] = []
        for idx in np.ndindex(*self.shape):
            nc = int(self.n_cycles[idx])
            for c in range(nc if nc else (1 if sim else 0)):
                for (name, values), i in zip(self.axes, idx):
                    cols[name].append(values[i])
                cols["cycle"].append(c + 1 if nc else 0)
                cols["amplitude"].append(self.amplitude[idx + (c,)] if nc else 0.0)
                cols["omega"].append(self.omega[idx + (c,)] if nc else 0.0)
                cols["stable"].append(bool(self.stable[idx + (c,)]) if nc else True)
                for j, s in enumerate(self.state_names):
                    cols[s + "_amp"].append(self.state_amp[idx + (c, j)] if nc else 0.0)
                if sim:
                    for k, st in enumerate(("small", "large")):
                        cols["sim_%s_amplitude" % st].append(self.sim_amplitude[idx + (k,)])
                        cols["sim_%s_omega" % st].append(self.sim_omega[idx + (k,)])
                        cols["sim_%s_outcome" % st].append(self.sim_outcome[idx + (k,)])
        return cols


def _amp_range(value, what):
    """(A0, A1) with 0 <= A0 < A1, as the command line's A0:A1."""
    try:
        lo, hi = (float(v) for v in value)
    except (TypeError, ValueError):
        raise InputError("%s %r: expected (A0, A1), amplitudes of the input (e.g. rad)"
                         % (what, value), input=what) from None
    if lo < 0 or hi < 0:
        raise InputError("%s %r: the amplitude range starts below 0 (amplitudes are >= 0)"
                         % (what, value), input=what)
    if not hi > lo:
        raise InputError("%s %r: the amplitude range is empty (need A0 < A1)" % (what, value),
                         input=what)
    return lo, hi


def _whole(name, value, lo, hi):
    if isinstance(value, bool) or not isinstance(value, int) or not lo <= value <= hi:
        raise InputError("%s %r: expected a whole number in [%d, %d]" % (name, value, lo, hi),
                         input=name)
    return value


def _number(name, value, lo, hi, unit=""):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not lo <= value <= hi:
        raise InputError("%s %r: expected a number in [%g, %g]%s" % (name, value, lo, hi, unit),
                         input=name)
    return float(value)


def describing_function(gear, sweep=None, family=None, approx="exact", poly_order=2,
                        fit_range=None, fit_samples=200, amp_range=None, scan=1000,
                        compare_sim=False, sim_time=20.0, settle_tol=1e-7, sim_starts=(0.01, 1.0),
                        method=None, rtol=None, atol=None, threads=0, strict=True,
                        progress=None):
    """Describing-function limit cycles (harmonic balance): shimmy df.

    Each static nonlinearity of the model is replaced by its describing
    function at the amplitude A of its input (for somieski: the slip angle
    alpha); every A at which the quasi-linear system has a pair lambda =
    +-i omega is a predicted limit cycle.

    gear         a shimmy.Gear.
    sweep        None (the gear's point), one sweep or a list of two; each
                 "NAME=START:STOP:N", "NAME=V1,V2,..." or (NAME, values) in
                 display units.
    family       one more dimension, slowest: "NAME=V1,V2,..." or (NAME,
                 values), e.g. "k=0,-10,-20,-30,-40" (one curve per value).
    approx       "exact" (default) or "poly": even polynomial fits of the
                 describing functions (the paper's route).
    poly_order   even degree in A of the fits, default 2 (approx="poly").
    fit_range    (A0, A1): the fits' amplitude range (input units, e.g. rad);
                 default 0 .. each law's amp_fit (approx="poly").
    fit_samples  equally spaced fit samples, default 200 (approx="poly").
    amp_range    (A0, A1): amplitudes searched for cycles (input units);
                 default 0 .. the first law's amp_max (1.5 rad for alpha).
    scan         scan points over the amplitude range, default 1000.
    compare_sim  also simulate each point from a small and a large start
                 and measure the cycle reached, default False.
    sim_time     give up each simulation after this time [s], default 20.
    settle_tol   settled when within this of the limit (relative), 1e-7.
    sim_starts   (small, large): offsets of the section state (its unit,
                 e.g. rad), default (0.01, 1).
    method, rtol, atol  the simulations' integrator (default taylor where
                 the model has Taylor coefficients, else dopri5) and
                 tolerances (1e-8, 1e-10).
    threads      OpenMP threads, 0 (default): all; the numbers do not
                 depend on it.
    strict       True (default): ComputationError or InputError if a point
                 fails (as the command line); False: its n_cycles is 0 and
                 point_errors lists it.
    progress     optional callable(done, total) after points.

    Returns DescribingFunction: axes, n_cycles shaped like the grid,
    amplitude (input units), omega [rad/s] and stable shaped (grid...,
    cycles), state_amp (grid..., cycles, n_states), with compare_sim
    sim_amplitude, sim_omega [rad/s], sim_outcome (grid..., 2), and the
    tables of the describing functions.

    Raises InputError (a ValueError) naming a bad argument, ComputationError,
    KeyboardInterrupt on Ctrl-C. The GIL is released while it runs."""
    if approx not in ("exact", "poly"):
        raise InputError("approx %r: expected 'exact' or 'poly'" % (approx,), input="approx")
    poly = approx == "poly"
    if not poly and (poly_order != 2 or fit_range is not None or fit_samples != 200):
        raise InputError("describing_function: poly_order, fit_range and fit_samples need "
                         "approx='poly'", input="approx")
    ctl = Control(threads, progress)
    o = ffi.new("shm_df_options *", lib.shm_df_options_default())
    o.approx = lib.SHM_DF_APPROX_POLY if poly else lib.SHM_DF_APPROX_EXACT
    o.fit.degree = _whole("poly_order", poly_order, 0, 1000)
    o.fit.n_samples = _whole("fit_samples", fit_samples, 1, 100000)
    if fit_range is not None:
        o.fit.a_lo, o.fit.a_hi = _amp_range(fit_range, "fit_range")
        o.fit_range_given = 1
    if amp_range is not None:
        o.hb.a_min, o.hb.a_max = _amp_range(amp_range, "amp_range")
    o.hb.n_scan = _whole("scan", scan, 2, 10000000)
    o.compare_sim = bool(compare_sim)
    if compare_sim:
        o.settle.t_max = _number("sim_time", sim_time, 1e-6, 1e6, " s")
        o.settle.settle_tol = _number("settle_tol", settle_tol, 1e-14, 0.5)
        try:
            small, large = (float(v) for v in sim_starts)
        except (TypeError, ValueError):
            raise InputError("sim_starts %r: expected (SMALL, LARGE)" % (sim_starts,),
                             input="sim_starts") from None
        o.sim_start = [small, large]
        m, opt = ode_settings(gear, method, rtol, atol)
        o.method, o.ode = m, opt[0]
    elif (sim_time, settle_tol, sim_starts, method, rtol, atol) != \
            (20.0, 1e-7, (0.01, 1.0), None, None, None):
        raise InputError("describing_function: the simulation options need compare_sim=True",
                         input="compare_sim")
    with Sweeps(gear, sweep, lib.SHM_DF_MAX_SWEEPS) as sw, \
            Sweeps(gear, family, 1, "family") as fam:
        n_points = int(np.prod(sw.shape + fam.shape))
        if n_points > 200000:
            raise InputError("describing_function: %d points is too many (at most 200000)"
                             % n_points, input="sweep")
        o.n_sweeps = sw.n
        o.sweeps = sw.c
        o.family = fam.c if fam.n else ffi.NULL
        ctl.fill(o.control)
        out = ffi.new("shm_df_result **")
        st, err = ctl.run(lib.shm_df_run, gear._ps, o, out)
        if st != lib.SHM_OK:
            raise_error(err, st, input="describing_function")
        r = out[0]
        try:
            return _result(gear, r, sw.axes + fam.axes, sw.shape + fam.shape, strict)
        finally:
            lib.shm_df_free(r)


def _result(gear, r, axes, shape, strict):
    n, ns = r.n_points, r.n_states
    for k in range(n):
        e = r.point_error[k]
        if strict and e.status != lib.SHM_OK:
            text = message(e) if n == 1 else "describing_function: point %d: %s" % (k + 1,
                                                                                     message(e))
            if e.status == lib.SHM_ERANGE:
                raise InputError(text, input="describing_function", status=e.status)
            raise ComputationError(text, status=e.status)
    counts = c_array(r.n_cycles, n, np.uintp).astype(np.int64)
    first = c_array(r.first_cycle, n, np.uintp).astype(np.int64)
    mc = int(counts.max()) if n else 0
    amp = np.full((n, mc), np.nan)
    omega = np.full((n, mc), np.nan)
    stable = np.zeros((n, mc), bool)
    samp = np.full((n, mc, ns), np.nan)
    for k in range(n):
        for c in range(counts[k]):
            cy = r.cycles[first[k] + c]
            amp[k, c], omega[k, c], stable[k, c] = cy.amplitude, cy.omega, bool(cy.stable)
            samp[k, c] = [cy.state_amp[i] for i in range(ns)]
    sim_out = sim_amp = sim_omega = sim_outcome = None
    if r.compare_sim:
        sims = [r.sim[i] for i in range(2 * n)]
        sim_amp = grid(np.array([s.alpha_amp for s in sims]).reshape(n, 2), shape)
        sim_omega = grid(np.array([s.omega if pystr(lib.shm_settle_outcome_name(s.outcome)) ==
                                   "cycle" else np.nan for s in sims]).reshape(n, 2), shape)
        sim_outcome = grid(np.array([pystr(lib.shm_settle_outcome_name(s.outcome))
                                     for s in sims], dtype=object).reshape(n, 2), shape)
        sim_out = gear.outputs[r.sim_amp_output]
    nl, nt = r.n_laws, r.n_table
    law = gear._m.nonlin[0] if nl else None
    return DescribingFunction(
        axes=axes, input=pystr(law.input) if law else None,
        input_unit=pystr(law.input_unit) if law else None, n_cycles=grid(counts, shape),
        amplitude=grid(amp, shape), omega=grid(omega, shape), stable=grid(stable, shape),
        state_amp=grid(samp, shape), state_names=gear.states, sim_output=sim_out,
        sim_amplitude=sim_amp, sim_omega=sim_omega, sim_outcome=sim_outcome,
        table_amp=c_array(r.table_amp, nt, np.float64),
        table_exact=c_array(r.table_exact, nl * nt, np.float64).reshape(nl, nt),
        table_fit=c_array(r.table_fit, nl * nt, np.float64).reshape(nl, nt))
