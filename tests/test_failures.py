"""A case whose shooting cannot converge fails its own job, leaves no output, and is contained.

The case made to fail is physical, not a solver knob: with m0 = 0.2 kg and k = 0.4 kg/s the
points are used up at m0/k = 0.5 s, while the extremal of E0 = 10 J would need t_f ~ 0.8 s
(0.87 s with the paper's masses). No trial t_f of the solver may reach m0/k: following the
extremal down from an energy that can be solved, t_f reaches the depletion time first (at about
57 J), and the job says so. E0 = 90 and 150 J, with the same parameters, take 0.38 s and
0.28 s and are solved.
"""

from __future__ import annotations

import json

import pytest
from sandbox import TEST_CONFIGS, copy_repo, planned_jobs, snakemake, write_config

pytestmark = pytest.mark.workflow

FAILING = (TEST_CONFIGS / "failing.yaml").read_text()
#: Where the failing run writes (it has other physics than the paper's: a run of its own).
RESULTS = "results/runs/failing"


@pytest.fixture(scope="module")
def failed_run(tmp_path_factory):
    repo = copy_repo(tmp_path_factory.mktemp("failing"))
    config = write_config(repo, FAILING)
    return repo, config, snakemake(repo, "--keep-going", "--configfile", config)


def test_the_run_fails(failed_run):
    _, _, proc = failed_run
    assert proc.returncode != 0
    assert "Error in rule solve" in proc.stdout + proc.stderr


def test_the_job_reports_why(failed_run):
    """Diagnostic: the case, the physical reason (the depletion time, and the energy below
    which the extremal would need more of it), the residuals and iterations."""
    _, _, proc = failed_run
    out = proc.stdout + proc.stderr
    assert "SolveError: case E0=10: shooting failed: no motion at E0 = 10 J" in out
    assert "its t_f grows to m0/k = 0.5 s, when the points' mass m0 - k t runs out" in out
    assert "residuals" in out and "iterations" in out


def test_the_failed_case_leaves_no_output(failed_run):
    repo, _, _ = failed_run
    case = repo / RESULTS / "cases" / "E0=10"
    assert not (case / "solution.json").exists()
    assert not (case / "trajectory.csv").exists()


def test_the_other_cases_are_solved(failed_run):
    repo, _, _ = failed_run
    for E0, tf_max in (("90", 0.5), ("150", 0.5)):
        record = json.loads((repo / f"{RESULTS}/cases/E0={E0}/solution.json").read_text())
        assert record["success"] and 0 < record["tf"] < tf_max  # m(t_f) > 0
        assert (repo / f"{RESULTS}/cases/E0={E0}/trajectory.csv").exists()


def test_keep_going_built_everything_not_needing_the_failed_case(failed_run):
    """What is left to do is the failed case and what needs it, nothing of the other cases."""
    repo, config, _ = failed_run
    assert not (repo / "paper_figures" / "runs" / "failing" / "table1.csv").exists()
    assert not (repo / RESULTS / "MANIFEST.sha256").exists()
    dry = snakemake(repo, "-n", "--configfile", config)
    assert dry.returncode == 0, dry.stderr
    jobs = planned_jobs(dry.stdout + dry.stderr)
    assert jobs, "nothing left to do although one case failed"
    pending = dry.stdout + dry.stderr
    assert "case=10\n" in pending
    for other in ("90", "150"):
        assert f"case={other}\n" not in pending
    assert "derive" not in jobs and "provenance" not in jobs
