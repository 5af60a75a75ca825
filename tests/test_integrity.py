"""Nothing changed, deleted or foreign survives a rerun; other configurations run apart.

The corruption matrix damages each kind of artifact (solution sidecar, trajectory, per-case
table, derivation, paper table, paper figure) in each way (truncated, a garbage row, one
changed number, deleted). The 24 cells are laid out over one rerun of a copy of the finished
small run: four artifacts of each kind, the ``j``-th of a kind getting damage ``j``, so every
kind meets every damage once and the rerun repairs all 24 artifacts at once. For every cell:
the rerun names the artifact with its path and the right words, makes it again with the same
bytes, and ends with the clean run's manifest.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import stat
from pathlib import Path

import pytest
from pipeline import SMALL_CONFIG, TEST_CONFIGS, clone, manifest_paths, snakemake, write_config

from brachistochrone.core.integrity import CHANGED, MISSING

#: Four artifacts of each kind in the small run (energies 90 and 150 J, both models).
VARIANT = "results/variants/consistent"
KINDS = {
    "solution sidecar": (
        "results/cases/E0=90/solution.json",
        "results/cases/E0=150/solution.json",
        f"{VARIANT}/cases/E0=90/solution.json",
        f"{VARIANT}/cases/E0=150/solution.json",
    ),
    "trajectory": (
        "results/cases/E0=150/trajectory.csv",
        "results/cases/E0=90/trajectory.csv",
        f"{VARIANT}/cases/E0=90/trajectory.csv",
        f"{VARIANT}/cases/E0=150/trajectory.csv",
    ),
    "per-case table": (
        "results/cases/E0=90/reactions.csv",
        "results/cases/E0=150/kelley.csv",
        "results/cases/E0=90/centrodes.csv",
        f"{VARIANT}/cases/E0=150/realization.csv",
    ),
    "derivation": (
        "results/derivation/reduced.py",
        f"{VARIANT}/derivation/reduced.py",
        "results/derivation/derivation.md",
        f"{VARIANT}/derivation/derivation.md",
    ),
    "paper table": (
        "paper_figures/table1.csv",
        "paper_figures/table1.tex",
        "paper_figures/table1.md",
        "results/table1_vs_paper.csv",
    ),
    "paper figure": (
        "paper_figures/fig5_kelley.png",
        "paper_figures/fig3_reactions.pdf",
        "paper_figures/fig6_centrodes.png",
        "paper_figures/realization.pdf",
    ),
}
DAMAGES = ("truncated", "garbage row", "changed number", "deleted")


def damage(path, how: str) -> None:
    data = path.read_bytes()
    if how == "truncated":
        path.write_bytes(data[: len(data) // 2])
    elif how == "garbage row":
        cut = data.index(b"\n", len(data) // 2) + 1 if b"\n" in data[len(data) // 2 :] else 0
        path.write_bytes(data[:cut] + b"garbage,row,%%\n" + data[cut:])
    elif how == "changed number":
        digits = [i for i in range(len(data) // 3, len(data)) if data[i : i + 1].isdigit()]
        i = digits[0] if digits else len(data) // 2
        new = b"7" if data[i : i + 1] != b"7" else b"3"
        path.write_bytes(data[:i] + new + data[i + 1 :])
    else:
        path.unlink()


def sha(path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def cells() -> dict[str, str]:
    """Path -> damage: the ``j``-th artifact of each kind gets the ``j``-th damage."""
    return {path: DAMAGES[j] for paths in KINDS.values() for j, path in enumerate(paths)}


@pytest.fixture(scope="module")
def repaired(small_run, tmp_path_factory):
    """A damaged copy of the small run, rerun once: (repo, process)."""
    repo = clone(small_run, tmp_path_factory.mktemp("damaged"))
    for path, how in cells().items():
        damage(repo / path, how)
    return repo, snakemake(repo, "--configfile", "test.yaml")


def test_the_matrix_covers_every_kind_with_every_damage():
    seen = {(kind, cells()[path]) for kind, paths in KINDS.items() for path in paths}
    assert seen == {(kind, d) for kind in KINDS for d in DAMAGES}
    assert len(cells()) == len(KINDS) * len(DAMAGES)


def test_damaged_artifacts_are_named_rebuilt_and_the_manifest_is_clean(small_run, repaired):
    repo, proc = repaired
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out[-3000:]
    for path, how in cells().items():
        words = MISSING if how == "deleted" else CHANGED
        assert f"  {path}: {words}" in proc.stderr, (path, how, proc.stderr[-2000:])
        assert sha(repo / path) == sha(small_run / path), f"{path} ({how}) not rebuilt"
    clean = (small_run / "results" / "MANIFEST.sha256").read_bytes()
    assert (repo / "results" / "MANIFEST.sha256").read_bytes() == clean
    again = snakemake(repo, "-n", "--configfile", "test.yaml")
    assert "Nothing to be done" in again.stdout + again.stderr
    assert "Integrity check" not in again.stderr


def test_an_untouched_run_reports_nothing(small_run):
    proc = snakemake(small_run, "-n", "--configfile", "test.yaml")
    assert "Integrity check" not in proc.stderr
    assert "Nothing to be done" in proc.stdout + proc.stderr


def test_a_dry_run_shows_the_repair_and_changes_nothing(small_run, tmp_path):
    repo = clone(small_run, tmp_path / "dry")
    trajectory = KINDS["trajectory"][0]
    damage(repo / trajectory, "changed number")
    before = sha(repo / trajectory)
    proc = snakemake(repo, "-n", "--configfile", "test.yaml")
    assert f"  {trajectory}: {CHANGED}" in proc.stderr
    assert "reason: Forced execution" in proc.stdout + proc.stderr
    assert sha(repo / trajectory) == before


# -- runs apart ----------------------------------------------------------------------------------


def tree_hashes(repo, top: str, skip: str) -> dict[str, str]:
    return {
        str(p.relative_to(repo)): sha(p)
        for p in sorted((repo / top).rglob("*"))
        if p.is_file() and not str(p.relative_to(repo)).startswith(skip)
        and "/logs/" not in str(p) and "/.records/" not in str(p)
    }  # fmt: skip


@pytest.fixture(scope="module")
def apart(small_run, tmp_path_factory):
    """The small run's copy, then a run with another mass rate (config: other_physics.yaml)."""
    repo = clone(small_run, tmp_path_factory.mktemp("apart"))
    before = {top: tree_hashes(repo, top, f"{top}/runs/") for top in ("results", "paper_figures")}
    shutil.copy(TEST_CONFIGS / "other_physics.yaml", repo / "other.yaml")
    proc = snakemake(repo, "--configfile", "other.yaml")
    return repo, before, proc


def test_other_physics_runs_apart(apart):
    repo, before, proc = apart
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    run = repo / "results" / "runs" / "k0.2"
    assert (run / "MANIFEST.sha256").is_file()
    assert (repo / "paper_figures" / "runs" / "k0.2" / "table1.csv").is_file()
    assert not (run / "table1_vs_paper.csv").exists()  # no diff against the paper: other k
    listed = manifest_paths(repo, "results/runs/k0.2")
    assert all(p.startswith(("results/runs/k0.2/", "paper_figures/runs/k0.2/")) for p in listed)


def test_other_physics_leaves_every_byte_of_the_papers_run(apart):
    repo, before, _ = apart
    for top in ("results", "paper_figures"):
        assert tree_hashes(repo, top, f"{top}/runs/") == before[top]


def test_other_physics_without_a_run_name_stops_before_any_job(small_run, tmp_path):
    repo = clone(small_run, tmp_path / "unnamed")
    config = write_config(repo, SMALL_CONFIG + "params: {k: 0.2}\n", "unnamed.yaml")
    proc = snakemake(repo, "--configfile", config)
    assert proc.returncode != 0
    assert "params.k = 0.2 (the paper's: 0.4)" in proc.stderr
    assert "run: my-study" in proc.stderr and "results/runs/my-study/" in proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr
    assert not (repo / "results" / "runs").exists()


def test_the_manifest_lists_exactly_the_files_it_is_given(tmp_path, monkeypatch):
    """Files of the run's folder that are not among the job's inputs (stale cases) stay out."""
    from brachistochrone.core.integrity import manifest_lines

    monkeypatch.chdir(tmp_path)
    for name in ("results/cases/E0=150/solution.json", "results/cases/E0=90/solution.json"):
        Path(name).parent.mkdir(parents=True, exist_ok=True)
        Path(name).write_text(name)
    text = manifest_lines(["results/cases/E0=150/solution.json"], "results")
    digest = hashlib.sha256(b"results/cases/E0=150/solution.json").hexdigest()
    assert text == f"{digest}  results/cases/E0=150/solution.json\n"


def planned_inputs(output: str, rule: str) -> list[str]:
    """The inputs of the one job of ``rule`` in ``snakemake -n`` output."""
    lines = output.splitlines()
    at = lines.index(f"rule {rule}:")
    line = next(ln.strip() for ln in lines[at:] if ln.strip().startswith("input:"))
    return line[len("input:") :].strip().split(", ")


def test_energies_no_longer_configured_stay_out_of_the_manifest(small_run, tmp_path):
    """The manifest lists its job's inputs (pipeline/manifest.py), which are the artifacts of
    the configured run: with 90 J no longer configured, none of its files is among them,
    though they stay on disk. (A dry run shows the job's inputs; building it would redo the
    figures and tables of the new config, half a minute, to show the same.)"""
    repo = clone(small_run, tmp_path / "fewer")
    fewer = "energies: [150]\nfigures: {centrode_energies: [150]}\n"
    config = write_config(repo, fewer + "solver: {trajectory_points: 201}\n", "fewer.yaml")
    proc = snakemake(repo, "-n", "results/MANIFEST.sha256", "--configfile", config)
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    listed = planned_inputs(proc.stdout, "manifest")
    assert "results/cases/E0=150/solution.json" in listed
    assert not [p for p in listed if "E0=90" in p]
    assert (repo / "results" / "cases" / "E0=90" / "solution.json").is_file()  # kept, unlisted


def test_read_only_results_is_one_line(small_run, tmp_path):
    repo = clone(small_run, tmp_path / "readonly")
    results = repo / "results"
    mode = results.stat().st_mode
    results.chmod(mode & ~(stat.S_IWUSR | stat.S_IWGRP | stat.S_IWOTH))
    try:
        if os.access(results, os.W_OK):
            pytest.skip("running as a user who may write anywhere (root): no read-only folder")
        proc = snakemake(repo, "--configfile", "test.yaml")
    finally:
        results.chmod(mode)
    assert proc.returncode != 0
    assert "results/ is not writable" in proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr
