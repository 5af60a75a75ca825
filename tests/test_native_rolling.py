"""The rolling on the extremal's centrodes in C (numeric/rolling.c) against its Python reference.

Layer by layer: the compiled jets of the centrodes against the Python ones (complex step), the
compiled rates of the rolling system against the Python mechanics (the generated body's
DescribedBody.motion_at, and the hand-written disk of the test fixture), the C
integration of that non-autonomous system against solve_ivp, and the whole rolled motion
against the scipy path; then what a realization job imports, and the backend's choice.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from types import SimpleNamespace

import numpy as np
import pytest
from rolling_fixture import PAPER_SYSTEM, disk_body, paper_body
from scipy.integrate import solve_ivp

from brachistochrone.api import solve
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.params import MODELS, Params
from brachistochrone.numeric import native
from brachistochrone.pipeline import solve as solve_tasks
from brachistochrone.realization import extremal_rolling
from brachistochrone.realization.extremal_centrodes import extremal_curves, jet_pairs
from brachistochrone.realization.realize import described_body, realize
from brachistochrone.realization.rolling import Branch
from brachistochrone.symbolic.compile import compile_model

#: Compiled jets against the Python ones, relative to each component's largest value: b, b', r,
#: r' are the same arithmetic (bitwise so far); b'', r'' come from the tangent against the complex
#: step, both exact to round-off (measured <= 2e-15).
JET_REL_TOL = 1e-13

#: Compiled rates of the rolling system against DescribedBody.motion_at, relative to each rate's
#: largest value: the same formulas in the same order (measured 0 or ~1e-16).
RATES_REL_TOL = 1e-13

#: The generated body's rates against the hand-written disk's (u = sqrt(W) u_disk): the same
#: mechanics by other formulas (the metric and forces of eqs. 3-10 against W diag(1, 1, R^2) and
#: eq. 18's thrust), relative to each rate's largest value.
HAND_RATES_REL_TOL = 1e-12

#: The C integration of the rolling system against solve_ivp on the same rates: same method and
#: steps, so the end states agree to round-off (as the shooting's, NATIVE_SCIPY_TOL).
NATIVE_SCIPY_TOL = 1e-12

#: Arrival and detachment of the native rolling against the scipy path [s]: both integrate at
#: rtol = atol = 1e-12 over <= 0.9 s, one with the extremal's state alongside (11 components),
#: the other on its interpolant (3): measured <= 8.2e-12 s.
ROLLED_TIME_TOL = 5e-11

#: The normal reaction's least value, both paths (the same curves): relative, measured <= 1.4e-11.
MIN_F_N_REL_TOL = 1e-9

#: The consistent model's rolled body arrives at t_f within this [s] (sigma(t) = t exactly):
#: measured <= 1.9e-13 s on every case of Table 1.
CONSISTENT_ARRIVAL_TOL = 1e-12


def rolling_of(compiled, params):
    """The compiled rolling of the paper's body on ``compiled``'s centrodes, its ``par`` (the
    model's then the body's) and the body."""
    body = described_body(paper_body(), params)
    return (
        extremal_rolling.native_rolling(compiled, body),
        np.concatenate([params.physical, body.par]),
        body,
    )


@pytest.fixture(scope="module")
def extremals():
    """A solved case per model: (params, compiled, result)."""
    out = {}
    for model in MODELS:
        params, compiled = Params(model=model), compile_model(model)
        result = solve(150.0, params, compiled=compiled)
        assert result.success, result.message
        out[model] = params, compiled, result
    return out


@pytest.mark.parametrize("model", MODELS)
def test_compiled_jets_are_the_python_jets(extremals, model):
    params, compiled, result = extremals[model]
    sigma = np.linspace(0.0, result.tf, 401)
    python = np.array(extremal_curves(result, compiled, params).jets(sigma))
    native_curves = extremal_curves(result, compiled, params, rolling_of(compiled, params)[0])
    fast = np.array(native_curves.jets(sigma))
    scale = np.max(np.abs(python), axis=2, keepdims=True)
    assert np.max(np.abs(fast - python) / scale) <= JET_REL_TOL
    one = np.array(native_curves.at(float(sigma[123])))  # the scalar path is the vector path
    assert np.max(np.abs(one - fast[:, :, 123]) / scale[..., 0]) <= JET_REL_TOL


@pytest.mark.parametrize("model", MODELS)
def test_compiled_rates_are_the_python_mechanics(extremals, model):
    """At states (t, y, u) along the extremal with arbitrary t and u: y' sigma_dot, u_dot and
    the work rate of rolling.c are those of DescribedBody.motion_at on the same jets, and those
    of the hand-written disk (test fixture) with u = sqrt(W) u_disk, u_dot = sqrt(W) u_disk_dot +
    u Wdot / (2 W)."""
    params, compiled, result = extremals[model]
    rolling, par, body = rolling_of(compiled, params)
    sigma = np.linspace(0.0, result.tf, 57)
    t = np.linspace(0.0, 0.9 * result.tf, sigma.size)[::-1]
    u = np.linspace(1.5, 4.0, sigma.size) * 6.0
    y = result.sol(sigma)
    rates = rolling.rates(t, np.vstack([y, u, np.zeros_like(u)]), par)
    curves = extremal_curves(result, compiled, params, rolling)
    jets = jet_pairs(rolling.jets(y, params.physical))
    m = body.motion_at(t, sigma, u, jets, Branch(curves))
    ydot = compiled.along("rhs", y, params.physical)
    expected = np.vstack([ydot * m["sigma_dot"], m["u_dot"], m["energy_rate"]])
    scale = np.max(np.abs(expected), axis=1, keepdims=True)
    scale[scale == 0] = 1.0
    assert np.max(np.abs(rates - expected) / scale) <= RATES_REL_TOL
    disk = disk_body(params)
    root_W = np.sqrt(disk.mass(t))
    hand = disk.motion_at(t, sigma, u / root_W, jets, Branch(curves))
    u_dot = hand["u_dot"] * root_W + u * disk.mass_rate / (2 * disk.mass(t))  # d(sqrt(W) u_disk)
    by_hand = np.vstack([ydot * hand["sigma_dot"], u_dot, hand["energy_rate"]])
    assert np.max(np.abs(by_hand - expected) / scale) <= HAND_RATES_REL_TOL


def test_rolling_system_integrates_as_solve_ivp(extremals):
    """The non-autonomous rolling system (mass W(t)) by the C DOP853 and by solve_ivp on the
    same compiled rates: the stage times t + c h, the error norm over 11 components, the dense
    output."""
    params, compiled, result = extremals["as_printed"]
    rolling, par, _body = rolling_of(compiled, params)
    X0 = np.concatenate([result.sol(0.0), [2.4 * 6.0, 0.0]])
    X0[3] = 0.0
    t_end = 0.2

    def rates(t, X):
        return rolling.rates(np.array([t]), X[:, None], par)[:, 0]

    ref = solve_ivp(rates, (0.0, t_end), X0, method="DOP853", rtol=1e-12, atol=1e-12,
                    dense_output=True)  # fmt: skip
    shot = rolling.integrate(
        par, 0.0, t_end, X0, rtol=1e-12, atol=1e-12, guard_index=3, guard=math.inf,
        max_steps=10_000, dense=True,
    )  # fmt: skip
    assert shot.status == native.OK and shot.t == t_end
    assert np.max(np.abs(shot.y - ref.y[:, -1])) <= NATIVE_SCIPY_TOL
    t = np.linspace(0.0, t_end, 301)
    assert np.max(np.abs(shot.sol(t) - ref.sol(t))) <= NATIVE_SCIPY_TOL


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("E0", [10.0, 150.0, 201.0])
def test_native_rolling_is_the_scipy_rolling(model, E0):
    params, compiled = Params(model=model), compile_model(model)
    result = solve(E0, params, compiled=compiled)
    fast = realize(result, compiled, params, "x", paper_body(), backend="native").record()
    ref = realize(result, compiled, params, "x", paper_body(), backend="scipy").record()
    assert fast["outcome"] == ref["outcome"] and fast["detaches"] == ref["detaches"]
    assert abs(fast["t_rolled"] - ref["t_rolled"]) <= ROLLED_TIME_TOL
    if ref["detaches"]:
        assert abs(fast["t_detach"] - ref["t_detach"]) <= ROLLED_TIME_TOL
    assert abs(fast["min_F_N_rolled"] - ref["min_F_N_rolled"]) <= MIN_F_N_REL_TOL * abs(
        ref["min_F_N_rolled"]
    )
    assert fast["samples"] == ref["samples"]
    if model == "consistent":
        assert abs(fast["rolled_minus_tf"]) <= CONSISTENT_ARRIVAL_TOL


def test_native_failure_is_reported_not_raised(extremals):
    """Curves of a state that is not finite: the integration reports the arithmetic failure."""
    params, compiled, result = extremals["as_printed"]
    broken = SimpleNamespace(tf=result.tf, sol=lambda s: np.full((9, *np.shape(s)), math.nan))
    body = described_body(paper_body(), params)
    motion = extremal_rolling.roll_extremal(broken, compiled, params, body, backend="native")
    assert not motion.success and motion.status == -1
    assert motion.message.startswith("arithmetic failure in the rolling equation at t = ")


def test_unknown_backend_is_rejected(extremals):
    params, compiled, _result = extremals["as_printed"]
    body = described_body(paper_body(), params)
    with pytest.raises(ValueError, match="backend: 'fortran' is not one of auto, native, scipy"):
        extremal_rolling.rolling_backend("fortran", compiled, body)


def test_auto_rolls_with_scipy_without_a_compiler_and_says_so_once(
    extremals, monkeypatch, tmp_path, caplog
):
    params, compiled, result = extremals["as_printed"]
    monkeypatch.setenv("CC", str(tmp_path / "no-such-cc"))
    monkeypatch.setenv("BRACHISTOCHRONE_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(extremal_rolling, "_warned", False)
    fresh = type(compiled)(compiled.name, compiled.source, compiled.scalar, compiled.vector)
    code = paper_body()
    body = described_body(type(code)(code.name, code.source, code.scalar, code.vector), params)
    with caplog.at_level("WARNING", logger="brachistochrone"):
        assert extremal_rolling.rolling_backend("auto", fresh, body) == "scipy"
        assert extremal_rolling.rolling_backend("auto", fresh, body) == "scipy"
    lines = [r.getMessage() for r in caplog.records if r.name == "brachistochrone"]
    assert len(lines) == 1 and "no-such-cc" in lines[0] and "scipy" in lines[0]
    with pytest.raises(native.NativeBuildError, match="no-such-cc.* not found"):
        extremal_rolling.roll_extremal(result, fresh, params, body, backend="native")


#: A realization job in a fresh interpreter: the task of the rule, then the modules it loaded.
JOB = """
import json, sys
from brachistochrone.pipeline.realization import realization
realization(case="150", solution=sys.argv[1], code=sys.argv[2], table=sys.argv[3],
            summary=sys.argv[4], body=sys.argv[5])
print(json.dumps(sorted(m for m in sys.modules if m.startswith("scipy"))))
"""


def test_a_realization_job_imports_no_scipy(extremals, tmp_path):
    """Issue 18: the job rolls in C; scipy.integrate (and scipy.optimize) are not imported."""
    _params, compiled, _result = extremals["as_printed"]
    solution, code = tmp_path / "solution.json", tmp_path / "reduced.py"
    code.write_text(compiled.source)
    solve_tasks.solve(
        case="150", code=code, model="as_printed", physical=DEFAULTS["params"],
        boundary=DEFAULTS["boundary"], solver=DEFAULTS["solver"],
        trajectory_points=DEFAULTS["solver"]["trajectory_points"], solution=solution,
        trajectory=tmp_path / "trajectory.csv",
    )  # fmt: skip
    paths = [str(p) for p in (solution, code, tmp_path / "r.csv", tmp_path / "r.json")]
    paths.append(str(PAPER_SYSTEM))
    job = subprocess.run([sys.executable, "-c", JOB, *paths], capture_output=True, text=True)
    assert job.returncode == 0, job.stderr[-2000:]
    assert json.loads(job.stdout.splitlines()[-1]) == []
    assert json.loads((tmp_path / "r.json").read_text())["outcome"] == "arrived"
