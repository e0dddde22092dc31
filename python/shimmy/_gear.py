"""_gear.py: the models of the registry and a gear: a model with its
parameter set (defaults, an INI file, overrides), as `shimmy --model M
--params FILE --set NAME=VALUE` builds it."""
import math
import os
from dataclasses import dataclass

from ._errors import InputError, ParameterError
from ._lib import cstr, ffi, lib, message, new_error, pystr, raise_error


@dataclass(frozen=True)
class Model:
    """A model of the registry: its name, description and the names of its
    states, parameters and outputs."""
    name: str
    description: str
    states: tuple
    params: tuple
    outputs: tuple


def _model_info(m):
    return Model(pystr(m.name), pystr(m.description),
                 tuple(pystr(m.states[i].name) for i in range(m.n_states)),
                 tuple(pystr(m.params[i].name) for i in range(m.n_params)),
                 tuple(pystr(m.outputs[i].name) for i in range(m.n_outputs)))


def models():
    """The models of the registry, as a dict name -> Model (description,
    state, parameter and output names), in the order `shimmy models` lists
    them."""
    out = {}
    for i in range(lib.shm_model_count()):
        info = _model_info(lib.shm_model_at(i))
        out[info.name] = info
    return out


# The plugins loaded, by absolute path: (model, handle). A plugin stays
# loaded for the life of the process (gears and results may point into it).
_plugins = {}


def find_model(name):
    """The model of a registry name or of a plugin's file (a path with a '/'
    or ending in .so)."""
    if isinstance(name, os.PathLike):
        name = os.fspath(name)
    if not isinstance(name, str):
        raise InputError("model %r: expected a model name (shimmy.models()) or a plugin's "
                         "file" % (name,), input="model")
    if lib.shm_model_is_plugin_path(cstr(name)):
        path = os.path.abspath(name)
        if path not in _plugins:
            err = new_error()
            model, handle = ffi.new("const shm_model **"), ffi.new("void **")
            st = lib.shm_model_load(cstr(name), model, handle, err)
            if st != lib.SHM_OK:
                raise InputError(message(err), input="model", status=st)
            _plugins[path] = (model[0], handle[0])
        return _plugins[path][0]
    m = lib.shm_model_find(cstr(name))
    if m == ffi.NULL:
        raise InputError("model '%s': unknown (known: %s)" % (name, ", ".join(models())),
                         input="model")
    return m


@dataclass(frozen=True)
class Param:
    """One parameter of a gear: its value and range in display units (`unit`;
    the tyre-law angles in degrees, all else SI), where the value came from
    ("default", "derived", the INI file's name and line, "override")."""
    name: str
    symbol: str
    value: float
    unit: str
    lo: float
    hi: float
    default: float
    source: str
    description: str


class ParamTable(dict):
    """The parameters of a gear: a dict name -> Param, printed as a table."""

    def __str__(self):
        rows = [("name", "value", "unit", "range", "source")]
        for p in self.values():
            rows.append((p.name, "%.10g" % p.value, p.unit, "%g .. %g" % (p.lo, p.hi), p.source))
        w = [max(len(r[i]) for r in rows) for i in range(5)]
        return "\n".join("  ".join(c.ljust(w[i]) for i, c in enumerate(r)).rstrip() for r in rows)

    def to_pandas(self):
        """The table as a pandas DataFrame indexed by name (needs pandas)."""
        import pandas as pd
        return pd.DataFrame([vars(p) for p in self.values()]).set_index("name")


class Gear:
    """A gear: a model of the registry with its parameters.

        Gear(model, params=None, **overrides)

    model      the model's name (shimmy.models()), e.g. "somieski", or a
               plugin's file (a path with a '/' or ending in .so, e.g.
               "./mygear.so": docs/writing-a-model.md), loaded once and
               kept for the life of the process.
    params     an INI file (section [parameters], lines NAME = VALUE in
               display units), read after the model's defaults.
    overrides  NAME=VALUE in display units (gear.params[NAME].unit), set
               last, e.g. Gear("somieski", k=-10, V=50).

    Derived parameters follow the others unless set. An unknown name, a
    value out of range or an inconsistent set raises ParameterError (a
    ValueError) with the library's message and suggestion. gear["V"] is a
    value in display units; gear.params the whole table; gear.with_(**kw) a
    copy with more overrides. A gear is read-only once made: studies may use
    it from several threads at once."""

    def __init__(self, model, params=None, **overrides):
        self._m = find_model(model)
        self.model = pystr(self._m.name)
        self._source = os.fspath(model)
        self.params_file = None if params is None else os.fspath(params)
        self.overrides = dict(overrides)
        err = new_error()
        ps = lib.shm_params_create(self._m, err)
        if ps == ffi.NULL:
            raise_error(err, err.status, input="model", parameter=True)
        self._ps = ffi.gc(ps, lib.shm_params_destroy)
        if self.params_file is not None:
            st = lib.shm_params_load_ini(ps, cstr(self.params_file), err)
            if st != lib.SHM_OK:
                raise_error(err, st, input="params", parameter=True)
        for name, value in self.overrides.items():
            try:
                v = float(value)
            except (TypeError, ValueError):
                raise ParameterError("%s=%r: expected a number (%s)" % (name, value,
                                     self._unit(name)), input=name) from None
            st = lib.shm_params_set(ps, cstr(name), v, b"override", err)
            if st != lib.SHM_OK:
                raise_error(err, st, input=name, parameter=True)
        st = lib.shm_params_finish(ps, err)
        if st != lib.SHM_OK:
            raise_error(err, st, input="params", parameter=True)

    def _unit(self, name):
        i = self.param_index(name, check=False)
        return pystr(self._m.params[i].unit) if i is not None else "unknown parameter"

    def param_index(self, name, what=None, check=True):
        """The index of parameter `name` in the model; ParameterError with the
        closest known name if there is none (check=False: None)."""
        err = new_error()
        idx = ffi.new("size_t *")
        st = lib.shm_params_lookup(self._m, cstr(name), cstr(what or name), idx, err)
        if st != lib.SHM_OK:
            if not check:
                return None
            raise ParameterError(message(err), input=what or name, status=st)
        return idx[0]

    def params_name(self, i):
        """The name of parameter index i."""
        return pystr(self._m.params[i].name)

    def with_(self, **overrides):
        """A new Gear with the same model and file, these overrides added."""
        return Gear(self._source, self.params_file, **{**self.overrides, **overrides})

    @property
    def states(self):
        """The state names (their units: state_units)."""
        return tuple(pystr(self._m.states[i].name) for i in range(self._m.n_states))

    @property
    def state_units(self):
        return tuple(pystr(self._m.states[i].unit) for i in range(self._m.n_states))

    @property
    def outputs(self):
        """The output names (their units: output_units)."""
        return tuple(pystr(self._m.outputs[i].name) for i in range(self._m.n_outputs))

    @property
    def output_units(self):
        return tuple(pystr(self._m.outputs[i].unit) for i in range(self._m.n_outputs))

    @property
    def params(self):
        """The parameter table (ParamTable of Param), values in display units."""
        t = ParamTable()
        ps = self._ps
        for i in range(self._m.n_params):
            pi = self._m.params[i]
            t[pystr(pi.name)] = Param(
                pystr(pi.name), pystr(pi.symbol), self._display(i, ps.value[i]), pystr(pi.unit),
                pi.lo, pi.hi, getattr(pi, "def"), ffi.string(ps.source[i]).decode(), pystr(pi.description))
        return t

    def _display(self, i, si):
        return lib.shm_param_to_display(self._m, i, si)

    def __getitem__(self, name):
        i = self.param_index(name)
        return self._display(i, self._ps.value[i])

    def __repr__(self):
        args = [repr(self._source)]
        if self.params_file:
            args.append("params=%r" % self.params_file)
        args += ["%s=%r" % kv for kv in self.overrides.items()]
        return "Gear(%s)" % ", ".join(args)


def state_vector(gear, values, what, base):
    """base (a list of n_states floats) with the named states of the dict
    `values` replaced (SI units); InputError naming `what` for a bad name."""
    x = list(base)
    if values is None:
        return x
    if not hasattr(values, "items"):
        raise InputError("%s %r: expected a dict STATE -> value (states: %s)"
                         % (what, values, ", ".join(gear.states)), input=what)
    for name, v in values.items():
        if name not in gear.states:
            raise InputError("%s: model '%s' has no state '%s' (states: %s)"
                             % (what, gear.model, name, ", ".join(gear.states)), input=what)
        try:
            v = float(v)
        except (TypeError, ValueError):
            raise InputError("%s: %s=%r is not a number" % (what, name, v), input=what) from None
        if not math.isfinite(v):
            raise InputError("%s: %s=%r is not finite" % (what, name, v), input=what)
        x[gear.states.index(name)] = v
    return x

