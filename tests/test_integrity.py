"""Nothing changed, deleted or foreign survives a rerun; other configurations run apart.

The corruption matrix damages each kind of artifact (solution sidecar, trajectory, per-case
table, derivation, paper table, paper figure) in each way (truncated, a garbage row, one
changed number, deleted). The 24 cells are laid out over one rerun of a copy of the finished
small run: four artifacts of each kind, the ``j``-th of a kind getting damage ``j``, so every
kind meets every damage once and the rerun repairs all 24 artifacts at once. For every cell:
the rerun names the artifact with its path and the right words, makes it again with the same
bytes, and ends with the clean run's manifest. The same rerun finds the derivation cache
damaged too, and repairs it.

The matrix and the other damages (records, foreign files, runs apart) share one finished run;
hence longer than the house's ~300 lines.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import stat
from pathlib import Path

import pytest
from sandbox import (
    ROOT,
    SHARED_CACHE,
    SMALL_CONFIG,
    TEST_CONFIGS,
    clone,
    planned_jobs,
    snakemake,
    write_config,
)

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


#: The derivation cache's damages of the same rerun (its derive jobs run: the matrix damages
#: both models' derivations), one per model.
CACHE_DAMAGES = {"as_printed": "garbage row", "consistent": "truncated"}


def workflow_entry(model, system_cache_entry, load) -> Path:
    """The cached code the workflow's derive job reads for ``model``: the typed model's entry
    for as_printed, the entry of the paper's description's derived variant (``consistent``)."""
    paper = load(ROOT / "config" / "systems" / "paper.yaml")
    return system_cache_entry(paper, model).with_suffix(".py")


@pytest.fixture(scope="module")
def repaired(small_run, tmp_path_factory):
    """A damaged copy of the small run, rerun once with a damaged copy of the derivation cache:
    (repo, process)."""
    from brachistochrone.core.description import load
    from brachistochrone.symbolic.compile import system_cache_entry

    repo = clone(small_run, tmp_path_factory.mktemp("damaged"))
    for path, how in cells().items():
        damage(repo / path, how)
    cache = tmp_path_factory.mktemp("damaged_cache") / "cache"
    shutil.copytree(SHARED_CACHE, cache)
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("BRACHISTOCHRONE_CACHE", str(cache))
        for model, how in CACHE_DAMAGES.items():
            damage(workflow_entry(model, system_cache_entry, load), how)
    return repo, snakemake(repo, "--configfile", "test.yaml", cache=cache)


def test_the_matrix_covers_every_kind_with_every_damage():
    seen = {(kind, cells()[path]) for kind, paths in KINDS.items() for path in paths}
    assert seen == {(kind, d) for kind in KINDS for d in DAMAGES}
    assert len(cells()) == len(KINDS) * len(DAMAGES)


@pytest.mark.workflow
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


@pytest.mark.workflow
def test_an_untouched_run_reports_nothing(small_run):
    """The finished run: no artifact reported, no job planned (the base of test_staleness)."""
    proc = snakemake(small_run, "-n", "--configfile", "test.yaml")
    assert "Integrity check" not in proc.stderr
    assert "Nothing to be done" in proc.stdout + proc.stderr
    assert planned_jobs(proc.stdout + proc.stderr) == {}, proc.stdout[-2000:]


@pytest.mark.workflow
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


#: The run with other physics (config: other_physics.yaml) and its folders.
OTHER_RUN = ("results/runs/k0.2/", "paper_figures/runs/k0.2/")
#: What that run builds for real: its Table 1 (its derivations, its solve, its table). The
#: rest of the run is checked on its plan (``snakemake -n``), which names every output, log
#: and the manifest's inputs of every job: building them would redraw every figure of the
#: run, about 50 s of CPU on two cores, to write files whose paths the plan already states.
OTHER_TARGET = "paper_figures/runs/k0.2/table1.csv"


def planned_paths(output: str, field: str) -> list[str]:
    """The paths of every ``field:`` line (``output``, ``log``) of ``snakemake -n`` output."""
    found = []
    for line in output.splitlines():
        if line.strip().startswith(f"{field}:"):
            found += line.strip()[len(field) + 1 :].strip().split(", ")
    return found


@pytest.fixture(scope="module")
def apart(small_run, tmp_path_factory):
    """The small run's copy; the plan of a whole run with another mass rate, then its Table 1
    built: (repo, the paper's files before, the plan, the build)."""
    repo = clone(small_run, tmp_path_factory.mktemp("apart"))
    before = {top: tree_hashes(repo, top, f"{top}/runs/") for top in ("results", "paper_figures")}
    shutil.copy(TEST_CONFIGS / "other_physics.yaml", repo / "other.yaml")
    plan = snakemake(repo, "-n", "--configfile", "other.yaml")
    proc = snakemake(repo, OTHER_TARGET, "--configfile", "other.yaml")
    return repo, before, plan, proc


@pytest.mark.workflow
def test_other_physics_runs_apart(apart):
    repo, before, plan, proc = apart
    assert plan.returncode == 0, (plan.stdout + plan.stderr)[-3000:]
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    outputs = planned_paths(plan.stdout, "output")
    assert "results/runs/k0.2/MANIFEST.sha256" in outputs
    assert "paper_figures/runs/k0.2/fig6_centrodes.png" in outputs
    assert not [p for p in outputs if "table1_vs_paper" in p]  # no diff against the paper: other k
    for path in outputs + planned_paths(plan.stdout, "log"):
        assert path.startswith(OTHER_RUN), path
    listed = [p for p in planned_inputs(plan.stdout, "manifest") if not p.startswith("src/")]
    assert "results/runs/k0.2/cases/E0=90/solution.json" in listed
    assert all(p.startswith(OTHER_RUN) for p in listed), listed  # what its manifest lists
    assert (repo / OTHER_TARGET).is_file()
    made = {str(p.relative_to(repo)) for top in ("results", "paper_figures")
            for p in (repo / top).rglob("*") if p.is_file()}  # fmt: skip
    new = made - set(before["results"]) - set(before["paper_figures"])
    new = {p for p in new if "/logs/" not in p and "/.records/" not in p}
    assert "results/runs/k0.2/cases/E0=90/solution.json" in new
    assert all(p.startswith(OTHER_RUN) for p in new), sorted(new)


@pytest.mark.workflow
def test_other_physics_leaves_every_byte_of_the_papers_run(apart):
    repo, before, _, _ = apart
    for top in ("results", "paper_figures"):
        assert tree_hashes(repo, top, f"{top}/runs/") == before[top]


@pytest.mark.workflow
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


@pytest.mark.workflow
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


@pytest.mark.workflow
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


# -- the caches ----------------------------------------------------------------------------------


@pytest.mark.workflow
def test_a_damaged_derivation_cache_is_repaired_by_a_plain_rerun(small_run, repaired):
    """Garbage in one model's cached code, the other's truncated, in the matrix's rerun (whose
    derive jobs run): the rerun names both entries, derives them anew and ends in the clean
    run's manifest (issue 17; before, derive failed with a SyntaxError at every run)."""
    repo, proc = repaired
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    for model in CACHE_DAMAGES:
        entry = "system-consistent-" if model == "consistent" else f"{model}-"
        assert f"model {model}: cached derivation {entry}" in proc.stdout + proc.stderr
    assert "discarded, derived anew" in (repo / "results" / "logs" / "derive.log").read_text()
    clean = (small_run / "results" / "MANIFEST.sha256").read_bytes()
    assert (repo / "results" / "MANIFEST.sha256").read_bytes() == clean
