"""Realization by centrodes (:mod:`brachistochrone.realization.realize`) on answers known in
advance.

Closed forms first (a disk rolling down and up an incline, leaving the top of a circular hump,
hanging under a ceiling), then the numeric 1-DOF equation against its symbolic derivation
(``tests/rolling_equation.py``), then the extremals of both models: every case of
Table 1 plus each model's own critical energy.

Each closed form and each model's cases is a test of its own; hence longer than the house's ~300
lines.
"""

from __future__ import annotations

import ast
import inspect
import math

import numpy as np
import pytest
import rolling_equation
import rolling_fixture
import sympy as sp
from rolling_fixture import disk_body, paper_body
from scipy.integrate import solve_ivp

from brachistochrone.api import solve
from brachistochrone.core import tolerances as tol
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.params import MODELS, Params
from brachistochrone.postprocess.kinematics import (
    fixed_centrode,
    fixed_centrode_velocity,
    moving_centrode,
)
from brachistochrone.realization import curve_rolling, rolled_motion, rolling
from brachistochrone.realization import extremal_centrodes as ec
from brachistochrone.realization import extremal_rolling as er
from brachistochrone.realization import realize as rz
from brachistochrone.solving.critical.energy import locate_critical_energy
from brachistochrone.symbolic.compile import compile_model

# -- tolerances of this file, each with its reason ---------------------------------------------

#: Closed forms on a line or circle: the curves are exact, the rolling is integrated at
#: rtol = atol = 1e-12 over ~1 s, so sigma(t) and the arrival time agree to ~1e-11.
CLOSED_FORM_TOL = 1e-9

#: Issue 12's promise for the consistent model, arrival at t_f and the rebuilt pose [s, m, rad]:
#: the tolerances by which the claims and the report call an extremal realized.
REALIZED_TF_TOL = tol.REALIZATION_TIME_TOL
POSE_TOL = tol.REALIZATION_POSE_TOL

#: Rolled reaction against the extremal's control (u1, u2) and eq. (44)'s F_N, relative to
#: max |u| (~770 N): both come from the same states to ~1e-12 relative, but the tangent of a
#: near-cusp (|b'| ~ 3e-5 m/s at the consistent critical energy) is resolved to ~1e-11 rad;
#: measured <= 2e-11 relative.
REACTION_REL_TOL = 1e-9

#: E(t) - E(0) - w(t) relative to the energy scale: u and w are integrated at 1e-12 over
#: ~50 steps, measured <= 5e-10.
ENERGY_BALANCE_TOL = 1e-8

#: Moment balance about C with the reaction applied at the contact [N m]: an identity of the
#: 1-DOF equation and the kinematics, evaluated in floating point on terms of ~1e3 N m.
MOMENT_TOL = 1e-8

#: Numeric kinematics and rates against the lambdified symbolic ones, relative: the same
#: formulas in a different order, ~1e-14; Euler-Savary's phi' on a regular pose is benign.
SYMBOLIC_REL_TOL = 1e-10

#: Second derivatives of the centrodes (complex step) against central differences of the
#: analytic first derivatives with h = 1e-5 s: truncation h^2 |b'''| ~ 1e-8 relative.
FD_REL_TOL = 1e-6

CASES = ("10", "30", "60", "90", "150", "201", "critical")


# -- closed forms: a disk on a straight line ---------------------------------------------------


def line_and_rim(tangent, a: float, length: float) -> rolling.CurvePair:
    """Fixed centrode: the line ``sigma * tangent``; moving: the rim of radius ``a``.

    The disk lies on the side of the normal ``n = (t_y, -t_x)`` (the tangent turned by -90
    degrees, eq. 44), so its centre is at ``b + a n`` and ``F_N > 0`` means pushing; it turns
    by ``phi = sigma / a``. In the body frame the contact is ``r = Rot(-phi)(-a n)``, with
    ``r' = J Rot(-phi) n`` and ``r'' = Rot(-phi) n / a``; ``b' = t``, ``b'' = 0``.
    """
    tx, ty = tangent
    nx, ny = ty, -tx

    def jets(sigma):
        sigma = np.asarray(sigma, dtype=float)
        c, s = np.cos(sigma / a), np.sin(sigma / a)
        rot = (c * nx + s * ny, -s * nx + c * ny)  # Rot(-phi) n
        zero = 0.0 * sigma
        return (
            (sigma * tx, sigma * ty),
            (tx + zero, ty + zero),
            (zero, zero),
            (-a * rot[0], -a * rot[1]),
            (-rot[1], rot[0]),
            (rot[0] / a, rot[1] / a),
        )

    return rolling.CurvePair((0.0, length), jets)


@pytest.mark.parametrize("gyration", [1.0, math.sqrt(0.5)])
def test_disk_rolls_down_an_incline_with_the_closed_form_acceleration(gyration):
    """a = g sin(alpha) / (1 + I / (m a^2)): 1/2 for the disk of eq. (4), 2/3 for a solid one."""
    alpha, a, g, W, v0, length = 0.4, 0.5, 9.80665, 30.0, 0.7, 2.0
    curves = line_and_rim((-math.cos(alpha), -math.sin(alpha)), a, length)
    rho = gyration * a
    body = rolling_fixture.Body(mass0=W, mass_rate=0.0, gyration_radius=rho, g=g)
    motion = curve_rolling.roll(curves, body, sigma_dot0=v0)
    assert motion.success and motion.outcome == "arrived", motion.message
    accel = g * math.sin(alpha) / (1 + rho**2 / a**2)
    t_arrive = (-v0 + math.sqrt(v0**2 + 2 * accel * length)) / accel
    assert abs(motion.t_end - t_arrive) <= CLOSED_FORM_TOL
    t = np.linspace(0.0, motion.t_end, 101)
    m = motion.evaluate(t)
    np.testing.assert_allclose(m["sigma"], v0 * t + accel * t**2 / 2, atol=CLOSED_FORM_TOL)
    np.testing.assert_allclose(m["F_N"], W * g * math.cos(alpha), rtol=CLOSED_FORM_TOL)
    friction = -W * g * math.sin(alpha) * rho**2 / (a**2 + rho**2)  # up the slope
    np.testing.assert_allclose(m["F_T"], friction, rtol=CLOSED_FORM_TOL)
    np.testing.assert_allclose(m["phi"], m["sigma"] / a, atol=CLOSED_FORM_TOL)
    assert np.max(np.abs(m["energy"] - m["energy"][0] - m["work"])) <= CLOSED_FORM_TOL * W * g
    assert np.all(m["work"] == 0.0)  # constant mass, no thrust: the energy itself is constant
    assert math.isnan(motion.t_detach) and motion.min_F_N > 0


def test_disk_rolling_up_an_incline_stalls_where_its_energy_runs_out():
    alpha, a, g, v0 = 0.3, 0.5, 9.80665, 1.2
    curves = line_and_rim((-math.cos(alpha), math.sin(alpha)), a, 5.0)
    body = rolling_fixture.Body(mass0=30.0, mass_rate=0.0, gyration_radius=a, g=g)
    motion = curve_rolling.roll(curves, body, sigma_dot0=v0)
    decel = g * math.sin(alpha) / 2
    assert motion.success and motion.outcome == "stalled", motion.message
    assert abs(motion.t_end - v0 / decel) <= CLOSED_FORM_TOL
    assert abs(motion.sigma_end - v0**2 / (2 * decel)) <= CLOSED_FORM_TOL
    assert "stalled" in motion.message


def test_disk_under_a_ceiling_detaches_at_once():
    """Gravity pulls a disk hanging under a line away from it: F_N = -W g from the start."""
    curves = line_and_rim((1.0, 0.0), 0.5, 1.0)
    body = rolling_fixture.Body(mass0=30.0, mass_rate=0.0, gyration_radius=0.5, g=9.80665)
    motion = curve_rolling.roll(curves, body, sigma_dot0=1.0)
    assert motion.success and motion.outcome == "detached" and motion.status == 2
    assert motion.t_detach == 0.0 and motion.sigma_detach == 0.0
    assert abs(motion.min_F_N + 30.0 * 9.80665) <= CLOSED_FORM_TOL * 300
    assert motion.arrived  # a two-sided track holds it to the end


# -- curves of a symbolic pose -----------------------------------------------------------------


def curves_of_pose(X, Y, Phi, s, span) -> rolling.CurvePair:
    """Lambdified :func:`rolling_equation.centrodes_of_pose` as a :class:`CurvePair`."""
    pairs = rolling_equation.centrodes_of_pose(X, Y, Phi, s)
    functions = [sp.lambdify(s, list(p), "numpy") for p in pairs]

    def jets(sigma):
        sigma = np.asarray(sigma, dtype=float)
        return tuple(
            tuple(np.broadcast_to(np.asarray(v, dtype=float), sigma.shape) for v in f(sigma))
            for f in functions
        )

    return rolling.CurvePair(span, jets)


def test_disk_leaves_the_top_of_a_hump_at_the_closed_form_angle():
    """Disk (radius a, I = W a^2) rolling over a circle of radius Rc from its top at speed v0.

    With L = Rc + a and kappa = 1 + I/(W a^2) = 2, energy and the normal law
    W g cos(theta) - N = W v^2 / L give N = 0 at cos(theta) = (v0^2/(g L) + 2/kappa)/(1 + 2/kappa).
    The curves come from the pose by :func:`rolling_equation.centrodes_of_pose`.
    """
    Rc, a, g, v0 = 1.5, 0.5, 9.80665, 0.8
    L = Rc + a
    s = sp.Symbol("s", real=True)
    theta = s / Rc  # contact angle from the top, moving left (counterclockwise)
    curves = curves_of_pose(-L * sp.sin(theta), L * sp.cos(theta), L * s / (Rc * a), s, (0, 3.0))
    b = curves.jets(np.linspace(0.0, 3.0, 7))
    np.testing.assert_allclose(np.hypot(*b[0]), Rc, rtol=1e-14)  # the base is the circle
    np.testing.assert_allclose(np.hypot(*b[3]), a, rtol=1e-14)  # the roulette is the rim
    body = rolling_fixture.Body(mass0=30.0, mass_rate=0.0, gyration_radius=a, g=g)
    motion = curve_rolling.roll(curves, body, sigma_dot0=v0 * Rc / L)
    kappa = 2.0
    cos_theta = (v0**2 / (g * L) + 2 / kappa) / (1 + 2 / kappa)
    assert motion.success and motion.outcome == "detached", motion.message
    assert abs(motion.sigma_detach / Rc - math.acos(cos_theta)) <= CLOSED_FORM_TOL


# -- the numeric 1-DOF equation against the symbolic derivation --------------------------------


@pytest.fixture(scope="module")
def equation():
    return rolling_equation.derive()


def test_derived_kinetic_energy_is_eq4(equation):
    """T summed over the disk and the points A, B is eq. (4) along the pose."""
    M, m0, k, _v_r, R, _g = equation.par
    s, sd, t = equation.s, equation.sd, equation.t
    X, Y, Phi = (f(s) for f in (equation.X, equation.Y, equation.Phi))
    W = M + 2 * (m0 - k * t)
    eq4 = W * (sp.diff(X, s) ** 2 + sp.diff(Y, s) ** 2 + R**2 * sp.diff(Phi, s) ** 2) * sd**2 / 2
    assert sp.simplify(equation.kinetic_energy - eq4) == 0


def test_numeric_rolling_equation_matches_lagrange(equation):
    """On a generic pose with the paper's variable mass and thrust: u_dot, the reaction and the
    pose rebuilt from the curves, numeric (:func:`realization.rolling_state`) vs symbolic."""
    params = Params()
    s, sd, t = equation.s, equation.sd, equation.t
    X = 0.6 * s + 0.3 * s**2 - 0.2 * sp.sin(2 * s)
    Y = -0.8 * s + 0.5 * s**2
    Phi = 0.1 + 1.7 * s + 0.4 * s**2
    curves = curves_of_pose(X, Y, Phi, s, (0.0, 1.0))
    body = disk_body(params)

    F_x, F_y, moment, sdd = rolling_equation.reaction_of_pose(equation, X, Y, Phi)
    G = sum(sp.diff(e, s) ** 2 for e in (X, Y)) + params.R**2 * sp.diff(Phi, s) ** 2
    u_dot = sp.sqrt(G) * sdd + sp.diff(G, s) * sd**2 / (2 * sp.sqrt(G))
    values = dict(zip(equation.par, params.physical, strict=True))
    symbolic = sp.lambdify(
        (s, sd, t), [e.subs(values) for e in (u_dot, F_x, F_y, moment, X, Y, Phi, G)], "numpy"
    )

    sigma = np.linspace(0.0, 1.0, 11)
    time = np.linspace(0.0, 0.6, 11)
    sigma_dot = np.linspace(0.5, 2.0, 11)
    ref = [np.broadcast_to(v, sigma.shape) for v in symbolic(sigma, sigma_dot, time)]
    u = np.sqrt(ref[7]) * sigma_dot
    num = rolling_fixture.rolling_state(curves, body, time, sigma, u)
    np.testing.assert_allclose(num["C"][0], ref[4], rtol=SYMBOLIC_REL_TOL, atol=1e-14)
    np.testing.assert_allclose(num["C"][1], ref[5], rtol=SYMBOLIC_REL_TOL, atol=1e-14)
    np.testing.assert_allclose(num["phi"], ref[6], rtol=SYMBOLIC_REL_TOL)
    np.testing.assert_allclose(num["sigma_dot"], sigma_dot, rtol=SYMBOLIC_REL_TOL)
    scale = np.max(np.abs(ref[0]))
    np.testing.assert_allclose(num["u_dot"], ref[0], rtol=0, atol=SYMBOLIC_REL_TOL * scale)
    force = max(np.max(np.abs(ref[1])), np.max(np.abs(ref[2])))
    np.testing.assert_allclose(num["reaction"][0], ref[1], atol=SYMBOLIC_REL_TOL * force)
    np.testing.assert_allclose(num["reaction"][1], ref[2], atol=SYMBOLIC_REL_TOL * force)
    assert np.max(np.abs(ref[3])) <= SYMBOLIC_REL_TOL * force  # Lagrange = Newton-Euler
    assert np.max(np.abs(num["moment_residual"])) <= MOMENT_TOL


def test_energy_balance_on_a_generic_pose():
    """d(T + Pi)/dt = P_thrust + Wdot (u^2/2 + g y_C) along a rolled motion with thrust."""
    s = sp.Symbol("s", real=True)
    X, Y, Phi = 0.6 * s + 0.3 * s**2, -0.8 * s + 0.5 * s**2, 1.7 * s + 0.4 * s**2
    curves = curves_of_pose(X, Y, Phi, s, (0.0, 1.0))
    motion = curve_rolling.roll(curves, disk_body(Params()), sigma_dot0=1.0)
    assert motion.success, motion.message
    m = motion.evaluate(np.linspace(0.0, motion.t_end, 201))
    scale = np.max(np.abs(m["energy"]))
    assert np.max(np.abs(m["energy"] - m["energy"][0] - m["work"])) <= ENERGY_BALANCE_TOL * scale
    assert np.max(np.abs(m["work"])) > 1.0  # the thrust and the mass change do work here


# -- the extremals' centrodes ------------------------------------------------------------------


@pytest.fixture(scope="module")
def solved():
    """Every case of both models: (params, compiled, result, realization, record) by (model,
    case)."""
    out = {}
    for model in MODELS:
        params = Params(model=model)
        compiled = compile_model(model)
        energies = {c: float(c) for c in CASES[:-1]}
        energies["critical"] = locate_critical_energy(
            params,
            compiled,
            E_start=DEFAULTS["critical"]["search_start"],
            growth=DEFAULTS["critical"]["growth"],
        ).E0c
        for case, E0 in energies.items():
            result = solve(E0, params, compiled=compiled)
            assert result.success, result.message
            real = rz.realize(result, compiled, params, case, paper_body())
            out[model, case] = (params, compiled, result, real, real.record())
    return out


@pytest.mark.parametrize("model", MODELS)
def test_extremal_curves_are_eqs_42_43_with_their_derivatives(model):
    params = Params(model=model)
    compiled = compile_model(model)
    result = solve(150.0, params, compiled=compiled)
    curves = ec.extremal_curves(result, compiled, params)
    sigma = np.linspace(0.0, result.tf, 41)
    b, b1, b2, r, r1, r2 = curves.jets(sigma)
    y = result.sol(sigma)
    ydot = compiled.along("rhs", y, params.physical)
    np.testing.assert_allclose(b, fixed_centrode(y), rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(r, moving_centrode(y), rtol=1e-14, atol=1e-14)
    np.testing.assert_allclose(b1, fixed_centrode_velocity(y, ydot), rtol=1e-13, atol=1e-13)
    # the scalar fast path is the vector path
    for i in (0, 17, 40):
        for v, w in zip(curves.at(float(sigma[i])), (b, b1, b2, r, r1, r2), strict=True):
            np.testing.assert_allclose(v, (w[0][i], w[1][i]), rtol=1e-13, atol=1e-12)
    # second derivatives against central differences of the first, inside [0, t_f]
    h = 1e-5
    inner = sigma[1:-1]
    plus, minus = curves.jets(inner + h), curves.jets(inner - h)
    for first, second in ((1, 2), (4, 5)):
        fd = np.array(plus[first]) / (2 * h) - np.array(minus[first]) / (2 * h)
        exact = np.array(curves.jets(inner)[second])
        np.testing.assert_allclose(fd, exact, atol=FD_REL_TOL * np.max(np.abs(exact)))
    np.testing.assert_allclose(np.hypot(*b1), np.hypot(*r1), rtol=1e-12)  # no slip


@pytest.mark.slow
def test_consistent_model_is_realized_in_every_case(solved):
    """Issue 12: sigma(t) = t, arrival at t_f to 1e-8 s, pose to 1e-8, reaction = (u1, u2)."""
    for case in CASES:
        _p, _c, result, real, s = solved["consistent", case]
        assert real.success and s["arrived_two_sided"], real.message
        assert abs(s["t_rolled"] - result.tf) <= REALIZED_TF_TOL, case
        assert s["max_time_law_deviation"] <= REALIZED_TF_TOL, case
        assert s["max_position_error_m"] <= POSE_TOL and s["max_angle_error_rad"] <= POSE_TOL
        assert s["max_reaction_deviation"] <= REACTION_REL_TOL * s["reaction_scale"], case
        assert s["max_F_N_deviation"] <= REACTION_REL_TOL * s["reaction_scale"], case
        assert abs(s["min_F_N_rolled"] - s["min_F_N_extremal"]) <= (
            REACTION_REL_TOL * s["reaction_scale"]
        )
        np.testing.assert_allclose(
            real.table["F_N"], real.table["F_N_extremal"], atol=REACTION_REL_TOL * 1e3
        )
    # above its own critical energy (~132.8 J) the consistent extremal needs a pulling track
    assert solved["consistent", "90"][4]["detaches"] is False
    assert solved["consistent", "150"][4]["detaches"] is True
    assert solved["consistent", "critical"][4]["detaches"] is False  # touches only


@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_pose_rebuilt_from_the_curves_is_the_extremal(solved, model):
    for case in CASES:
        s = solved[model, case][4]
        assert s["max_position_error_m"] <= POSE_TOL, (model, case)
        assert s["max_angle_error_rad"] <= POSE_TOL, (model, case)
        assert s["arc_length_slip_m"] <= POSE_TOL * s["arc_length_fixed_m"], (model, case)
        assert s["max_speed_mismatch"] <= POSE_TOL, (model, case)


@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_energy_and_moment_balance_along_every_rolled_path(solved, model):
    for case in CASES:
        s = solved[model, case][4]
        assert s["energy_balance_residual"] <= ENERGY_BALANCE_TOL, (model, case)
        assert s["moment_residual"] <= MOMENT_TOL, (model, case)


@pytest.mark.slow
def test_printed_centrodes_never_beat_the_consistent_optimum(solved):
    """The rolled motion on the printed centrodes is an admissible motion of the real system
    (eq. 4, zero-power reaction, same E0, same end points), so it cannot be faster than the
    consistent model's minimum time at the same E0."""
    consistent = Params(model="consistent")
    compiled = compile_model("consistent")
    for case in CASES:
        _p, _c, result, _real, s = solved["as_printed", case]
        optimum = solve(result.E0, consistent, compiled=compiled)
        assert optimum.success, optimum.message
        assert s["t_rolled"] >= optimum.tf, (case, s["t_rolled"])


@pytest.mark.slow
def test_printed_centrodes_do_not_realize_the_printed_motion(solved):
    """The finding: the real disk on the paper's own centrodes does not follow its extremal."""
    for case in CASES:
        s = solved["as_printed", case][4]
        assert s["rolled_minus_tf"] < -0.01, case  # it arrives earlier than t_f
        assert s["max_time_law_deviation"] > 0.01, case


@pytest.mark.slow
def test_summary_row_has_the_issue_columns(solved):
    expected = (
        "model,case,E0,tf,t_rolled,rolled_minus_tf,max_position_error_m,max_angle_error_rad,"
        "min_F_N_rolled,detaches"
    )
    assert ",".join(rz.ROW_COLUMNS) == expected
    real, record = solved["as_printed", "90"][3:]
    row = rz.row(record)
    assert tuple(row) == rz.ROW_COLUMNS
    assert row["model"] == "as_printed" and row["case"] == "90" and row["detaches"] is False
    assert tuple(real.table) == rz.TABLE_COLUMNS
    lengths = {len(v) for v in real.table.values()}
    assert len(lengths) == 1 and lengths.pop() > rolled_motion.REALIZATION_TABLE_POINTS - 1
    assert np.all(np.diff(real.table["t"]) > 0)


@pytest.mark.slow
def test_realization_is_deterministic(solved):
    params, compiled, result, real, record = solved["consistent", "critical"]
    again = rz.realize(result, compiled, params, "critical", paper_body())
    for name in rz.TABLE_COLUMNS:
        np.testing.assert_array_equal(again.table[name], real.table[name])
    again_record = again.record()  # wall-clock times (timings) are not in it
    assert tuple(again_record) == tuple(record)
    for key, value in record.items():
        other = again_record[key]
        same_nan = isinstance(value, float) and math.isnan(value) and math.isnan(other)
        assert other == value or same_nan, key


# -- failure paths and the import rule ----------------------------------------------------------


def test_failures_are_reported_not_raised():
    curves = line_and_rim((-1.0, 0.0), 0.5, 10.0)  # level: the disk rolls on at constant speed
    body = rolling_fixture.Body(mass0=30.0, mass_rate=0.0, gyration_radius=0.5, g=9.80665)
    motion = curve_rolling.roll(curves, body, sigma_dot0=1.0, t_max=2.0)
    assert not motion.success and motion.status == -1 and motion.outcome == "failed"
    assert "horizon" in motion.message
    motion = curve_rolling.roll(curves, body, sigma_dot0=0.0)
    assert not motion.success and "not positive" in motion.message


def test_realize_refuses_code_of_another_model():
    params = Params(model="consistent")
    result = solve(90.0, params, compiled=compile_model("consistent"))
    with pytest.raises(ValueError, match="model"):
        rz.realize(result, compile_model("as_printed"), params, "90", paper_body())


@pytest.mark.parametrize("module", [rz, er, ec])
def test_realization_imports_neither_sympy_nor_matplotlib_nor_scipy(module):
    """scipy only where the rolling of any curves is integrated (curve_rolling.roll)."""
    tree = ast.parse(inspect.getsource(module))
    names = {
        a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names
    }
    names |= {
        (n.module or "").split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)
    }
    assert not names & {"sympy", "matplotlib", "scipy"}


@pytest.mark.slow
@pytest.mark.parametrize("case", ["10", "critical"])
def test_printed_rolled_time_agrees_with_the_pose_form_of_the_equation(solved, case):
    """An independent integration of the same physics: the second-order form
    W (G sigma'' + Q'^T A Q'' sigma_dot^2) = Q'^T F with the pose taken from the extremal
    itself (Q' = p(sigma), Q'' = p'(sigma) from eq. 18), not from the centrodes."""
    params, compiled, result, _real, record = solved["as_printed", case]
    par, R2 = params.physical, params.R**2
    body = disk_body(params)

    def rhs(t, state):
        sigma, rate = state
        y = result.sol(sigma)
        dy = compiled.scalar.rhs(0.0, y.tolist(), par)
        p, dp = np.array(y[4:7]), np.array(dy[4:7])
        weights = np.array([1.0, 1.0, R2])
        Tx, Ty, Tm = body.thrust(t, y[2])
        W = body.mass(t)
        force = np.array([Tx, Ty - W * params.g, Tm])
        G = weights @ p**2
        return [rate, (p @ force / W - (weights * p) @ dp * rate**2) / G]

    def arrive(t, state):
        return state[0] - result.tf

    arrive.terminal = True
    sol = solve_ivp(rhs, (0, 2.0), [0.0, 1.0], method="DOP853", rtol=1e-12, atol=1e-12,
                    events=arrive)  # fmt: skip
    assert abs(sol.t_events[0][0] - record["t_rolled"]) <= CLOSED_FORM_TOL
