"""_sweep.py: sweeps from Python (a string "NAME=START:STOP:N" or
"NAME=V1,V2,...", or a pair (NAME, values)) into the library's shm_sweep,
and the grid's C order (the first sweep fastest) into numpy's (n1, n2, ...)."""
import numpy as np

from ._errors import InputError
from ._lib import cstr, ffi, lib, raise_error


class Sweeps:
    """Up to `limit` sweeps for `gear`, kept alive for one study call. `axes`:
    a list of (name, values in display units), in the order given."""

    def __init__(self, gear, sweep, limit, what="sweep"):
        if sweep is None:
            specs = []
        elif isinstance(sweep, str) or (isinstance(sweep, tuple) and len(sweep) == 2
                                        and isinstance(sweep[0], str)
                                        and not isinstance(sweep[1], str)):
            specs = [sweep]
        else:
            specs = list(sweep)
        if len(specs) > limit:
            raise InputError("%s: at most %d sweeps (got %d)" % (what, limit, len(specs)),
                             input=what)
        self.gear = gear
        self.c = ffi.new("shm_sweep[]", max(len(specs), 1))
        self._keep = []
        self._parsed = []
        self.axes = []
        try:
            for k, spec in enumerate(specs):
                self._fill(k, spec, what)
        except BaseException:
            self.close()
            raise

    def _fill(self, k, spec, what):
        gear, sw = self.gear, self.c[k]
        err = ffi.new("shm_error *")
        if isinstance(spec, str):
            st = lib.shm_sweep_parse(gear._m, cstr(spec), cstr(what), ffi.addressof(self.c, k),
                                     err)
            if st != lib.SHM_OK:
                raise_error(err, st, input=what)
            self._parsed.append(k)
        else:
            name, values = spec
            i = gear.param_index(name, what)
            v = np.asarray(values, dtype=float).ravel()
            if v.size == 0 or not np.all(np.isfinite(v)):
                raise InputError("%s %s: expected one or more finite values" % (what, name),
                                 input=what)
            to_si = gear._m.params[i].to_si
            buf = ffi.new("double[]", [float(x) * to_si for x in v])
            self._keep.append(buf)
            sw.param, sw.n, sw.value = i, v.size, buf
            text = cstr("%s=%s" % (name, ",".join(repr(float(x)) for x in v)))
            n = len(sw.spec) - 1
            ffi.memmove(sw.spec, text[:n] + b"\0", min(len(text), n) + 1)
        i = sw.param
        self.axes.append((gear.params_name(i), np.array(
            [lib.shm_param_to_display(gear._m, i, sw.value[j]) for j in range(sw.n)])))

    @property
    def n(self):
        return len(self.axes)

    @property
    def shape(self):
        return tuple(len(v) for _, v in self.axes)

    def close(self):
        for k in self._parsed:
            lib.shm_sweep_free(ffi.addressof(self.c, k))
        self._parsed = []

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def c_array(ptr, count, dtype):
    """A numpy copy of `count` elements of a C array."""
    if count == 0:
        return np.zeros(0, dtype=dtype)
    return np.frombuffer(ffi.buffer(ptr, count * ffi.sizeof(ffi.typeof(ptr).item)),
                         dtype=dtype).copy()


def grid(a, shape):
    """Per-point rows in the library's grid order (the first sweep fastest)
    reshaped so that a[i1, i2, ...] is sweep 1's value i1, sweep 2's i2."""
    d, tail = len(shape), a.shape[1:]
    axes = tuple(reversed(range(d))) + tuple(range(d, d + len(tail)))
    return a.reshape(tuple(reversed(shape)) + tail).transpose(axes).copy()

