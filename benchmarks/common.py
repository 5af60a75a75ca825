"""What the benchmark sections share: timing, rows, the A/B runner, the trivial workflow, the CSV.

* :func:`timed` and :func:`spread`: a median with its minimum and maximum;
* :func:`row`: one row of ``results/benchmarks.csv`` (the columns of
  ``brachistochrone.core.catalog.BENCHMARKS``), its numbers formatted once, here;
* :func:`interleaved`: commands run in turn (A, B, A, B, ...), each run's wall and CPU time and
  the load average before it; on a shared machine a change of load then hits every command
  alike, where hyperfine would time each command's runs one after the other;
* :func:`trivial_workflow`: the floor the targets are measured against, 40 rules of one
  ``echo`` each;
* :func:`copy_repo`, :func:`repo_env`, :func:`clean`: the pipeline in a fresh copy of the
  repository (its tracked and its untracked-but-not-ignored files), with its own sources on
  ``PYTHONPATH`` and no compiled integrator from elsewhere;
* :func:`merge`: a section's rows into ``results/benchmarks.csv`` (the rows of other sections
  kept), through the catalog's writer.
"""

from __future__ import annotations

import importlib.util
import math
import os
import resource
import shutil
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from brachistochrone.core import catalog

ROOT = Path(__file__).resolve().parents[1]
#: The benchmarks' table (its columns and its reader and writer are the catalog's).
OUT = ROOT / catalog.BENCHMARKS.pattern
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
#: Rules (and jobs) of the trivial baseline workflow (issue 18's floor of the targets).
TRIVIAL_RULES = 40
#: Folders a run makes, removed for a run from clean (``.snakemake`` holds the compiled
#: integrator too, so the run compiles it anew as on a fresh machine).
RUN_FOLDERS = ("results", "paper_figures", "out", ".snakemake")
#: The SLURM executor plugin: where SLURM's client tools are installed but no controller runs,
#: a venv that can import it makes every snakemake start wait ~10 s (make keeps it beside the
#: venv, in .venv/slurm-extra, on the PYTHONPATH of the SLURM test only).
SLURM_PLUGIN = "snakemake_executor_plugin_slurm"
#: The row's number columns, each printed with 6 significant digits (times) or 12 (t_f and
#: the differences and ratios, which are compared across backends to ~1e-11).
TIME_COLUMNS = ("median_s", "min_s", "max_s")
VALUE_COLUMNS = ("tf", "tf_minus_shooting", "ratio_to_shooting")


@dataclass
class Context:
    """What the driver gives each section: repetitions, a scratch folder it removes at the
    end, and ``shared`` for what one section leaves to a later one (the default run's job
    logs, the cold-start solves)."""

    runs: int
    slow_runs: int
    direct_runs: int
    test_runs: int
    figure_cases: tuple
    tmp: Path
    shared: dict = field(default_factory=dict)

    def model(self):
        """``(Params(), compiled printed model)``, built once per driver run (outside any
        timing)."""
        if "model" not in self.shared:
            from brachistochrone.core.params import Params
            from brachistochrone.symbolic.compile import compile_model

            compiled = compile_model()
            if compiled.native is None:
                raise RuntimeError("benchmarks: the native integrator did not build (no cc?)")
            self.shared["model"] = (Params(), compiled)
        return self.shared["model"]


def spread(samples) -> tuple[float, float, float]:
    """``(median, min, max)`` of ``samples``."""
    samples = list(samples)
    return statistics.median(samples), min(samples), max(samples)


def timed(fn, runs: int):
    """``(median, min, max, last result)`` of the wall times of ``runs`` calls of ``fn``."""
    times, out = [], None
    for _ in range(runs):
        start = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - start)
    return (*spread(times), out)


def row(section, item, case="", runs=1, stats=(math.nan,) * 3, **extra) -> dict:
    """One row of the table; ``extra``: ``tf``, ``tf_minus_shooting``, ``ratio_to_shooting``
    (a ratio or a difference, as the item says) and ``detail``."""
    out = {"section": section, "item": item, "case": str(case), "runs": str(runs)}
    out.update({c: f"{v:.6g}" for c, v in zip(TIME_COLUMNS, stats[:3], strict=True)})
    for key in VALUE_COLUMNS:
        value = extra.get(key)
        out[key] = "" if value is None else f"{value:.12g}"
    out["detail"] = extra.get("detail", "")
    return out


def load() -> float:
    """The 1-minute load average of the machine."""
    return os.getloadavg()[0]


def loads(samples) -> str:
    """The load averages sampled before each run, as a median and a range."""
    values = [s.load for s in samples]
    median, lo, hi = spread(values)
    return f"load average {median:.1f} (median; {lo:.1f} to {hi:.1f})"


# -- commands ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Sample:
    """One run of a command: wall and CPU seconds (user + system of it and every process it
    waited for) and the load average just before it."""

    wall: float
    cpu: float
    load: float


def measure(args, cwd, env) -> Sample:
    """Run ``args`` once; a failure raises with the end of its standard error."""
    before_load = load()
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    proc = subprocess.run([str(a) for a in args], cwd=cwd, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        command = " ".join(map(str, args))
        raise RuntimeError(f"{command} failed in {cwd}:\n{(proc.stdout + proc.stderr)[-3000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return Sample(wall, cpu, before_load)


def interleaved(commands: dict, runs: int, prepare=None) -> dict:
    """``name -> [Sample]`` of each of ``commands`` (``name -> (cwd, args, env)``), run in turn
    ``runs`` times (A, B, A, B, ...); ``prepare(name)`` runs untimed before each run."""
    samples = {name: [] for name in commands}
    for _ in range(runs):
        for name, (cwd, args, env) in commands.items():
            if prepare is not None:
                prepare(name)
            samples[name].append(measure(args, cwd, env))
    return samples


def require_no_slurm_plugin() -> None:
    """Refuse to time snakemake where its starts would wait for a SLURM controller."""
    if importlib.util.find_spec(SLURM_PLUGIN) is not None:
        raise SystemExit(
            f"benchmarks: {SLURM_PLUGIN} is importable by {sys.executable}; every snakemake "
            "start would wait ~10 s for a SLURM controller. Install it beside the venv "
            "(make .venv/.slurm-extra) or use a venv without it."
        )


# -- workflows ---------------------------------------------------------------------------------


def copy_repo(dest: Path) -> Path:
    """A copy of the repository's tracked and untracked-but-not-ignored files at ``dest``."""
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
    return dest


def plain_env() -> dict:
    """This process's environment without a compiled integrator's cache of its own."""
    return {k: v for k, v in os.environ.items() if k != "BRACHISTOCHRONE_CACHE"}


def repo_env(repo: Path, cache: Path | None = None) -> dict:
    """The environment of snakemake in a copy: the copy's package sources first on the path,
    the compiled integrator in ``cache`` (or, by default, the copy's own ``.snakemake``)."""
    env = dict(plain_env(), PYTHONPATH=str(repo / "src"))
    if cache is not None:
        env["BRACHISTOCHRONE_CACHE"] = str(cache)
    return env


def clean(folder: Path) -> None:
    """Remove what a run made in ``folder`` (:data:`RUN_FOLDERS`)."""
    for name in RUN_FOLDERS:
        shutil.rmtree(folder / name, ignore_errors=True)


def write_workflow(folder: Path, rules: list[str], targets: list[str]) -> Path:
    """A Snakefile in ``folder`` of ``rules`` (their text) and a rule ``all`` of ``targets``."""
    folder.mkdir(parents=True, exist_ok=True)
    listed = ", ".join(f'"{t}"' for t in targets)
    head = f"rule all:\n    input:\n        [{listed}],\n\n\n"
    (folder / "Snakefile").write_text(head + "\n\n".join(rules) + "\n")
    return folder


def trivial_workflow(folder: Path, count: int = TRIVIAL_RULES) -> Path:
    """A workflow of ``count`` rules, one trivial ``echo`` job each."""
    rule = 'rule r{i}:\n    output:\n        "out/{i}.txt",\n'
    rule += '    shell:\n        "echo {i} > {{output}}"'
    rules = [rule.format(i=i) for i in range(count)]
    return write_workflow(folder, rules, [f"out/{i}.txt" for i in range(count)])


# -- the table ---------------------------------------------------------------------------------


def merge(rows: list[dict], sections, order, path: Path = OUT) -> None:
    """Write ``rows`` into ``path`` in place of the rows of ``sections``, keeping the others;
    rows sorted by their section's place in ``order``, stable within a section."""
    kept = []
    if path.exists():
        kept = [r for r in catalog.BENCHMARKS.read(path) if r["section"] not in sections]
    place = {s: i for i, s in enumerate(order)}
    merged = sorted(kept + rows, key=lambda r: place.get(r["section"], len(place)))
    path.parent.mkdir(parents=True, exist_ok=True)
    catalog.BENCHMARKS.write_rows(path, merged)
