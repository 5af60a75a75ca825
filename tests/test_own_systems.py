"""Systems a user writes (issue 25, "Done when"): three descriptions written here, not copies of
config/systems, run through the command line as a user runs it (``solve`` and ``critical``),
and each solution re-checked against its boundary conditions (12)-(13) with the other
backend's integration.

* ``own-offcentre``: a point A below and ahead of C losing mass exponentially and a point B on
  the rim losing it linearly: the centre of mass leaves C (a_13 != 0; a_23 is 0 at t = 0
  only, as A and B empty at different rates), Pi(q0) < 0, and the final position has q2 != 0;
* ``own-rimjets``: a ring whose two points at the ends of a diameter expel particles along the
  rim (tangent to it), so that their thrusts make a couple;
* ``own-spring``: three points at 120 degrees with the mass law m0/(1 + t/tau) (never spent)
  and radial jets, and non-potential forces that depend on q1, q2 and t (a spring pulling C
  back to its start and a torque decaying in time); solved with ``--backend scipy``, so that
  its re-check runs on the native integrator.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import subprocess
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import pytest
import yaml
from sandbox import cli
from scipy.integrate import solve_ivp

from brachistochrone import solve
from brachistochrone.core.expressions import evaluate
from brachistochrone.core.system import System, system
from brachistochrone.numeric.compiled import CompiledModel
from brachistochrone.postprocess.extrema import min_normal_reaction
from brachistochrone.solving.shooting import MAX_STEPS, P3_GUARD, ShootingMap
from brachistochrone.symbolic.compile import compile_system

#: The issue's promise: a solution meets its boundary conditions to 1e-8 when it is integrated
#: again by the other backend. Measured: <= 6e-11 (backward residuals, and q, p, lambda3, v3 at
#: t_f of the forward integration from q(0) = 0).
OTHER_BACKEND_TOL = 1e-8
#: The converged solve's own residuals (core/tolerances.py: RESIDUAL_TOL).
RESIDUAL_TOL = 1e-10
#: DOP853 tolerances of the forward re-integration (those of the shooting, core/defaults.py).
RTOL = ATOL = 1e-12
#: min_t F_N at the critical energy [N]: 1e-11 to 3e-9 measured; within 1 % of E0c on either
#: side it is tens of newtons (below) and hundreds (above, where the centrode's tangent turns).
F_N_AT_ROOT_TOL = 1e-6
#: The energies [x E0c] where the disk must still roll (min F_N > 0) and must detach (< 0).
BELOW, ABOVE = 0.9, 1.1


@dataclass(frozen=True)
class Own:
    """A hand-written description, the energy [J] and backend it is solved at, its final
    position and its potential energy at the start [J], both worked out by hand."""

    text: str
    E0: float
    backend: str
    final: tuple
    potential: float


SYSTEMS = {
    "own-offcentre": Own(
        """\
name: own-offcentre
description: >-
  A uniform disk with a point A below and ahead of C that loses mass exponentially and a
  point B on the rim behind C that loses mass linearly; the centre of mass leaves C
parameters:
  M: {value: 15.0, unit: kg, description: disk mass, sign: positive}
  mA: {value: 6.0, unit: kg, description: initial mass of A, sign: positive}
  tau: {value: 4.0, unit: s, description: time constant of A, sign: positive}
  mB: {value: 3.0, unit: kg, description: initial mass of B, sign: positive}
  k: {value: 0.5, unit: kg/s, description: mass rate of B, sign: nonnegative}
  v_r: {value: 8.0, unit: m/s, description: relative speed of the particles, sign: nonnegative}
  R: {value: 0.4, unit: m, description: radius, sign: positive}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration, sign: positive}
body: {mass: M, inertia: M*R**2/2}
points:
  - {name: A, at: [R/2, -R/2], mass: mA*exp(-t/tau), v_rel: [-v_r, 0]}
  - {name: B, at: [-R, 0], mass: mB - k*t, v_rel: [0, -v_r]}
gravity: g
final: [0.6, -0.1, pi/2]
""",
        E0=40.0,
        backend="auto",
        final=(0.6, -0.1, math.pi / 2),
        potential=-9.81 * 6.0 * 0.2,  # g m_A eta_A; B is level with C
    ),
    "own-rimjets": Own(
        """\
name: own-rimjets
description: >-
  A ring whose two points at the ends of a diameter lose mass linearly and expel particles
  along the rim, so that their thrusts make a couple
parameters:
  M: {value: 20.0, unit: kg, description: ring mass, sign: positive}
  m0: {value: 8.0, unit: kg, description: initial mass of each point, sign: positive}
  k: {value: 0.3, unit: kg/s, description: mass rate of each point, sign: nonnegative}
  v_r: {value: 6.0, unit: m/s, description: "relative speed along the rim (< 0: jets reversed)"}
  R: {value: 0.5, unit: m, description: radius, sign: positive}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration, sign: positive}
body: {mass: M, inertia: M*R**2}
points:
  - {name: A, at: [R, 0], mass: m0 - k*t, v_rel: [0, -v_r]}
  - {name: B, at: [-R, 0], mass: m0 - k*t, v_rel: [0, v_r]}
gravity: g
final: [0.7, 0, pi/2]
""",
        E0=60.0,
        backend="auto",
        final=(0.7, 0.0, math.pi / 2),
        potential=0.0,
    ),
    "own-spring": Own(
        """\
name: own-spring
description: >-
  Three points at 120 degrees with hyperbolic mass laws and radial jets; a spring pulls C
  back to its start and a torque decays in time
parameters:
  M: {value: 12.0, unit: kg, description: disk mass, sign: positive}
  m0: {value: 3.0, unit: kg, description: initial mass of each point, sign: positive}
  tau: {value: 2.0, unit: s, description: time scale of the mass laws, sign: positive}
  v_r: {value: 5.0, unit: m/s, description: relative speed of the particles, sign: nonnegative}
  R: {value: 0.3, unit: m, description: radius, sign: positive}
  g: {value: 9.81, unit: m/s^2, description: gravitational acceleration, sign: positive}
  ks: {value: 20.0, unit: N/m, description: spring stiffness, sign: nonnegative}
  T0: {value: 2.0, unit: N m, description: torque at t = 0}
body: {mass: M, inertia: M*R**2/2}
points:
  - {name: A, at: [R, 0], mass: m0/(1 + t/tau), v_rel: [v_r, 0]}
  - {name: B, at: [-R/2, sqrt(3)*R/2], mass: m0/(1 + t/tau), v_rel: [-v_r/2, sqrt(3)*v_r/2]}
  - {name: D, at: [-R/2, -sqrt(3)*R/2], mass: m0/(1 + t/tau), v_rel: [-v_r/2, -sqrt(3)*v_r/2]}
gravity: g
forces: [-ks*q1, -ks*q2, T0*exp(-t/tau)]
final: [0.8, 0.1, pi/2]
""",
        E0=50.0,
        backend="scipy",
        final=(0.8, 0.1, math.pi / 2),
        potential=0.0,  # B and D at +-sqrt(3) R/2 with equal masses, A level with C
    ),
}
OTHER = {"native": "scipy", "scipy": "native"}

pytestmark = pytest.mark.slow  # ~40 s: three derivations (sympy) and their C compilations


def written(tmp_path_factory, name: str) -> Path:
    path = tmp_path_factory.mktemp(name) / f"{name}.yaml"
    path.write_text(SYSTEMS[name].text)
    return path


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    """One cache for the command line and this process: each system is derived and compiled
    once, by its first solve."""
    folder = tmp_path_factory.mktemp("own-systems-cache")
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("BRACHISTOCHRONE_CACHE", str(folder))
        yield folder


@dataclass
class Case:
    name: str
    own: Own
    path: Path
    solved: subprocess.CompletedProcess
    critical: subprocess.CompletedProcess

    @cached_property
    def system(self) -> System:
        return system(self.path)

    @cached_property
    def compiled(self) -> CompiledModel:
        return compile_system(self.system)


@pytest.fixture(scope="module", params=sorted(SYSTEMS))
def case(request, tmp_path_factory, cache) -> Case:
    """The file written to a folder of its own, solved, then its critical energy located."""
    name, own = request.param, SYSTEMS[request.param]
    path = written(tmp_path_factory, name)
    solved = cli("solve", repr(own.E0), "--system", str(path), "--points", "3",
                 "--backend", own.backend, BRACHISTOCHRONE_CACHE=str(cache))  # fmt: skip
    critical = cli("critical", "--system", str(path), BRACHISTOCHRONE_CACHE=str(cache))
    return Case(name, own, path, solved, critical)


def test_the_command_line_solves_a_written_system(case):
    proc = case.solved
    assert proc.returncode == 0, proc.stderr
    # the first command on a new file derives it, and says so in one line
    assert proc.stderr.splitlines() == [
        f"python -m brachistochrone: deriving and compiling the equations of system "
        f"{case.name} (variant derived): seconds, once (then cached)"
    ]
    out = json.loads(proc.stdout)
    assert out["success"] is True and out["status"] == 0
    assert math.isfinite(out["tf"]) and out["tf"] > 0
    assert max(abs(r) for r in out["residuals"]) <= RESIDUAL_TOL
    assert out["E0"] == case.own.E0
    values = {k: v["value"] for k, v in yaml.safe_load(case.own.text)["parameters"].items()}
    assert out["system"] == {
        "name": case.name,
        "sha256": hashlib.sha256(case.path.read_bytes()).hexdigest(),
        "parameters": values,
    }
    assert out["backend"] in OTHER and case.own.backend in ("auto", out["backend"])


def shot(out: dict) -> tuple[np.ndarray, str]:
    """The unknowns ``z = (p(t_f), t_f)`` of a printed extremal and the other backend."""
    return np.array([*out["p_final"], out["tf"]]), OTHER[out["backend"]]


def forward(s: System, compiled: CompiledModel, y0, tf: float, backend: str) -> np.ndarray:
    """The reduced state at ``tf`` integrated forward from ``y0`` at t = 0 by ``backend``."""
    if backend == "scipy":
        sol = solve_ivp(
            lambda t, y: compiled.scalar.rhs(t, y.tolist(), s.physical),
            (0.0, tf), y0, method="DOP853", rtol=RTOL, atol=ATOL,
        )  # fmt: skip
        assert sol.status == 0, sol.message
        return sol.y[:, -1]
    out = compiled.native.integrate(
        np.array(s.physical), 0.0, tf, y0, rtol=RTOL, atol=ATOL,
        guard_index=6, guard=P3_GUARD, max_steps=MAX_STEPS,
    )  # fmt: skip
    assert out.status == 0 and out.t == tf, out.message
    return np.asarray(out.y)


def test_the_solution_meets_its_boundary_conditions_with_the_other_backend(case):
    """Backward from the printed (p(t_f), t_f), the other backend's integration reaches
    q(0) = 0 with E(0) = E0; forward from q(0) = 0 and the costates there (the printing
    backend's), it reaches the file's final position with the printed p(t_f), lambda3(t_f) of
    eq. (37) and v3(t_f) = 0."""
    out = json.loads(case.solved.stdout)
    s, compiled = case.system, case.compiled
    z, other = shot(out)
    backward = ShootingMap(s, compiled, backend=other).residual(z, case.own.E0)
    assert np.max(np.abs(backward)) <= OTHER_BACKEND_TOL, backward

    own_map = ShootingMap(s, compiled, backend=out["backend"])
    y0 = np.array(own_map.integrate(z).y[:, -1], dtype=float)
    y0[:4] = 0.0  # q(0) = 0 at t = 0 exactly; the costates p, lambda3, v3 as solved
    y_final = forward(s, compiled, y0, out["tf"], other)
    args = compiled.lambda3_final_args(*z, s.physical, case.own.final)
    lambda3 = compiled.scalar.lambda3_final(*args)
    expected = np.array([*case.own.final, out["tf"], *out["p_final"], lambda3, 0.0])
    scale = np.maximum(1.0, np.abs(expected))
    assert np.max(np.abs(y_final - expected) / scale) <= OTHER_BACKEND_TOL, y_final - expected


def test_critical_finds_the_energy_where_the_reaction_vanishes(case):
    proc = case.critical
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr  # derived once, by solve
    out = json.loads(proc.stdout)
    assert out["success"] is True and out["message"] == "converged"
    assert out["system"]["name"] == case.name
    E0c = out["E0c"]
    s = case.system
    assert s.initial_potential == pytest.approx(case.own.potential, abs=1e-12)
    assert math.isfinite(E0c) and E0c > s.initial_potential
    lo, hi = out["bracket"]
    assert lo < E0c < hi and hi - lo <= 1e-6 * E0c
    assert 0 < out["t_star"] < out["tf"] and abs(out["F_N_min"]) <= F_N_AT_ROOT_TOL
    # the extremal printed at E0c meets its boundary conditions with the other backend
    z, other = shot(out)
    residual = ShootingMap(s, case.compiled, backend=other).residual(z, E0c)
    assert np.max(np.abs(residual)) <= OTHER_BACKEND_TOL, residual


@pytest.mark.parametrize(("factor", "rolls"), [(BELOW, True), (ABOVE, False)])
def test_the_disk_rolls_below_the_critical_energy_and_detaches_above(case, factor, rolls):
    E0c = json.loads(case.critical.stdout)["E0c"]
    s, compiled = case.system, case.compiled
    result = solve(factor * E0c, s, compiled=compiled, n_points=3)
    assert result.success, result.message
    _t, F_N = min_normal_reaction(result, compiled, s)
    assert (F_N > 0) is rolls, F_N


def test_the_written_systems_are_what_they_claim(tmp_path_factory):
    """The premises, from the files as read: own-offcentre's metric is not diagonal (a_13 =
    -S_eta = m_A R/2 at the start); own-rimjets' jets are tangent to the rim."""
    off = system(written(tmp_path_factory, "own-offcentre"))
    assert off.initial_metric[0][2] == pytest.approx(6.0 * 0.2, rel=1e-15)
    desc = system(written(tmp_path_factory, "own-rimjets")).description
    values = {**desc.values(), "t": 0.0}
    for point in desc.points:
        at = np.array([evaluate(e.tree, values) for e in point.at])
        v_rel = np.array([evaluate(e.tree, values) for e in point.v_rel])
        assert np.linalg.norm(at) == pytest.approx(0.5) and np.linalg.norm(v_rel) > 0
        assert np.dot(at, v_rel) == 0


@pytest.mark.parametrize("case", ["own-rimjets"], indirect=True)
def test_the_couple_of_the_rim_jets_turns_the_ring_the_way_it_goes(case):
    """The points lose mass, so each thrust is -|dm/dt| v_rel: with v_r > 0 the two make a
    couple of 2 R |dm/dt| v_r counter-clockwise, the way q3 turns to pi/2, and the ring arrives
    sooner than without jets (v_r = 0); reversed (v_r < 0) it arrives later."""
    cache = Path(os.environ["BRACHISTOCHRONE_CACHE"])
    tf = {}
    for v_r in (6.0, 0.0, -6.0):
        proc = cli("solve", repr(case.own.E0), "--system", str(case.path), "--points", "3",
                   "--set", f"v_r={v_r}", BRACHISTOCHRONE_CACHE=str(cache))  # fmt: skip
        assert proc.returncode == 0, proc.stderr
        tf[v_r] = json.loads(proc.stdout)["tf"]
    assert tf[6.0] == json.loads(case.solved.stdout)["tf"]
    assert tf[6.0] < tf[0.0] < tf[-6.0], tf
