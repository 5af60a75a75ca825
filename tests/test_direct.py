"""The direct method: collocation exactness, a problem with a closed-form minimum time, and
agreement with the indirect extremal where the controls do no work (consistent model)."""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest

from brachistochrone import Params, solve
from brachistochrone.audit.collocation import (
    DIRECT_DEGREE,
    MinTimeProblem,
    control_work,
    radau,
    refine,
)
from brachistochrone.audit.direct_method import disk_problem

#: Direct method on the particle brachistochrone: its mesh refinement stops when t_f changes by
#: at most direct.TF_TOL = 1e-7 s between levels; the remaining discretisation error is of that
#: size, so 1e-6 s (ten times) is "matched to mesh accuracy".
DIRECT_TF_TOL = 1e-6

#: Final velocities of the direct method: the minimum time does not depend on them to first
#: order (v(t_f) = 0, eq. 36), so the NLP fixes them only weakly; ~1e-3 measured at 1e-7 in t_f.
DIRECT_VELOCITY_TOL = 5e-3

G = 9.80665
#: Cycloid of the test: radius [m], start and end parameter [rad] (descending all the way).
RC, THETA_A, THETA_B = 0.5, math.pi / 3, 3 * math.pi / 4


def cycloid(theta):
    return RC * (theta - math.sin(theta)), -RC * (1 - math.cos(theta))


def particle_problem() -> MinTimeProblem:
    """Particle brachistochrone with the disk's structure: initial speed fixed (energy), its
    direction free, final position fixed, final velocity free, a force of zero power.

    States ``(x, y, vx, vy)``, unit mass; free control ``F1``, algebraic ``F2`` with
    ``F1 vx + F2 vy = 0``. The speed is ``sqrt(2 g (h0 - y))``, so the minimiser is the cycloid
    with cusps on ``y = h0``: ``T = sqrt(RC / g) (THETA_B - THETA_A)`` in closed form.
    """
    xa, ya = cycloid(THETA_A)
    xb, yb = cycloid(THETA_B)
    target = np.array([xb - xa, yb - ya])
    v0 = math.sqrt(2 * G * RC * (1 - math.cos(THETA_A)))
    X = ca.SX.sym("x", 4)
    U = ca.SX.sym("u", 2)

    def guess(tau):
        tf = float(np.hypot(*target)) / v0
        x = np.zeros((4, tau.size))
        x[:2] = target[:, None] * tau[None, :]
        x[2:] = (target / tf)[:, None]
        return x, tf

    return MinTimeProblem(
        name="particle",
        dynamics=ca.Function("f", [X, U], [ca.vertcat(X[2], X[3], U[0], U[1] - G)]),
        path=ca.Function("power", [X, U], [U[0] * X[2] + U[1] * X[3]]),
        initial=ca.Function("b0", [X], [ca.vertcat(X[0], X[1], (X[2] ** 2 + X[3] ** 2) - v0**2)]),
        final=ca.Function("bf", [X], [X[:2] - ca.DM(target)]),
        n_free=1,
        guess=guess,
        control_scale=G,
        energy=ca.Function("E", [X], [(X[2] ** 2 + X[3] ** 2) / 2 + G * X[1]]),
    )


def test_radau_differentiates_polynomials_exactly():
    tau, C = radau(DIRECT_DEGREE)
    for power in range(DIRECT_DEGREE + 1):
        values = tau**power
        slopes = values @ C[:, 1:]
        exact = power * tau[1:] ** (power - 1) if power else np.zeros(DIRECT_DEGREE)
        assert slopes == pytest.approx(exact, abs=1e-12)


@pytest.fixture(scope="module")
def particle_run():
    return refine(particle_problem())


def test_particle_brachistochrone_matches_closed_form(particle_run):
    exact = math.sqrt(RC / G) * (THETA_B - THETA_A)
    assert particle_run.converged, particle_run.message
    assert abs(particle_run.solution.tf - exact) <= DIRECT_TF_TOL
    # It is the cycloid: the final velocity is the cycloid's at THETA_B.
    speed = math.sqrt(2 * G * RC * (1 - math.cos(THETA_B)))
    direction = np.array([1 - math.cos(THETA_B), -math.sin(THETA_B)])
    expected = speed * direction / np.linalg.norm(direction)
    assert particle_run.solution.x[2:, -1] == pytest.approx(expected, abs=DIRECT_VELOCITY_TOL)


def test_particle_force_does_no_work(particle_run):
    """Zero power at every node makes the quadrature of the control work vanish."""
    work = control_work(particle_problem(), particle_run.solution)
    assert abs(work["work"]) <= 1e-8


def test_mesh_convergence_table(particle_run):
    levels = particle_run.levels
    assert [r["level"] for r in levels] == list(range(len(levels)))
    assert all(b["intervals"] > a["intervals"] for a, b in zip(levels, levels[1:], strict=False))
    assert abs(levels[-1]["tf_change"]) <= 1e-7


def test_nonlinear_path_constraint_is_rejected():
    problem = particle_problem()
    X, U = ca.SX.sym("x", 4), ca.SX.sym("u", 2)
    bad = MinTimeProblem(
        **{**problem.__dict__, "path": ca.Function("p", [X, U], [U[0] ** 2 + U[1] * X[3]])}
    )
    with pytest.raises(ValueError, match="not linear in the controls"):
        refine(bad, max_levels=1)


@pytest.mark.slow
def test_disk_consistent_agrees_with_indirect():
    """Consistent model: controls conserve E, transversality holds, the methods agree."""
    params = Params(model="consistent")
    run = refine(disk_problem(90.0, params))
    indirect = solve(90.0, params)
    assert run.converged, run.message
    assert abs(run.solution.tf - indirect.tf) <= DIRECT_TF_TOL
    assert run.solution.x[4:, -1] == pytest.approx(indirect.p_final, abs=DIRECT_VELOCITY_TOL)
    assert abs(control_work(disk_problem(90.0, params), run.solution)["work"]) <= 1e-6


def test_disk_rejects_bad_energy():
    with pytest.raises(ValueError, match="E0"):
        disk_problem(-1.0)
