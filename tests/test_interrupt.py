"""An interrupted run, run again, completes with the same bytes as a clean run.

The run is interrupted twice: by Ctrl-C (SIGINT to the whole process group, so the running
jobs die mid-way) once the first case is solved, and by ``kill -TERM`` of Snakemake alone
(it lets the running jobs finish) once more artifacts exist. Each time the jobs that were
running are left marked incomplete; the workflow profile's ``rerun-incomplete`` makes the
plain rerun re-make them (without it, Snakemake stops with IncompleteFilesException).
"""

from __future__ import annotations

import os
import signal
import time

import pytest
from pipeline import SMALL_CONFIG, clone, snakemake, start, write_config

pytestmark = pytest.mark.workflow

#: Longest wait for the run to reach the point where it is interrupted [s]; a loaded CI
#: machine takes ~20 s to the first solved case.
REACH_TIMEOUT = 600


def files_under(repo) -> set[str]:
    return {
        str(p.relative_to(repo))
        for top in ("results", "paper_figures")
        if (repo / top).exists()
        for p in (repo / top).rglob("*")
        if p.is_file() and "logs" not in p.parts
    }


def interrupt(repo, config, log, ready, send) -> int:
    """Start the run, wait for ``ready(repo)``, ``send(process)``; return its exit code."""
    proc = start(repo, "--configfile", config, log=log)
    deadline = time.monotonic() + REACH_TIMEOUT
    while not ready(repo):
        assert proc.poll() is None, f"run ended before the interrupt:\n{log.read_text()[-3000:]}"
        assert time.monotonic() < deadline, "run did not reach the interrupt point"
        time.sleep(0.1)
    send(proc)
    return proc.wait(timeout=REACH_TIMEOUT)


@pytest.fixture(scope="module")
def interrupted(snapshot, tmp_path_factory):
    repo = clone(snapshot, tmp_path_factory.mktemp("interrupted"))
    config = write_config(repo, SMALL_CONFIG)
    logs = tmp_path_factory.mktemp("interrupted_logs")
    first_case = repo / "results" / "cases" / "E0=90" / "solution.json"
    rc_int = interrupt(
        repo,
        config,
        logs / "int.log",
        ready=lambda r: first_case.exists(),
        send=lambda p: os.killpg(p.pid, signal.SIGINT),
    )
    after_int = files_under(repo)
    rc_term = interrupt(
        repo,
        config,
        logs / "term.log",
        ready=lambda r: len(files_under(r) - after_int) >= 2,
        send=lambda p: p.send_signal(signal.SIGTERM),
    )
    final = snakemake(repo, "--configfile", config)
    return repo, rc_int, rc_term, final, logs


def test_both_interrupts_stopped_the_run(interrupted):
    repo, rc_int, rc_term, _, logs = interrupted
    assert rc_int != 0 and rc_term != 0
    assert not (repo / ".snakemake" / "locks").exists() or not any(
        (repo / ".snakemake" / "locks").iterdir()
    ), "an interrupted run left its lock"
    assert "Will exit after finishing currently running jobs" in (logs / "term.log").read_text()


def test_rerun_completes(interrupted):
    _, _, _, final, _ = interrupted
    assert final.returncode == 0, final.stdout[-3000:] + final.stderr[-3000:]


def test_rerun_gives_the_manifest_of_a_clean_run(interrupted, small_run):
    repo = interrupted[0]
    clean = (small_run / "results" / "MANIFEST.sha256").read_bytes()
    assert (repo / "results" / "MANIFEST.sha256").read_bytes() == clean
