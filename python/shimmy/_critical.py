"""_critical.py: shimmy.critical, the critical values of the linearised gear
(shimmy/study_critical.h), as `shimmy critical` computes them: the values of
a parameter where stability changes (critical speeds; with a sweep, e.g.
k_crit(V)), or the values of one parameter that keep the gear stable over a
whole range of another (the damping needed up to a speed)."""
import math
from dataclasses import dataclass

import numpy as np

from ._errors import ComputationError, InputError
from ._lib import Control, cstr, ffi, lib, pystr, raise_error
from ._result import Result
from ._sweep import Sweeps

_KIND = {0: "complex", 1: "real"}


@dataclass
class Critical(Result):
    """Crossings (question "crossings"): param (the searched parameter's
    name), lo, hi (its range, display units); per crossing: value (display
    units), omega [rad/s] (0 for a real crossing), kind ("complex" or
    "real"), n_unstable_below, n_unstable_above, change ("stable->unstable",
    "unstable->stable", "unstable->unstable") and, with a sweep,
    sweep_value (the sweep's value it belongs to, display units) with
    sweep_param its name; sweep_values lists all of them (a value may have
    no crossing).
    Require-stable (question "require_stable"): param is the solved
    parameter, require_param the one whose range [require_lo, require_hi]
    must be stable; intervals (n, 2) of the solved parameter's values (display
    units, columns lo and hi), with per end: critical (bool: a boundary
    touches there), critical_value (where, in require_param's display units;
    NaN if not critical), omega [rad/s] and kind."""
    question: str
    param: str
    lo: float
    hi: float
    value: np.ndarray = None
    omega: np.ndarray = None
    kind: np.ndarray = None
    n_unstable_below: np.ndarray = None
    n_unstable_above: np.ndarray = None
    change: np.ndarray = None
    sweep_param: str = None
    sweep_value: np.ndarray = None
    sweep_values: np.ndarray = None
    require_param: str = None
    require_lo: float = None
    require_hi: float = None
    intervals: np.ndarray = None
    critical: np.ndarray = None
    critical_value: np.ndarray = None

    def columns(self):
        if self.question == "crossings":
            cols = {} if self.sweep_param is None else {self.sweep_param: self.sweep_value}
            cols[self.param] = self.value
            for name in ("omega", "kind", "n_unstable_below", "n_unstable_above", "change"):
                cols[name] = getattr(self, name)
            return cols
        n = len(self.intervals)
        return {"interval": np.repeat(np.arange(1, n + 1), 2), "end": ["min", "max"] * n,
                self.param: self.intervals.ravel(), "critical": self.critical.ravel(),
                "critical_" + self.require_param: self.critical_value.ravel(),
                "omega": self.omega.ravel(), "kind": self.kind.ravel()}


def _range(gear, spec, what):
    """NAME=MIN:MAX into (index, lo SI, hi SI), clipped inside the valid
    range as the command line does."""
    if not isinstance(spec, str):
        raise InputError("%s %r: expected 'NAME=MIN:MAX'" % (what, spec), input=what)
    err = ffi.new("shm_error *")
    p, lo, hi = ffi.new("size_t *"), ffi.new("double *"), ffi.new("double *")
    st = lib.shm_range_parse(gear._m, cstr(spec), cstr(what), p, lo, hi, err)
    if st != lib.SHM_OK:
        raise_error(err, st, input=what)
    lib.shm_boundary_clip_axis(gear._m, p[0], lo, hi)
    return p[0], lo[0], hi[0]


def critical(gear, range=None, solve=None, sweep=None, require_stable=None, scan=None,
             threads=0, strict=True, progress=None):
    """Critical values of the linearised gear: shimmy critical.

    Crossings (the default): every value of a parameter where an eigenvalue
    crosses the imaginary axis.
      range    "NAME=MIN:MAX" in display units; default the forward speed
               over 0:200 m/s (clipped inside the valid range), i.e. the
               critical speeds.
      solve    instead of range: "NAME" (its default search range, value
               +- 10 max(|value|, 1)) or "NAME=MIN:MAX".
      sweep    repeat at each value of a second parameter, "NAME=START:STOP:N"
               or (NAME, values), e.g. critical(g, solve="k", sweep="V=10:80:8")
               gives the critical damping k_crit(V).
      scan     scan points, default 401 (2 ... 1e7); crossings closer than a
               scan interval can be missed.
    Require-stable: the values of `solve` that keep the gear stable for
    every value in require_stable="NAME=MIN:MAX", e.g.
    critical(g, solve="k=-100:0", require_stable="V=0.1:100"): the damping
    needed up to 100 m/s; scan is then the boundary grid's nodes per axis
    (default 41, 3 ... 2000).
      threads  OpenMP threads (0: all), the numbers do not depend on it.
      strict   True: ComputationError where the search at a sweep value
               failed (as the command line) or no value keeps the gear
               stable; False: those are left out.
      progress optional callable(done, total) after sweep values.

    Returns Critical (values in display units, omega in rad/s). Raises
    InputError (a ValueError) naming a bad argument, ComputationError,
    KeyboardInterrupt on Ctrl-C. The GIL is released while it runs."""
    if solve is not None and range is not None:
        raise InputError("critical: give solve or range, not both", input="range")
    if require_stable is not None and solve is None:
        raise InputError("critical: require_stable needs solve='NAME[=MIN:MAX]'",
                         input="require_stable")
    if require_stable is not None and sweep is not None:
        raise InputError("critical: require_stable and sweep do not combine", input="sweep")
    req = require_stable is not None
    if scan is None:
        scan = 41 if req else 401
    lo_n, hi_n = (3, 2000) if req else (2, 10000000)
    if isinstance(scan, bool) or not isinstance(scan, int) or not lo_n <= scan <= hi_n:
        raise InputError("scan %r: expected a whole number in [%d, %d]" % (scan, lo_n, hi_n),
                         input="scan")
    ctl = Control(threads, progress)
    o = ffi.new("shm_critical_options *", lib.shm_critical_options_default())
    o.question = lib.SHM_CRITICAL_REQUIRE_STABLE if req else lib.SHM_CRITICAL_CROSSINGS
    if solve is not None and (not isinstance(solve, str) or "=" not in solve):
        o.param = gear.param_index(solve, "solve")
        lo, hi = ffi.new("double *"), ffi.new("double *")
        lib.shm_critical_default_range(gear._ps, o.param, lo, hi)
        o.lo, o.hi = lo[0], hi[0]
    elif solve is not None:
        o.param, o.lo, o.hi = _range(gear, solve, "solve")
    else:
        if range is None:
            if _speed_name(gear) is None:
                raise InputError("critical: model %s has no forward-speed parameter: give "
                                 "range='NAME=MIN:MAX'" % gear.model, input="range")
            range = "%s=0:200" % _speed_name(gear)
        o.param, o.lo, o.hi = _range(gear, range, "range")
    if req:
        o.grid_nodes = scan
        o.require_param, o.require_lo, o.require_hi = _range(gear, require_stable,
                                                             "require_stable")
    else:
        o.n_scan = scan
    with Sweeps(gear, sweep, 1) as sw:
        if sw.n:
            o.sweep = sw.c[0]
        ctl.fill(o.control)
        out = ffi.new("shm_critical_result **")
        st, err = ctl.run(lib.shm_critical_run, gear._ps, o, out)
        if st != lib.SHM_OK:
            raise_error(err, st, input="critical")
        r = out[0]
        try:
            return _result(gear, r, sw, strict)
        finally:
            lib.shm_critical_free(r)


def _speed_name(gear):
    """The name of the model's forward-speed parameter (its SHM_ROLE_SPEED),
    or None."""
    i = lib.shm_model_role(gear._m, lib.SHM_ROLE_SPEED)
    return gear.params_name(i) if i >= 0 else None


def _disp(gear, i, si):
    return lib.shm_param_to_display(gear._m, i, si)


def _result(gear, r, sw, strict):
    name = gear.params_name(r.param)
    lo, hi = _disp(gear, r.param, r.lo), _disp(gear, r.param, r.hi)
    if r.question == lib.SHM_CRITICAL_CROSSINGS:
        for i in range(r.n_values):
            if strict and r.status[i] != lib.SHM_OK:
                raise ComputationError(pystr(r.message[i]) or pystr(lib.shm_strerror(
                    r.status[i])), status=int(r.status[i]))
        c = [r.crossing[j] for j in range(r.n_crossings)]
        res = Critical(
            "crossings", name, lo, hi,
            value=np.array([_disp(gear, r.param, x.value) for x in c]),
            omega=np.array([x.omega for x in c]),
            kind=np.array([_KIND.get(x.kind, str(x.kind)) for x in c], dtype=object),
            n_unstable_below=np.array([x.n_unstable_below for x in c], dtype=int),
            n_unstable_above=np.array([x.n_unstable_above for x in c], dtype=int),
            change=np.array([pystr(lib.shm_crossing_change(ffi.addressof(r.crossing, j)))
                             for j in range(r.n_crossings)], dtype=object))
        if r.has_sweep:
            sname, values = sw.axes[0]
            res.sweep_param, res.sweep_values = sname, values
            owner = np.empty(r.n_crossings)
            for i in range(r.n_values):
                owner[r.first[i]:r.first[i + 1]] = values[i]
            res.sweep_value = owner
        return res
    q, p = r.param, r.require_param
    if strict and r.n_intervals == 0:
        raise ComputationError("critical: no value of %s in [%.10g, %.10g] keeps the gear "
                               "stable for every %s in the range" % (name, lo, hi,
                                                                     gear.params_name(p)))
    ends = [(iv.lo, iv.hi) for iv in (r.interval[j] for j in range(r.n_intervals))]
    shape = (len(ends), 2)

    def field(f):
        return np.array([[f(e) for e in pair] for pair in ends]).reshape(shape)
    return Critical(
        "require_stable", name, lo, hi, require_param=gear.params_name(p),
        require_lo=_disp(gear, p, r.require_lo), require_hi=_disp(gear, p, r.require_hi),
        intervals=field(lambda e: _disp(gear, q, e.q)),
        critical=field(lambda e: bool(e.critical)).astype(bool),
        critical_value=field(lambda e: _disp(gear, p, e.p) if e.critical else math.nan),
        omega=field(lambda e: e.omega if e.critical else math.nan),
        kind=np.array([[_KIND.get(e.kind, str(e.kind)) if e.critical else None for e in pair]
                       for pair in ends], dtype=object).reshape(shape))
