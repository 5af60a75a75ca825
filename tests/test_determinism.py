"""Two clean runs in two directories give the same bytes; the manifest and provenance say so.

The small run and the second run (``small_run`` and ``second_run`` in conftest) are made in
different temporary directories, each a git copy of the same files (hence the same commit,
as two clones); the second is interrupted twice on its way. ``results/MANIFEST.sha256``
lists the SHA-256 of every artifact; equal manifests mean equal bytes for every CSV, JSON,
PNG and PDF.
"""

from __future__ import annotations

import hashlib
import json
import re
import subprocess
import tomllib

import pytest
import yaml
from sandbox import ROOT, SMALL_CONFIG, manifest_paths

from brachistochrone import __version__
from brachistochrone.reporting.provenance import DEPENDENCIES, config_sha256, versions

pytestmark = pytest.mark.workflow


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
        f"artifacts missing from the manifest: {unlisted}; the rules file writing them adds "
        "them to INTERMEDIATE (workflow/rules/common.smk)"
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


def test_package_version_is_stated_once():
    """pyproject.toml and brachistochrone.__version__ must not drift apart."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert project["version"] == __version__
