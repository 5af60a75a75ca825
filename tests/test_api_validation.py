"""The Python API rejects what the configuration rejects, with the configuration's words.

``Params`` and ``solve`` raise :class:`ParameterError` (a ``ValueError``) whose message names
the key, the value and what is allowed, and never let a ``ZeroDivisionError`` of the
generated code, a comparison ``TypeError`` or a numpy traceback through. Every probe is also
given to the configuration's validation, which must reject it with the same line.
"""

from __future__ import annotations

import copy
import math

import pytest
from sandbox import ROOT

from brachistochrone import Params, solve
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.params import ParameterError, energy
from brachistochrone.settings.schema import load as load_schema
from brachistochrone.settings.validate import ConfigError, check

SCHEMA = load_schema(ROOT / "workflow/schemas/config.schema.yaml")

M = "(Disk mass [kg], eq. (40))"

#: (keyword arguments of Params, the whole message).
PROBES = [
    ({"M": -1}, f"params.M = -1 is not allowed; allowed: a number > 0 {M}"),
    (
        {"k": -0.4},
        "params.k = -0.4 is not allowed; allowed: a number >= 0 (Mass rate of each point "
        "[kg/s], m = m0 - k t, eqs. (1), (40); 0 is the constant-mass limit)",
    ),
    (
        {"m0": 0},
        "params.m0 = 0 is not allowed; allowed: a number > 0 "
        "(Initial mass of each point A and B [kg], eqs. (1), (40))",
    ),
    (
        {"R": 0},
        "params.R = 0 is not allowed; allowed: a number > 0 (Disk radius [m], eqs. (4), (40))",
    ),
    (
        {"g": 0.0},
        "params.g = 0.0 is not allowed; allowed: a number > 0 "
        "(Gravitational acceleration [m/s^2], eqs. (18), (40))",
    ),
    (
        {"a": -1.0},
        "params.a = -1.0 is not allowed; allowed: a number > 0 "
        "(Length scale of the final position [m], eqs. (13), (40))",
    ),
    (
        {"v_r": -10},
        "params.v_r = -10 is not allowed; allowed: a number >= 0 "
        "(Relative speed of the expelled particles [m/s], eqs. (2), (40))",
    ),
    ({"M": math.nan}, f"params.M = .nan is not allowed; allowed: a finite number {M}"),
    ({"M": math.inf}, f"params.M = .inf is not allowed; allowed: a finite number {M}"),
    ({"M": -math.inf}, f"params.M = -.inf is not allowed; allowed: a number > 0 {M}"),
    ({"M": "20"}, f'params.M = "20" is not allowed; allowed: a number > 0 {M}'),
    ({"M": True}, f"params.M = true is not allowed; allowed: a number > 0 {M}"),
    ({"M": None}, f"params.M = null is not allowed; allowed: a number > 0 {M}"),
    (
        {"q2_final": "x"},
        'boundary.q2_final = "x" is not allowed; allowed: a number (Final q2 [m], eq. (13))',
    ),
    (
        {"q1_final_over_a": math.nan},
        "boundary.q1_final_over_a = .nan is not allowed; allowed: a finite number "
        "(Final q1 in units of a [-], eq. (13))",
    ),
    (
        {"q3_final_over_pi": 0},
        "boundary.q3_final_over_pi = 0 is not allowed; allowed: a number other than 0 (the "
        "controls (15) divide by dq3/dt, so q3 is strictly monotone along the motion and cannot "
        "return to its initial value 0, eq. 12)",
    ),
    (
        {"model": "x"},
        'model = "x" is not allowed; allowed: one of "as_printed", "consistent" '
        "(Model variant of eq. (18))",
    ),
    (
        {"model": None},
        'model = null is not allowed; allowed: one of "as_printed", "consistent" '
        "(Model variant of eq. (18))",
    ),
]

SECTION = {"model": None, **{k: "params" for k in DEFAULTS["params"]}}
SECTION.update({k: "boundary" for k in DEFAULTS["boundary"]})


def as_config(kwargs: dict) -> dict:
    """The paper's configuration with the probe's values in their sections."""
    config = copy.deepcopy(DEFAULTS)
    for key, value in kwargs.items():
        if SECTION[key] is None:
            config[key] = value
        else:
            config[SECTION[key]][key] = value
    return config


@pytest.mark.parametrize(("kwargs", "message"), PROBES)
def test_params_rejects(kwargs, message):
    with pytest.raises(ParameterError) as info:
        Params(**kwargs)
    assert str(info.value) == message
    assert info.value.problems == [message]
    assert isinstance(info.value, ValueError)


@pytest.mark.parametrize(("kwargs", "message"), PROBES)
def test_config_rejects_the_same_with_the_same_words(kwargs, message):
    """The same line; the config may add advice on a YAML slip ("; a number in quotes is
    text: ..."), which would be wrong advice in Python (``Params(M="1e-12")``)."""
    with pytest.raises(ConfigError) as info:
        check(as_config(kwargs), SCHEMA)
    problems = info.value.problems
    assert any(p == message or p.startswith(message + "; ") for p in problems), problems


def test_params_names_every_problem_at_once():
    with pytest.raises(ParameterError) as info:
        Params(M=-1, R=0, model="x")
    assert [p.split(" = ")[0] for p in info.value.problems] == ["params.M", "params.R", "model"]


def test_params_stores_floats():
    """Integers are accepted and stored as floats: the sidecars show 20.0 for M = 20."""
    p = Params(M=20, m0=10, k=0, q2_final=0)
    assert p == Params(M=20.0, m0=10.0, k=0.0, q2_final=0.0)
    assert all(type(getattr(p, k)) is float for k in (*DEFAULTS["params"], *DEFAULTS["boundary"]))
    assert p.as_dict()["M"] == 20.0 and repr(p.as_dict()["M"]) == "20.0"


@pytest.mark.parametrize(
    "kwargs",
    [{"k": 0}, {"v_r": 0}, {"q3_final_over_pi": -0.5}, {"model": "consistent"}, {"M": 1e-300}],
)
def test_params_accepts_the_limits_the_config_accepts(kwargs):
    Params(**kwargs)
    check(as_config(kwargs), SCHEMA)


def test_params_defaults_are_the_papers():
    p = Params()
    assert p.as_dict() == {**DEFAULTS["params"], **DEFAULTS["boundary"], "model": "as_printed"}


E = "(Initial mechanical energy [J], eq. (12))"

#: (E0 given to solve, the whole message).
ENERGY_PROBES = [
    ("90", f'E0 = "90" is not allowed; allowed: a number > 0 {E}'),
    (-1, f"E0 = -1 is not allowed; allowed: a number > 0 {E}"),
    (0, f"E0 = 0 is not allowed; allowed: a number > 0 {E}"),
    (math.inf, f"E0 = .inf is not allowed; allowed: a finite number {E}"),
    (math.nan, f"E0 = .nan is not allowed; allowed: a finite number {E}"),
    (None, f"E0 = null is not allowed; allowed: a number > 0 {E}"),
    ([90], f"E0 = [90] is not allowed; allowed: a number > 0 {E}"),
    (True, f"E0 = true is not allowed; allowed: a number > 0 {E}"),
]


@pytest.mark.parametrize(("E0", "message"), ENERGY_PROBES)
def test_solve_rejects_energy_before_deriving(E0, message, monkeypatch):
    """Rejected before the model is derived (no 2 s of sympy for a typo)."""
    import brachistochrone.symbolic.compile as compile_module

    def no_derivation(*_args, **_kwargs):
        raise AssertionError("the model was derived for a rejected E0")

    monkeypatch.setattr(compile_module, "compile_model", no_derivation)
    with pytest.raises(ParameterError) as info:
        solve(E0)
    assert str(info.value) == message


@pytest.mark.parametrize(("E0", "message"), ENERGY_PROBES)
def test_solver_layer_rejects_energy(E0, message, compiled, params):
    from brachistochrone.solving.extremal import solve_tpbvp

    with pytest.raises(ParameterError) as info:
        solve_tpbvp(E0, params, compiled)
    assert str(info.value) == message


def test_energy_accepts_numbers_of_any_kind():
    import numpy as np

    assert [energy(E) for E in (90, 90.0, np.float64(90), np.int64(90))] == [90.0] * 4
    assert all(type(energy(E)) is float for E in (90, np.int64(90)))


def test_solve_rejects_params_that_are_not_params(compiled):
    with pytest.raises(ParameterError, match=r"^params = \{M: 20\} is not allowed; allowed: a "):
        solve(90, {"M": 20}, compiled=compiled)


def test_solve_with_bad_params_cannot_succeed(compiled):
    """solve(90, Params(M=-1)) used to return success: the Params cannot even be made."""
    with pytest.raises(ParameterError, match=r"^params\.M = -1 is not allowed"):
        solve(90, Params(M=-1), compiled=compiled)


@pytest.mark.parametrize("kwargs", [{"R": 0}, {"M": 0}, {"m0": 0}, {"g": 0}])
def test_no_zero_division_from_the_generated_code(kwargs, compiled):
    """Params(R=0) used to end in a ZeroDivisionError inside the generated code."""
    with pytest.raises(ParameterError):
        solve(90, Params(**kwargs), compiled=compiled)
