"""An interrupted run, run again, completes with the same bytes as a clean run.

The interrupted run is the session's ``second_run`` (conftest): interrupted by Ctrl-C once
the first case is solved and by ``kill -TERM`` of Snakemake once more artifacts exist. Each
time the jobs that were running are left marked incomplete; the workflow profile's
``rerun-incomplete`` makes the plain rerun re-make them (without it, Snakemake stops with
IncompleteFilesException).
"""

from __future__ import annotations

import pytest

pytestmark = pytest.mark.workflow


def test_both_interrupts_stopped_the_run(second_run):
    assert second_run.rc_int != 0 and second_run.rc_term != 0
    locks = second_run.repo / ".snakemake" / "locks"
    assert not locks.exists() or not any(locks.iterdir()), "an interrupted run left its lock"
    term = (second_run.logs / "term.log").read_text()
    assert "Will exit after finishing currently running jobs" in term


def test_rerun_completes(second_run):
    final = second_run.final
    assert final.returncode == 0, final.stdout[-3000:] + final.stderr[-3000:]


def test_rerun_gives_the_manifest_of_a_clean_run(second_run, small_run):
    clean = (small_run / "results" / "MANIFEST.sha256").read_bytes()
    assert (second_run.repo / "results" / "MANIFEST.sha256").read_bytes() == clean
