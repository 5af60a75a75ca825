"""Stored artifacts: CSV tables and JSON sidecars, written deterministically and read back.

Formats are fixed so that the same solution gives the same bytes: floats are written with
``repr`` (shortest round-trip form), JSON keys are sorted, lines end in ``\\n``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from .state import REDUCED

TRAJECTORY_COLUMNS = ("t",) + REDUCED


def write_json(data: dict, path) -> None:
    Path(path).write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")


def read_json(path) -> dict:
    return json.loads(Path(path).read_text())


def read_columns(path) -> dict:
    """A CSV with a header line (as written by :func:`write_table`): name -> array.

    ``inf`` cells (an unbounded friction coefficient) are read as ``numpy.inf``.
    """
    with open(path) as handle:
        names = handle.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return dict(zip(names, data.T, strict=True))


def write_columns(path, columns: dict) -> None:
    """CSV of ``columns`` (name -> equal-length sequences), in the dict's order."""
    names = tuple(columns)
    write_table(path, names, zip(*(columns[n] for n in names), strict=True))


def write_table(path, columns, rows) -> None:
    """CSV with a header and ``repr`` floats (exact, deterministic)."""
    lines = [",".join(columns)]
    lines += [",".join(_cell(v) for v in row) for row in rows]
    Path(path).write_text("\n".join(lines) + "\n")


def _cell(value) -> str:
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    return str(value)


def solution_record(result, params, case: str, **extra) -> dict:
    """JSON-ready scalars and convergence data of a solved case."""
    return {
        "case": case,
        "E0": result.E0,
        "tf": result.tf,
        "p_final": list(result.p_final),
        "success": result.success,
        "status": result.status,
        "message": result.message,
        "residuals": list(result.residuals),
        "residual_norm": result.residual_norm,
        "nit": result.nit,
        "nfev": result.nfev,
        "params": params.as_dict(),
        **extra,
    }


def write_solution(result, params, case: str, json_path, csv_path, **extra) -> None:
    """Write the trajectory CSV and the JSON sidecar of a converged case."""
    rows = np.vstack([result.t, result.y]).T
    write_table(csv_path, TRAJECTORY_COLUMNS, rows)
    write_json(solution_record(result, params, case, **extra), json_path)


def read_trajectory(path) -> dict:
    """Trajectory CSV as a dict of column name -> array."""
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return dict(zip(TRAJECTORY_COLUMNS, data.T, strict=True))
