"""Section ``jobs``: the in-job work of every job of a default run from clean, per rule.

Every job log ends with ``done in X s`` (``brachistochrone.pipeline.jobs.run``): the time of
the task itself, from the job runner's start to its last write, lazy imports included, the
interpreter's start and the script's own imports not. Snakemake's record of each job
(``.snakemake/metadata``: its rule, log, outputs, start and end) gives the job's wall time and
its rule. Per rule: the number of jobs, the median, least and largest in-job time, their sum,
what the jobs cost besides the task (wall minus in-job), and issue 18's goal where it has one
(:data:`GOALS`, by the artifact the rule writes, so that a renamed rule keeps its goal).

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
#: Where a run's job logs are, relative to the repository (the paper's run: both trees).
LOG_GLOBS = ("results/logs/*.log", "results/variants/*/logs/*.log")
#: Issue 18's goals of in-job work, by the catalog entry a rule writes: seconds per job, per
#: model (one job per model tree) or per energy of the sweep. Every figure rule (an entry with
#: file extensions): :data:`FIGURE_GOAL`.
GOALS = {
    catalog.ROLLED_SUMMARY.name: (0.3, "job"),
    catalog.DERIVED_CODE.name: (3.0, "model"),
    catalog.CRITICAL.name: (1.0, "model"),
    catalog.SWEEP.name: (0.015, "energy"),
}
FIGURE_GOAL = (1.2, "job")


@dataclass(frozen=True)
class Job:
    """One job of a run: its rule, its log, its in-job and wall seconds, its outputs."""

    rule: str
    log: str
    work: float
    wall: float
    outputs: tuple


@dataclass(frozen=True)
class RunLogs:
    """The jobs of a run, the number of energies its sweep solved, and which run it was."""

    jobs: list
    sweep_energies: int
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
    """Every job of the run in ``repo`` with its in-job time, rule and wall time; ``source``
    says which run it is."""
    known = records(repo)
    jobs = []
    for pattern in LOG_GLOBS:
        for path in sorted(repo.glob(pattern)):
            log = str(path.relative_to(repo))
            if log not in known:
                raise RuntimeError(f"{log}: Snakemake has no record of its job")
            rule, wall, outputs = known[log]
            jobs.append(Job(rule, log, in_job_seconds(path), wall, tuple(sorted(outputs))))
    if not jobs:
        raise RuntimeError(f"no job logs in {repo} ({', '.join(LOG_GLOBS)})")
    sweep = repo / catalog.SWEEP.pattern.format(results="results")
    return RunLogs(jobs, len(catalog.SWEEP.read(sweep)["E0"]), source)


def goal(jobs) -> tuple | None:
    """Issue 18's goal of the rule of ``jobs``, by the artifacts it writes."""
    found = (catalog.entry_of(out) for job in jobs for out in job.outputs)
    entries = [entry for entry in found if entry is not None]
    for entry in entries:
        if entry.name in GOALS:
            return GOALS[entry.name]
    return FIGURE_GOAL if any(entry.exts for entry in entries) else None


def judged(jobs, energies: int) -> str:
    """What the goal of the rule of ``jobs`` asks and whether the run meets it."""
    aim = goal(jobs)
    if aim is None:
        return ""
    limit, per = aim
    if per == "energy":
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
            detail += judged(jobs, logs.sweep_energies)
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
