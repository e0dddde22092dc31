"""_eig.py: shimmy.eig, the eigenvalues of the linearised gear at a point or
over one or two sweeps (shimmy/study_eig.h), as `shimmy eig` computes them."""
from dataclasses import dataclass

import numpy as np

from ._errors import ComputationError
from ._lib import Control, ffi, lib, pystr, raise_error
from ._result import Result
from ._sweep import Sweeps, c_array, grid


@dataclass
class Eig(Result):
    """Eigenvalues over a grid of shape `shape` = (n1, n2) for two sweeps,
    (n1,) for one, () for a single point. axes: [(name, values)] of the swept
    parameters in display units. re, im [1/s]: shape + (n_states,), sorted
    by descending real part (of a pair, positive im first). max_re [1/s],
    stable (bool), n_unstable (int): shape. zeta (damping ratio -re/|lambda|,
    NaN for lambda = 0) and f (frequency im/(2 pi) [Hz]) of each eigenvalue:
    shape + (n_states,). status (int, 0 = ok) and message (str or None) per
    point: a failed point (strict=False) has NaN values."""
    axes: list
    re: np.ndarray
    im: np.ndarray
    max_re: np.ndarray
    stable: np.ndarray
    n_unstable: np.ndarray
    zeta: np.ndarray
    f: np.ndarray
    status: np.ndarray
    message: np.ndarray

    @property
    def shape(self):
        return self.max_re.shape

    @property
    def eigenvalues(self):
        """re + 1j im [1/s], shape + (n_states,)."""
        return self.re + 1j * self.im

    def columns(self):
        cols = {}
        mesh = np.meshgrid(*[v for _, v in self.axes], indexing="ij")
        for (name, _), m in zip(self.axes, mesh):
            cols[name] = m.ravel()
        for i in range(self.re.shape[-1]):
            cols["re_%d" % (i + 1)] = self.re[..., i].ravel()
            cols["im_%d" % (i + 1)] = self.im[..., i].ravel()
        for name in ("max_re", "stable", "n_unstable"):
            cols[name] = getattr(self, name).ravel()
        for i in range(self.re.shape[-1]):
            cols["zeta_%d" % (i + 1)] = self.zeta[..., i].ravel()
            cols["f_%d" % (i + 1)] = self.f[..., i].ravel()
        return cols


def eig(gear, sweep=None, threads=0, strict=True, progress=None):
    """Eigenvalues of the linearised gear at its equilibrium: shimmy eig.

    gear      a shimmy.Gear.
    sweep     None (the gear's own point), one sweep, or a list of two (a
              plane). A sweep is "NAME=START:STOP:N" (N points, ends
              included), "NAME=V1,V2,...", or (NAME, values); values in
              display units (gear.params[NAME].unit), each in its range.
    threads   OpenMP threads, 0 (default): all; the numbers do not depend on
              it.
    strict    True (default): ComputationError if any point fails (as the
              command line); False: failed points are NaN, see status.
    progress  optional callable(done, total) on the calling thread after
              points; an exception it raises cancels the study.

    Returns Eig: axes, re and im [1/s], zeta and f [Hz] shaped (n1[, n2],
    n_states), max_re [1/s], stable, n_unstable, status and message shaped
    (n1[, n2]).

    Raises InputError (a ValueError) naming a bad sweep, ComputationError,
    KeyboardInterrupt on Ctrl-C (the study stops within a point). The GIL is
    released while it runs."""
    ctl = Control(threads, progress)
    with Sweeps(gear, sweep, lib.SHM_EIG_MAX_SWEEPS) as sw:
        o = ffi.new("shm_eig_sweep_options *", lib.shm_eig_sweep_options_default())
        o.n_sweeps = sw.n
        for k in range(sw.n):
            o.sweep[k] = sw.c[k]
        ctl.fill(o.control)
        out = ffi.new("shm_eig_sweep_result **")
        st, err = ctl.run(lib.shm_eig_sweep_run, gear._ps, o, out)
        if st != lib.SHM_OK:
            raise_error(err, st, input="sweep")
        r = out[0]
        try:
            n, ns, shape = r.n_points, r.n_states, sw.shape
            status = c_array(r.status, n, np.intc) if ffi.sizeof("shm_status") == 4 else \
                np.array([r.status[k] for k in range(n)])
            message = np.array([pystr(r.message[k]) for k in range(n)], dtype=object)
            if strict and r.n_failed:
                k = int(np.flatnonzero(status)[0])
                raise ComputationError("eig: point %d: %s" % (k + 1, message[k] or pystr(
                    lib.shm_strerror(int(status[k])))), status=int(status[k]))
            return Eig(
                axes=sw.axes,
                re=grid(c_array(r.re, n * ns, np.float64).reshape(n, ns), shape),
                im=grid(c_array(r.im, n * ns, np.float64).reshape(n, ns), shape),
                max_re=grid(c_array(r.max_re, n, np.float64), shape),
                stable=grid(c_array(r.stable, n, np.intc).astype(bool), shape),
                n_unstable=grid(c_array(r.n_unstable, n, np.intc), shape),
                zeta=grid(c_array(r.zeta, n * ns, np.float64).reshape(n, ns), shape),
                f=grid(c_array(r.freq, n * ns, np.float64).reshape(n, ns), shape),
                status=grid(status, shape), message=grid(message, shape))
        finally:
            lib.shm_eig_sweep_free(r)
