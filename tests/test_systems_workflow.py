"""The whole chain on any system (issue 26, "Done when"): each description of config/systems/
and one written here, not in the repository, with its centre of mass off C, run through the
workflow from clean as a user runs it,

    snakemake -j2 --config system=FILE run=NAME energies=[...]

in a copy of the repository each. Every artifact of the run is made (its manifest lists them);
the realization holds in every case (|t_rolled - t_f| <= 1e-8 s); each solution meets its
boundary conditions when integrated again by the other backend; every record names its
system; nothing of the printed paper is compared with another system, and the run's summary
says so. A description the workflow must refuse is refused before any job, in one line, and
nothing is written.

These runs take minutes (a derivation each, and the whole chain): they run under
``make test-systems`` (marker ``systems``), which ``.ci/run`` calls after ``make test``.
"""

from __future__ import annotations

import hashlib
import json
import math
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
import sandbox
from test_own_systems import OTHER, OTHER_BACKEND_TOL

from brachistochrone.core import catalog
from brachistochrone.core.system import problem_of
from brachistochrone.numeric.compiled import load_model
from brachistochrone.solving.shooting import ShootingMap

pytestmark = [pytest.mark.systems, pytest.mark.workflow]

#: The issue's promise for the realization: the body rolled on the centrodes arrives at t_f.
ROLLED_TOL = 1e-8

#: A system of the user's, not in the repository, whose centre of mass is off C: a ring with
#: an emptying point A on the rim behind C and a point B of constant mass half-way out ahead
#: of it. Its critical energy is 82.026 J (the CLI's critical), above the energies it runs.
HAND = """\
name: hand-offcentre
description: >-
  A ring with a point A on the rim behind C that empties linearly and expels
  particles along -mu, and a heavy point B of constant mass half-way out on the axis C-xi:
  the centre of mass sits ahead of C and moves as A empties
parameters:
  M: {value: 20.0, unit: kg, description: disk mass, sign: positive}
  mA: {value: 8.0, unit: kg, description: initial mass of A, sign: positive}
  k: {value: 0.4, unit: kg/s, description: mass rate of A, sign: nonnegative}
  mB: {value: 6.0, unit: kg, description: mass of B (constant), sign: nonnegative}
  v_r: {value: 10.0, unit: m/s, description: speed of the particles A expels, sign: nonnegative}
  R: {value: 0.5, unit: m, description: disk radius, sign: positive}
  g: {value: 9.80665, unit: m/s^2, description: gravitational acceleration, sign: positive}
body: {mass: M, inertia: M*R**2}
points:
  - {name: A, at: [-R, 0], mass: mA - k*t, v_rel: [0, -v_r]}
  - {name: B, at: [R/2, 0], mass: mB, v_rel: [0, 0]}
gravity: g
final: [0.7, 0, pi/2]
"""


@dataclass(frozen=True)
class Run:
    """A system's run: its description (a file of the repository, or one written here), its
    run name and energies."""

    system: str
    run: str
    energies: str
    text: str | None = None  # a file of the user's, written beside the copy


RUNS = {
    # The paper's system as a run of its own: the default run's chain, the paper compared.
    "paper": Run("config/systems/paper.yaml", "paper-system", "[10,90,critical]"),
    "offset-centre": Run("config/systems/offset-centre.yaml", "offset", "[30,40,critical]"),
    "uniform-exponential": Run(
        "config/systems/uniform-exponential.yaml", "uniform-exp", "[30,60,critical]"
    ),
    # A file of the user's, outside the repository (HAND).
    "hand-offcentre": Run("../hand-offcentre.yaml", "hand", "[30,60,critical]", HAND),
}


@pytest.fixture(
    scope="module",
    # one xdist group per system (make test-systems: --dist loadgroup), so that each run is
    # made once, on one worker, and two systems run side by side
    params=[pytest.param(name, marks=pytest.mark.xdist_group(name)) for name in sorted(RUNS)],
)
def made(request, tmp_path_factory):
    """The run, from clean, in a copy of the repository of its own."""
    spec = RUNS[request.param]
    base = tmp_path_factory.mktemp(request.param)
    repo = sandbox.copy_repo(base / "repo")
    if spec.text is not None:
        (base / "hand-offcentre.yaml").write_text(spec.text)
    proc = sandbox.snakemake(
        repo, "--config", f"system={spec.system}", f"run={spec.run}",
        f"energies={spec.energies}", timeout=1800,
    )  # fmt: skip
    return spec, repo, proc


def test_the_whole_chain_is_made(made):
    spec, repo, proc = made
    assert proc.returncode == 0, proc.stderr[-4000:]
    results = repo / "results" / "runs" / spec.run
    listed = sandbox.manifest_paths(repo, f"results/runs/{spec.run}")
    assert listed and all((repo / p).is_file() for p in listed)
    names = {Path(p).name for p in listed}
    for expected in ("table1.csv", "fig2_controls.png", "fig6_centrodes.png", "realization.csv"):
        assert expected in names
    for expected in ("sensitivities.csv", "sweep_energy.csv", "transversality.csv"):
        assert (results / expected).is_file()
    if spec.run == "paper-system":  # the paper's system: compared with the printed paper
        assert (results / "table1_vs_paper.csv").is_file() and (results / "claims.csv").is_file()
        return
    # nothing of the printed paper is made for another system, and the summary says why
    assert not (results / "table1_vs_paper.csv").exists()
    assert not (results / "claims.csv").exists()
    assert "Table 1 against the printed paper: not evaluated" in proc.stderr


def _described(spec: Run, repo: Path) -> Path:
    """The run's description file."""
    return repo / spec.system if spec.text is None else repo.parent / "hand-offcentre.yaml"


def _problem(record: dict, spec: Run, repo: Path):
    """The record's problem as the run's jobs rebuild it: the paper's Params in the paper's
    system (its jobs name no description), else the described system."""
    return problem_of(record, None if spec.run == "paper-system" else _described(spec, repo))


def _solutions(repo: Path, run: str):
    """Every solution of the run, in each model tree (the paper's two, a system's one)."""
    return sorted((repo / "results" / "runs" / run).rglob("cases/E0=*/solution.json"))


def test_every_record_names_its_system(made):
    spec, repo, proc = made
    assert proc.returncode == 0, proc.stderr[-2000:]
    path = _described(spec, repo)
    for solution in _solutions(repo, spec.run):
        record = json.loads(solution.read_text())
        assert record["system"]["name"] == path.stem
        assert record["system"]["sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
        problem = _problem(record, spec, repo)  # the file's SHA-256 is checked again here
        assert record["params"] == problem.as_dict()
    provenance = json.loads((repo / "results" / "runs" / spec.run / "provenance.json").read_text())
    assert provenance["system"]["name"] == path.stem


def test_the_solutions_meet_their_boundary_conditions_with_the_other_backend(made):
    spec, repo, proc = made
    assert proc.returncode == 0, proc.stderr[-2000:]
    checked = 0
    for solution in _solutions(repo, spec.run):
        compiled = load_model(solution.parents[2] / "derivation" / "reduced.py")
        record = json.loads(solution.read_text())
        problem = _problem(record, spec, repo)
        z = np.array([*record["p_final"], record["tf"]])
        other = OTHER[record["backend_used"]]
        residual = ShootingMap(problem, compiled, backend=other).residual(z, record["E0"])
        assert np.max(np.abs(residual)) <= OTHER_BACKEND_TOL, (solution, residual)
        checked += 1
    assert checked >= 3


def test_the_realization_holds_in_every_case(made):
    spec, repo, proc = made
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = catalog.REALIZATION.read(repo / "results" / "runs" / spec.run / "realization.csv")
    assert len(rows) >= 3
    for row in rows:
        gap = row["rolled_minus_tf"]
        if row["model"] == "as_printed":  # eq. (18) as printed: its extremals are not realized
            assert gap is None or abs(gap) > 1e-3, row  # (ERRATUM entry 5)
            continue
        assert gap is not None and math.isfinite(gap), row
        assert abs(gap) <= ROLLED_TOL, row


def test_a_description_that_calls_a_function_is_refused_before_any_job(tmp_path):
    repo = sandbox.copy_repo(tmp_path / "repo")
    text = HAND.replace("mass: mA - k*t", "mass: __import__('os')")
    (tmp_path / "evil.yaml").write_text(text)
    before = sandbox.files_under(repo)
    proc = sandbox.snakemake(
        repo, "--config", "system=../evil.yaml", "run=evil", "energies=[30]", timeout=300
    )
    assert proc.returncode != 0
    problems = [line for line in proc.stderr.splitlines() if line.startswith("  - ")]
    assert problems == [
        "  - system = '../evil.yaml': evil.yaml: points[0].mass: \"__import__('os')\" calls "
        "'__import__' (names may not start with _); allowed: numbers, + - * / **, parentheses, "
        "pi, t, the parameters (M, mA, k, mB, v_r, R, g) and the functions sin, cos, tan, "
        "asin, acos, atan, sinh, cosh, tanh, exp, log, sqrt"
    ]
    assert "Traceback" not in proc.stderr
    created = sandbox.files_under(repo) - before
    assert not [p for p in created if not p.startswith(".snakemake/")], created
    shutil.rmtree(repo)


def test_the_direct_target_runs_on_a_system_of_config_systems(made):
    """`snakemake -j2 direct` on a system's run (issue 27): the direct method agrees with the
    indirect extremal in each case, every case has its multistart from the configured
    number of starts, and each verdict is one a system gets (no "no minimum": the limit of
    impulsive controls is the printed model's)."""
    spec, repo, proc = made
    if spec.run != "offset":
        pytest.skip("the direct target runs on one system of config/systems/ (minutes each)")
    assert proc.returncode == 0, proc.stderr[-2000:]
    direct = sandbox.snakemake(
        repo, "direct", "--config", f"system={spec.system}", f"run={spec.run}",
        f"energies={spec.energies}", timeout=1800,
    )  # fmt: skip
    assert direct.returncode == 0, direct.stderr[-4000:]
    results = repo / "results" / "runs" / spec.run
    model = "offset-centre-derived"  # the system and its variant, as its generated code names it
    comparison = catalog.DIRECT_COMPARISON.read(results / "direct_vs_indirect.csv")
    assert [(r["model"], r["outcome"]) for r in comparison] == [(model, "agrees")] * 3
    starts = catalog.DIRECT_MULTISTART.read(results / "direct" / "multistart.csv")
    per_case = {c: [r for r in starts if r["case"] == c] for c in ("30", "40", "critical")}
    assert all(
        len(rows) >= 12 and {r["model"] for r in rows} == {model} for rows in per_case.values()
    )
    verdicts = catalog.DIRECT_MULTISTART_VERDICTS.read(
        results / "direct" / "multistart_verdicts.csv"
    )
    assert [v["case"] for v in verdicts] == ["30", "40", "critical"]
    assert {v["outcome"] for v in verdicts} <= {"no lower t_f", "lower optimum"}
    assert all(math.isnan(v["tf_impulsive_limit"]) for v in verdicts)
    assert "multistart of the direct method, 3 cases:" in direct.stderr


def test_a_system_runs_report_introduces_the_system_not_the_paper(made):
    """`snakemake --report` of a system's run opens with the system's file and what its run
    makes, not with the paper's replication (Table 1 diffed, the corrected paper)."""
    spec, repo, proc = made
    if spec.run != "hand":
        pytest.skip("one report per kind of run: the user's own file")
    assert proc.returncode == 0, proc.stderr[-2000:]
    report = sandbox.snakemake(
        repo, "--config", f"system={spec.system}", f"run={spec.run}", f"energies={spec.energies}",
        "--report", "report.html", timeout=600,
    )  # fmt: skip
    assert report.returncode == 0, report.stderr[-3000:]
    html = (repo / "report.html").read_text()
    assert "Run of a system of the user" in html and "../hand-offcentre.yaml" in html
    assert "Reference replication of" not in html
