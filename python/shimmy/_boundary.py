"""_boundary.py: shimmy.boundary, the stability boundaries of a gear in a
parameter plane for one value or a family of a third parameter
(shimmy/study_boundary.h), as `shimmy boundary` computes them."""
from dataclasses import dataclass, field

import numpy as np

from ._errors import InputError
from ._lib import Control, cstr, ffi, lib, pystr, raise_error
from ._result import Result
from ._sweep import Sweeps, c_array


@dataclass
class BoundaryCurve:
    """One curve: kind ("complex": a pair lambda = +-i omega; "real":
    lambda = 0), branch (its number from 1), closed (bool), x and y (its
    points in the plane's display units, shape (n,)), omega [rad/s]; for the
    numerical method normal (n, 2) (unit normal in box-scaled coordinates
    toward the side with more unstable eigenvalues), n_unstable_lo and
    n_unstable_hi (eigenvalues with Re > 0 on the two sides) and ends (why
    it ends at its first and last point, e.g. "edge", "closed"); for the
    closed form valid and in_box (bool) and note per point."""
    kind: str
    branch: int
    x: np.ndarray
    y: np.ndarray
    omega: np.ndarray
    closed: bool = False
    normal: np.ndarray = None
    n_unstable_lo: np.ndarray = None
    n_unstable_hi: np.ndarray = None
    ends: tuple = None
    valid: np.ndarray = None
    in_box: np.ndarray = None
    note: np.ndarray = None


@dataclass
class BoundaryFamily:
    """The curves at one family value (`value` in display units, None
    without a family); with the numerical method also the scan grid:
    scan_x (nx,), scan_y (ny,) in display units and scan_n_unstable,
    scan_max_re [1/s] shaped (nx, ny) (scan_max_re[i, j] at scan_x[i],
    scan_y[j]); failures: (kind, x, y, reason) where a curve could not be
    followed."""
    value: float
    curves: list
    scan_x: np.ndarray = None
    scan_y: np.ndarray = None
    scan_n_unstable: np.ndarray = None
    scan_max_re: np.ndarray = None
    failures: list = field(default_factory=list)


@dataclass
class Boundary(Result):
    """Stability boundaries in the plane (x, y) (their names; box
    [x_lo, x_hi] x [y_lo, y_hi] in display units, after clipping, with
    notes), one BoundaryFamily per value of `family_param` (None: one).
    method: "numerical" or "closed_form"."""
    method: str
    x: str
    y: str
    x_lo: float
    x_hi: float
    y_lo: float
    y_hi: float
    notes: tuple
    family_param: str
    families: list

    def columns(self):
        """One row per point, the CSV's columns."""
        cols = {"family": [], "kind": [], "branch": [], "point": [], self.x: [], self.y: [],
                "omega": []}
        extra = ("normal_x", "normal_y", "n_unstable_lo", "n_unstable_hi") \
            if self.method == "numerical" else ("valid", "in_box", "note")
        cols.update((e, []) for e in extra)
        for fam in self.families:
            for cv in fam.curves:
                for i in range(len(cv.x)):
                    cols["family"].append(fam.value)
                    cols["kind"].append(cv.kind)
                    cols["branch"].append(cv.branch)
                    cols["point"].append(i + 1)
                    cols[self.x].append(cv.x[i])
                    cols[self.y].append(cv.y[i])
                    cols["omega"].append(cv.omega[i])
                    if self.method == "numerical":
                        cols["normal_x"].append(cv.normal[i, 0])
                        cols["normal_y"].append(cv.normal[i, 1])
                        cols["n_unstable_lo"].append(cv.n_unstable_lo[i])
                        cols["n_unstable_hi"].append(cv.n_unstable_hi[i])
                    else:
                        cols["valid"].append(bool(cv.valid[i]))
                        cols["in_box"].append(bool(cv.in_box[i]))
                        cols["note"].append(cv.note[i])
        return cols


_UNSET = int(ffi.cast("size_t", -1))  # SHM_BOUNDARY_STUDY_UNSET


def _axis(gear, spec, what):
    if not isinstance(spec, str):
        raise InputError("%s %r: expected 'NAME=MIN:MAX'" % (what, spec), input=what)
    err = ffi.new("shm_error *")
    p, lo, hi = ffi.new("size_t *"), ffi.new("double *"), ffi.new("double *")
    st = lib.shm_range_parse(gear._m, cstr(spec), cstr(what), p, lo, hi, err)
    if st != lib.SHM_OK:
        raise_error(err, st, input=what)
    return p[0], lo[0], hi[0]


def boundary(gear, x, y, family=None, kind="both", scan=41, step=0.005, closed_form=False,
             points=401, threads=0, progress=None):
    """Stability boundaries in a parameter plane, parameter-space method:
    shimmy boundary.

    Every curve in the box where the equilibrium has an eigenvalue lambda =
    i omega (kind complex) or lambda = 0 (kind real), seeded from a scan of
    the box and followed by pseudo-arclength continuation.

    gear         a shimmy.Gear.
    x, y         the plane: "NAME=MIN:MAX" each (display units), e.g.
                 x="V=0:90", y="k=-60:10". An end on an excluded bound
                 (V = 0 where V > 0) moves inside by 1e-3 of the range (a
                 note in the result).
    family       one curve set per value: "NAME=V1,V2,...",
                 "NAME=START:STOP:N" or (NAME, values) in display units;
                 derived parameters follow it.
    kind         "complex", "real" or "both" (default).
    scan         seeding grid of scan x scan nodes, default 41 (3 ... 2000).
    step         largest continuation step, box-scaled, default 0.005
                 (1e-6 ... 0.1).
    closed_form  True: the model's closed-form curves in this plane instead
                 (somieski's (V, k) and (V, e) planes), at `points` x values
                 (default 401).
    threads      OpenMP threads over the family values (0: all); the numbers
                 do not depend on it.
    progress     optional callable(done, total) after family values.

    Returns Boundary: the box, families (one per value) of BoundaryCurve
    (x, y in display units, omega [rad/s], normals, unstable counts) and
    the scan grid (scan_max_re [1/s] shaped (nx, ny)).

    Raises InputError (a ValueError) naming a bad argument, ComputationError,
    KeyboardInterrupt on Ctrl-C. The GIL is released while it runs."""
    ctl = Control(threads, progress)
    o = ffi.new("shm_boundary_study_options *", lib.shm_boundary_study_options_default())
    o.x, o.x_lo, o.x_hi = _axis(gear, x, "x")
    o.y, o.y_lo, o.y_hi = _axis(gear, y, "y")
    if isinstance(scan, bool) or not isinstance(scan, int) or not 3 <= scan <= 2000:
        raise InputError("scan %r: expected a whole number in [3, 2000]" % (scan,),
                         input="scan")
    if isinstance(step, bool) or not isinstance(step, (int, float)) or not 1e-6 <= step <= 0.1:
        raise InputError("step %r: expected a number in [1e-06, 0.1]" % (step,), input="step")
    o.trace.scan_nx = o.trace.scan_ny = scan
    o.trace.step_max = float(step)
    o.trace.step_init = min(o.trace.step_init, o.trace.step_max)
    if kind == "complex":
        o.trace.want_real = 0
    elif kind == "real":
        o.trace.want_complex = 0
    elif kind != "both":
        raise InputError("kind %r: expected 'complex', 'real' or 'both'" % (kind,),
                         input="kind")
    if closed_form:
        if isinstance(points, bool) or not isinstance(points, int) or \
                not 2 <= points <= 10000000:
            raise InputError("points %r: expected a whole number in [2, 10000000]"
                             % (points,), input="points")
        o.closed_form, o.closed_points = 1, points
    with Sweeps(gear, family, 1, "family") as fam:
        if fam.n:
            sw = fam.c[0]
            o.family_param, o.n_family, o.family = sw.param, sw.n, sw.value
        ctl.fill(o.control)
        out = ffi.new("shm_boundary_study_result **")
        st, err = ctl.run(lib.shm_boundary_study_run, gear._ps, o, out)
        if st != lib.SHM_OK:
            raise_error(err, st, input="boundary")
        r = out[0]
        try:
            return _result(gear, r)
        finally:
            lib.shm_boundary_study_free(r)


def _result(gear, r):
    m = gear._m

    def dx(v):
        return lib.shm_param_to_display(m, r.x, v)

    def dy(v):
        return lib.shm_param_to_display(m, r.y, v)
    has_family = r.family_param != _UNSET
    families = []
    for f in range(r.n_family):
        fam = r.family[f]
        value = lib.shm_param_to_display(m, r.family_param, fam.value) if has_family else None
        if r.closed_form:
            families.append(BoundaryFamily(value, _closed_curves(fam, dx, dy)))
            continue
        t = fam.trace
        curves = []
        for b in range(t.n_branches):
            br = t.branch[b]
            pts = [br.pt[i] for i in range(br.n)]
            curves.append(BoundaryCurve(
                kind=pystr(lib.shm_boundary_kind_name(br.kind)), branch=b + 1,
                x=np.array([dx(p.x) for p in pts]), y=np.array([dy(p.y) for p in pts]),
                omega=np.array([p.omega for p in pts]), closed=bool(br.closed),
                normal=np.array([[p.nx, p.ny] for p in pts]).reshape(len(pts), 2),
                n_unstable_lo=np.array([p.n_unstable_lo for p in pts], dtype=int),
                n_unstable_hi=np.array([p.n_unstable_hi for p in pts], dtype=int),
                ends=tuple(pystr(lib.shm_boundary_end_name(br.end[k])) for k in range(2))))
        nx, ny = t.scan_nx, t.scan_ny
        families.append(BoundaryFamily(
            value, curves,
            scan_x=np.array([dx(v) for v in c_array(t.scan_x, nx, np.float64)]),
            scan_y=np.array([dy(v) for v in c_array(t.scan_y, ny, np.float64)]),
            scan_n_unstable=c_array(t.scan_n_unstable, nx * ny, np.intc).reshape(ny, nx).T.copy(),
            scan_max_re=c_array(t.scan_max_re, nx * ny, np.float64).reshape(ny, nx).T.copy(),
            failures=[(pystr(lib.shm_boundary_kind_name(fl.kind)), dx(fl.x), dy(fl.y),
                       ffi.string(fl.reason).decode())
                      for fl in (t.failure[q] for q in range(t.n_failures))]))
    return Boundary(
        method="closed_form" if r.closed_form else "numerical", x=gear.params_name(r.x),
        y=gear.params_name(r.y), x_lo=dx(r.x_lo), x_hi=dx(r.x_hi), y_lo=dy(r.y_lo),
        y_hi=dy(r.y_hi), notes=tuple(ffi.string(r.note[k]).decode() for k in range(2)),
        family_param=gear.params_name(r.family_param) if has_family else None,
        families=families)


def _closed_curves(fam, dx, dy):
    """The closed form's points, one curve per (kind, branch), in x order."""
    by = {}
    for i in range(fam.n_closed):
        p = fam.closed[i]
        by.setdefault((int(p.branch), pystr(lib.shm_boundary_kind_name(p.kind))), []).append(p)
    curves = []
    for (b, kind), pts in sorted(by.items()):
        curves.append(BoundaryCurve(
            kind=kind, branch=b, x=np.array([dx(p.x) for p in pts]),
            y=np.array([dy(p.y) for p in pts]), omega=np.array([p.omega for p in pts]),
            valid=np.array([bool(p.valid) for p in pts]),
            in_box=np.array([bool(p.in_box) for p in pts]),
            note=np.array([pystr(p.note) for p in pts], dtype=object)))
    return curves
