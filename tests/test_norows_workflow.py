"""A run whose energies hold no printed row and no ``critical`` builds its whole default
target, says in its reports what is not evaluated and why, and its summary names no case of
another run (issue: every run a user asks for finishes)."""

from __future__ import annotations

import json
import shutil

import pytest
import sandbox

from brachistochrone.core.verdicts import NO_PRINTED_ROW

pytestmark = pytest.mark.workflow

RESULTS, FIGURES = "results/runs/norows", "paper_figures/runs/norows"


@pytest.fixture(scope="module")
def norows(small_run, tmp_path_factory):
    """A copy of the small run, in which an earlier run left a case of its own in norows's
    folder (a solution above the critical energy, a log with a warning), then the run
    ``norows`` at 0.5, 45 and 2000 J."""
    repo = sandbox.clone(small_run, tmp_path_factory.mktemp("norows"))
    stale = repo / RESULTS / "cases" / "E0=150.5"
    stale.mkdir(parents=True)
    record = json.loads(
        (repo / "results/variants/consistent/cases/E0=150/solution.json").read_text()
    )
    assert record["above_critical"]
    (stale / "solution.json").write_text(json.dumps({**record, "case": "150.5", "E0": 150.5}))
    (repo / RESULTS / "logs").mkdir(parents=True)
    warning = "warning: no working C compiler (a stale log of an earlier run)"
    (repo / RESULTS / "logs" / "solve_E0=150.5.log").write_text(warning + "\n")
    config = sandbox.write_config(repo, sandbox.SMALL_CONFIG)
    proc = sandbox.snakemake(
        repo, "--configfile", config, "--config", "run=norows", "energies=[0.5, 45, 2000]"
    )
    return repo, proc


def test_the_whole_default_target_is_built(norows):
    repo, proc = norows
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert (repo / RESULTS / "table1_vs_paper.csv").read_text().count("\n") == 1  # header
    listed = sandbox.manifest_paths(repo, RESULTS)
    assert f"{FIGURES}/ERRATUM.md" in listed and f"{FIGURES}/REPLICATION.md" in listed
    assert not any("150.5" in p for p in listed)


def test_the_reports_say_what_is_not_evaluated_and_why(norows):
    repo, _ = norows
    replication = (repo / FIGURES / "REPLICATION.md").read_text()
    erratum = (repo / FIGURES / "ERRATUM.md").read_text()
    assert f"**Table 1**: not evaluated: {NO_PRINTED_ROW}" in replication
    assert f"Not evaluated: {NO_PRINTED_ROW}." in replication
    assert "Row 7 (the critical energy) is not evaluated" in replication
    assert f"not evaluated in this run: {NO_PRINTED_ROW}" in erratum
    assert "no case `critical`" in erratum
    corrected = (repo / FIGURES / "consistent" / "table1.md").read_text()
    assert "the last row" not in corrected  # the run has no critical row to point to


def test_the_summary_names_only_the_runs_cases(norows):
    repo, proc = norows
    summary = proc.stderr[proc.stderr.index("Summary of run 'norows'") :]
    assert f"Table 1: not evaluated: {NO_PRINTED_ROW}" in summary
    assert "150.5" not in summary and "stale log" not in summary
    printed = next(line for line in summary.splitlines() if "model as_printed (" in line)
    assert "E0 = 2000 J above" in printed
    consistent = next(line for line in summary.splitlines() if "model consistent (" in line)
    assert "E0 = 150 J (solved for Figure 6), 2000 J above" in consistent


def test_a_single_energy_without_critical_finishes(norows, tmp_path):
    """``energies=[45]`` in the paper's run: no printed row, one energy, no ``critical``."""
    repo = sandbox.clone(norows[0], tmp_path / "one")
    shutil.rmtree(repo / RESULTS)
    config = sandbox.write_config(repo, sandbox.SMALL_CONFIG)
    proc = sandbox.snakemake(repo, "--configfile", config, "--config", "energies=[45]")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert f"Table 1: not evaluated: {NO_PRINTED_ROW}" in proc.stderr
