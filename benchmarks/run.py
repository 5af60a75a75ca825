"""Benchmarks of the replication, one module per section, rows into results/benchmarks.csv.

Run from the repository root (minutes; ``tests`` alone takes ~20)::

    .venv/bin/python benchmarks/run.py                    # every section but tests
    .venv/bin/python benchmarks/run.py --sections targets,jobs --slow-runs 5
    .venv/bin/python benchmarks/run.py --sections tests   # make test, make test-fast

A section run alone replaces only its own rows of ``results/benchmarks.csv`` (the catalog's
``BENCHMARKS``), written after each section, with one row more per section saying when, at
which load and on which commit it ran. Every time is a median over repetitions, measured on the
machine as it is. The tables of ``benchmarks/README.md`` are rendered from that file by the
README step (``make readme``), not here.

A section is a module of this folder (:data:`SECTIONS`) with ``SECTION`` (its name), a
docstring that says what it measures, and ``run(context) -> list[dict]``: its rows, made with
``common.row``; ``context`` is a :class:`common.Context` (repetitions, a scratch folder, the
compiled printed model, what earlier sections left in ``shared``). The sections run in the
order of :data:`SECTIONS`:

solve
    ``bench_solve``: the shooting, cold and warm, native and scipy; the critical energy.
derive
    ``bench_derive``: deriving each system of ``config/systems/`` from its description.
direct
    ``solve_vs_collocation``: :func:`brachistochrone.solve` against a direct-collocation
    baseline (CasADi + IPOPT, Hermite-Simpson, N = 200) at the same energies.
multistart
    ``bench_multistart``: the direct method's multistart per start and per case, and the
    target ``direct`` from clean (minutes; not a default section).
pipeline
    ``bench_pipeline``: ``snakemake -j2`` from clean, the no-op rerun, the paper's artifacts.
targets
    ``bench_targets``: issue 18's targets against the trivial workflows, alternating.
jobs
    ``bench_jobs``: the in-job work of every job of a default run, per rule, against issue
    18's goals.
sweep
    ``bench_sweep``: 200 energies by continuation in one process.
figures
    ``bench_figures``: each figure rule's job time with 1, 10 and 100 cases.
realization
    ``bench_realization``: reconstruct and roll each case of both models.
maps
    ``bench_maps``: maps of E0c on growing grids and the curves in one process, the target
    ``maps`` from clean, the 10^4-point map through the SLURM profile where a cluster answers.
tests
    ``bench_tests``: ``make test`` and ``make test-fast`` (not a default section).
"""

from __future__ import annotations

import argparse
import datetime
import importlib
import importlib.util
import os
import subprocess
import tempfile
import time
from pathlib import Path

from common import OUT, ROOT, Context, load, merge, require_no_slurm_plugin, row

from brachistochrone.reporting.readme import RUN_ITEM

#: Every section and its module, in the order they run (and their rows are kept).
SECTIONS = {
    "solve": "bench_solve",
    "derive": "bench_derive",
    "direct": "solve_vs_collocation",
    "multistart": "bench_multistart",
    "pipeline": "bench_pipeline",
    "targets": "bench_targets",
    "jobs": "bench_jobs",
    "sweep": "bench_sweep",
    "figures": "bench_figures",
    "realization": "bench_realization",
    "maps": "bench_maps",
    "tests": "bench_tests",
}
#: Sections run only when asked for (``tests`` runs the test suite, ``multistart`` the target
#: ``direct``: minutes each).
ON_REQUEST = ("tests", "multistart")
FIGURE_CASES = (1, 10, 100)


def available(section: str) -> bool:
    return importlib.util.find_spec(SECTIONS[section]) is not None


def default_sections() -> list[str]:
    return [s for s in SECTIONS if s not in ON_REQUEST and available(s)]


def commit() -> str:
    """The repository's commit, and whether its work tree differs from it."""

    def git(*args):
        return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True).stdout

    head = git("rev-parse", "--short", "HEAD").strip() or "unknown"
    return f"{head} with changes" if git("status", "--porcelain").strip() else head


def run_section(section: str, context: Context) -> list[dict]:
    """The rows of ``section``, and one more that says when, at which load and on which
    commit it ran."""
    module = importlib.import_module(SECTIONS[section])
    tree = commit()  # before the section copies the tree
    started, before, start = datetime.datetime.now(datetime.UTC), load(), time.perf_counter()
    rows = module.run(context)
    seconds, ended = time.perf_counter() - start, datetime.datetime.now(datetime.UTC)
    detail = (
        f"{started:%Y-%m-%d %H:%M} to {ended:%H:%M} UTC; load average {before:.1f} before, "
        f"{load():.1f} after; {os.cpu_count()} cores; commit {tree}"
    )
    return [*rows, row(section, RUN_ITEM, "", 1, (seconds,) * 3, detail=detail)]


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sections", default=",".join(default_sections()))
    parser.add_argument("--runs", type=int, default=7, help="repetitions of fast timings")
    parser.add_argument("--slow-runs", type=int, default=3, help="repetitions of slow timings")
    parser.add_argument("--direct-runs", type=int, default=3, help="repetitions of the baseline")
    parser.add_argument("--test-runs", type=int, default=3, help="repetitions of make test")
    parser.add_argument(
        "--figure-cases", default=",".join(map(str, FIGURE_CASES)), help="case counts"
    )
    args = parser.parse_args(argv)
    sections = args.sections.split(",")
    unknown = [s for s in sections if s not in SECTIONS]
    if unknown:
        parser.error(f"--sections: {', '.join(unknown)} not among {', '.join(SECTIONS)}")
    missing = [s for s in sections if not available(s)]
    if missing:
        names = ", ".join(f"{s} (benchmarks/{SECTIONS[s]}.py)" for s in missing)
        parser.error(f"--sections: {names} not in this tree")
    require_no_slurm_plugin()
    rows, done = [], []
    with tempfile.TemporaryDirectory(prefix="benchmarks-") as tmp:
        context = Context(
            runs=args.runs,
            slow_runs=args.slow_runs,
            direct_runs=args.direct_runs,
            test_runs=args.test_runs,
            figure_cases=tuple(int(n) for n in args.figure_cases.split(",")),
            tmp=Path(tmp),
        )
        for section in (s for s in SECTIONS if s in sections):
            print(f"[benchmarks] {section} ...", flush=True)
            new = run_section(section, context)
            for r in new:
                print(f"  {r['item']} {r['case']}: {r['median_s']} s {r['detail']}", flush=True)
            rows += new
            done.append(section)
            merge(rows, done, list(SECTIONS))  # after each section: a later failure keeps these
    print(
        f"[benchmarks] wrote {OUT.relative_to(ROOT)}; "
        "`make readme` puts its tables in benchmarks/README.md"
    )


if __name__ == "__main__":
    main()
