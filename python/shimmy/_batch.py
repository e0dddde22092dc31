"""_batch.py: shimmy.batch and shimmy.tolerance, many gears in one run
(shimmy/study_batch.h) and tolerance studies on random samples of them
(shimmy/sample.h), as `shimmy batch --gears` and `--sample` compute them."""
import math
from dataclasses import dataclass

import numpy as np

from ._errors import InputError
from ._lib import Control, cstr, ffi, lib, pystr, raise_error
from ._result import Result
from ._simulate import ode_settings

_MAX_COLUMNS = 64
_count = range  # batch() and tolerance() take an argument named range


@dataclass
class Batch(Result):
    """One row per gear, in input order (arrays of shape (n_gears,) unless
    said). columns: the gears' parameter names, values (n_gears, n_columns)
    in display units as given (NaN: the base gear's value kept). status
    ("ok" or "failed") and message (why; the other fields of a failed gear
    are NaN). Critical speeds over [lo, hi] (speed_param, display units):
    n_crossings, crossings (a list per gear: every speed where stability
    changes, at most 16), v_crit (the lowest speed where the gear turns
    unstable; NaN: none), omega_crit [rad/s], max_re [1/s] (the largest Re
    lambda over the scan) and max_re_speed, unstable (bool: unstable
    somewhere in the range). With require_stable (damping_param): n_intervals,
    damping_min, damping_max (the first interval of damping values stable
    over [require_lo, require_hi]), damping_min_critical,
    damping_max_critical (bool), damping_min_speed, damping_max_speed. At
    speeds (n_speeds,): outcome, amp (half peak-to-peak of section_state,
    its SI unit), omega [rad/s] shaped (n_gears, n_speeds, 2) for the small
    and the large start, bistable (n_gears, n_speeds). With dry friction:
    fold_speed (the lowest speed with a cycle) and fold_note."""
    columns_names: tuple
    values: np.ndarray
    speed_param: str
    lo: float
    hi: float
    status: np.ndarray
    message: np.ndarray
    n_crossings: np.ndarray
    crossings: list
    v_crit: np.ndarray
    omega_crit: np.ndarray
    max_re: np.ndarray
    max_re_speed: np.ndarray
    unstable: np.ndarray
    damping_param: str = None
    n_intervals: np.ndarray = None
    damping_min: np.ndarray = None
    damping_max: np.ndarray = None
    damping_min_critical: np.ndarray = None
    damping_max_critical: np.ndarray = None
    damping_min_speed: np.ndarray = None
    damping_max_speed: np.ndarray = None
    speeds: np.ndarray = None
    section_state: str = None
    outcome: np.ndarray = None
    amp: np.ndarray = None
    omega: np.ndarray = None
    bistable: np.ndarray = None
    fold_speed: np.ndarray = None
    fold_note: np.ndarray = None

    def columns(self):
        cols = {"id": np.arange(1, len(self.status) + 1)}
        for j, name in enumerate(self.columns_names):
            cols[name] = self.values[:, j]
        for f in ("status", "message", "n_crossings", "v_crit", "omega_crit", "max_re",
                  "max_re_speed", "unstable"):
            cols[f] = getattr(self, f)
        cols["crossings"] = [" ".join(repr(float(v)) for v in c) for c in self.crossings]
        if self.damping_param is not None:
            for f in ("n_intervals", "damping_min", "damping_max", "damping_min_critical",
                      "damping_max_critical", "damping_min_speed", "damping_max_speed"):
                cols[f] = getattr(self, f)
        for j, v in enumerate(self.speeds if self.speeds is not None else []):
            for s, start in enumerate(("small", "large")):
                for f in ("outcome", "amp", "omega"):
                    cols["%s_%s@%g" % (f, start, v)] = getattr(self, f)[:, j, s]
            cols["bistable@%g" % v] = self.bistable[:, j]
        if self.fold_speed is not None:
            cols["fold_speed"], cols["fold_note"] = self.fold_speed, self.fold_note
        return cols


@dataclass
class Tolerance(Result):
    """A tolerance study: dists (the distributions' texts), seed, lhs;
    samples (n, n_params) of the sampled parameters (`params`, display
    units); batch (the Batch of the sampled gears); p_shimmy, the share of
    the computed gears unstable somewhere in the speed range, with its 95 %
    Wilson interval (p_lo, p_hi), of n gears (n_unstable unstable, n_failed
    failed); sensitivity: per parameter Spearman's rank correlation with
    max Re lambda (rho_max_re) and with the critical speed (rho_v_crit, NaN
    with fewer than 3 gears with one); ranking: the parameter names by
    |rho_max_re|, largest first."""
    dists: tuple
    seed: int
    lhs: bool
    params: tuple
    samples: np.ndarray
    batch: Batch
    n: int
    n_unstable: int
    n_failed: int
    p_shimmy: float
    p_lo: float
    p_hi: float
    rho_max_re: np.ndarray
    rho_v_crit: np.ndarray
    ranking: tuple

    def columns(self):
        return {"parameter": list(self.params), "spearman_max_re": self.rho_max_re,
                "spearman_crit": self.rho_v_crit,
                "rank": [self.ranking.index(p) + 1 for p in self.params]}


def _axis(gear, spec, what):
    """NAME=MIN:MAX, clipped inside an open bound, both ends valid (as the
    command line's box axes)."""
    if not isinstance(spec, str):
        raise InputError("%s %r: expected 'NAME=MIN:MAX'" % (what, spec), input=what)
    err = ffi.new("shm_error *")
    p, lo, hi = ffi.new("size_t *"), ffi.new("double *"), ffi.new("double *")
    st = lib.shm_range_parse(gear._m, cstr(spec), cstr(what), p, lo, hi, err)
    if st != lib.SHM_OK:
        raise_error(err, st, input=what)
    lib.shm_boundary_clip_axis(gear._m, p[0], lo, hi)
    for v in (lo[0], hi[0]):
        st = lib.shm_param_check_value(gear._m, p[0], lib.shm_param_to_display(gear._m, p[0], v),
                                       err)
        if st != lib.SHM_OK:
            raise InputError("%s %s: %s" % (what, spec, ffi.string(err.msg).decode()),
                             input=what, status=st)
    return p[0], lo[0], hi[0]


def _options(gear, range, scan, require_stable, solve, speeds, t_max, method, rtol, atol):
    o = ffi.new("shm_batch_options *", lib.shm_batch_options_default())
    m = gear._m
    if range is None:
        v = lib.shm_model_role(m, lib.SHM_ROLE_SPEED)
        if v < 0:
            raise InputError("batch: model %s has no forward-speed parameter: give "
                             "range='NAME=MIN:MAX'" % gear.model, input="range")
        range = "%s=0:200" % gear.params_name(v)
    o.speed_param, o.lo, o.hi = _axis(gear, range, "range")
    if isinstance(scan, bool) or not isinstance(scan, int) or not 2 <= scan <= 10000000:
        raise InputError("scan %r: expected a whole number in [2, 10000000]" % (scan,),
                         input="scan")
    o.n_scan = scan
    if require_stable is not None:
        o.require_stable = 1
        p, o.require_lo, o.require_hi = _axis(gear, require_stable, "require_stable")
        if p != o.speed_param:
            raise InputError("require_stable %s: must be the range parameter %s"
                             % (require_stable, gear.params_name(o.speed_param)),
                             input="require_stable")
        if solve is not None:
            o.damping_param, o.damping_lo, o.damping_hi = _axis(gear, solve, "solve")
    elif solve is not None:
        raise InputError("batch: solve goes with require_stable", input="solve")
    values = [] if speeds is None else list(np.atleast_1d(speeds))
    if len(values) > lib.SHM_BATCH_MAX_SPEEDS:
        raise InputError("speeds: at most %d speeds" % lib.SHM_BATCH_MAX_SPEEDS, input="speeds")
    err = ffi.new("shm_error *")
    for v in values:
        try:
            v = float(v)
        except (TypeError, ValueError):
            raise InputError("speeds: %r is not a number" % (v,), input="speeds") from None
        st = lib.shm_param_check_value(m, o.speed_param, v, err)
        if st != lib.SHM_OK:
            raise InputError("speeds: %s" % ffi.string(err.msg).decode(), input="speeds",
                             status=st)
        o.speed[o.n_speeds] = lib.shm_param_to_si(m, o.speed_param, v)
        o.n_speeds += 1
    if isinstance(t_max, bool) or not isinstance(t_max, (int, float)) or \
            not 1e-6 <= t_max <= 1e7:
        raise InputError("t_max %r: expected a number in [1e-06, 1e+07] s" % (t_max,),
                         input="t_max")
    o.cycles.t_max = float(t_max)
    meth, opt = ode_settings(gear, method, rtol, atol)
    o.cycles.method, o.cycles.ode = meth, opt[0]
    return o


def _gear_table(gear, gears):
    """A mapping NAME -> values (display units; NaN keeps the base value),
    e.g. a dict or a pandas DataFrame, into (names, indices, values (n, c))."""
    if not hasattr(gears, "items"):
        raise InputError("gears %r: expected a mapping NAME -> values (a dict or a DataFrame)"
                         % (gears,), input="gears")
    names, cols = [], []
    for name, values in gears.items():
        try:
            v = np.atleast_1d(np.asarray(values, dtype=float))
        except (TypeError, ValueError):
            raise InputError("gears: column %s: expected numbers (display units; NaN keeps the "
                             "base value)" % (name,), input="gears") from None
        if v.ndim != 1:
            raise InputError("gears: column %s: expected one value per gear" % (name,),
                             input="gears")
        names.append(name)
        cols.append(v)
    if not names:
        raise InputError("gears: no columns (a mapping NAME -> values)", input="gears")
    if len(names) > _MAX_COLUMNS:
        raise InputError("gears: at most %d columns" % _MAX_COLUMNS, input="gears")
    n = len(cols[0])
    if n == 0 or any(len(c) != n for c in cols):
        raise InputError("gears: every column needs the same number (>= 1) of values (%s)"
                         % ", ".join("%s: %d" % (a, len(c)) for a, c in zip(names, cols)),
                         input="gears")
    idx = [gear.param_index(name, "gears") for name in names]
    return tuple(gear.params_name(i) for i in idx), idx, np.column_stack(cols)


def _run(gear, o, idx, values, threads, progress):
    ctl = Control(threads, progress)
    n, c = values.shape
    col = ffi.new("size_t[]", list(idx) or [0])
    val = ffi.new("double[]", [float(x) for x in values.ravel()] or [0.0])
    o.n_gears, o.n_columns, o.column, o.value = n, c, col, val
    ctl.fill(o.control)
    out = ffi.new("shm_batch_result **")
    st, err = ctl.run(lib.shm_batch_run, gear._ps, o, out)
    if st != lib.SHM_OK:
        raise_error(err, st, input="batch")
    return out[0], (col, val)


def _batch_result(gear, r, names, values):
    m = gear._m
    vp = r.speed_param
    gs = [r.gear[i] for i in range(r.n_gears)]
    ok = np.array([g.status == lib.SHM_OK for g in gs])

    def disp(p, v):
        return lib.shm_param_to_display(m, p, v) if not math.isnan(v) else math.nan

    def per(f, p=None, dtype=float):
        a = np.array([(disp(p, f(g)) if p is not None else f(g)) if o else math.nan
                      for g, o in zip(gs, ok)], dtype=float)
        return a if dtype is float else np.where(ok, a, 0).astype(dtype)
    res = Batch(
        columns_names=names, values=values, speed_param=gear.params_name(vp),
        lo=disp(vp, r.lo), hi=disp(vp, r.hi),
        status=np.array(["ok" if o else "failed" for o in ok], dtype=object),
        message=np.array([ffi.string(g.message).decode() for g in gs], dtype=object),
        n_crossings=per(lambda g: g.n_crossings, dtype=int),
        crossings=[np.array([disp(vp, g.crossing[k]) for k in range(
            min(g.n_crossings, lib.SHM_BATCH_MAX_CROSSINGS))]) if o else np.zeros(0)
            for g, o in zip(gs, ok)],
        v_crit=per(lambda g: g.v_crit, vp), omega_crit=per(lambda g: g.omega_crit),
        max_re=per(lambda g: g.max_re), max_re_speed=per(lambda g: g.max_re_speed, vp),
        unstable=per(lambda g: g.unstable, dtype=bool))
    if r.require_stable:
        kp = r.damping_param
        has = per(lambda g: g.n_intervals, dtype=int) > 0

        def iv(f, p=None):
            a = per(f, p)
            a[~has] = math.nan
            return a
        res.damping_param = gear.params_name(kp)
        res.n_intervals = per(lambda g: g.n_intervals, dtype=int)
        res.damping_min, res.damping_max = iv(lambda g: g.damping_min, kp), \
            iv(lambda g: g.damping_max, kp)
        res.damping_min_critical = per(lambda g: g.damping_min_critical, dtype=bool) & has
        res.damping_max_critical = per(lambda g: g.damping_max_critical, dtype=bool) & has
        res.damping_min_speed = iv(lambda g: g.damping_min_speed, vp)
        res.damping_max_speed = iv(lambda g: g.damping_max_speed, vp)
    ns = r.n_speeds
    res.speeds = np.array([disp(vp, r.speed[j]) for j in range(ns)])
    res.section_state = gear.states[r.section_state]
    shape = (len(gs), ns, 2)
    res.outcome = np.empty(shape, dtype=object)
    res.amp, res.omega = np.full(shape, math.nan), np.full(shape, math.nan)
    res.bistable = np.zeros(shape[:2], bool)
    for i, (g, o) in enumerate(zip(gs, ok)):
        for j in range(ns if o else 0):
            for s in range(2):
                if g.cycle_status[j][s] != lib.SHM_OK:
                    res.outcome[i, j, s] = "failed"
                    continue
                res.outcome[i, j, s] = pystr(lib.shm_settle_outcome_name(g.outcome[j][s]))
                res.amp[i, j, s], res.omega[i, j, s] = g.amp[j][s], g.omega[j][s]
            res.bistable[i, j] = bool(g.bistable[j])
    if r.has_friction:
        res.fold_speed = np.array([disp(vp, g.fold_speed) if o and g.fold_applies else math.nan
                                   for g, o in zip(gs, ok)])
        res.fold_note = np.array([(ffi.string(g.fold_note).decode() if g.fold_applies
                                   else "no dry friction") if o else "" for g, o in
                                  zip(gs, ok)], dtype=object)
    return res


_DOC_OPTIONS = """
    range        the speed range of the critical speeds, "NAME=MIN:MAX"
                 (display units), default the forward speed over 0:200 (an
                 end on an excluded bound moved inside by 1e-3 of the range).
    scan         scan points of the range, default 401.
    require_stable  "NAME=MIN:MAX" of the range parameter: also the damping
                 that keeps each gear stable at every speed there.
    solve        with require_stable: the damping parameter and its search
                 range, "NAME=MIN:MAX" (default the torsional damping, its
                 value +- 10 max(|value|, 1)).
    speeds       limit cycles at these speeds (display units, at most 16)
                 from a small and a large start.
    t_max        give up a cycle after this simulated time [s], default 20.
    method, rtol, atol  the cycles' integrator (default taylor where the
                 model has Taylor coefficients, else dopri5), tolerances.
    threads      OpenMP threads over the gears (0: all); the numbers do not
                 depend on it.
    progress     optional callable(done, total) after gears."""


def batch(gear, gears, range=None, scan=401, require_stable=None, solve=None, speeds=None,
          t_max=20.0, method=None, rtol=None, atol=None, threads=0, progress=None):
    names, idx, values = _gear_table(gear, gears)
    o = _options(gear, range, scan, require_stable, solve, speeds, t_max, method, rtol, atol)
    r, keep = _run(gear, o, idx, values, threads, progress)
    try:
        return _batch_result(gear, r, names, values)
    finally:
        lib.shm_batch_free(r)
        del keep


def tolerance(gear, dist, n, seed=1, lhs=False, range=None, scan=401, require_stable=None,
              solve=None, speeds=None, t_max=20.0, method=None, rtol=None, atol=None,
              threads=0, progress=None):
    specs = [dist] if isinstance(dist, str) else list(dist)
    if not specs:
        raise InputError("tolerance: needs at least one dist 'NAME=KIND:A:B'", input="dist")
    if len(specs) > _MAX_COLUMNS:
        raise InputError("dist: at most %d" % _MAX_COLUMNS, input="dist")
    if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 100000000:
        raise InputError("n %r: expected a whole number in [1, 100000000]" % (n,), input="n")
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2 ** 63:
        raise InputError("seed %r: expected a whole number in [0, 2^63)" % (seed,),
                         input="seed")
    d = ffi.new("shm_dist[]", len(specs))
    err = ffi.new("shm_error *")
    for j, s in enumerate(specs):
        if not isinstance(s, str):
            raise InputError("dist %r: expected 'NAME=KIND:A:B[:C]'" % (s,), input="dist")
        st = lib.shm_dist_parse(gear._m, cstr(s), b"dist", ffi.addressof(d, j), err)
        if st != lib.SHM_OK:
            raise_error(err, st, input="dist")
    vals = ffi.new("double[]", n * len(specs))
    st = lib.shm_sample_draw(d, len(specs), n, seed, int(bool(lhs)), vals, err)
    if st != lib.SHM_OK:
        raise_error(err, st, input="dist")
    samples = np.frombuffer(ffi.buffer(vals), np.float64).reshape(n, len(specs)).copy()
    idx = [d[j].param for j in _count(len(specs))]
    names = tuple(gear.params_name(i) for i in idx)
    o = _options(gear, range, scan, require_stable, solve, speeds, t_max, method, rtol, atol)
    r, keep = _run(gear, o, idx, samples, threads, progress)
    try:
        b = _batch_result(gear, r, names, samples)
        s = ffi.new("shm_tolerance_summary *")
        st = lib.shm_tolerance_summarize(r, o, 1.959963984540054, s, err)
        if st != lib.SHM_OK:
            raise_error(err, st, input="tolerance")
    finally:
        lib.shm_batch_free(r)
        del keep
    k = s.n_params
    return Tolerance(
        dists=tuple(specs), seed=seed, lhs=bool(lhs), params=names, samples=samples, batch=b,
        n=s.n, n_unstable=s.n_unstable, n_failed=s.n_failed, p_shimmy=s.p, p_lo=s.p_lo,
        p_hi=s.p_hi, rho_max_re=np.array([s.rho_max_re[j] for j in _count(k)]),
        rho_v_crit=np.array([s.rho_v_crit[j] for j in _count(k)]),
        ranking=tuple(names[s.order[j]] for j in _count(k)))


# The docstrings share the options' text (a docstring must be a literal).
batch.__doc__ = ("""Many gears in one run: shimmy batch --gears.

    gear         the base shimmy.Gear; every gear is it with a row of
                 overrides.
    gears        a mapping NAME -> values (display units; NaN keeps the
                 base value), a dict or a pandas DataFrame: gear i sets
                 every NAME to values[i]. A gear whose values are out of
                 range fails alone (status "failed", message).""" + _DOC_OPTIONS + """

    Returns Batch: per gear (arrays of n_gears) the critical speeds
    (v_crit, crossings; display units), omega_crit [rad/s], max_re [1/s],
    unstable; the damping needed; the cycles at the speeds shaped (n_gears,
    n_speeds, 2); the fold speed with dry friction.

    Raises InputError (a ValueError) naming a bad argument, ComputationError,
    KeyboardInterrupt on Ctrl-C. The GIL is released while it runs.""")
tolerance.__doc__ = ("""A tolerance study: n gears sampled from distributions of their
    parameters, the probability of shimmy and the parameters' sensitivity:
    shimmy batch --sample N --dist ... --summary.

    gear         the base shimmy.Gear.
    dist         one or a list of "NAME=KIND:A:B[:C]" (display units):
                 normal:MEAN:SD, uniform:LO:HI, lognormal:MU:SIGMA,
                 triangular:LO:MODE:HI.
    n            the number of gears sampled (1 ... 1e8).
    seed         the sampling seed, default 1 (xoshiro256** seeded by
                 splitmix64: the same numbers on every platform).
    lhs          True: Latin hypercube sampling instead of plain Monte
                 Carlo.""" + _DOC_OPTIONS + """

    Returns Tolerance: samples (n, n_params), the Batch of the samples,
    p_shimmy with its 95 % Wilson interval (p_lo, p_hi), Spearman's rho of
    each parameter with max Re lambda and with the critical speed, ranking.

    Raises InputError (a ValueError) naming a bad argument, ComputationError
    (no gear could be computed), KeyboardInterrupt on Ctrl-C. The GIL is
    released while it runs.""")
