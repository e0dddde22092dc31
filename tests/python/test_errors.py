"""Bad inputs raise ValueError subclasses naming the input (with the
library's suggestion); a numerical failure raises ComputationError with the
library's message."""
import pytest

import shimmy


def test_unknown_parameter_names_it_and_suggests():
    with pytest.raises(shimmy.ParameterError) as e:
        shimmy.Gear("somieski", kk=-10)
    assert isinstance(e.value, ValueError) and e.value.input == "kk"
    assert "'kk'" in str(e.value) and "did you mean 'k'" in str(e.value)


def test_parameter_out_of_range_names_it():
    with pytest.raises(shimmy.ParameterError) as e:
        shimmy.Gear("somieski", delta=100)
    assert e.value.input == "delta" and "delta" in str(e.value) and "90" in str(e.value)


def test_parameter_not_a_number():
    with pytest.raises(shimmy.ParameterError) as e:
        shimmy.Gear("somieski", V="fast")
    assert e.value.input == "V"


def test_parameter_file(tmp_path):
    ini = tmp_path / "gear.ini"
    ini.write_text("[parameters]\nk = -12\nV = 40\n")
    g = shimmy.Gear("somieski", params=ini, V=45)
    assert g["k"] == -12 and g["V"] == 45
    assert g.params["k"].source.endswith("gear.ini:2") and g.params["V"].source == "override"
    assert g.params["V"].unit == "m/s"
    bad = tmp_path / "bad.ini"
    bad.write_text("[parameters]\nkx = 1\n")
    with pytest.raises(shimmy.ParameterError) as e:
        shimmy.Gear("somieski", params=bad)
    assert "bad.ini:2" in str(e.value) and "did you mean" in str(e.value)
    with pytest.raises(shimmy.ParameterError) as e:
        shimmy.Gear("somieski", params=tmp_path / "missing.ini")
    assert e.value.input == "params" and "missing.ini" in str(e.value)


def test_unknown_model():
    with pytest.raises(shimmy.InputError) as e:
        shimmy.Gear("somiesky")
    assert e.value.input == "model" and "somieski" in str(e.value)
    assert set(shimmy.models()) >= {"somieski", "gear5d", "landing"}
    assert "psi" in shimmy.models()["somieski"].states


@pytest.mark.parametrize("call, input, text", [
    (lambda g: shimmy.eig(g, sweep="V=1:2"), "sweep", "V=START:STOP:N"),
    (lambda g: shimmy.eig(g, sweep="W=1:2:3"), "sweep", "did you mean 'V'"),
    (lambda g: shimmy.eig(g, sweep=["V=1:2:2", "k=-5:-1:2", "a=0.1:0.2:2"]), "sweep",
     "at most 2"),
    (lambda g: shimmy.simulate(g, init={"phi": 1}), "init", "'phi'"),
    (lambda g: shimmy.simulate(g, method="rk9"), "method", "rk9"),
    (lambda g: shimmy.simulate(g, dt=0), "dt", "dt"),
    (lambda g: shimmy.simulate(g, rtol=1), "rtol", "rtol"),
    (lambda g: shimmy.critical(g, range="V=0:500:3"), "range", "V=MIN:MAX"),
    (lambda g: shimmy.critical(g, solve="q"), "solve", "'q'"),
    (lambda g: shimmy.critical(g, require_stable="V=0:100"), "require_stable", "solve"),
    (lambda g: shimmy.limit_cycles(g, t_max=-1), "limit_cycles", "t_max"),
    (lambda g: shimmy.limit_cycles(g, start="medium"), "start", "medium"),
    (lambda g: shimmy.limit_cycles(g, threads=-1), "threads", "threads"),
])
def test_bad_study_input_names_it(call, input, text):
    with pytest.raises(shimmy.InputError) as e:
        call(shimmy.Gear("somieski", k=-10))
    assert isinstance(e.value, ValueError)
    assert e.value.input == input and text in str(e.value), str(e.value)


def test_integration_failure_is_a_computation_error():
    g = shimmy.Gear("somieski", k=-10)
    with pytest.raises(shimmy.ComputationError) as e:
        shimmy.simulate(g, init={"psi": 0.01}, method="dopri5", rtol=1e-15, atol=1e-300,
                        t_end=1, dt=1)
    assert "step size" in str(e.value) and not isinstance(e.value, ValueError)


def test_help_reads_like_the_command_line():
    doc = shimmy.simulate.__doc__
    for text in ("t_end", "[s]", "dt", "init", "method", "rtol", "atol", "Returns", "Raises"):
        assert text in doc
    for f in (shimmy.eig, shimmy.critical, shimmy.limit_cycles, shimmy.Gear, shimmy.models):
        assert f.__doc__ and len(f.__doc__) > 100
    for f in (shimmy.eig, shimmy.critical, shimmy.limit_cycles):
        assert "threads" in f.__doc__ and ("rad/s" in f.__doc__ or "1/s" in f.__doc__)


def test_every_public_function_documents_every_argument_with_units():
    import inspect
    import re
    funcs = [getattr(shimmy, n) for n in shimmy.__all__ if n[0].islower()]
    assert len(funcs) >= 11
    for f in funcs:
        doc = f.__doc__ or ""
        for name in inspect.signature(f).parameters:
            assert name in doc, "%s: argument %s undocumented" % (f.__name__, name)
        # The studies (not the lookups, nor the MPI job's own calls) state units.
        if f not in (shimmy.models, shimmy.methods) and not f.__name__.startswith("mpi_"):
            assert "Returns" in doc and "Raises" in doc, f.__name__
            assert re.search(r"\[(s|m/s|rad/s|1/s)\]|rad/s", doc), f.__name__ + ": no unit"
            assert "display units" in doc or f is shimmy.simulate, f.__name__
