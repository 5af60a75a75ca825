"""One solver setting for every solve of a run (issue 24).

The setting (``solver.rtol``, ``solver.atol``, ``solver.backend``) is one
:class:`~brachistochrone.core.solver_setting.SolverSetting`. That it is *used*, not only
written, is checked where it acts: every shooting map that each entry point builds (the solve,
the tolerance check, the critical energy, the sweep, the maps and their curves, the
sensitivities, the parameter fit, the impulsive limit, the re-integration of a stored solution,
and the workflow tasks that call them) has the setting it was given, seen by a spy on
:class:`~brachistochrone.solving.shooting.ShootingMap`. A run of the workflow at rtol 1e-10
then finds it recorded in the critical energy's record, a solution's, the analysis', and in
the provenance of the run that made the sweep and of a map run, and ``make verify`` rebuilds
that run's solutions at their own tolerances.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys

import pytest
import yaml
from sandbox import copy_repo, env_for, snakemake

from brachistochrone import solve
from brachistochrone.core import catalog
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.params import Params
from brachistochrone.core.solver_setting import (
    DEFAULT_SOLVER,
    RECORD_KEYS,
    SolverSetting,
    SolverSettingError,
)
from brachistochrone.pipeline import crosschecks, maps, parameters, verify
from brachistochrone.pipeline import solve as solve_tasks
from brachistochrone.pipeline.solve import solution_record
from brachistochrone.solving import extremal, impulsive, sensitivity
from brachistochrone.solving import maps as solving_maps
from brachistochrone.solving.critical import curve as critical_curve
from brachistochrone.solving.critical import energy as critical
from brachistochrone.solving.shooting import ShootingMap, solver_record
from brachistochrone.solving.sweep import sweep_energies

#: A setting unlike the default in each of its fields (atol apart from rtol, so that a swap
#: shows), within the schema's range.
SETTING = SolverSetting(rtol=1e-10, atol=1e-11, backend="native")
#: The same as the configuration writes it (a rule's param ``solver``).
SOLVER = SETTING.as_config()


class _Enough(BaseException):
    """Raised by the spy once it has seen the maps a test asks for: a BaseException, so that
    no ``except Exception`` of the solver takes it for a failed solve."""


@pytest.fixture
def maps_made(monkeypatch):
    """The setting of every ShootingMap built while the test runs (``seen``); with ``stop``
    set, the build of the ``stop``-th map ends the call (for entry points that solve long)."""

    class Spy:
        seen: list = []
        stop: int | None = None

    original = ShootingMap.__init__

    def spy(self, *args, **kwargs):
        original(self, *args, **kwargs)
        Spy.seen.append(self.solver)
        if Spy.stop is not None and len(Spy.seen) >= Spy.stop:
            raise _Enough

    Spy.seen = []
    monkeypatch.setattr(ShootingMap, "__init__", spy)
    return Spy


# -- the object ------------------------------------------------------------------------------


def test_the_setting_of_the_configuration():
    solver = {**DEFAULTS["solver"], "rtol": 1e-10}
    setting = SolverSetting.from_config(solver)
    assert setting == SolverSetting(1e-10, DEFAULTS["solver"]["atol"], "auto")
    assert setting.as_config() == {"rtol": 1e-10, "atol": 1e-12, "backend": "auto"}
    assert DEFAULT_SOLVER == SolverSetting.from_config(DEFAULTS["solver"])
    record = setting.as_record("scipy")
    assert tuple(record) == RECORD_KEYS and record["backend_used"] == "scipy"
    assert SolverSetting.from_record(record) == setting
    assert setting.halved() == SolverSetting(5e-11, 5e-13, "auto")


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: SolverSetting(rtol=0.0), "solver.rtol = 0.0 is not allowed; allowed: a finite"),
        (lambda: SolverSetting(atol="1e-12"), "solver.atol = '1e-12' is not allowed; allowed: a"),
        (lambda: SolverSetting(backend="c"), "solver.backend = 'c' is not allowed; allowed: one"),
        (
            lambda: SolverSetting.from_config({"rtol": 1e-12}),
            "solver: the key(s) atol, backend are",
        ),
        (lambda: SolverSetting().as_record("auto"), "backend_used = 'auto' is not allowed"),
        (
            lambda: SolverSetting(backend="native").as_record("scipy"),
            "backend_used = 'scipy' is not allowed with solver.backend = 'native'; allowed",
        ),
    ],
)
def test_a_setting_not_allowed_names_key_value_and_what_is_allowed(make, message):
    with pytest.raises(SolverSettingError, match="^" + re.escape(message)):
        make()


def test_a_record_without_a_setting_says_to_make_it_again():
    with pytest.raises(SolverSettingError) as error:
        SolverSetting.from_record({"rtol": 1e-12, "atol": 1e-12}, "results/x/solution.json")
    text = str(error.value)
    assert text.startswith("results/x/solution.json: has no solver setting (key(s) backend")
    assert "make it again" in text


# -- used: every shooting map of every entry point has the setting -------------------------------


def test_the_solve_and_its_tolerance_check(maps_made, compiled, params):
    result = extremal.solve_tpbvp(90.0, params, compiled, n_points=2, solver=SETTING)
    assert result.success and set(maps_made.seen) == {SETTING}
    maps_made.seen.clear()
    check = extremal.tolerance_halving(result, params, compiled, SETTING)
    assert check["success"] and maps_made.seen == [SETTING.halved()]


def test_the_public_solve_keeps_its_keywords(maps_made, compiled, params):
    assert solve(90.0, params, compiled=compiled, n_points=2, rtol=1e-10, atol=1e-11,
                 backend="native").success  # fmt: skip
    assert set(maps_made.seen) == {SETTING}


def test_the_critical_energy(maps_made, compiled, params):
    found = critical.locate_critical_energy(params, compiled, 100.0, 1.05, solver=SETTING)
    again = critical.find_critical_energy(params, compiled, 100.0, 1.05, solver=SETTING)
    assert found.E0c == pytest.approx(again.E0c, abs=1e-6)
    assert maps_made.seen and set(maps_made.seen) == {SETTING}


def test_the_sweep(maps_made, compiled, params):
    rows = sweep_energies([60.0, 90.0], params, compiled, solver=SETTING)
    assert len(rows) == 2 and maps_made.seen and set(maps_made.seen) == {SETTING}


def test_a_map_of_both_quantities_and_a_curve(maps_made, compiled):
    points = [{"k": 0.4}, {"k": 0.45}]
    rows = solving_maps.map_points(Params(), compiled, points, solver=SETTING)
    rows += solving_maps.map_points(Params(), compiled, points, "tf", (90.0,), solver=SETTING)
    assert all(row["success"] for row in rows)
    curve = critical_curve.critical_curve(
        Params(), compiled, "k", 0.4, 0.45, max_points=3, solver=SETTING
    )
    assert curve.rows and maps_made.seen and set(maps_made.seen) == {SETTING}


def test_the_sensitivities_and_the_impulsive_limit(maps_made, compiled, params):
    result = extremal.solve_tpbvp(60.0, params, compiled, n_points=2, solver=SETTING)
    found = sensitivity.solution_sensitivities(result, params, compiled, SETTING)
    weight = 1.0  # the printed model's invariant weight (symbolic.export.invariant_weight)
    limit = impulsive.impulsive_infimum(60.0, params, compiled, result.z, weight, solver=SETTING)
    assert found.success and limit < result.tf
    assert set(maps_made.seen) == {SETTING}


def test_the_parameter_fit(maps_made, compiled, params, tmp_path):
    """The task's first solves and the fit's first map (the fit itself solves long: stopped)."""
    code = tmp_path / "reduced.py"
    code.write_text(compiled.source)
    maps_made.stop = 9  # the task's seven rows of Table 1, then the fit's map and its first row
    with pytest.raises(_Enough):
        parameters.parameter_fit(
            code=code, paper=catalog.PAPER_TABLE1.pattern, model="as_printed",
            physical=DEFAULTS["params"], boundary=DEFAULTS["boundary"], solver=SOLVER,
            fit=tmp_path / "fit.csv", directions=tmp_path / "directions.csv",
        )  # fmt: skip
    assert maps_made.seen == [SETTING] * 9


def test_the_tasks_that_solve_hand_the_setting_down(maps_made, compiled, tmp_path):
    """critical_energy, sweep, map_chunk, map_curve: each stopped at its first map."""
    code = tmp_path / "reduced.py"
    code.write_text(compiled.source)
    record = tmp_path / "critical.json"
    physics = dict(physical=DEFAULTS["params"], boundary=DEFAULTS["boundary"])
    search = DEFAULTS["critical"]
    spec = {"quantity": "E0c", "models": ["as_printed"], "energies": []}
    spec["axes"] = {"k": {"low": 0.4, "high": 0.4, "points": 1}}
    curve = {"models": ["as_printed"], "parameter": "k", "start": 0.4, "stop": 0.45}
    maps_made.stop = 1
    tasks = [
        lambda: solve_tasks.critical_energy(
            code=code, model="as_printed", search=search, solver=SOLVER, critical=record,
            **physics,
        ),
        lambda: crosschecks.sweep(
            code=code, model="as_printed", grid={"low": 60.0, "points": 2}, solver=SOLVER,
            critical=record, sweep=tmp_path / "sweep.csv", **physics,
        ),
        lambda: maps.map_chunk(
            code=code, map="m", model="as_printed", chunk="0", spec=spec, search=search,
            chunk_points=1, solver=SOLVER, rows=tmp_path / "chunk.csv", **physics,
        ),
        lambda: maps.map_curve(
            curve="c", codes=[code], spec=curve, search=search, solver=SOLVER,
            table=tmp_path / "curve.csv", **physics,
        ),
    ]  # fmt: skip
    catalog.CRITICAL_ENERGY.write(
        record,
        {"E0c": 203.3, "t_star": 0.2, "F_N_min": 0.0, "tf": 0.3, "p_final": [0.0] * 3,
         "params": Params().as_dict(), **SETTING.as_record("native")},
    )  # fmt: skip
    for task in tasks:
        maps_made.seen.clear()
        with pytest.raises(_Enough):
            task()
        assert maps_made.seen == [SETTING]


def test_a_stored_solution_is_rebuilt_and_verified_at_its_own_setting(
    maps_made, compiled, params, tmp_path
):
    result = extremal.solve_tpbvp(90.0, params, compiled, n_points=2, solver=SETTING)
    record = solution_record(result, params, "90", **solver_record(SETTING, compiled))
    maps_made.seen.clear()
    rebuilt = extremal.reconstruct(record, compiled)
    assert rebuilt.residual_norm <= 1e-9 and maps_made.seen == [SETTING]
    # make verify: a record without the setting is a problem naming the file
    stored, code = tmp_path / "solution.json", tmp_path / "reduced.py"
    code.write_text(compiled.source)
    check = dict(F_N_min=1.0, t_F_N_min=0.0, above_critical=False, warnings=[])
    stored.write_text(json.dumps({**record, **check}))
    maps_made.seen.clear()
    assert verify.verify_solution(stored, code) is None and maps_made.seen == [SETTING]
    # as written before the setting was recorded: rtol and atol, no backend
    old = {k: v for k, v in record.items() if k not in ("backend", "backend_used")}
    stored.write_text(json.dumps({**old, **check}))
    problem = verify.verify_solution(stored, code)
    assert problem.startswith(f"{stored}: has no key 'backend'"), problem


# -- recorded: a run of the workflow at rtol 1e-10 -------------------------------------------

RUN = "rtol-1e-10"
RESULTS = f"results/runs/{RUN}"
#: A map of one point and no curve: the map run's own provenance, in seconds.
MAPS = {
    "chunk_points": 1,
    "grids": {
        "critical_energy": {
            "quantity": "E0c",
            "models": ["as_printed"],
            "energies": [],
            "axes": {"k": {"low": 0.4, "high": 0.4, "points": 1}},
        }
    },
    "curves": {},
}


@pytest.fixture(scope="module")
def tolerance_run(tmp_path_factory):
    """At solver.rtol = 1e-10, a run of its own name: the map run first (which makes the run's
    provenance), then the critical energy, the case 90 J analysed and the sweep."""
    repo = copy_repo(tmp_path_factory.mktemp("solver"))
    config = repo / "config" / "config.yaml"
    text = yaml.safe_load(config.read_text())
    text.update(run=RUN, energies=[90], maps=MAPS)
    text["solver"].update(rtol=1.0e-10, trajectory_points=201)
    text["sweep"]["points"] = 3
    config.write_text(yaml.safe_dump(text, sort_keys=False))
    targets = [f"{RESULTS}/{p}" for p in ("cases/E0=90/summary.json", "sweep_energy.csv")]
    for args in (["maps"], targets):
        proc = snakemake(repo, *args)
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
        if args == ["maps"]:
            assert (repo / RESULTS / "provenance.json").is_file(), "the map run's provenance"
    return repo


@pytest.mark.workflow
def test_the_run_records_its_setting(tolerance_run):
    repo = tolerance_run
    expected = {"rtol": 1e-10, "atol": DEFAULTS["solver"]["atol"], "backend": "auto"}
    for name in ("critical_energy.json", "cases/E0=90/solution.json", "cases/E0=90/summary.json",
                 "provenance.json"):  # fmt: skip
        record = json.loads((repo / RESULTS / name).read_text())
        assert {k: record[k] for k in expected} == expected, name
        assert record["backend_used"] in ("native", "scipy"), name
    assert (repo / RESULTS / "maps" / "critical_energy.csv").is_file()
    sweep_log = (repo / RESULTS / "logs" / "sweep.log").read_text()
    assert "rtol 1e-10, atol 1e-12, backend auto" in sweep_log


@pytest.mark.workflow
def test_the_run_verifies_as_itself(tolerance_run):
    """make verify rebuilds its solution at rtol 1e-10 (the record's) and finds it sound."""
    proc = subprocess.run(
        [sys.executable, "-m", "brachistochrone.pipeline.verify", RESULTS],
        cwd=tolerance_run, env=env_for(tolerance_run), capture_output=True, text=True,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    assert "1 solutions meeting their boundary conditions" in proc.stdout
