"""Benchmarks of the replication: solver, direct baseline, pipeline, targets, sweep, figures.

Run from the repository root (a few minutes; the figure section solves 100 cases)::

    .venv/bin/python benchmarks/run.py                    # every section but tests
    .venv/bin/python benchmarks/run.py --sections solve,direct
    .venv/bin/python benchmarks/run.py --sections tests   # make test, make test-fast (~25 min)

Rows are written to ``results/benchmarks.csv`` (a section run alone replaces only its own rows).
Every time is a wall-clock median over ``runs`` repetitions, measured on the machine as it is.

Sections
--------
solve
    (a) Cold-start solve (:func:`brachistochrone.solve`: cold start, Newton, 2001-point dense
    trajectory, as the ``solve`` rule does it) of every default case with the native backend
    and with the scipy reference backend; warm start (``solving.continuation.continue_to`` from
    the previous case's solution, plus the trajectory); the critical-energy search.
direct
    (b) The direct-collocation baseline (``brachistochrone.audit.direct_method.solve_direct``, Radau
    collocation + IPOPT with mesh refinement until t_f moves by <= 1e-7 s) on the same cases in
    the same run: its total time and that of its final mesh alone, their ratio to the cold-start
    shooting solve, and its t_f difference from the shooting t_f.
pipeline
    (c) ``snakemake -j2`` from clean in a temporary copy of the repository (fresh compile cache),
    then a no-op rerun; and from clean for the paper's artifacts alone (Table 1, Figures 2-6),
    without the audit that the default target adds. Wall and CPU time.
targets
    (c') The targets of issue 9, each measured against a trivial workflow of 40 rules (one
    trivial job each) in the same run, the two commands alternating so that a change of load
    hits both: the no-op ``snakemake -j2 -n`` (ratio), the full default run from clean with the
    venv present (ratio), and one forced solve job ``snakemake -j2 -f <solution.json>`` (the
    difference to one forced trivial job). hyperfine would time each command's runs one after
    the other; alternating them is what a shared, noisy machine needs.
sweep
    (d) 200 energies in [1, 203.3] J in one process: one cold start, then continuation from
    each solution to the next, with the dense trajectory of each; and the same grid through
    ``brachistochrone.solving.sweep.sweep_energies`` (adds min F_N and the largest friction
    coefficient).
figures
    (e) Each figure rule's job time (snakemake's own start/end record) with 1, 10 and 100 cases.
realization
    (f) Reconstruct and roll each case of both models on its centrodes (the work of one
    ``realization`` job, without its start-up).
tests
    (g) The test tiers of issue 9 as a developer runs them in the repository (venv present):
    ``make test`` (lint and every test, as CI runs it; target <= 6 min) and ``make test-fast``
    (target <= 60 s), each alternating with the trivial 40-rule workflow's full run, so that
    the times can be read against the machine of the moment. Not among the default sections
    (``--sections tests``): each ``make test`` takes minutes.
"""

from __future__ import annotations

import argparse
import base64
import csv
import json
import math
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

from brachistochrone.api import solve
from brachistochrone.core.cases import CRITICAL, case_key
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.params import MODELS, Params
from brachistochrone.solving.continuation import anchor, continue_to
from brachistochrone.solving.critical import locate_critical_energy
from brachistochrone.solving.shooting import ShootingMap
from brachistochrone.symbolic.compile import compile_model

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from sandbox import copy_repo as _copy_repo  # noqa: E402  (the tests' clone helper, one copy)

OUT = ROOT / "results" / "benchmarks.csv"
COLUMNS = (
    "section",
    "item",
    "case",
    "runs",
    "median_s",
    "min_s",
    "max_s",
    "tf",
    "tf_minus_shooting",
    "ratio_to_shooting",
    "detail",
)
SECTIONS = ("solve", "direct", "pipeline", "targets", "sweep", "figures", "realization", "tests")
#: The sections run when ``--sections`` is not given (``tests`` runs the test suite: minutes).
DEFAULT_SECTIONS = tuple(s for s in SECTIONS if s != "tests")
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
FIGURE_CASES = (1, 10, 100)


def timed(fn, runs: int):
    """``(median, min, max, last result)`` of ``runs`` calls of ``fn``."""
    times, out = [], None
    for _ in range(runs):
        start = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), min(times), max(times), out


def row(section, item, case="", runs=1, stats=(math.nan,) * 3, **extra) -> dict:
    median, lo, hi = stats[:3]
    out = {"section": section, "item": item, "case": case, "runs": runs}
    out.update(median_s=f"{median:.6g}", min_s=f"{lo:.6g}", max_s=f"{hi:.6g}")
    for key in ("tf", "tf_minus_shooting", "ratio_to_shooting"):
        value = extra.get(key)
        out[key] = "" if value is None else f"{value:.12g}"
    out["detail"] = extra.get("detail", "")
    return out


def default_energies() -> list:
    return DEFAULTS["energies"]


def locate_critical(params, compiled):
    search = DEFAULTS["critical"]
    return locate_critical_energy(params, compiled, search["search_start"], search["growth"])


# -- (a) shooting ----------------------------------------------------------------------------


def bench_solve(state: dict, runs: int) -> list[dict]:
    params, compiled = state["params"], state["compiled"]
    assert compiled.native is not None  # build (or load) the library outside the timings
    rows = []
    stats = timed(lambda: locate_critical(params, compiled), max(1, runs // 3))
    state["E0c"] = stats[3].E0c
    rows.append(
        row(
            "solve",
            "critical energy search (Brent on min F_N, warm-started solves)",
            CRITICAL,
            max(1, runs // 3),
            stats,
            detail=f"E0c={stats[3].E0c!r} J, {stats[3].evaluations} solves",
        )
    )
    energies = [(case_key(e), state["E0c"] if e == CRITICAL else float(e)) for e in state["cases"]]
    cold = {}
    for key, E0 in energies:
        stats = timed(lambda E0=E0: solve(E0, params, compiled=compiled), runs)
        res = stats[3]
        if not res.success:
            raise RuntimeError(f"shooting failed at E0={key}: {res.message}")
        cold[key] = (stats[0], res)
        rows.append(
            row(
                "solve",
                "shooting cold start (native)",
                key,
                runs,
                stats,
                tf=res.tf,
                detail=f"{res.nfev} shots",
            )
        )
    state["cold"] = cold
    ref_runs = max(1, runs // 3)
    for key, E0 in energies:
        stats = timed(lambda E0=E0: solve(E0, params, compiled=compiled, backend="scipy"), ref_runs)
        res = stats[3]
        rows.append(
            row(
                "solve",
                "shooting cold start (scipy reference backend)",
                key,
                ref_runs,
                stats,
                tf=res.tf,
                tf_minus_shooting=res.tf - cold[key][1].tf,
                ratio_to_shooting=stats[0] / cold[key][0],
                detail=f"{res.nfev} shots",
            )
        )
    shooter = ShootingMap(params, compiled)
    for i, (key, E0) in enumerate(energies):
        j = i - 1 if i > 0 else 1
        start = cold[energies[j][0]][1]

        def warm(start=start, E0=E0):
            return shooter.trajectory(continue_to(shooter, start, E0), 2001)

        stats = timed(warm, runs)
        rows.append(
            row(
                "solve",
                "shooting warm start (continuation from the neighbouring case)",
                key,
                runs,
                stats,
                tf=stats[3].tf,
                tf_minus_shooting=stats[3].tf - cold[key][1].tf,
                detail=f"from E0={energies[j][0]}",
            )
        )
    return rows


# -- (b) direct collocation ------------------------------------------------------------------


def bench_direct(state: dict, runs: int) -> list[dict]:
    try:
        from brachistochrone.audit.direct_method import solve_direct
    except ImportError as exc:
        return [row("direct", "direct collocation", detail=f"not available: {exc}")]
    params, rows = state["params"], []
    for key, (t_shoot, res) in state["cold"].items():
        E0 = res.E0
        try:
            stats = timed(lambda E0=E0: solve_direct(E0, params), runs)
        except Exception as exc:  # report the baseline's failure, do not hide the others
            rows.append(row("direct", "direct collocation", key, detail=f"failed: {exc}"))
            continue
        run = stats[3]
        final = run.levels[-1]
        intervals = final.get("intervals", run.solution.n_intervals)
        detail = (
            f"{len(run.levels)} mesh levels, final {intervals} intervals, converged={run.converged}"
        )
        tf = run.solution.tf
        rows.append(
            row(
                "direct",
                "direct collocation with mesh refinement (CasADi + IPOPT)",
                key,
                runs,
                stats,
                tf=tf,
                tf_minus_shooting=tf - res.tf,
                ratio_to_shooting=stats[0] / t_shoot,
                detail=detail,
            )
        )
        seconds = run.solution.seconds
        if seconds:
            rows.append(
                row(
                    "direct",
                    "direct collocation, final mesh only (one NLP, warm-started)",
                    key,
                    1,
                    (seconds, seconds, seconds),
                    tf=tf,
                    tf_minus_shooting=tf - res.tf,
                    ratio_to_shooting=seconds / t_shoot,
                    detail=f"{intervals} intervals",
                )
            )
    return rows


# -- (c) pipeline ----------------------------------------------------------------------------


def copy_repo(target: Path) -> Path:
    """A fresh tree of the repository's files (tests/sandbox.py's helper)."""
    target.mkdir(parents=True, exist_ok=True)
    return _copy_repo(target)


def run_snakemake(repo: Path, cache: Path, *args) -> tuple[float, float]:
    """Wall-clock and CPU seconds (user + system, all processes) of one snakemake run.

    The CPU time does not depend on what else the machine runs: on 2 idle cores the wall time
    of a well-parallelised run approaches half of it.
    """
    env = dict(os.environ, PYTHONPATH=str(repo / "src"), BRACHISTOCHRONE_CACHE=str(cache))
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    proc = subprocess.run(
        [str(SNAKEMAKE), *args], cwd=repo, env=env, capture_output=True, text=True
    )
    elapsed = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise RuntimeError(f"snakemake {' '.join(args)} failed:\n{proc.stderr[-3000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return elapsed, cpu


def clean(repo: Path) -> None:
    for name in ("results", "paper_figures", ".snakemake"):
        shutil.rmtree(repo / name, ignore_errors=True)


def bench_pipeline(state: dict, runs: int) -> list[dict]:
    full, noop, paper = [], [], []
    # The paper's artifacts alone: Table 1 with its diff, Figures 2-6 (no audit, no manifest).
    paper_targets = ["table1", "compare_table1", *figure_rules()]
    with tempfile.TemporaryDirectory() as tmp:
        repo = copy_repo(Path(tmp) / "repo")
        for i in range(runs):
            clean(repo)
            cache = Path(tmp) / f"cache{i}"  # a fresh machine compiles the C code once
            full.append(run_snakemake(repo, cache, "-j2"))
            noop.append(run_snakemake(repo, cache, "-j2"))
            clean(repo)
            paper.append(run_snakemake(repo, Path(tmp) / f"paper{i}", *paper_targets, "-j2"))
    rows = []
    for item, samples in (
        ("snakemake -j2 from clean (full replication, default target)", full),
        ("snakemake -j2 no-op rerun", noop),
        ("snakemake -j2 from clean, paper artifacts only (Table 1, Figures 2-6)", paper),
    ):
        wall = [w for w, _ in samples]
        cpu = statistics.median(c for _, c in samples)
        stats = (statistics.median(wall), min(wall), max(wall))
        load = os.getloadavg()[0]
        detail = f"CPU {cpu:.1f} s (user + system, median); load average {load:.1f} after"
        rows.append(row("pipeline", item, "", runs, stats, detail=detail))
    return rows


# -- (c') targets of issue 9: ratios to a trivial workflow, measured interleaved ----------------

#: Rules (and jobs) of the trivial baseline workflow.
TRIVIAL_RULES = 40


def trivial_workflow(folder: Path) -> Path:
    """A Snakemake workflow of ``TRIVIAL_RULES`` rules, one trivial job each."""
    folder.mkdir(parents=True, exist_ok=True)
    rule = "\n".join(
        [
            "rule r{i}:",
            "    output:",
            '        "out/{i}.txt",',
            "    shell:",
            '        "echo {i} > {{output}}"',
        ]
    )
    rules = [rule.format(i=i) for i in range(TRIVIAL_RULES)]
    targets = ", ".join(f'"out/{i}.txt"' for i in range(TRIVIAL_RULES))
    (folder / "Snakefile").write_text(
        f"rule all:\n    input:\n        [{targets}],\n\n\n" + "\n\n".join(rules)
    )
    return folder


def interleaved(commands: dict, runs: int, prepare=None) -> dict:
    """Wall seconds of each command, run in turn (A, B, A, B, ...) so that a change of the
    machine's load hits both alike; ``prepare(name)`` runs untimed before each."""
    times = {name: [] for name in commands}
    for _ in range(runs):
        for name, (cwd, args, env) in commands.items():
            if prepare is not None:
                prepare(name)
            start = time.perf_counter()
            proc = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True)
            times[name].append(time.perf_counter() - start)
            if proc.returncode != 0:
                raise RuntimeError(f"{' '.join(args)} failed in {cwd}:\n{proc.stderr[-3000:]}")
    return times


def bench_targets(state: dict, runs: int) -> list[dict]:
    """No-op, full run from clean and one forced solve job, each against the trivial workflow."""
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        repo = copy_repo(tmp / "repo")
        trivial = trivial_workflow(tmp / "trivial")
        ours_env = dict(os.environ, PYTHONPATH=str(repo / "src"))
        base_env = dict(os.environ)
        sm = str(SNAKEMAKE)

        def wipe(name):
            folder = repo if name == "ours" else trivial
            for sub in ("results", "paper_figures", "out", ".snakemake"):
                shutil.rmtree(folder / sub, ignore_errors=True)

        full = interleaved(
            {"ours": (repo, [sm, "-j2"], ours_env), "trivial": (trivial, [sm, "-j2"], base_env)},
            runs,
            prepare=wipe,
        )
        noop = interleaved(
            {
                "ours": (repo, [sm, "-j2", "-n"], ours_env),
                "trivial": (trivial, [sm, "-j2", "-n"], base_env),
            },
            runs,
        )
        target = "results/cases/E0=90/solution.json"
        forced = interleaved(
            {
                "ours": (repo, [sm, "-j2", "-f", target], ours_env),
                "trivial": (trivial, [sm, "-j2", "-f", "out/1.txt"], base_env),
            },
            runs,
        )
    load = os.getloadavg()[0]
    for item, times, goal, how in (
        ("no-op snakemake -j2 -n", noop, 1.4, "ratio"),
        ("full default run from clean, venv present", full, 6.0, "ratio"),
        ("one forced solve job (snakemake -j2 -f solution.json)", forced, 0.5, "difference"),
    ):
        ours, base = statistics.median(times["ours"]), statistics.median(times["trivial"])
        stats = (ours, min(times["ours"]), max(times["ours"]))
        if how == "ratio":
            value, met = ours / base, ours / base <= goal
            detail = f"{value:.2f}x the trivial {TRIVIAL_RULES}-rule workflow ({base:.2f} s); "
            detail += f"target <= {goal}x: {'met' if met else 'missed'}"
        else:
            value, met = ours - base, ours - base <= goal
            detail = f"{value:+.2f} s against a trivial forced job ({base:.2f} s); "
            detail += f"target <= +{goal} s: {'met' if met else 'missed'}"
        rows.append(
            row(
                "targets",
                item,
                "",
                runs,
                stats,
                ratio_to_shooting=value,
                detail=f"{detail}; load average {load:.1f}",
            )  # fmt: skip
        )
    return rows


# -- (g) the test tiers ----------------------------------------------------------------------

#: make target -> its time limit [s] (issue 9).
TEST_TIERS = {"test": 360.0, "test-fast": 60.0}


def bench_tests(state: dict, runs: int) -> list[dict]:
    """``make test`` and ``make test-fast`` in the repository, each alternating with the
    trivial workflow's full run from clean."""
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        trivial = trivial_workflow(Path(tmp) / "trivial")

        def wipe(name):
            for sub in ("out", ".snakemake"):
                shutil.rmtree(trivial / sub, ignore_errors=True)

        for tier, limit in TEST_TIERS.items():
            times = interleaved(
                {
                    "ours": (ROOT, ["make", tier], dict(os.environ)),
                    "trivial": (trivial, [str(SNAKEMAKE), "-j2"], dict(os.environ)),
                },
                runs,
                prepare=wipe,
            )
            ours, base = statistics.median(times["ours"]), statistics.median(times["trivial"])
            within = sum(t <= limit for t in times["ours"])
            detail = (
                f"{ours / base:.0f}x the trivial {TRIVIAL_RULES}-rule workflow's full run "
                f"({base:.2f} s); target <= {limit:.0f} s: {'met' if ours <= limit else 'missed'}"
                f" (median), {within} of {runs} runs within; runs "
                + ", ".join(f"{t:.0f}" for t in times["ours"])
                + f" s; load average {os.getloadavg()[0]:.1f}"
            )
            stats = (ours, min(times["ours"]), max(times["ours"]))
            rows.append(row("tests", f"make {tier}", "", runs, stats, detail=detail))
    return rows


# -- (d) sweep -------------------------------------------------------------------------------


def bench_sweep(state: dict, runs: int) -> list[dict]:
    params, compiled = state["params"], state["compiled"]
    energies = np.linspace(1.0, 203.3, 200)

    def sweep():
        shooter = ShootingMap(params, compiled)
        first = continue_to(shooter, anchor(shooter, energies[0]), 1.0)
        current = shooter.trajectory(first, 2001)
        tfs = [current.tf]
        for E0 in energies[1:]:
            current = shooter.trajectory(continue_to(shooter, current, float(E0)), 2001)
            tfs.append(current.tf)
        return np.array(tfs), shooter.nfev

    stats = timed(sweep, runs)
    tfs, shots = stats[3]
    if not np.all(np.diff(tfs) < 0):
        raise RuntimeError("sweep: t_f is not decreasing in E0")
    rows = [
        row(
            "sweep",
            "200 energies in [1, 203.3] J, continuation + 2001-point trajectories, one process",
            "",
            runs,
            stats,
            detail=f"{shots} shots; t_f from {tfs[0]:.6f} to {tfs[-1]:.6f} s",
        )
    ]
    from brachistochrone.solving import sweep as sweep_module

    grid = sweep_module.energy_grid(1.0, 203.3, 200)
    stats = timed(lambda: sweep_module.sweep_energies(grid, params, compiled), runs)
    rows.append(
        row(
            "sweep",
            "200 energies, solving.sweep (t_f, p(t_f), min F_N, max friction), one process",
            "",
            runs,
            stats,
            detail=f"{len(stats[3])} rows",
        )
    )
    return rows


# -- (e) figures -----------------------------------------------------------------------------


def figure_rules() -> list[str]:
    text = (ROOT / "workflow" / "rules" / "figures.smk").read_text()
    return re.findall(r"^rule (\w+):", text, flags=re.MULTILINE)


def energies_for(n: int, centrodes) -> list:
    """About ``n`` integer energies in [10, 201] J, always with the centrode cases of Fig. 6."""
    if n == 1:
        return list(centrodes[:1])
    return sorted({int(round(e)) for e in np.linspace(10, 201, n)} | set(centrodes))


def job_times(repo: Path, rules) -> dict:
    """Latest job duration of each of ``rules`` from snakemake's metadata records [s]."""
    out = {}
    for record in (repo / ".snakemake" / "metadata").iterdir():
        data = json.loads(record.read_text())
        if data.get("rule") in rules:
            name = base64.b64decode(record.name).decode()
            if name.endswith(".pdf"):
                out[data["rule"]] = data["endtime"] - data["starttime"]
    return out


def bench_figures(state: dict, runs: int, sizes=FIGURE_CASES) -> list[dict]:
    rules = figure_rules()
    base = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())  # the workflow's
    centrodes = base.get("figures", {}).get("centrode_energies", [])
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        repo = copy_repo(Path(tmp) / "repo")
        cache = Path(tmp) / "cache"
        for n in sizes:
            clean(repo)
            config = dict(base, energies=energies_for(n, centrodes))
            if "figures" in config:
                shown = centrodes[:1] if n == 1 else centrodes
                config["figures"] = dict(config["figures"], centrode_energies=shown)
            path = repo / "config" / f"bench_{n}.yaml"
            path.write_text(yaml.safe_dump(config, sort_keys=False))
            run_snakemake(repo, cache, *rules, "-j2", "--configfile", str(path))
            samples = {rule: [] for rule in rules}
            for _ in range(runs):
                forced = ("--configfile", str(path), "--forcerun", *rules, "--", *rules)
                run_snakemake(repo, cache, "-j1", *forced)
                for rule, seconds in job_times(repo, rules).items():
                    samples[rule].append(seconds)
            for rule in rules:
                xs = samples[rule]
                rows.append(
                    row(
                        "figures",
                        f"rule {rule} (job wall time)",
                        f"{len(config['energies'])} cases",
                        len(xs),
                        (statistics.median(xs), min(xs), max(xs)),
                    )
                )
    return rows


# -- (f) realization by centrodes -------------------------------------------------------------


def bench_realization(state: dict, runs: int) -> list[dict]:
    """Reconstruct + roll each case of both models (the per-case work of rule realization)."""
    from brachistochrone.core.artifacts import solution_record
    from brachistochrone.postprocess.realize import realize
    from brachistochrone.solving.extremal import reconstruct

    rows = []
    for model in MODELS:
        params = Params(model=model)
        compiled = compile_model(model)
        E0c = locate_critical(params, compiled).E0c
        for case in ("10", "30", "60", "90", "150", "201", CRITICAL):
            E0 = E0c if case == CRITICAL else float(case)
            record = solution_record(solve(E0, params, compiled=compiled), params, case)

            def rolled(r=record, c=compiled, p=params, k=case):
                return realize(reconstruct(r, c), c, p, k)

            stats = timed(rolled, runs)
            s = stats[3].summary
            rows.append(
                row(
                    "realization",
                    f"reconstruct + roll on the centrodes ({model})",
                    # the model's own critical energy (the pipeline's variant case "critical"
                    # is at the printed model's, see REPLICATION.md)
                    f"{case} ({E0:.7g} J)" if case == CRITICAL else case,
                    runs,
                    stats,
                    tf=s["tf"],
                    detail=f"t_rolled - t_f = {s['rolled_minus_tf']:.3g} s, {s['outcome']}",
                )
            )
    return rows


# -- the README's tables ----------------------------------------------------------------------

#: The lines that enclose the generated tables in README.md.
README_BEGIN = "<!-- benchmarks: tables from results/benchmarks.csv (benchmarks/run.py) -->"
README_END = "<!-- end of benchmarks -->"


def _ms(text: str) -> str:
    value = float(text)
    return f"{1000 * value:.1f} ms" if value < 1 else f"{value:.2f} s"


def readme_tables(rows: list[dict]) -> str:
    """The README's performance tables from the rows of ``results/benchmarks.csv``."""
    by = {}
    for r in rows:
        by.setdefault(r["section"], []).append(r)
    out = [README_BEGIN]
    if "targets" in by:
        out += ["", "| target (issue 9) | measured | result |", "|---|---|---|"]
        for r in by["targets"]:
            out.append(
                f"| {r['item']} | {_ms(r['median_s'])} (median of {r['runs']}) | {r['detail']} |"
            )
    solve = {(r["item"], r["case"]): r for r in by.get("solve", [])}
    cases = [r["case"] for r in by.get("solve", []) if r["item"] == "shooting cold start (native)"]
    if cases:
        out += [
            "",
            "| E0 [J] | cold start, native | cold start, scipy | warm start | shots |",
            "|---|---:|---:|---:|---|",
        ]
        for case in cases:
            native = solve[("shooting cold start (native)", case)]
            scipy_ = solve.get(("shooting cold start (scipy reference backend)", case))
            warm = solve.get(
                ("shooting warm start (continuation from the neighbouring case)", case)
            )
            out.append(
                f"| {case} | {_ms(native['median_s'])} | "
                f"{_ms(scipy_['median_s']) if scipy_ else '-'} | "
                f"{_ms(warm['median_s']) if warm else '-'} | {native['detail']} |"
            )
    if "tests" in by:
        out += ["", "| test tier (issue 9) | measured | result |", "|---|---|---|"]
        for r in by["tests"]:
            out.append(
                f"| {r['item']} | {_ms(r['median_s'])} (median of {r['runs']}) | {r['detail']} |"
            )
    for section, title in (("pipeline", "pipeline run"), ("realization", "realization, per case")):
        if section in by:
            out += ["", f"| {title} | case | median | detail |", "|---|---|---:|---|"]
            for r in by[section]:
                out.append(f"| {r['item']} | {r['case']} | {_ms(r['median_s'])} | {r['detail']} |")
    out += ["", README_END]
    return "\n".join(out) + "\n"


def update_readme(path: Path = ROOT / "README.md") -> None:
    """Replace the README's tables (between the markers) by those of results/benchmarks.csv."""
    with OUT.open() as f:
        rows = list(csv.DictReader(f))
    text = path.read_text()
    start, end = text.index(README_BEGIN), text.index(README_END) + len(README_END) + 1
    path.write_text(text[:start] + readme_tables(rows) + text[end:])
    print(f"[benchmarks] wrote the tables of {OUT.relative_to(ROOT)} into {path.name}")


# -- driver ----------------------------------------------------------------------------------


def write(rows: list[dict], sections) -> None:
    """Replace the rows of ``sections`` in :data:`OUT`, keep the others."""
    kept = []
    if OUT.exists():
        with OUT.open() as f:
            kept = [r for r in csv.DictReader(f) if r["section"] not in sections]
    OUT.parent.mkdir(parents=True, exist_ok=True)
    with OUT.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        writer.writeheader()
        order = {s: i for i, s in enumerate(SECTIONS)}
        for r in sorted(kept + rows, key=lambda r: order[r["section"]]):
            writer.writerow(r)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sections", default=",".join(DEFAULT_SECTIONS))
    parser.add_argument("--runs", type=int, default=7, help="repetitions of fast timings")
    parser.add_argument("--slow-runs", type=int, default=3, help="repetitions of slow timings")
    parser.add_argument("--direct-runs", type=int, default=3, help="repetitions of the baseline")
    parser.add_argument("--test-runs", type=int, default=3, help="repetitions of make test")
    parser.add_argument(
        "--figure-cases", default=",".join(map(str, FIGURE_CASES)), help="case counts"
    )
    parser.add_argument(
        "--readme", action="store_true", help="only write results/benchmarks.csv into README.md"
    )
    args = parser.parse_args(argv)
    if args.readme:
        update_readme()
        return
    sections = args.sections.split(",")
    unknown = set(sections) - set(SECTIONS)
    if unknown:
        parser.error(f"--sections: {sorted(unknown)} not among {', '.join(SECTIONS)}")
    if "direct" in sections and "solve" not in sections:
        parser.error("--sections: direct is reported as a ratio to solve; run both")
    state = {"params": Params(), "compiled": compile_model(), "cases": default_energies()}
    runners = {
        "solve": lambda: bench_solve(state, args.runs),
        "direct": lambda: bench_direct(state, args.direct_runs),
        "pipeline": lambda: bench_pipeline(state, args.slow_runs),
        "targets": lambda: bench_targets(state, args.slow_runs),
        "realization": lambda: bench_realization(state, args.slow_runs),
        "sweep": lambda: bench_sweep(state, args.slow_runs),
        "tests": lambda: bench_tests(state, args.test_runs),
        "figures": lambda: bench_figures(
            state, args.slow_runs, [int(n) for n in args.figure_cases.split(",")]
        ),
    }
    rows, done = [], []
    for section in SECTIONS:
        if section in sections:
            print(f"[benchmarks] {section} ...", flush=True)
            new = runners[section]()
            for r in new:
                print(f"  {r['item']} {r['case']}: {r['median_s']} s {r['detail']}", flush=True)
            rows += new
            done.append(section)
            write(rows, done)  # after each section: a later failure keeps the earlier rows
    print(f"[benchmarks] wrote {OUT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
