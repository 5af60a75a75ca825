"""The direct method and its multistart on a described system whose metric is not diagonal
(config/systems/offset-centre.yaml): the control moment u3 through the inverse metric."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from brachistochrone import solve
from brachistochrone.audit import direct_method as dm
from brachistochrone.audit.multistart import NO_LOWER, Extremal, multistart_system
from brachistochrone.core.system import system
from brachistochrone.symbolic.export import system_with_control_moment
from brachistochrone.symbolic.system import state_equations

ROOT = Path(__file__).resolve().parents[1]
OFFSET = ROOT / "config" / "systems" / "offset-centre.yaml"
PAPER = ROOT / "config" / "systems" / "paper.yaml"
#: The energy of the test [J] (the CLI's example: solve 60 --system offset-centre.yaml).
E0 = 60.0
#: Random starts of the multistart, and its seed and iteration cap (config's direct.multistart).
STARTS, SEED, MAX_ITER = 3, 27, 500


def test_u3_eliminated_by_zero_power_gives_the_derived_equations():
    """With u3 = -(u1 p1 + u2 p2) / p3 (eq. 15) the equations with the third control are the
    derived ones (eq. 17), at random states, times and controls: u3 acts through a^{k3}."""
    offset = system(OFFSET)
    assert offset.initial_metric[0][2] != 0 and offset.initial_metric[1][2] != 0
    m, u3, f = system_with_control_moment(offset.description)
    derived = state_equations(offset.description)
    values = dict(zip(m.par, offset.physical, strict=True))
    rng = np.random.default_rng(3)
    for _ in range(5):
        x = rng.uniform(0.2, 1.5, 7)
        u = rng.uniform(-50.0, 50.0, 2)
        point = {**values, **dict(zip(m.x, x, strict=True)), **dict(zip(m.u, u, strict=True))}
        point[u3] = -(u[0] * x[4] + u[1] * x[5]) / x[6]
        for mine, theirs in zip(f, derived.f, strict=True):
            assert float(mine.subs(point)) == pytest.approx(float(theirs.subs(point)), rel=1e-12)


def test_a_system_that_is_the_paper_disk_is_the_paper_problem():
    """paper.yaml is the paper's disk: its direct problem is the paper's, number for number."""
    paper = system(PAPER)
    assert paper.paper is not None
    mine, theirs = dm.system_problem(E0, paper), dm.disk_problem(E0, paper.paper)
    assert mine.name == theirs.name and mine.control_scale == theirs.control_scale
    assert mine.tf_bounds == theirs.tf_bounds
    x = np.linspace(0.1, 0.7, 7)
    u = np.array([3.0, -2.0, 1.0])
    assert np.array_equal(np.asarray(mine.dynamics(x, u)), np.asarray(theirs.dynamics(x, u)))


def test_system_problem_takes_its_bounds_from_the_system():
    offset = system(OFFSET)
    problem = dm.system_problem(E0, offset)
    assert problem.tf_bounds[1] == dm.DIRECT_TF_DEPLETION_FRACTION * offset.mass_depletion_time
    assert problem.control_scale == offset.initial_mass * offset.gravity
    with pytest.raises(ValueError, match="E0"):
        dm.system_problem(-1.0, offset)


@pytest.mark.slow
def test_offset_centre_direct_agrees_with_indirect_and_no_start_is_lower():
    offset = system(OFFSET)
    indirect = solve(E0, offset)
    assert indirect.success
    problem = dm.system_problem(E0, offset)
    run = dm.refine(problem)
    assert run.converged, run.message
    assert abs(run.solution.tf - indirect.tf) <= dm.DIRECT_AGREE_TOL
    record = dm.record("60", E0, offset, problem, run)
    assert record["system"]["name"] == "offset-centre" and abs(record["work"]) < 1e-6
    extremal = Extremal(indirect.t, indirect.y[:3])
    rows, verdict = multistart_system(
        offset, E0, run.solution.mesh, extremal, indirect.tf, SEED, STARTS, MAX_ITER
    )
    assert len(rows) == STARTS and verdict["outcome"] == NO_LOWER
    assert verdict["verdict"].startswith("no start found a lower t_f")
