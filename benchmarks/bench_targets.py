"""Section ``targets``: issue 18's targets of the workflow, each against its floor in one run.

Each target compares our command with a baseline workflow's, the commands alternating
(:func:`common.interleaved`) so that a change of the machine's load hits both; each is quoted
as a ratio (or a difference) of medians, with the load average before the runs:

* the full default run from clean, venv present (``snakemake -j2`` in a fresh copy, the C
  integrator compiled anew): its wall time against the trivial 40-rule ``echo`` workflow's,
  <= 6x; its CPU time against that of as many trivial ``script:`` jobs as the default run has,
  each importing numpy and writing its output (the least a Snakemake pipeline of Python scripts
  can cost), <= 2x;
* the no-op ``snakemake -j2 -n`` against the trivial workflow's, <= 1.4x;
* one forced solve job (``snakemake -j2 -f results/cases/E0=90/solution.json``) against one
  forced trivial job, <= +0.5 s.

The default run's job logs are read right after its last run from clean (section ``jobs``,
:func:`bench_jobs.read_jobs`) and left in ``context.shared["jobs"]``.
"""

from __future__ import annotations

import re
import subprocess

import bench_jobs
from common import (
    SNAKEMAKE,
    TRIVIAL_RULES,
    clean,
    copy_repo,
    interleaved,
    loads,
    plain_env,
    repo_env,
    row,
    spread,
    trivial_workflow,
    write_workflow,
)

from brachistochrone.core import catalog

SECTION = "targets"
#: Issue 18's targets: the wall time of the full run and of the no-op dry run against the
#: trivial workflow's (ratios), the full run's CPU time against the numpy jobs' (ratio), one
#: forced solve job against one forced trivial job (difference, s).
FULL_RATIO = 6.0
CPU_RATIO = 2.0
NOOP_RATIO = 1.4
FORCED_EXTRA_S = 0.5
#: The forced job: the solve of E0 = 90 J of the paper's run.
FORCED_TARGET = catalog.SOLUTION.pattern.format(tree="results", case="90")
#: The script of each job of the numpy baseline: a few lines, as a workflow script is.
NUMPY_SCRIPT = """\
import numpy as np

with open(snakemake.output[0], "w") as out:
    out.write(f"{np.arange(10).sum()}\\n")
"""
#: A line of the job stats of ``snakemake -n``: the rule and its count of jobs.
JOB_STATS_LINE = re.compile(r"^(\w+)\s+(\d+)$")


def numpy_workflow(folder, count: int):
    """A workflow of ``count`` rules, each a ``script:`` job that imports numpy."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "job.py").write_text(NUMPY_SCRIPT)
    rule = 'rule r{i}:\n    output:\n        "out/{i}.txt",\n    script:\n        "job.py"'
    rules = [rule.format(i=i) for i in range(count)]
    return write_workflow(folder, rules, [f"out/{i}.txt" for i in range(count)])


def default_jobs(repo, env) -> int:
    """The jobs of the default run from clean (rule ``all`` aside), from its dry run's stats."""
    proc = subprocess.run(
        [str(SNAKEMAKE), "-j2", "-n", "--quiet", "rules"],
        cwd=repo,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    text = proc.stdout + proc.stderr
    stats = text[text.index("Job stats:") :].splitlines()[3:]
    counts = {}
    for line in stats:
        match = JOB_STATS_LINE.match(line.strip())
        if not match:
            break
        counts[match[1]] = int(match[2])
    if "total" not in counts:
        raise RuntimeError(f"no job stats in the dry run of the default target:\n{text[-2000:]}")
    return sum(n for rule, n in counts.items() if rule not in ("all", "total"))


def verdict(value: float, goal: float, how: str) -> str:
    met = "met" if value <= goal else "missed"
    return f"target <= {goal}x: {met}" if how == "ratio" else f"target <= +{goal} s: {met}"


def run(context) -> list[dict]:
    repo = copy_repo(context.tmp / "targets")
    ours = repo_env(repo)  # no cache of its own: compiled into .snakemake, which clean empties
    jobs = default_jobs(repo, ours)
    trivial = trivial_workflow(context.tmp / "trivial")
    numpy = numpy_workflow(context.tmp / "numpy", jobs)
    base = plain_env()
    folders = {"ours": repo, "trivial": trivial, "numpy": numpy}
    sm = str(SNAKEMAKE)

    full = interleaved(
        {
            "ours": (repo, [sm, "-j2"], ours),
            "trivial": (trivial, [sm, "-j2"], base),
            "numpy": (numpy, [sm, "-j2"], base),
        },
        context.slow_runs,
        prepare=lambda name: clean(folders[name]),
    )
    last = "the last default run from clean of section targets"
    context.shared["jobs"] = bench_jobs.read_jobs(repo, last)
    noop = interleaved(
        {"ours": (repo, [sm, "-j2", "-n"], ours), "trivial": (trivial, [sm, "-j2", "-n"], base)},
        context.slow_runs,
    )
    forced = interleaved(
        {
            "ours": (repo, [sm, "-j2", "-f", FORCED_TARGET], ours),
            "trivial": (trivial, [sm, "-j2", "-f", "out/1.txt"], base),
        },
        context.slow_runs,
    )
    trivial_name = f"the trivial {TRIVIAL_RULES}-rule workflow"
    rows = []
    for item, samples, floor, measure, goal, how, name in (
        ("full default run from clean, venv present", full, "trivial", "wall", FULL_RATIO,
         "ratio", trivial_name),
        ("full default run from clean, CPU time (user + system)", full, "numpy", "cpu",
         CPU_RATIO, "ratio", f"{jobs} trivial numpy script: jobs"),
        ("no-op snakemake -j2 -n", noop, "trivial", "wall", NOOP_RATIO, "ratio", trivial_name),
        ("one forced solve job (snakemake -j2 -f solution.json)", forced, "trivial", "wall",
         FORCED_EXTRA_S, "difference", "a trivial forced job"),
    ):  # fmt: skip
        stats = spread(getattr(s, measure) for s in samples["ours"])
        baseline = spread(getattr(s, measure) for s in samples[floor])[0]
        unit = "CPU-s" if measure == "cpu" else "s"
        if how == "ratio":
            value = stats[0] / baseline
            said = f"{value:.2f}x {name} ({baseline:.2f} {unit})"
        else:
            value = stats[0] - baseline
            said = f"{value:+.2f} s against {name} ({baseline:.2f} s)"
        everything = [s for runs in samples.values() for s in runs]
        detail = f"{said}; {verdict(value, goal, how)}; {loads(everything)}"
        rows.append(
            row(SECTION, item, "", len(samples["ours"]), stats, ratio_to_shooting=value,
                detail=detail)
        )  # fmt: skip
    return rows
