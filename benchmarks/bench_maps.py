"""Section ``maps``: the cost of a map per point and how it grows with the grid.

In one process (the compiled models built before any timing): the map of the critical energy
over k x R (k in [0, 1] kg/s, R in [0.1, 1.1] m) on n x n grids, n = 5, 10, 20, 40, for each
model, by continuation from each point to the next (:func:`brachistochrone.solving.maps.
map_points`), CPU time; and each default curve. Then the target ``maps`` from clean in a copy
of the repository (the default map and curves, the derivations included), wall and CPU time,
against issue 20's 3 minutes; and, where a SLURM cluster answers and the SLURM extra is beside
the venv, the map of ``config/maps.yaml`` (10^4 points) through the SLURM profile, with the
in-job seconds per point read off its chunks' logs.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import yaml
from common import SNAKEMAKE, clean, copy_repo, measure, repo_env, row

from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.map_grid import linear_axis
from brachistochrone.core.params import MODELS, Params
from brachistochrone.solving.critical.curve import critical_curve
from brachistochrone.solving.maps import map_points
from brachistochrone.symbolic.compile import compile_model

SECTION = "maps"
#: The grids: n x n points over the default map's region.
SIZES = (5, 10, 20, 40)
K_RANGE, R_RANGE = (0.0, 1.0), (0.1, 1.1)
#: Issue 20's goal for the target maps from clean on two cores [s].
MAPS_GOAL = 180.0
#: The slurm extra beside the venv (make test installs it there, not in the venv).
SLURM_EXTRA = Path(sys.prefix) / "slurm-extra"
#: Options of the single-node test cluster of .ci/slurm.sh (as tests/test_slurm.py).
TEST_CLUSTER = ("--slurm-no-account", "--slurm-status-command", "squeue",
                "--slurm-init-seconds-before-status-checks", "1")  # fmt: skip
#: A chunk job's own line: ``<n> points in <s> s``.
CHUNK_LINE = re.compile(r"^(\d+) points in ([0-9.]+) s", re.MULTILINE)


def run(context) -> list[dict]:
    rows = _grids() + _curves()
    rows.append(_target(context))
    rows += _large_map_on_slurm(context)
    return rows


def _grids() -> list[dict]:
    rows = []
    for model in MODELS:
        compiled = compile_model(model)
        for n in SIZES:
            axes = {"k": linear_axis(*K_RANGE, n), "R": linear_axis(*R_RANGE, n)}
            points = [{"k": k, "R": R} for R in axes["R"] for k in axes["k"]]
            start = time.process_time()
            found = map_points(Params(model=model), compiled, points)
            cpu = time.process_time() - start
            failed = sum(not r["success"] for r in found)
            rows.append(row(
                SECTION, f"E0c map over k x R, {n} x {n} points, one process (CPU)", model, 1,
                (cpu,) * 3, ratio_to_shooting=len(points) / cpu,
                detail=f"{len(points) / cpu:.0f} points per CPU-second, "
                f"{1000 * cpu / len(points):.1f} ms per point; {failed} failed",
            ))  # fmt: skip
    return rows


def _curves() -> list[dict]:
    rows = []
    for name, spec in DEFAULTS["maps"]["curves"].items():
        for model in spec["models"]:
            compiled = compile_model(model)
            start = time.process_time()
            curve = critical_curve(Params(model=model), compiled, spec["parameter"],
                                   spec["start"], spec["stop"])  # fmt: skip
            cpu = time.process_time() - start
            events = ", ".join(e["event"] for e in curve.events) or "no event"
            rows.append(row(
                SECTION, f"curve {name} ({spec['parameter']} from {spec['start']:g} to "
                f"{spec['stop']:g}), one process (CPU)", model, 1, (cpu,) * 3,
                ratio_to_shooting=len(curve.rows) / cpu,
                detail=f"{len(curve.rows)} points, {1000 * cpu / max(len(curve.rows), 1):.0f} ms "
                f"per point; {events}; {curve.message}",
            ))  # fmt: skip
    return rows


def _target(context) -> dict:
    repo = copy_repo(context.tmp / "maps")
    clean(repo)
    sample = measure([SNAKEMAKE, "maps", "-j2"], repo, repo_env(repo))
    verdict = "met" if sample.wall <= MAPS_GOAL else "missed"
    return row(
        SECTION, "snakemake -j2 maps from clean (default map and curves, derive included)", "",
        1, (sample.wall,) * 3,
        detail=f"CPU {sample.cpu:.1f} s; goal <= {MAPS_GOAL:.0f} s: {verdict}; load average "
        f"{sample.load:.1f} before",
    )  # fmt: skip


def _slurm_missing() -> str:
    if not (SLURM_EXTRA / "snakemake_executor_plugin_slurm").is_dir():
        return f"no SLURM executor plugin in {SLURM_EXTRA}"
    if shutil.which("sinfo") is None:
        return "no SLURM client (sinfo)"
    proc = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True)
    if not any(s.startswith(("idle", "mixed")) for s in proc.stdout.split()):
        return f"no idle SLURM node ({proc.stdout.strip() or proc.stderr.strip()})"
    return ""


def _large_map_on_slurm(context) -> list[dict]:
    missing = _slurm_missing()
    if missing:
        print(f"  the large map on SLURM: not run ({missing})")
        return []
    repo = copy_repo(context.tmp / "maps_slurm")
    clean(repo)
    env = repo_env(repo)
    env["PYTHONPATH"] += f":{SLURM_EXTRA}"
    env["PATH"] = f"{Path(sys.executable).parent}:{env.get('PATH', '')}"
    args = [SNAKEMAKE, "maps", "--configfile", "config/maps.yaml", "--workflow-profile",
            "workflow/profiles/slurm", *TEST_CLUSTER]  # fmt: skip
    sample = measure(args, repo, env)
    fine = yaml.safe_load((repo / "config" / "maps.yaml").read_text())["maps"]
    name = next(iter(fine["grids"]))
    points, seconds = 0, 0.0
    for log in (repo / "results" / "maps" / "logs").glob(f"map_{name}_*_chunk_*.log"):
        for n, s in CHUNK_LINE.findall(log.read_text()):
            points, seconds = points + int(n), seconds + float(s)
    nodes = subprocess.run(["sinfo", "-h", "-o", "%D x %c CPUs"], capture_output=True,
                           text=True).stdout.strip()  # fmt: skip
    return [row(
        SECTION, f"snakemake maps --configfile config/maps.yaml through the SLURM profile "
        f"({points} points of both models)", "", 1, (sample.wall,) * 3,
        ratio_to_shooting=points / seconds if seconds else None,
        detail=f"in-job {seconds:.0f} s in all, {1000 * seconds / max(points, 1):.1f} ms per "
        f"point ({points / max(seconds, 1e-9):.0f} points per in-job second); the cluster: "
        f"{nodes or 'unknown'}; CPU of the submitting process {sample.cpu:.1f} s",
    )]  # fmt: skip
