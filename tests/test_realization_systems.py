"""The realization by centrodes of any described system: its real body, its rolling generated.

Every description of ``config/systems/`` at a low energy and one below its critical energy, and
a system written here whose centre of mass is off C and moves (a point of constant mass off both
axes, one that empties and expels obliquely, a constant push ``Q^w``): the body rolled on the
centrodes of its derived equations arrives at ``t_f``, follows the extremal's time law, meets
the extremal's controls as the track's reaction, and balances energy and moment, in C and with
scipy. Then the generated rolling of ``paper.yaml`` against the paper's disk written by hand
(the test fixture ``rolling_fixture``), on the paper's models.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from rolling_fixture import PAPER_SYSTEM, disk_body, paper_body

from brachistochrone.api import solve
from brachistochrone.core import tolerances as tol
from brachistochrone.core.description import load
from brachistochrone.core.expressions import evaluate
from brachistochrone.core.params import MODELS, Params
from brachistochrone.core.system import system
from brachistochrone.realization import curve_rolling
from brachistochrone.realization import extremal_centrodes as ec
from brachistochrone.realization.realize import realize, table_columns
from brachistochrone.symbolic.compile import compile_model, compile_system
from brachistochrone.symbolic.rolling_code import (
    body_cache_entry,
    body_source,
    compile_body,
    rolling_expressions,
)
from brachistochrone.symbolic.system import mechanics

SYSTEMS = Path(__file__).resolve().parents[1] / "config" / "systems"

#: The realization holds: arrival at t_f and the time law sigma(t) = t [s], the pose rebuilt
#: from the curves [m, rad] (the tolerances by which the claims call an extremal realized).
REALIZED_TF_TOL = tol.REALIZATION_TIME_TOL
POSE_TOL = tol.REALIZATION_POSE_TOL

#: The rolled reaction against the extremal's controls, relative to max |u| (~600-800 N): both
#: from the same states to ~1e-12 relative; measured <= 2e-11 on every system here.
REACTION_REL_TOL = 1e-9

#: E(t) - E(0) - w(t) relative to the energy scale (u and w integrated at 1e-12 over ~50
#: steps): measured <= 2.5e-10.
ENERGY_BALANCE_TOL = 1e-8

#: The moment of the reaction about the contact, V . R [N m], an identity of the 1-DOF
#: equation evaluated on terms of ~1e3 N m: measured <= 1e-12.
MOMENT_TOL = 1e-8

#: The generated rolling of paper.yaml against the hand-written disk on the same curves (both
#: with scipy's DOP853 at 1e-12, the same mechanics by other formulas): arrival [s], measured
#: <= 1e-12 s; the least normal reaction relative, measured <= 1e-12.
HAND_TIME_TOL = 1e-10
HAND_F_N_REL_TOL = 1e-10

#: (file, energies [J]): a low one (above the start's potential Pi(q0), offset-centre's is
#: 24.5 J) and one below the critical energy that ``critical --system`` gives (paper 132.8 J,
#: uniform-exponential 104.1 J, offset-centre 51.0 J, lopsided > 30 J).
CASES = {
    "paper.yaml": (10.0, 120.0),
    "uniform-exponential.yaml": (10.0, 95.0),
    "offset-centre.yaml": (30.0, 45.0),
}

#: A body written here, its centre of mass off C in both axes and moving as A empties, with a
#: thrust oblique to the rim and a constant push.
LOPSIDED = """\
name: lopsided
description: a disk with a point of constant mass off both axes, one that empties, a push
parameters:
  M: {value: 18.0, unit: kg, description: body mass, sign: positive}
  m0: {value: 8.0, unit: kg, description: initial mass of the point A, sign: positive}
  k: {value: 0.3, unit: kg/s, description: mass rate of A, sign: nonnegative}
  m_B: {value: 4.0, unit: kg, description: mass of the point B (constant), sign: nonnegative}
  v_r: {value: 8.0, unit: m/s, description: speed of the particles A expels, sign: nonnegative}
  R: {value: 0.5, unit: m, description: radius, sign: positive}
  F0: {value: 2.0, unit: N, description: constant horizontal push}
  g: {value: 9.80665, unit: m/s^2, description: gravity, sign: positive}
body: {mass: M, inertia: M*R**2/3}
points:
  - {name: A, at: [-R, 0], mass: m0 - k*t, v_rel: [-0.8*v_r, 0.6*v_r]}
  - {name: B, at: [0.3*R, -0.4*R], mass: m_B, v_rel: [0, 0]}
gravity: g
forces: [F0, 0, 0]
final: [0.7, 0, pi/2]
"""


def assert_realized(real, result, label):
    """The realization of a derived system's extremal holds (module docstring)."""
    s = real.record()
    assert real.success and s["arrived_two_sided"], (label, real.message)
    assert abs(s["t_rolled"] - result.tf) <= REALIZED_TF_TOL, (label, s["rolled_minus_tf"])
    assert s["max_time_law_deviation"] <= REALIZED_TF_TOL, label
    assert s["max_position_error_m"] <= POSE_TOL and s["max_angle_error_rad"] <= POSE_TOL, label
    assert s["max_speed_mismatch"] <= POSE_TOL, label
    assert s["max_reaction_deviation"] <= REACTION_REL_TOL * s["reaction_scale"], label
    assert s["max_F_N_deviation"] <= REACTION_REL_TOL * s["reaction_scale"], label
    assert s["energy_balance_residual"] <= ENERGY_BALANCE_TOL, label
    assert s["moment_residual"] <= MOMENT_TOL, label
    return s


def realized_system(sys_, E0, backends=("native", "scipy")):
    compiled, body = compile_system(sys_), compile_body(sys_.description)
    result = solve(E0, sys_, compiled=compiled)
    assert result.success, result.message
    return result, {b: realize(result, compiled, sys_, f"{E0:g}", body, b) for b in backends}


@pytest.mark.parametrize(
    ("name", "E0"), [(name, E0) for name, energies in CASES.items() for E0 in energies]
)
def test_every_described_system_is_realized(name, E0):
    sys_ = system(SYSTEMS / name)
    result, reals = realized_system(sys_, E0)
    for backend, real in reals.items():
        assert_realized(real, result, (name, E0, backend))
    # the table's point columns are the description's points, where the body puts them
    real = reals["native"]
    names = tuple(p.name for p in sys_.description.points)
    assert tuple(real.table) == table_columns(real.motion.body)
    assert all(f"x_{n}" in real.table and f"y_{n}" in real.table for n in names)
    values = sys_.description.values()
    for point in sys_.description.points:
        xi, eta = (evaluate(e.tree, values) for e in point.at)
        c, s = np.cos(real.table["phi"]), np.sin(real.table["phi"])
        np.testing.assert_allclose(
            real.table[f"x_{point.name}"], real.table["x_C"] + c * xi - s * eta, atol=1e-14
        )
        np.testing.assert_allclose(
            real.table[f"y_{point.name}"], real.table["y_C"] + s * xi + c * eta, atol=1e-14
        )


@pytest.fixture(scope="module")
def lopsided(tmp_path_factory):
    path = tmp_path_factory.mktemp("systems") / "lopsided.yaml"
    path.write_text(LOPSIDED)
    return system(path)


def test_a_body_with_its_centre_of_mass_off_c_is_realized(lopsided):
    m = mechanics(lopsided.description)
    assert all(v != 0 for v in m.first_moment)  # the centre of mass is off C in both axes
    assert m.metric[0][2] != 0 and m.metric[1][2] != 0  # so the metric has cross terms
    for E0 in (10.0, 20.0):
        result, reals = realized_system(lopsided, E0)
        for backend, real in reals.items():
            assert_realized(real, result, ("lopsided", E0, backend))
        # the push and the thrust do work: the balance checks a real term
        work = reals["native"].motion.evaluate(np.array([reals["native"].motion.t_end]))["work"]
        assert abs(float(work[0])) > 1.0


def test_the_generated_terms_are_the_description_mechanics(lopsided):
    """The generated metric and forces are those of eqs. (3)-(10) at a state, and the rolling
    body is cached on disk under a key of the description."""
    desc = lopsided.description
    exprs, points = rolling_expressions(desc)
    m = mechanics(desc)
    body = compile_body(desc)
    assert body.parameters == desc.equation_parameters() and body.point_names == ("A", "B")
    assert body_cache_entry(desc).with_suffix(".py").read_text() == body_source(desc)
    state = dict(zip((*m.q, m.t, *m.p), (0.3, -0.2, 0.7, 0.4, 1.1, -0.6, 2.3), strict=True))
    state.update({m.par[n]: v for n, v in zip(body.parameters, lopsided.physical, strict=True)})
    got = body.terms(0.4, (0.3, -0.2, 0.7), (1.1, -0.6, 2.3), lopsided.physical)
    for name, expr in exprs.items():
        assert got[name] == pytest.approx(float(expr.subs(state)), rel=1e-13, abs=1e-12), name
    T = float(m.kinetic.subs(state))
    p = np.array([1.1, -0.6, 2.3])
    a = np.array([[got["a11"], got["a12"], got["a13"]], [got["a12"], got["a22"], got["a23"]],
                  [got["a13"], got["a23"], got["a33"]]])  # fmt: skip
    assert p @ a @ p / 2 == pytest.approx(T, rel=1e-13)
    assert len(points) == 2


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("E0", [10.0, 150.0])
def test_the_generated_paper_body_is_the_disk_written_by_hand(model, E0):
    """The paper's models roll the body of paper.yaml (generated); the disk of eq. (4) written
    by hand (test fixture) on the same curves arrives at the same time with the same least
    normal reaction, and its rim points are the table's A and B."""
    params, compiled = Params(model=model), compile_model(model)
    result = solve(E0, params, compiled=compiled)
    assert result.success, result.message
    generated = realize(result, compiled, params, "x", paper_body(), "scipy")
    hand = curve_rolling.roll(ec.extremal_curves(result, compiled, params), disk_body(params), 1.0)
    assert generated.outcome == hand.outcome
    assert abs(generated.motion.t_end - hand.t_end) <= HAND_TIME_TOL
    assert abs(generated.motion.min_F_N - hand.min_F_N) <= HAND_F_N_REL_TOL * abs(hand.min_F_N)
    t = generated.table
    c, s = np.cos(t["phi"]), np.sin(t["phi"])
    np.testing.assert_allclose(t["x_A"], t["x_C"] - params.R * c, atol=1e-14)
    np.testing.assert_allclose(t["y_B"], t["y_C"] + params.R * s, atol=1e-14)
    assert load(PAPER_SYSTEM).name == generated.motion.body.code.name == "paper"
