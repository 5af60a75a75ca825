"""Centrodes (eqs. 42-43), rim points A, B, C, and the reactions (eq. 44) on known answers."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from brachistochrone.api import solve
from brachistochrone.core.description import load
from brachistochrone.core.system import body_points
from brachistochrone.postprocess.kinematics import (
    body_to_fixed,
    fixed_centrode,
    fixed_centrode_velocity,
    friction_coefficient,
    moving_centrode,
    point_paths,
    reactions,
)
from brachistochrone.symbolic.model import build

#: Euler-Savary check of the centrodes: curvatures from second finite differences on a grid
#: of 20001 points (h ~ 3e-5 s) agree with -p3/|v_b| to ~1e-7 relative (h^2 truncation).
CURVATURE_REL_TOL = 1e-5

#: Exact-arithmetic identities evaluated in floating point: a few ulps of O(1) values.
EXACT = 1e-12


def rolling_on_line(t, rho=0.3, accel=0.8, v0=0.5):
    """Disk of radius rho rolling without slipping on y = 0 to the right, accelerating.

    Returns the states (9, n) and their time derivatives: q1 = s(t), q2 = rho,
    q3 = -s/rho, p = (s', 0, -s'/rho), p' = (s'', 0, -s''/rho).
    """
    s, sd, sdd = v0 * t + accel * t**2 / 2, v0 + accel * t, accel + 0 * t
    zero = 0 * t
    y = np.array([s, rho + zero, -s / rho, t, sd, zero, -sd / rho, zero, zero])
    ydot = np.array([sd, zero, -sd / rho, 1 + zero, sdd, zero, -sdd / rho, zero, zero])
    return y, ydot


def rolling_on_circle(t, rho=0.3, Rf=0.7):
    """Disk of radius rho rolling without slipping outside the circle |r| = Rf (centre O).

    The contact angle is psi(t) = 0.4 t + 0.3 t^2; C = (Rf + rho) e(psi) and the disk turns at
    q3' = (Rf + rho) psi' / rho. Returns states, their time derivatives and psi, psi'.
    """
    psi, psid, psidd = 0.4 * t + 0.3 * t**2, 0.4 + 0.6 * t, 0.6 + 0 * t
    L = Rf + rho
    c, s = np.cos(psi), np.sin(psi)
    p1, p2 = -L * psid * s, L * psid * c
    p1d = -L * (psidd * s + psid**2 * c)
    p2d = L * (psidd * c - psid**2 * s)
    w, wd = L * psid / rho, L * psidd / rho
    zero = 0 * t
    y = np.array([L * c, L * s, 0.2 + L * psi / rho, t, p1, p2, w, zero, zero])
    ydot = np.array([p1, p2, w, 1 + zero, p1d, p2d, wd, zero, zero])
    return y, ydot, psi, psid


def test_disk_rolling_on_a_line():
    """Fixed centrode = the line, moving centrode = the rim, base velocity = centre velocity."""
    t = np.linspace(0.0, 2.0, 41)
    y, ydot = rolling_on_line(t)
    xb, yb = fixed_centrode(y)
    np.testing.assert_allclose(yb, 0.0, atol=EXACT)
    np.testing.assert_allclose(xb, y[0], atol=EXACT)
    xi, eta = moving_centrode(y)
    np.testing.assert_allclose(np.hypot(xi, eta), 0.3, rtol=EXACT)
    vx, vy = fixed_centrode_velocity(y, ydot)
    np.testing.assert_allclose(vx, y[4], rtol=EXACT)
    np.testing.assert_allclose(vy, 0.0, atol=EXACT)
    # The contact point in the body frame goes once round the rim per 2 pi rho of travel.
    angle = np.unwrap(np.arctan2(eta, xi))
    np.testing.assert_allclose(angle[-1] - angle[0], (y[0, -1] - y[0, 0]) / 0.3, rtol=EXACT)


def test_disk_rolling_on_a_circle():
    t = np.linspace(0.0, 1.5, 31)
    y, ydot, psi, psid = rolling_on_circle(t)
    xb, yb = fixed_centrode(y)
    np.testing.assert_allclose(np.hypot(xb, yb), 0.7, rtol=EXACT)
    np.testing.assert_allclose(np.arctan2(yb, xb), psi, atol=EXACT)
    xi, eta = moving_centrode(y)
    np.testing.assert_allclose(np.hypot(xi, eta), 0.3, rtol=EXACT)
    vx, vy = fixed_centrode_velocity(y, ydot)
    np.testing.assert_allclose(vx, -0.7 * psid * np.sin(psi), atol=EXACT)
    np.testing.assert_allclose(vy, 0.7 * psid * np.cos(psi), atol=EXACT)


@pytest.fixture(scope="module")
def extremal(compiled, params):
    result = solve(90.0, params, compiled=compiled, n_points=201)
    assert result.success, result.message
    return result


def test_moving_centrode_placed_on_the_body_touches_the_fixed_one(extremal):
    y = extremal.y
    xi, eta = moving_centrode(y)
    X, Y = body_to_fixed(y, xi, eta)
    xb, yb = fixed_centrode(y)
    np.testing.assert_allclose(X, xb, atol=EXACT)
    np.testing.assert_allclose(Y, yb, atol=EXACT)


def test_moment_of_u_about_C_is_u3(compiled, params, extremal):
    """u applied at the instantaneous centre has the moment u3 of eq. (15) about C, and u3 is
    the control moment that drives p3 in the generated state equations (18)."""
    par = params.physical
    y = extremal.y
    u1, u2 = compiled.along("control", y, par)
    xb, yb = fixed_centrode(y)
    rx, ry = xb - y[0], yb - y[1]
    moment = rx * u2 - ry * u1
    u3 = -(u1 * y[4] + u2 * y[5]) / y[6]  # eq. (15)
    np.testing.assert_allclose(moment, u3, rtol=EXACT, atol=EXACT * np.max(np.abs(u3)))
    W = params.M + 2 * (params.m0 - params.k * y[3])
    p3dot = compiled.along("rhs", y, par)[6]
    # as printed: p3' = (k v_r / R + u3) / (M + 2m)
    np.testing.assert_allclose(W * p3dot - params.k * params.v_r / params.R, u3, rtol=1e-10)


def test_reactions_resolve_u_on_the_tangent_of_the_base(compiled, params, extremal):
    """(F_T, F_N) is u in the orthonormal frame (tangent, tangent turned by -90 degrees)."""
    par = params.physical
    y = extremal.y
    ydot = compiled.along("rhs", y, par)
    u = compiled.along("control", y, par)
    F_T, F_N = reactions(y, ydot, u)
    np.testing.assert_allclose(np.hypot(F_T, F_N), np.hypot(*u), rtol=EXACT)
    vx, vy = fixed_centrode_velocity(y, ydot)
    speed = np.hypot(vx, vy)
    np.testing.assert_allclose(F_T * vx / speed + F_N * vy / speed, u[0], atol=1e-9)
    np.testing.assert_allclose(F_T * vy / speed - F_N * vx / speed, u[1], atol=1e-9)
    mu = friction_coefficient(F_T, F_N)
    assert np.all(mu == np.abs(F_T) / F_N)
    assert friction_coefficient(1.0, 0.0) == np.inf and friction_coefficient(1.0, -1.0) == np.inf


def _signed_curvature(x, y, h):
    xd, yd = np.gradient(x, h), np.gradient(y, h)
    xdd, ydd = np.gradient(xd, h), np.gradient(yd, h)
    return (xd * ydd - yd * xdd) / np.hypot(xd, yd) ** 3, np.hypot(xd, yd)


def test_centrodes_roll_euler_savary(extremal):
    """The centrodes of a real solution roll on each other: the contact point runs along both at
    the same speed, and their curvatures differ by -p3/|v_b| (so the body lies on the side of
    the normal of eq. 44 exactly where p3 > 0, and F_N > 0 means pushing)."""
    t = np.linspace(0.0, extremal.tf, 20001)
    y = extremal.sol(t)
    h = t[1] - t[0]
    kb, sb = _signed_curvature(*fixed_centrode(y), h)
    kr, sr = _signed_curvature(*moving_centrode(y), h)
    inner = slice(5, -5)
    np.testing.assert_allclose(sr[inner], sb[inner], rtol=CURVATURE_REL_TOL)
    np.testing.assert_allclose(
        (kr - kb)[inner], (-y[6] / sb)[inner], rtol=CURVATURE_REL_TOL, atol=0
    )
    assert np.all(y[6] > 0)


def test_the_paper_points_A_B_lie_on_the_diameter_along_xi(extremal):
    """The paths of the description's points (config/systems/paper.yaml: A at -R lambda, B at
    +R lambda) are C -/+ R (cos q3, sin q3)."""
    R = 0.5
    points = body_points(load("config/systems/paper.yaml"))
    assert points == (("A", -R, 0.0), ("B", R, 0.0))
    pts = point_paths(extremal.y, points)
    q3 = extremal.y[2]
    for name, sign in (("A", -1), ("B", 1)):
        dx = pts[name][0] - pts["C"][0]
        dy = pts[name][1] - pts["C"][1]
        np.testing.assert_allclose(dx, sign * R * np.cos(q3), atol=EXACT)
        np.testing.assert_allclose(dy, sign * R * np.sin(q3), atol=EXACT)


@pytest.mark.parametrize("sign_B, fits", [(1, True), (-1, False)])
def test_rim_positions_reproduce_the_thrust_of_eq_18(sign_B, fits):
    """Eq. (10) with A = C - R lambda, B = C + R lambda and the relative velocities of eq. (2)
    gives, after the adot terms of eq. (7), the thrust terms of eq. (18); the swapped
    placement (A = C + R lambda, B = C - R lambda) reverses the thrust moment."""
    q1, q2, q3, t = sp.symbols("q1 q2 q3 t", real=True)
    p1, p2, p3 = sp.symbols("p1 p2 p3", real=True)
    M, m0, k, v_r, R = sp.symbols("M m0 k v_r R", positive=True)
    q = (q1, q2, q3)
    qdot = (p1, p2, p3)
    mdot = -k
    lam = sp.Matrix([sp.cos(q3), sp.sin(q3)])
    mu = sp.Matrix([-sp.sin(q3), sp.cos(q3)])
    C = sp.Matrix([q1, q2])
    points = {"A": (C - sign_B * R * lam, -v_r * lam), "B": (C + sign_B * R * lam, -v_r * mu)}

    def velocity(r):
        return sum((r.diff(qi) * vi for qi, vi in zip(q, qdot, strict=True)), sp.zeros(2, 1))

    Q = [
        sum(mdot * (velocity(r) + vrel).dot(r.diff(qi)) for r, vrel in points.values()) for qi in q
    ]
    # a_ij = diag(W, W, W R^2) with W = M + 2m, so -adot_ij qdot^j = -2 mdot (p1, p2, R^2 p3)
    inertia = (1, 1, R**2)
    net = [sp.simplify(Qi - 2 * mdot * a * v) for Qi, a, v in zip(Q, inertia, qdot, strict=True)]
    m = build("as_printed")
    Mm, m0m, km, vm, Rm, _g = m.par
    W = Mm + 2 * (m0m - km * m.x[3])
    expected = [
        sp.expand(W * m.f[4] - m.u[0]),
        sp.expand(W * m.f[5] + W * _g - m.u[1]),
        # eq. (18) prints the thrust moment divided by R^2 (as_printed); undo it:
        sp.expand((W * m.f[6] - (-(m.u[0] * m.x[4] + m.u[1] * m.x[5]) / m.x[6])) * Rm**2),
    ]
    names = {Mm: M, m0m: m0, km: k, vm: v_r, Rm: R, m.x[2]: q3}
    expected = [sp.simplify(e.subs(names)) for e in expected]
    assert sp.simplify(net[0] - expected[0]) == 0
    assert sp.simplify(net[1] - expected[1]) == 0
    assert (sp.simplify(net[2] - expected[2]) == 0) is fits
