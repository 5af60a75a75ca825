"""The parameter study through the SLURM workflow profile: a dry run always, a real run on SLURM.

The real run needs a SLURM cluster that accepts jobs from this machine; ``.ci/slurm.sh``
starts a single-node one (controller and daemon on localhost). Without one it is skipped. It
spends most of its minute waiting on the plugin's polling of the cluster (the interval grows by
10 s while no job finishes), not on the CPU: it is started in the background at the start of
the session (``tests/conftest.py``, :func:`start_study`), and its test waits for it.
"""

from __future__ import annotations

import csv
import fcntl
import importlib.util
import os
import re
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml
from sandbox import ROOT, SLURM_EXTRA, SNAKEMAKE, copy_repo, shared_temp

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


# -- the real study, in the background from the start of the session ------------------------

#: Longest wait for the study [s]: a loaded machine takes about two minutes.
STUDY_TIMEOUT = 900


def study_folder(tmp_path_factory) -> Path:
    """Where the study runs: in the folder the pytest-xdist workers share (the test that
    waits for it may run on another worker than the one that started it)."""
    return shared_temp(tmp_path_factory) / "slurm_study"


def start_study(folder: Path) -> bool:
    """Start the small study on SLURM in ``folder`` in the background, unless it was started
    there (under a file lock: one start for all workers) or cannot run here; whether it runs.

    A copy of the repository in ``folder/repo``; snakemake in its own session, its output in
    ``folder/stdout`` and ``folder/stderr``, its exit status in ``folder/rc`` once it ends.
    """
    folder.parent.mkdir(parents=True, exist_ok=True)
    with (folder.parent / "slurm_study.lock").open("w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if folder.exists():
            return True
        if plugin_missing() or slurm_missing():
            return False
        repo = copy_repo(folder / "repo")
        config = repo / "config" / "small_study.yaml"
        config.write_text(yaml.safe_dump(SMALL_STUDY))
        args = ["study", "--configfile", str(config), "--workflow-profile", PROFILE]
        out, err, rc = (shlex.quote(str(folder / name)) for name in ("stdout", "stderr", "rc"))
        command = (
            f"{shlex.join([str(SNAKEMAKE), *args, *TEST_CLUSTER])} > {out} 2> {err}; "
            f"echo $? > {rc}.part && mv {rc}.part {rc}"
        )
        subprocess.Popen(["sh", "-c", command], cwd=repo, env=env_of(repo), start_new_session=True)
    return True


def finished_study(folder: Path, timeout: float = STUDY_TIMEOUT) -> tuple[Path, int, str, str]:
    """The study of ``folder`` once it has ended (started now if it was not): (repo, exit
    status, stdout, stderr)."""
    assert start_study(folder), "the study cannot run here"
    deadline = time.monotonic() + timeout
    while not (folder / "rc").exists():
        assert time.monotonic() < deadline, f"the SLURM study did not end within {timeout} s"
        time.sleep(0.5)
    read = (folder / name for name in ("rc", "stdout", "stderr"))
    rc, stdout, stderr = (path.read_text() for path in read)
    return folder / "repo", int(rc), stdout, stderr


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
def test_small_study_runs_on_slurm(tmp_path_factory):
    repo, rc, stdout, stderr = finished_study(study_folder(tmp_path_factory))
    assert rc == 0, stdout[-3000:] + stderr[-3000:]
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
