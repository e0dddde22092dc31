"""_simulate.py: shimmy.simulate, a time history of a gear (shimmy/simulate.h's
shm_simulate_history), as `shimmy simulate` computes it."""
import math
from dataclasses import dataclass

import numpy as np

from ._errors import InputError
from ._gear import state_vector
from ._lib import Control, cstr, ffi, lib, pystr, raise_error
from ._result import Result


@dataclass
class Simulation(Result):
    """A time history: t [s] of shape (n,), states (n, n_states) and outputs
    (n, n_outputs) in SI units at t = 0, dt, 2 dt, ... and t_end; their
    names and units; the integrator used and its counters (steps, rejected,
    rhs_evals). sim["psi"] is one state's or output's column."""
    t: np.ndarray
    states: np.ndarray
    outputs: np.ndarray
    state_names: tuple
    output_names: tuple
    state_units: tuple
    output_units: tuple
    method: str
    steps: int
    rejected: int
    rhs_evals: int

    def __getitem__(self, name):
        if name == "t":
            return self.t
        if name in self.state_names:
            return self.states[:, self.state_names.index(name)]
        if name in self.output_names:
            return self.outputs[:, self.output_names.index(name)]
        raise KeyError("%s: not a state or output (states: %s; outputs: %s)"
                       % (name, ", ".join(self.state_names), ", ".join(self.output_names)))

    def columns(self):
        cols = {"t": self.t}
        cols.update((n, self.states[:, i]) for i, n in enumerate(self.state_names))
        cols.update((n, self.outputs[:, i]) for i, n in enumerate(self.output_names))
        return cols


def ode_settings(gear, method, rtol, atol, what="method"):
    """The integrator (default: taylor where the model gives Taylor
    coefficients, else dopri5, as the command line) and its options."""
    opt = ffi.new("shm_ode_options *")
    lib.shm_ode_options_default(opt)
    if method is None:
        method = "taylor" if lib.shimmy_py_has_taylor(gear._m) else "dopri5"
    m = lib.shm_ode_method_find(cstr(method)) if isinstance(method, str) else ffi.NULL
    if m == ffi.NULL:
        raise InputError("%s %r: unknown integrator (known: %s)" % (what, method, ", ".join(
            methods())), input=what)
    if lib.shm_ode_method_needs_series(m) and not lib.shimmy_py_has_taylor(gear._m):
        raise InputError("%s %s: model '%s' gives no Taylor coefficients; use dopri5 or dop853"
                         % (what, method, gear.model), input=what)
    for name, value, lo, hi in (("rtol", rtol, 1e-15, 1e-1), ("atol", atol, 1e-300, 1.0)):
        if value is None:
            continue
        if not isinstance(value, (int, float)) or not lo <= value <= hi:
            raise InputError("%s %r: expected a number in [%g, %g]" % (name, value, lo, hi),
                             input=name)
        setattr(opt, name, float(value))
    return m, opt


def methods():
    """The names of the integrators (method= of simulate and limit_cycles)."""
    return [pystr(lib.shm_ode_method_name(lib.shm_ode_method_at(i)))
            for i in range(lib.shm_ode_method_count())]


def _positive(name, value, lo, hi):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or \
            not (math.isfinite(value) and lo <= value <= hi):
        raise InputError("%s %r: expected a number in [%g, %g] s" % (name, value, lo, hi),
                         input=name)
    return float(value)


def simulate(gear, t_end=4.0, dt=1e-3, init=None, start="initial", method=None, rtol=None,
             atol=None, progress=None):
    """Simulate the gear in time: shimmy simulate's numbers as numpy arrays.

    gear    a shimmy.Gear.
    t_end   end time [s], default 4.
    dt      output spacing [s], default 0.001: samples at 0, dt, 2 dt, ...
            and t_end, from the integrator's dense output (at most 5e7).
    init    initial state, a dict STATE -> value in SI units (rad, rad/s,
            m), e.g. {"psi": 0.01}; states not named start from `start`.
    start   "initial" (default: the model's scenario start, the origin for
            somieski) or "equilibrium".
    method  integrator name (shimmy.methods()); default taylor where the
            model gives Taylor coefficients, else dopri5.
    rtol    relative tolerance, default 1e-8.
    atol    absolute tolerance (SI units of the states), default 1e-10.
    progress  optional callable(done, total) on the calling thread, at most
            every 0.05 s, with the samples done and in all; an exception
            it raises stops the run.

    Returns a Simulation: t [s] (n,), states (n, n_states) and outputs
    (n, n_outputs) in SI, state_names, output_names, units, the method and
    the integrator's counters.

    One integration is sequential: there is no threads= (run several
    simulations in Python threads: the GIL is released while each runs).

    Raises InputError (a ValueError) naming a bad argument, ComputationError
    if the integration fails, KeyboardInterrupt on Ctrl-C (the run stops
    within 0.05 s). The GIL is released while it runs."""
    t_end = _positive("t_end", t_end, 1e-12, 1e9)
    dt = _positive("dt", dt, 1e-12, 1e9)
    if t_end / dt > 5e7:
        raise InputError("t_end %g, dt %g: more than 5e7 output samples" % (t_end, dt),
                         input="dt")
    n = gear._m.n_states
    base = ffi.new("double[]", max(n, 1))
    if start == "initial":
        rc = lib.shm_model_initial_state(gear._m, gear._ps.value, base)
    elif start == "equilibrium":
        rc = lib.shm_model_equilibrium(gear._m, gear._ps.value, base)
    else:
        raise InputError("start %r: expected 'initial' or 'equilibrium'" % (start,),
                         input="start")
    if rc != 0:
        raise InputError("start %s: model '%s' found no %s state" % (start, gear.model, start),
                         input="start")
    x0 = ffi.new("double[]", state_vector(gear, init, "init", [base[i] for i in range(n)]))
    m, opt = ode_settings(gear, method, rtol, atol)
    ctl = Control(0, progress)
    control = ffi.new("shm_study_control *")
    ctl.fill(control)
    out = ffi.new("shm_history **")
    st, err = ctl.run(lib.shm_simulate_history_ctl, gear._m, gear._ps.value, m, opt, x0, t_end,
                      dt, control, out)
    if st != lib.SHM_OK:
        raise_error(err, st)
    h = out[0]
    try:
        # A view of the library's rows, copied column block by column block
        # into the arrays the result owns (one copy of the samples).
        rows = np.frombuffer(ffi.buffer(h.rows, h.n * h.width * 8), np.float64).reshape(
            h.n, h.width)
        ns, no = h.n_states, h.n_outputs
        return Simulation(
            t=rows[:, 0].copy(), states=rows[:, 1:1 + ns].copy(),
            outputs=rows[:, 1 + ns:1 + ns + no].copy(),
            state_names=gear.states, output_names=gear.outputs, state_units=gear.state_units,
            output_units=gear.output_units, method=pystr(lib.shm_ode_method_name(m)),
            steps=h.stats.steps, rejected=h.stats.rejected, rhs_evals=h.stats.rhs_evals)
    finally:
        lib.shm_history_free(h)
