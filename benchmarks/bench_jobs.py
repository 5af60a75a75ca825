"""Section ``jobs``: the in-job work of every job of a default run from clean, per rule.

Every job log ends with ``done in X s`` (``brachistochrone.pipeline.jobs.run``): the time of
the task itself, from the job runner's start to its last write, lazy imports included, the
interpreter's start and the script's own imports not. Snakemake's records of a run from clean
(``.snakemake/metadata``: each job's rule, log, outputs, start and end) name every job, its
log and its rule, and give its wall time. Per rule: the number of jobs, the median, least and
largest in-job time, their sum, what the jobs cost besides the task (wall minus in-job), and
issue 18's goal where it has one (:data:`GOALS`, by the artifact the rule writes, so that a
renamed rule keeps its goal).

The default run is the last run from clean of section ``targets`` when it ran before in the
same driver run (``context.shared["jobs"]``), else one ``snakemake -j2`` in a fresh copy.
"""

from __future__ import annotations

import base64
import json
import re
import statistics
from dataclasses import dataclass

from common import SNAKEMAKE, copy_repo, measure, repo_env, row

from brachistochrone.core import catalog

SECTION = "jobs"
#: The last line of every job log (``brachistochrone.pipeline.jobs.run``).
DONE = re.compile(r"^done in (\d+(?:\.\d+)?) s$")
#: Issue 18's goals of in-job work, by the catalog entry a rule writes: seconds per job, per
#: model (one job per model tree) or per energy of the sweep. Every figure rule (an entry with
#: file extensions): :data:`FIGURE_GOAL`.
GOALS = {
    catalog.ROLLED_SUMMARY.name: (0.3, "job"),
    catalog.DERIVED_CODE.name: (3.0, "model"),
    catalog.CRITICAL_ENERGY.name: (1.0, "model"),
    catalog.SWEEP.name: (0.015, "energy"),
}
FIGURE_GOAL = (1.2, "job")


@dataclass(frozen=True)
class Job:
    """One job of a run: its rule, its log, its in-job and wall seconds, its outputs and, for
    a sweep job, the energies it solved (the rows of its table)."""

    rule: str
    log: str
    work: float
    wall: float
    outputs: tuple
    energies: int = 0


@dataclass(frozen=True)
class RunLogs:
    """The jobs of a run and which run it was."""

    jobs: list
    source: str


def records(repo) -> dict:
    """Snakemake's job records of ``repo`` by log path: ``(rule, wall seconds, outputs)``."""
    found = {}
    for path in (repo / ".snakemake" / "metadata").iterdir():
        data = json.loads(path.read_text())
        output = base64.b64decode(path.name).decode()
        for log in data.get("log") or ():
            outputs = found[log][2] if log in found else ()
            found[log] = (data["rule"], data["endtime"] - data["starttime"], (*outputs, output))
    return found


def in_job_seconds(path) -> float:
    """The ``done in X s`` of a job log (its last line)."""
    lines = path.read_text().splitlines()
    match = DONE.match(lines[-1]) if lines else None
    if match is None:
        raise RuntimeError(f"{path}: no 'done in X s' line at its end (did the job finish?)")
    return float(match[1])


def read_jobs(repo, source: str) -> RunLogs:
    """Every job Snakemake recorded in ``repo`` (a run from clean: that run's jobs) with its
    rule, in-job and wall time, outputs and energies; ``source`` says which run it is."""
    jobs = []
    for log, (rule, wall, outputs) in sorted(records(repo).items()):
        tables = [out for out in outputs if catalog.entry_of(out) is catalog.SWEEP]
        energies = sum(len(catalog.SWEEP.read(repo / t)["E0"]) for t in tables)
        work = in_job_seconds(repo / log)
        jobs.append(Job(rule, log, work, wall, tuple(sorted(outputs)), energies))
    if not jobs:
        raise RuntimeError(f"{repo}: Snakemake recorded no jobs")
    return RunLogs(jobs, source)


def goal(jobs) -> tuple | None:
    """Issue 18's goal of the rule of ``jobs``, by the artifacts it writes."""
    found = (catalog.entry_of(out) for job in jobs for out in job.outputs)
    entries = [entry for entry in found if entry is not None]
    for entry in entries:
        if entry.name in GOALS:
            return GOALS[entry.name]
    return FIGURE_GOAL if any(entry.exts for entry in entries) else None


def judged(jobs) -> str:
    """What the goal of the rule of ``jobs`` asks and whether the run meets it."""
    aim = goal(jobs)
    if aim is None:
        return ""
    limit, per = aim
    if per == "energy":
        energies = sum(j.energies for j in jobs)
        value = sum(j.work for j in jobs) / energies
        said = f"{1000 * value:.1f} ms per energy ({energies} energies)"
        wanted = f"{1000 * limit:.0f} ms per energy"
    else:
        value = max(j.work for j in jobs)
        said = f"at most {value:.2f} s per {per}"
        wanted = f"{limit} s per {per}"
    return f"; {said}, goal <= {wanted}: {'met' if value <= limit else 'missed'}"


def jobs_count(n: int) -> str:
    return f"{n} job" if n == 1 else f"{n} jobs"


def rows_of(logs: RunLogs) -> list[dict]:
    by_rule = {}
    for job in logs.jobs:
        by_rule.setdefault(job.rule, []).append(job)
    ranked = sorted(by_rule.items(), key=lambda kv: -sum(j.work for j in kv[1]))
    out = []
    for rule, jobs in [*ranked, ("every job", logs.jobs)]:
        work = [j.work for j in jobs]
        wall = sum(j.wall for j in jobs)
        besides = (wall - sum(work)) / len(jobs)
        detail = (
            f"in-job {sum(work):.2f} s in all; job wall {wall:.2f} s in all, "
            f"{besides:.2f} s per job besides the task"
        )
        if rule == "every job":
            detail += f"; {logs.source}"
        else:
            detail += judged(jobs)
        item = rule if rule == "every job" else f"rule {rule}"
        stats = (statistics.median(work), min(work), max(work))
        out.append(row(SECTION, item, jobs_count(len(jobs)), len(jobs), stats, detail=detail))
    return out


def run(context) -> list[dict]:
    logs = context.shared.get("jobs")
    if logs is None:
        repo = copy_repo(context.tmp / "jobs")
        measure([SNAKEMAKE, "-j2"], repo, repo_env(repo))
        logs = read_jobs(repo, "a default run from clean of its own")
    return rows_of(logs)
