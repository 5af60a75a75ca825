"""Per-case post-processing: refined grids, located extrema, the tables behind Figures 2-6."""

from __future__ import annotations

import numpy as np
import pytest

from brachistochrone.api import solve
from brachistochrone.core.catalog import CENTRODES, KELLEY, REACTIONS
from brachistochrone.core.description import load
from brachistochrone.core.system import body_points
from brachistochrone.postprocess.case_analysis import (
    F_N_ZERO,
    GridSettings,
    analyse,
    friction,
    monitored_log_mu,
)
from brachistochrone.postprocess.extrema import locate_maximum
from brachistochrone.postprocess.kinematics import fixed_centrode_velocity
from brachistochrone.postprocess.sampling import refine

#: Refinement bounds hold exactly by construction; the float comparison allows one ulp.
ULP = 1e-12


def test_refine_resolves_a_steep_step():
    width = 1e-5  # a feature 1000 times narrower than the base spacing

    def f(t):
        return np.array([np.tanh((t - 0.5003) / width)])

    t = refine(np.linspace(0.0, 1.0, 101), f, [0.01], max_rounds=40, extra=[0.25])
    assert np.all(np.diff(t) > 0)
    assert np.isin(np.linspace(0.0, 1.0, 101), t).all() and 0.25 in t
    assert np.max(np.abs(np.diff(f(t)[0]))) <= 0.01 + ULP
    assert t.size < 2000  # refinement is local


def test_refine_ignores_non_finite_values_and_stops_at_max_rounds():
    t0 = np.linspace(0.0, 1.0, 11)
    assert refine(t0, lambda t: np.array([np.where(t > 0.5, np.inf, 0.0)]), [0.1], 30).size == 11
    jump = refine(t0, lambda t: np.array([np.where(t > 0.55, 1.0, 0.0)]), [0.1], 5)
    assert jump.size == 11 + 5  # one interval bisected per round


def test_refinement_ends_where_F_N_is_zero_to_rounding():
    """At the critical energy F_N touches zero; where its minimum comes out a rounding error
    above zero, log10 |F_T|/F_N follows the noise of F_N and asked for bisection without end
    (an analysis job was killed at 24 GiB). Below F_N_ZERO of max |u| it asks for none."""
    u_scale, F_T = 770.0, 770.0
    rng = np.random.default_rng(0)

    def F_N(t):  # a parabola touching +1e-10 N, with noise of 1e-12 of max |u| on top
        return 1e-10 + 1e3 * (t - 0.5) ** 2 + 1e-12 * u_scale * rng.standard_normal(t.shape)

    def monitored(t):
        return np.array([monitored_log_mu(F_T, F_N(t), u_scale, 0.01)])

    t = refine(np.linspace(0.0, 1.0, 2001), monitored, [0.02], max_rounds=40, extra=[0.5])
    assert t.size < 20_000
    # where F_N is resolved the friction coefficient is still monitored to its step
    resolved = np.abs(F_N(t)) > 10 * F_N_ZERO * u_scale
    log_mu = monitored(t)[0]
    assert np.isfinite(log_mu[resolved]).all()
    assert not np.isfinite(monitored_log_mu(F_T, 0.0, 1.0, 0.01))
    assert not np.isfinite(monitored_log_mu(F_T, -1.0, 1.0, 0.01))
    assert monitored_log_mu(F_T, 1.0, 1.0, 0.01) == pytest.approx(np.log10(770.0))


def test_friction_is_unbounded_where_F_N_is_zero_to_rounding():
    """Whether a case at the critical energy reads "unbounded" must not hang on the sign of
    F_N's rounding error: +1.4e-10 N and -1.0e-10 N of a max |u| of 770 N are both zero."""
    F_N = np.array([-1.0e-10, 1.4e-10, F_N_ZERO * 770.0, 2 * F_N_ZERO * 770.0, 10.0])
    mu = friction(770.0, F_N, 770.0)
    assert np.isinf(mu[:3]).all()
    assert mu[3:] == pytest.approx(770.0 / F_N[3:], rel=1e-15)


def test_locate_maximum_between_samples():
    def f(s):
        return 1.0 - (s - 0.3141) ** 2

    t = np.linspace(0.0, 1.0, 11)
    t_max, f_max = locate_maximum(f, t, f(t), 1e-12)
    assert abs(t_max - 0.3141) < 1e-8 and f_max == pytest.approx(1.0, abs=1e-15)
    # an end-point maximum is returned as sampled
    assert locate_maximum(lambda s: s, t, t, 1e-12) == (1.0, 1.0)


@pytest.fixture(scope="module", params=[90.0, 203.0])
def case(request, compiled, params):
    """A moderate case and one just below the critical energy (sharp reactions)."""
    result = solve(request.param, params, compiled=compiled, n_points=201)
    assert result.success, result.message
    settings = GridSettings(grid_points=201)
    points = body_points(load("config/systems/paper.yaml"))  # A and B, from the description
    return (
        result,
        analyse(result, compiled, params, settings, f"{request.param:g}", points),
        settings,
    )


def test_tables_share_one_grid_with_the_located_minimum(case):
    result, a, _ = case
    assert tuple(a.reactions) == REACTIONS.columns
    assert tuple(a.kelley) == KELLEY.columns
    assert tuple(a.centrodes) == CENTRODES.columns_for(a.centrodes)
    assert tuple(a.centrodes)[3:7] == ("x_A", "y_A", "x_B", "y_B")
    t = a.reactions["t"]
    assert t[0] == 0.0 and t[-1] == result.tf and np.all(np.diff(t) > 0)
    assert a.kelley["t"] is t and a.centrodes["t"] is t
    s = a.summary
    assert s["t_F_N_min"] in t
    assert np.min(a.reactions["F_N"]) == s["F_N_min"]
    assert s["kelley"]["positive_definite"] and s["kelley"]["samples"] == t.size
    assert s["samples"] == t.size and s["p3_min"] > 0


def test_grid_resolves_the_reactions(case, compiled, params):
    """Neighbouring samples differ by less than the configured steps, also at the near-cusp."""
    result, a, settings = case
    r = a.reactions
    scale = np.max(np.hypot(r["u1"], r["u2"]))
    for name in ("F_T", "F_N"):
        assert np.max(np.abs(np.diff(r[name]))) <= settings.max_reaction_step * scale + ULP
    y = result.sol(r["t"])
    vx, vy = fixed_centrode_velocity(y, compiled.along("rhs", y, params.physical))
    turn = np.degrees(np.abs(np.diff(np.unwrap(np.arctan2(vy, vx)))))
    assert np.max(turn) <= settings.max_turn_deg * (1 + 1e-6)


def test_moving_centrode_is_drawn_touching_the_base_at_both_ends(case):
    _, a, _ = case
    c = a.centrodes
    assert c["x_r0"][0] == pytest.approx(c["x_b"][0], abs=1e-12)
    assert c["y_r0"][0] == pytest.approx(c["y_b"][0], abs=1e-12)
    assert c["x_rf"][-1] == pytest.approx(c["x_b"][-1], abs=1e-12)
    assert c["y_rf"][-1] == pytest.approx(c["y_b"][-1], abs=1e-12)
    # C, A, B start at the initial position q = 0 (eq. 12): A at (-R, 0), B at (R, 0)
    assert (c["x_A"][0], c["x_B"][0]) == pytest.approx((-0.5, 0.5), abs=1e-9)
