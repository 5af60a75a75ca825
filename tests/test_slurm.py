"""The parameter study through the SLURM workflow profile: a dry run always, a real run on SLURM.

The real run needs a SLURM cluster that accepts jobs from this machine; ``.ci/slurm.sh``
starts a single-node one (controller and daemon on localhost). Without one it is skipped. It
spends most of its minute waiting on the plugin's polling of the cluster (the interval grows by
10 s while no job finishes), not on the CPU, so the other pytest-xdist worker keeps running
tests meanwhile.
"""

from __future__ import annotations

import csv
import importlib.util
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from sandbox import ROOT, SLURM_EXTRA, SNAKEMAKE, copy_repo

from brachistochrone import Params, solve

pytestmark = pytest.mark.workflow

PROFILE = "workflow/profiles/slurm"
#: 2 energies x 2 mass rates: four independent SLURM jobs (and the summary job).
SMALL_STUDY = {"study": {"energies": [60, 150], "k": [0.2, 0.4]}}
#: Options for the test cluster of .ci/slurm.sh, which keeps no accounts and no job database
#: (so squeue, not sacct, reports job states); a real cluster needs none of them.
TEST_CLUSTER = (
    "--slurm-no-account",
    "--slurm-status-command",
    "squeue",
    "--slurm-init-seconds-before-status-checks",
    "1",
    "--slurm-keep-successful-logs",
)


def plugin_missing() -> str:
    """Why the SLURM executor plugin cannot be loaded, or ``""`` if it can."""
    if (SLURM_EXTRA / "snakemake_executor_plugin_slurm").is_dir():
        return ""
    if importlib.util.find_spec("snakemake_executor_plugin_slurm") is not None:
        return ""  # installed in the venv (make venv-slurm)
    return f"no SLURM executor plugin: make test installs the slurm extra into {SLURM_EXTRA}"


needs_plugin = pytest.mark.skipif(bool(plugin_missing()), reason=plugin_missing() or "plugin")


def slurm_missing() -> str:
    """Why no SLURM run is possible here, or ``""`` if a node is ready."""
    if shutil.which("sbatch") is None or shutil.which("sinfo") is None:
        return "no SLURM (sbatch, sinfo not on PATH); bash .ci/slurm.sh starts a one-node cluster"
    try:
        proc = subprocess.run(
            ["sinfo", "-h", "-o", "%T"], capture_output=True, text=True, timeout=20
        )
    except subprocess.TimeoutExpired:
        return "sinfo did not answer within 20 s: no SLURM controller reachable"
    states = proc.stdout.split()
    if proc.returncode != 0 or not any(s.startswith(("idle", "mixed")) for s in states):
        return f"no idle SLURM node (sinfo: {proc.stdout.strip() or proc.stderr.strip()})"
    return ""


def env_of(repo: Path) -> dict:
    return {
        **os.environ,
        "PYTHONPATH": os.pathsep.join((str(repo / "src"), str(SLURM_EXTRA))),
        # Jobs inherit this environment (sbatch --export=ALL): the venv's snakemake and python.
        "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}",
    }


def run(repo: Path, *args: str, timeout: float = 900) -> subprocess.CompletedProcess:
    return subprocess.run(
        [str(SNAKEMAKE), *args],
        cwd=repo,
        env=env_of(repo),
        capture_output=True,
        text=True,
        timeout=timeout,
    )


# -- the real study ------------------------------------------------------------------------

#: Longest wait for the study [s]: a loaded machine takes about two minutes.
STUDY_TIMEOUT = 900


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    """The small study and the small map run on SLURM in a copy of the repository, in one
    snakemake run (its wait on the cluster's polling, not its CPU, is most of its time):
    (repo, the process)."""
    repo = copy_repo(tmp_path_factory.mktemp("slurm_study"))
    config = repo / "config" / "config.yaml"
    text = yaml.safe_load(config.read_text())
    text.update(SMALL_STUDY, maps=SMALL_MAPS)
    config.write_text(yaml.safe_dump(text, sort_keys=False))
    args = ["study", "maps", "--workflow-profile", PROFILE, *TEST_CLUSTER]
    return repo, run(repo, *args, timeout=STUDY_TIMEOUT)


@needs_plugin
def test_profile_dry_run_fans_out_the_study(tmp_path):
    """The cluster-sized study is one job per (k, E0) pair, through the SLURM executor."""
    repo = copy_repo(tmp_path / "repo")
    proc = run(
        repo, "study", "-n", "--configfile", "config/study.yaml", "--workflow-profile", PROFILE
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    study = yaml.safe_load((ROOT / "config" / "study.yaml").read_text())["study"]
    jobs = len(study["energies"]) * len(study["k"])
    assert jobs >= 50  # "many independent jobs"
    assert re.search(rf"^study_solve\s+{jobs}$", proc.stdout, flags=re.MULTILINE), proc.stdout
    assert re.search(r"^study_summary\s+1$", proc.stdout, flags=re.MULTILINE)
    assert "rule all" not in proc.stdout  # the default target is untouched


def test_default_target_excludes_the_study(tmp_path):
    repo = copy_repo(tmp_path / "repo")
    proc = run(repo, "-n")
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "study_solve" not in proc.stdout


@needs_plugin
@pytest.mark.skipif(bool(slurm_missing()), reason=slurm_missing() or "SLURM available")
def test_small_study_runs_on_slurm(study):
    repo, proc = study
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    # Every solve went through sbatch: the plugin keeps one SLURM log per job.
    logs = list((repo / ".snakemake" / "slurm_logs" / "rule_study_solve").rglob("*.log"))
    assert len(logs) == 4, logs
    with (repo / "results" / "study" / "summary.csv").open() as f:
        rows = list(csv.DictReader(f))
    got = {(float(r["k"]), float(r["E0"])): float(r["tf"]) for r in rows}
    assert sorted(got) == [(0.2, 60.0), (0.2, 150.0), (0.4, 60.0), (0.4, 150.0)]
    # Each job solved with its own k: the same t_f as an in-process solve at that k.
    assert got[(0.2, 60.0)] == pytest.approx(solve(60.0, Params(k=0.2), n_points=3).tf, abs=1e-9)
    # More thrust (a larger mass rate k) and more energy both shorten the motion.
    assert got[(0.4, 60.0)] < got[(0.2, 60.0)] and got[(0.4, 150.0)] < got[(0.2, 150.0)]
    assert got[(0.2, 150.0)] < got[(0.2, 60.0)]


# -- the maps ------------------------------------------------------------------------------

#: The reduced map of the SLURM test: 2 x 2 points of k x R in chunks of 2, one model, no
#: curve: two map_chunk jobs on the cluster, then the table and the figure where Snakemake
#: runs (local rules).
SMALL_MAPS = {
    "chunk_points": 2,
    "grids": {
        "critical_energy": {
            "quantity": "E0c",
            "models": ["as_printed"],
            "energies": [],
            "axes": {
                "k": {"low": 0.3, "high": 0.4, "points": 2},
                "R": {"low": 0.5, "high": 0.6, "points": 2},
            },
        }
    },
    "curves": {},
}


@needs_plugin
def test_profile_dry_run_fans_out_the_large_map(tmp_path):
    """config/maps.yaml: at least 10^4 points, in chunks, one SLURM job each."""
    repo = copy_repo(tmp_path / "repo")
    proc = run(
        repo, "maps", "-n", "--configfile", "config/maps.yaml", "--workflow-profile", PROFILE
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    fine = yaml.safe_load((ROOT / "config" / "maps.yaml").read_text())["maps"]
    spec = fine["grids"]["critical_energy_fine"]
    points = 1
    for axis in spec["axes"].values():
        points *= axis["points"]
    assert points >= 10**4
    chunks = len(spec["models"]) * -(-points // fine["chunk_points"])
    default = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["maps"]
    chunks += sum(
        len(g["models"]) * -(-_points(g) // fine["chunk_points"]) for g in default["grids"].values()
    )
    assert re.search(rf"^map_chunk\s+{chunks}$", proc.stdout, flags=re.MULTILINE), proc.stdout


def _points(grid: dict) -> int:
    points = 1
    for axis in grid["axes"].values():
        points *= axis["points"]
    return points


@needs_plugin
@pytest.mark.skipif(bool(slurm_missing()), reason=slurm_missing() or "SLURM available")
def test_small_map_runs_on_slurm(study):
    repo, proc = study
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    logs = list((repo / ".snakemake" / "slurm_logs" / "rule_map_chunk").rglob("*.log"))
    assert len(logs) == 2, logs
    # The jobs that only gather ran where Snakemake runs (local rules), not through sbatch.
    for rule in ("study_summary", "map_table", "map_figure"):
        assert not (repo / ".snakemake" / "slurm_logs" / f"rule_{rule}").exists(), rule
    assert (repo / "paper_figures" / "maps" / "critical_energy.png").is_file()
    with (repo / "results" / "maps" / "critical_energy.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert [(r["k"], r["R"]) for r in rows] == [("0.3", "0.5"), ("0.4", "0.5"), ("0.3", "0.6"),
                                                ("0.4", "0.6")]  # fmt: skip
    assert all(r["success"] == "True" for r in rows)
    # The cluster's E0c at the paper's point: the in-process search's (see test_maps_workflow).
    from brachistochrone.solving.critical.energy import locate_critical_energy
    from brachistochrone.symbolic.compile import compile_model

    found = locate_critical_energy(Params(), compile_model("as_printed"), 100.0, 1.05)
    assert abs(float(rows[1]["E0c"]) - found.E0c) <= 1e-8
