"""Section ``multistart``: the direct method's multistart (issue 27), per start, per case and
as the target ``direct``.

Per start and per case: both models at :data:`ENERGY`, the configured starts (seed, count and
iteration cap of ``direct.multistart`` in ``core.defaults``) solved in one process as one job
of the ``direct_multistart`` rule solves its chunk, on the mesh of the case's direct solve
(made beforehand, not timed) and on it bisected. Per start: the median, least and largest wall
time over the starts (IPOPT on both meshes, the distance to the extremal); per case: the two
NLPs built and every start solved, once. The target: ``snakemake -j2 direct`` from clean in a
fresh copy of the repository (the default energies, both models: the shooting the direct
method compares with, the direct solves, the multistart and its verdicts), once, the goal of
issue 27 beside it.
"""

from __future__ import annotations

import statistics
import time

from common import SNAKEMAKE, clean, copy_repo, measure, repo_env, row

from brachistochrone import Params, solve
from brachistochrone.core.defaults import DEFAULTS
from brachistochrone.core.params import MODELS

SECTION = "multistart"
#: The energy of the per-start rows [J]: a row of Table 1 in the middle of its range.
ENERGY = 90.0
#: The goal of the target ``direct`` on this machine (issue 27) [s].
TARGET_GOAL = 600.0


def per_case(model: str) -> list[dict]:
    from brachistochrone.audit import multistart as ms
    from brachistochrone.audit.collocation import refine
    from brachistochrone.audit.direct_method import disk_problem

    settings = DEFAULTS["direct"]["multistart"]
    params = Params(model=model)
    problem = disk_problem(ENERGY, params)
    mesh = refine(problem).solution.mesh
    indirect = solve(ENERGY, params)
    extremal = ms.Extremal(indirect.t, indirect.y[:3])
    guesses = ms.random_guesses(
        params.q_final, ms.straight_line_tf(problem), settings["seed"], settings["starts"]
    )
    start = time.perf_counter()
    rows = ms.solve_starts(problem, mesh, guesses, extremal, settings["max_iter"])
    seconds = time.perf_counter() - start
    times = [r["seconds"] for r in rows]
    failed = sum(r["status"] == ms.FAILED for r in rows)
    case = f"{model} E0={ENERGY:g}"
    verdict = ms.verdict(rows, indirect.tf)
    lower = sum(ms.is_lower(r, indirect.tf) for r in rows)
    return [
        row(
            SECTION,
            "multistart: one start on the refined mesh and on it bisected",
            case,
            len(times),
            (statistics.median(times), min(times), max(times)),
            detail=f"{failed} of {len(rows)} starts failed; mesh of {mesh.size - 1} intervals",
        ),
        row(
            SECTION,
            f"multistart: one case, {len(rows)} starts (the two NLPs built once)",
            case,
            1,
            (seconds,) * 3,
            tf=verdict["best_tf"],
            tf_minus_shooting=verdict["best_tf"] - indirect.tf,
            detail=f"{lower} of {len(rows) - failed} solved starts below the extremal's t_f "
            "beyond their mesh error; tf: the lowest start's",
        ),
    ]


def target(context) -> dict:
    repo = copy_repo(context.tmp / "multistart")
    clean(repo)
    sample = measure([SNAKEMAKE, "-j2", "direct"], repo, repo_env(repo))
    met = "met" if sample.wall <= TARGET_GOAL else "missed"
    return row(
        SECTION,
        "snakemake -j2 direct from clean (default energies, both models, with the multistart)",
        "",
        1,
        (sample.wall,) * 3,
        detail=f"CPU {sample.cpu:.1f} s (user + system); load average {sample.load:.1f} before; "
        f"goal <= {TARGET_GOAL:.0f} s: {met}",
    )


def run(context) -> list[dict]:
    rows = []
    for model in MODELS:
        rows += per_case(model)
    rows.append(target(context))
    return rows
