"""Running the workflow in a temporary copy of the repository (helpers of the workflow tests).

Every run happens in a copy, never in the repository, with ``PYTHONPATH`` pointing at the
copy's ``src`` so that the jobs import the copy's package (the editable install points at the
repository). The small configuration keeps each run to about a minute on two cores.
"""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
#: The slurm extra (SLURM executor plugins and pandas), which ``make test`` installs beside the
#: venv's site-packages, not in it (Makefile): on ``PYTHONPATH`` of the SLURM tests only, so
#: that the other snakemake runs of the tests do not import pandas at their start.
SLURM_EXTRA = Path(sys.prefix) / "slurm-extra"

#: The test configurations, as the Snakemake workflow catalog keeps them.
TEST_CONFIGS = ROOT / ".test" / "config"
#: Two cases of Table 1 (those of Figure 6, the default figures.centrode_energies) with short
#: trajectories: every rule runs, in about a minute.
SMALL_CONFIG = (TEST_CONFIGS / "small.yaml").read_text()

#: Fixed identity and dates: two copies of the same files get the same commit.
GIT_ENV = {
    "GIT_AUTHOR_NAME": "test",
    "GIT_AUTHOR_EMAIL": "test@example.invalid",
    "GIT_COMMITTER_NAME": "test",
    "GIT_COMMITTER_EMAIL": "test@example.invalid",
    "GIT_AUTHOR_DATE": "2000-01-01T00:00:00+0000",
    "GIT_COMMITTER_DATE": "2000-01-01T00:00:00+0000",
}


def copy_repo(dest: Path, git: bool = False) -> Path:
    """Copy the tracked and the untracked-but-not-ignored files of the repository to ``dest``.

    With ``git``, the copy becomes a git work tree of one commit of exactly those files, made
    with a fixed identity and date, so two copies have the same commit (as two clones would).
    """
    names = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard", "-z"],
        cwd=ROOT,
        capture_output=True,
        check=True,
    ).stdout.split(b"\0")
    for name in filter(None, (n.decode() for n in names)):
        if (ROOT / name).is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, dest / name)
    if git:
        env = {**os.environ, **GIT_ENV}
        for args in (
            ["init", "-q"],
            ["add", "-A"],
            ["-c", "commit.gpgsign=false", "commit", "-q", "--no-verify", "-m", "copy"],
        ):
            subprocess.run(["git", *args], cwd=dest, env=env, check=True, capture_output=True)
    return dest


def clone(snapshot: Path, dest: Path) -> Path:
    """A copy of a snapshot made by :func:`copy_repo` (same files, same commit)."""
    shutil.copytree(snapshot, dest, symlinks=True, dirs_exist_ok=True)
    return dest


#: The cache of derivations and compiled integrators that the test runs share (keyed by their
#: sources, see brachistochrone.symbolic.compile and numeric.native): each run then derives and
#: compiles only what no earlier run did (in a fresh session, as on CI, the first run derives
#: and compiles). A test that must start from an empty cache (a machine without a compiler,
#: test_backend) passes its own folder.
SHARED_CACHE = Path(tempfile.gettempdir()) / f"brachistochrone-tests-{os.getuid()}"


def shared_temp(tmp_path_factory) -> Path:
    """The temporary folder that every pytest-xdist worker of this run sees (the basetemp of
    the whole run, above each worker's), for what is made once for all of them."""
    root = tmp_path_factory.getbasetemp()
    return root.parent if "PYTEST_XDIST_WORKER" in os.environ else root


def made_once(folder: Path, build) -> Path:
    """``folder``, made by ``build(folder)`` once for every pytest-xdist worker of the run.

    The first worker that asks makes it under a file lock (pytest-xdist's way of sharing a
    session fixture between workers); the others wait for the lock and find it done. A build
    that failed leaves no mark, so the next one tries again from an empty folder.
    """
    import fcntl

    done = folder.with_name(folder.name + ".done")
    with folder.with_name(folder.name + ".lock").open("w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not done.exists():
            shutil.rmtree(folder, ignore_errors=True)
            build(folder)
            done.touch()
    return folder


def runtime_python(dest: Path) -> Path:
    """A Python with only what ``requirements/runtime.txt`` pins importable: what
    ``make replicate`` installs, without the development tools of this venv.

    A venv without pip (milliseconds), whose site-packages lists a folder of links to the
    runtime distributions' files in this venv (read off their installed RECORDs): the pinned
    versions themselves, and no package that only ``requirements/dev.txt`` adds.
    """
    import importlib.metadata
    import venv

    venv.create(dest, with_pip=False)
    (site,) = dest.glob("lib/python*/site-packages")
    view = dest / "runtime-view"
    view.mkdir()
    lines = (ROOT / "requirements" / "runtime.txt").read_text().splitlines()
    names = [line.split("==")[0] for line in lines if "==" in line and not line.startswith("#")]
    for name in names:
        dist = importlib.metadata.distribution(name)
        for top in {Path(f).parts[0] for f in dist.files or ()} - {"..", "__pycache__"}:
            source = Path(dist.locate_file(top))
            if source.exists() and not (view / top).exists():
                (view / top).symlink_to(source)
    (site / "runtime-view.pth").write_text(f"{view}\n")
    return dest / "bin" / "python"


def seed_derivations(cache: Path) -> Path:
    """``cache`` with the derivations this session already made (the generated code, never a
    compiled integrator), for a test of a machine without a compiler: such a machine derives
    as any other (test_derivation checks that a cached derivation is the derived one), and
    what the test is about, that no integrator is built and the scipy backend solves, does not
    depend on sympy running again."""
    from brachistochrone.numeric.native import cache_dir

    for source in (cache_dir() / "models", SHARED_CACHE / "models"):
        if source.is_dir():
            shutil.copytree(source, cache / "models", dirs_exist_ok=True)
    return cache


def env_for(repo: Path, cache: Path | None = None) -> dict:
    env = {**os.environ, "PYTHONPATH": str(repo / "src")}
    env.setdefault("BRACHISTOCHRONE_CACHE", str(cache or SHARED_CACHE))
    if cache is not None:
        env["BRACHISTOCHRONE_CACHE"] = str(cache)
    return env


def _default_sigint() -> None:
    """Undo an inherited ``SIGINT`` ignore (background shells), so Ctrl-C can be emulated."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def snakemake(
    repo: Path, *args: str, timeout: float = 900, cache: Path | None = None
) -> subprocess.CompletedProcess:
    """``snakemake -j2 <args>`` in ``repo``; stdout and stderr captured as text."""
    return subprocess.run(
        [str(SNAKEMAKE), "-j2", *args],
        cwd=repo,
        env=env_for(repo, cache),
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def start(
    repo: Path, *args: str, log: Path, cache: Path | None = None, jobs: int = 2
) -> subprocess.Popen:
    """Start ``snakemake -j<jobs> <args>`` in its own process group, output to ``log``."""
    with open(log, "w") as out:
        return subprocess.Popen(
            [str(SNAKEMAKE), f"-j{jobs}", *args],
            cwd=repo,
            env=env_for(repo, cache),
            stdout=out,
            stderr=subprocess.STDOUT,
            start_new_session=True,
            preexec_fn=_default_sigint,
        )


def write_config(repo: Path, text: str, name: str = "test.yaml") -> str:
    (repo / name).write_text(text)
    return name


def cli(*args: str, **env: str) -> subprocess.CompletedProcess:
    """``python -m brachistochrone ARGS`` on this checkout's sources, ``env`` added."""
    return subprocess.run(
        [sys.executable, "-m", "brachistochrone", *args],
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT / "src"), **env},
        capture_output=True,
        text=True,
        timeout=300,
    )


def planned_jobs(output: str) -> dict[str, list[str]]:
    """Rule name -> the ``reason:`` lines of its jobs, from ``snakemake -n`` output."""
    jobs: dict[str, list[str]] = {}
    rule = None
    for line in output.splitlines():
        match = re.match(r"^(?:local)?rule (\w+):$", line)
        if match:
            rule = match.group(1)
            jobs.setdefault(rule, [])
        elif rule and line.strip().startswith("reason:"):
            jobs[rule].append(line.strip()[len("reason:") :].strip())
    jobs.pop("all", None)
    return jobs


def manifest_paths(repo: Path, results: str = "results") -> list[str]:
    text = (repo / results / "MANIFEST.sha256").read_text()
    return [line.split("  ", 1)[1] for line in text.splitlines()]


#: Longest wait for a run to reach the point where it is interrupted [s]; a loaded CI machine
#: takes ~20 s to the first solved case (more when it derives and compiles afresh).
REACH_TIMEOUT = 600


def files_under(repo: Path) -> set[str]:
    """The artifacts of a run so far (logs left out), as paths relative to ``repo``."""
    return {
        str(p.relative_to(repo))
        for top in ("results", "paper_figures")
        if (repo / top).exists()
        for p in (repo / top).rglob("*")
        if p.is_file() and "logs" not in p.parts
    }


#: Longest wait for an interrupted run to stop [s]: it finishes the jobs that are running
#: (each a second or two) and exits.
STOP_TIMEOUT = 120


def _waiting(log: Path) -> int | None:
    """Where the scheduler's log says it waits on a running job: the offset of an ``Execute``
    line after its last ``Select jobs to execute...``, if no job has ended since (no job's
    closing ``done in`` line, :func:`brachistochrone.pipeline.jobs.run`, nor Snakemake's
    ``Finished``); None otherwise.

    Snakemake 9's SIGTERM handler (``JobScheduler.exit_gracefully``) runs on the main thread
    and takes two non-reentrant locks: the scheduler's, which the main thread holds while it
    selects jobs and books the ones that ended, and that of the semaphore it releases, which
    the main thread holds as it wakes to a job's end. A SIGTERM landing then deadlocks the run.
    In a run of one job at a time the main thread, once it has handed out the job, waits on it
    holding neither until the job's process exits, which takes tens of milliseconds after its
    ``done in`` line."""
    text = log.read_text(errors="replace") if log.exists() else ""
    at = text.rfind("Execute ", max(text.rfind("Select jobs to execute..."), 0))
    rest = text[at:]
    return at if at >= 0 and "] done in " not in rest and "Finished job" not in rest else None


#: Poll interval of :func:`interrupt` [s]; it sends once :func:`_waiting` found the same job
#: at two polls in a row, by when the main thread has long gone from handing out the job to
#: waiting on it (a job's process lives ≥ 0.3 s).
POLL = 0.05


def interrupt(
    repo: Path, args, log: Path, ready, send, cache: Path | None = None, jobs: int = 2
) -> int:
    """Start ``snakemake -j<jobs> <args>``, wait for ``ready(repo)`` and then for the
    scheduler to wait on a running job (:func:`_waiting`, the same job at two polls in a row),
    then ``send(process)``. A SIGTERM is safe only with ``jobs=1`` (see :func:`_waiting`); a
    SIGINT (Ctrl-C) raises in the main thread instead and takes no lock.

    Returns the run's exit code."""
    proc = start(repo, *args, log=log, cache=cache, jobs=jobs)
    deadline = time.monotonic() + REACH_TIMEOUT
    seen = None
    while True:
        assert proc.poll() is None, f"run ended before the interrupt:\n{log.read_text()[-3000:]}"
        assert time.monotonic() < deadline, "run did not reach the interrupt point"
        time.sleep(POLL)
        last, seen = seen, _waiting(log) if ready(repo) else None
        if seen is not None and seen == last:
            break
    send(proc)
    try:
        return proc.wait(timeout=STOP_TIMEOUT)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        raise AssertionError(
            f"the interrupted run did not stop within {STOP_TIMEOUT} s (Snakemake's signal "
            f"handler waits on a lock the main thread holds?):\n{log.read_text()[-3000:]}"
        ) from None
