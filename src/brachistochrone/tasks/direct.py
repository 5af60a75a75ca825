"""Tasks of rules ``direct_solve`` (one case, one model) and ``direct_compare``."""

from __future__ import annotations

import csv
import math
import time
from pathlib import Path

import numpy as np

from ..compiled import load_model
from ..direct import control_work, disk_problem, refine
from ..params import Params
from ..results_io import read_json, write_json, write_table
from ..settings import CRITICAL, make_params
from ..transversality import impulsive_infimum

MESH_COLUMNS = (
    "level",
    "intervals",
    "tf",
    "tf_change",
    "max_error",
    "status",
    "iterations",
    "seconds",
)

#: Direct and indirect t_f agree when they differ by at most this [s]: the mesh-convergence
#: tolerance of the direct method (direct.TF_TOL) with a margin for its discretisation error.
AGREE_TOL = 1e-6


def direct_task(case, model, physical, boundary, critical_json, json_out, mesh_out) -> None:
    """Solve one case by the direct method with mesh refinement; write its record and table.

    Each refinement level is printed as it is solved (the rule's log)."""
    params = make_params(model, physical, boundary)
    E0 = read_json(critical_json)["E0c"] if case == CRITICAL else float(case)
    problem = disk_problem(E0, params)
    start = time.perf_counter()
    run = refine(problem, progress=lambda row: print(row, flush=True))
    seconds = time.perf_counter() - start
    print(run.message)
    write_table(mesh_out, MESH_COLUMNS, [[r[c] for c in MESH_COLUMNS] for r in run.levels])
    sol = run.solution
    p0 = sol.x[4:, 0]
    R2p3 = params.R**2 * p0[2] ** 2
    controls = sol.controls()
    write_json(
        {
            "case": case,
            "model": model,
            "E0": E0,
            "tf": sol.tf,
            "converged": run.converged,
            "message": run.message,
            "levels": len(run.levels),
            "intervals": sol.n_intervals,
            "seconds": seconds,
            "p_initial": [float(v) for v in p0],
            "spin_share_initial": float(R2p3 / (p0[0] ** 2 + p0[1] ** 2 + R2p3)),
            "p_final": [float(v) for v in sol.x[4:, -1]],
            "max_abs_control": float(np.max(np.abs(controls[:2]))),
            "t_max_abs_control": float(sol.t[1:][np.argmax(np.max(np.abs(controls[:2]), 0))]),
            "first_interval": float(sol.mesh[1] * sol.tf),
            **control_work(problem, sol),
            "params": params.as_dict(),
        },
        json_out,
    )


COMPARE_COLUMNS = (
    "model",
    "case",
    "E0",
    "tf_direct",
    "tf_indirect",
    "tf_diff",
    "tf_rel_diff",
    "p1f_diff",
    "p2f_diff",
    "p3f_diff",
    "p1_0_direct",
    "p2_0_direct",
    "p3_0_direct",
    "p1_0_indirect",
    "p2_0_indirect",
    "p3_0_indirect",
    "spin_share_initial",
    "control_work",
    "energy_after_first_interval",
    "max_abs_control",
    "first_interval",
    "tf_impulsive_limit",
    "converged",
    "levels",
    "intervals",
    "seconds",
    "verdict",
)


def _rows(path) -> list[dict]:
    with Path(path).open(newline="") as fh:
        return list(csv.DictReader(fh))


def compare_task(direct_jsons, variants_csv, transversality_csv, codes, csv_out) -> None:
    """Direct against indirect per case and model; for a direct t_f shorter than the
    extremal's, also the limit of impulsive initial controls (:func:`impulsive_infimum`)."""
    compiled = {}
    for path in codes:
        model = load_model(path)
        compiled[model.name] = model
    indirect = {row["case"]: row for row in _rows(variants_csv)}
    initial = {(row["model"], row["case"]): row for row in _rows(transversality_csv)}
    out = []
    for path in direct_jsons:
        d = read_json(path)
        model, case = d["model"], d["case"]
        ind = indirect[case]
        tf_ind = float(ind[f"tf_{model}"])
        pf_ind = [float(ind[f"{q}_{model}"]) for q in ("p1f", "p2f", "p3f")]
        start = initial[(model, case)]
        diff = d["tf"] - tf_ind
        if abs(diff) <= AGREE_TOL:
            verdict, limit = "agrees", math.nan
        elif diff < 0:
            verdict = "direct shorter"
            limit = impulsive_infimum(
                d["E0"], Params(**d["params"]), compiled[model], (*pf_ind, tf_ind)
            )
        else:
            verdict, limit = "direct longer", math.nan
        out.append(
            [
                model,
                case,
                d["E0"],
                d["tf"],
                tf_ind,
                diff,
                diff / tf_ind,
                *(a - b for a, b in zip(d["p_final"], pf_ind, strict=True)),
                *d["p_initial"],
                *(float(start[f"p{i}_0"]) for i in (1, 2, 3)),
                d["spin_share_initial"],
                d["work"],
                d["energy_after_first_interval"],
                d["max_abs_control"],
                d["first_interval"],
                limit,
                d["converged"],
                d["levels"],
                d["intervals"],
                d["seconds"],
                verdict,
            ]
        )
    write_table(csv_out, COMPARE_COLUMNS, out)
