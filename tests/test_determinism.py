"""Two clean runs in two directories give the same bytes, the second interrupted on its way;
the manifest and provenance say so.

The small run (``small_run``, conftest) and the second run (:func:`second_run`, here) are made
in different temporary directories, each a git copy of the same files (hence the same commit,
as two clones). The second is interrupted twice: by Ctrl-C once the first case is solved and
by ``kill -TERM`` of Snakemake once more artifacts exist (a run of one job at a time, so that
the signal can land while the scheduler waits: ``sandbox._waiting``). Each time the jobs that
were running are left marked incomplete; the workflow profile's ``rerun-incomplete`` makes the
plain rerun re-make them (without it, Snakemake stops with IncompleteFilesException).
``results/MANIFEST.sha256`` lists the SHA-256 of every artifact; equal manifests mean equal
bytes for every CSV, JSON, PNG and PDF.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import signal
import subprocess
from types import SimpleNamespace

import pytest
import yaml
from sandbox import (
    ROOT,
    SMALL_CONFIG,
    clone,
    files_under,
    interrupt,
    manifest_paths,
    snakemake,
    write_config,
)

from brachistochrone import __version__
from brachistochrone.reporting.provenance import DEPENDENCIES, config_sha256, versions

pytestmark = pytest.mark.workflow


@pytest.fixture(scope="module")
def second_run(snapshot, tmp_path_factory):
    """A second clean run of the small config, in another directory, interrupted twice on its
    way, then completed by a plain rerun. It shares the cache of derivations and integrators
    (``test_derivation`` checks that a cached derivation is the derived one)."""
    repo = clone(snapshot, tmp_path_factory.mktemp("second_run"))
    logs = tmp_path_factory.mktemp("second_run_logs")
    args = ["--configfile", write_config(repo, SMALL_CONFIG)]
    first_case = repo / "results" / "cases" / "E0=90" / "solution.json"
    rc_int = interrupt(
        repo, args, logs / "int.log",
        ready=lambda r: first_case.exists(),
        send=lambda p: os.killpg(p.pid, signal.SIGINT),
    )  # fmt: skip
    after_int = files_under(repo)
    rc_term = interrupt(
        repo, args, logs / "term.log",
        ready=lambda r: len(files_under(r) - after_int) >= 2,
        send=lambda p: p.send_signal(signal.SIGTERM), jobs=1,
    )  # fmt: skip
    final = snakemake(repo, *args)
    return SimpleNamespace(repo=repo, rc_int=rc_int, rc_term=rc_term, final=final, logs=logs)


def test_both_interrupts_stopped_the_run(second_run):
    assert second_run.rc_int != 0 and second_run.rc_term != 0
    locks = second_run.repo / ".snakemake" / "locks"
    assert not locks.exists() or not any(locks.iterdir()), "an interrupted run left its lock"
    term = (second_run.logs / "term.log").read_text()
    assert "Will exit after finishing currently running jobs" in term


def test_rerun_completes(second_run):
    final = second_run.final
    assert final.returncode == 0, final.stdout[-3000:] + final.stderr[-3000:]


def test_two_clean_runs_give_the_same_manifest(small_run, second_run):
    first = (small_run / "results" / "MANIFEST.sha256").read_bytes()
    second = (second_run.repo / "results" / "MANIFEST.sha256").read_bytes()
    assert first == second
    print("manifest sha256:", hashlib.sha256(first).hexdigest())


def test_manifest_covers_every_artifact_and_only_them(small_run):
    """Everything under results/ and paper_figures/ except logs and the manifest itself."""
    made = {
        str(p.relative_to(small_run))
        for top in ("results", "paper_figures")
        for p in (small_run / top).rglob("*")
        if p.is_file()
    }
    made -= {p for p in made if "/logs/" in p or "/.records/" in p}
    made -= {"results/MANIFEST.sha256"}
    listed = manifest_paths(small_run)
    assert listed == sorted(listed)
    unlisted = sorted(made - set(listed))
    assert not unlisted, (
        f"artifacts missing from the manifest: {unlisted}; each kind of artifact is an entry of "
        "brachistochrone.core.catalog with the scope in which a run makes it"
    )
    assert set(listed) == made
    kinds = {p.rsplit(".", 1)[-1] for p in listed}
    assert {"csv", "json", "md", "tex", "py"} <= kinds
    assert "results/provenance.json" in listed


def test_manifest_verifies_with_sha256sum(small_run):
    proc = subprocess.run(
        ["sha256sum", "--check", "--strict", "results/MANIFEST.sha256"],
        cwd=small_run,
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr


def test_artifacts_hold_no_path_of_the_run(small_run, second_run):
    """No absolute path (of either run directory, or of the repository) in any artifact."""
    for path in manifest_paths(small_run):
        data = (small_run / path).read_bytes()
        for where in (small_run, second_run.repo, ROOT):
            assert str(where).encode() not in data, (path, where)


def test_provenance_record(small_run):
    record = json.loads((small_run / "results" / "provenance.json").read_text())
    head = subprocess.run(
        ["git", "rev-parse", "HEAD"], cwd=small_run, capture_output=True, text=True, check=True
    ).stdout.strip()
    assert record["git"] == {"commit": head, "dirty": False}
    assert record["config_sha256"] == config_sha256(record["config"])
    assert record["config"]["energies"] == yaml.safe_load(SMALL_CONFIG)["energies"]
    assert record["package"] == {"name": "brachistochrone", "version": __version__}
    assert record["dependencies"] == versions()
    assert set(DEPENDENCIES) >= {"numpy", "scipy", "sympy", "matplotlib", "snakemake"}
    assert not re.search(r"\d{4}-\d\d-\d\dT\d\d:\d\d", json.dumps(record))  # no timestamps
