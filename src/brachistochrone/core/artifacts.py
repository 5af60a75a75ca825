"""Stored artifacts: their layouts, deterministic writing, and reading that validates.

Formats are fixed so that the same solution gives the same bytes: floats are written with
``repr`` (shortest round-trip form), JSON keys are sorted, lines end in ``\\n``.

Every reader checks what it reads whole, by the layout of the artifact's kind (known from its
file name, :data:`TABLES` and :data:`RECORDS`): a table has exactly the expected columns, every
row parses to that many numbers, the values are finite (but in the columns where an unbounded
value means something), its first column rises; a JSON record is an object with the expected
keys of the expected types. A failure raises :class:`ArtifactError`, naming the file, the
problem and the remedy, instead of a traceback of the parser.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .state import REDUCED

TRAJECTORY_COLUMNS = ("t",) + REDUCED
#: Columns of the three per-case tables of rule analysis (all on the same grid).
REACTION_COLUMNS = ("t", "u1", "u2", "u3", "F_T", "F_N", "mu", "base_speed")
KELLEY_COLUMNS = ("t", "K11", "K12", "K21", "K22", "eig_min", "eig_max", "eq39_sum")
CENTRODE_COLUMNS = (
    "t",
    "x_C",
    "y_C",
    "x_A",
    "y_A",
    "x_B",
    "y_B",
    "x_b",
    "y_b",
    "xi_r",
    "eta_r",
    "x_r0",
    "y_r0",
    "x_rf",
    "y_rf",
)
#: Columns of the per-case table of the rolled motion (rule realization). ``F_T_extremal``,
#: ``F_N_extremal`` are eq. (44) on the extremal at the same rolling parameter sigma.
REALIZATION_COLUMNS = (
    "t",
    "sigma",
    "x_C",
    "y_C",
    "phi",
    "speed",
    "F_T",
    "F_N",
    "mu",
    "x_A",
    "y_A",
    "x_B",
    "y_B",
    "F_T_extremal",
    "F_N_extremal",
)
#: Columns of the energy sweep (rule sweep), one row per energy.
SWEEP_COLUMNS = (
    "E0",
    "tf",
    "p1f",
    "p2f",
    "p3f",
    "min_F_N",
    "t_min_F_N",
    "max_friction",
    "t_max_friction",
    "nit",
)


@dataclass(frozen=True)
class TableLayout:
    """A numeric table: its columns, those where an infinite value is allowed (an unbounded
    friction coefficient), and that its first column strictly rises."""

    columns: tuple
    infinite: tuple = ()


#: Numeric tables by file name.
TABLES = {
    "trajectory.csv": TableLayout(TRAJECTORY_COLUMNS),
    "reactions.csv": TableLayout(REACTION_COLUMNS, infinite=("mu",)),
    "kelley.csv": TableLayout(KELLEY_COLUMNS),
    "centrodes.csv": TableLayout(CENTRODE_COLUMNS),
    "realization.csv": TableLayout(REALIZATION_COLUMNS, infinite=("mu",)),
    "sweep_energy.csv": TableLayout(SWEEP_COLUMNS, infinite=("max_friction",)),
}

_NUMBER = (int, float)
#: JSON records by file name: required keys and their types (a tuple: one of them).
RECORDS = {
    "solution.json": {
        "case": str,
        "E0": _NUMBER,
        "tf": _NUMBER,
        "p_final": list,
        "success": bool,
        "status": int,
        "message": str,
        "residuals": list,
        "residual_norm": _NUMBER,
        "nit": int,
        "nfev": int,
        "params": dict,
        "F_N_min": _NUMBER,
        "t_F_N_min": _NUMBER,
        "above_critical": bool,
        "warnings": list,
    },
    "summary.json": {
        "case": str,
        "E0": _NUMBER,
        "tf": _NUMBER,
        "p_final": list,
        "F_N_min": _NUMBER,
        "t_F_N_min": _NUMBER,
        "kelley": dict,
        "grid": dict,
    },
    "critical_energy.json": {
        "E0c": _NUMBER,
        "t_star": _NUMBER,
        "F_N_min": _NUMBER,
        "tf": _NUMBER,
        "p_final": list,
        "params": dict,
    },
    "realization.json": {
        "model": str,
        "case": str,
        "E0": _NUMBER,
        "tf": _NUMBER,
        "outcome": str,
        "detaches": bool,
    },
}

#: What to do about a damaged artifact, said after every reading failure.
REMEDY = (
    "it is not what its rule wrote: a plain rerun (snakemake -j2) makes it anew, "
    "and `make verify` lists every damaged artifact"
)


class ArtifactError(ValueError):
    """A stored artifact is damaged or not of its kind's layout; the message names the file,
    the problem and the remedy."""

    def __init__(self, path, problem: str):
        self.path, self.problem = str(path), problem
        super().__init__(f"{path}: {problem}; {REMEDY}")


def write_json(data: dict, path) -> None:
    Path(path).write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")


def read_json(path) -> dict:
    """A JSON object, checked whole: it parses, and a record of a known kind (by file name,
    :data:`RECORDS`) has its keys with their types."""
    try:
        data = json.loads(Path(path).read_text())
    except OSError as exc:
        raise ArtifactError(path, f"cannot be read ({exc.strerror})") from exc
    except ValueError as exc:
        raise ArtifactError(path, f"is not valid JSON ({exc})") from exc
    if not isinstance(data, dict):
        raise ArtifactError(path, f"holds a {type(data).__name__}, not a JSON object")
    for key, kind in RECORDS.get(Path(path).name, {}).items():
        if key not in data:
            raise ArtifactError(path, f"has no key {key!r}")
        value = data[key]
        kinds = kind if isinstance(kind, tuple) else (kind,)
        if (
            value is None
            or isinstance(value, bool) != (bool in kinds)
            or not isinstance(value, kinds)
        ):
            raise ArtifactError(
                path, f"key {key!r} holds {value!r}, not a {' or '.join(k.__name__ for k in kinds)}"
            )
    return data


def read_columns(path) -> dict:
    """A numeric CSV with a header line (as written by :func:`write_table`): name -> array,
    checked whole (by its kind's layout, :data:`TABLES`, where the file name is known).

    ``inf`` cells (an unbounded friction coefficient) are read as ``numpy.inf``.
    """
    try:
        lines = Path(path).read_text().splitlines()
    except OSError as exc:
        raise ArtifactError(path, f"cannot be read ({exc.strerror})") from exc
    except UnicodeDecodeError as exc:
        raise ArtifactError(path, "is not text") from exc
    if len(lines) < 2:
        raise ArtifactError(path, "has no data rows" if lines else "is empty")
    names = tuple(lines[0].split(","))
    layout = TABLES.get(Path(path).name)
    if layout is not None and names != layout.columns:
        raise ArtifactError(path, f"has the columns {', '.join(names)}; expected "
                            f"{', '.join(layout.columns)}")  # fmt: skip
    data = np.empty((len(lines) - 1, len(names)))
    for i, line in enumerate(lines[1:], start=2):
        cells = line.split(",")
        if len(cells) != len(names):
            raise ArtifactError(path, f"line {i} has {len(cells)} values, expected {len(names)}")
        try:
            data[i - 2] = [float(c) for c in cells]
        except ValueError as exc:
            raise ArtifactError(path, f"line {i} is not numeric ({exc})") from exc
    allowed = set(layout.infinite) if layout is not None else set(names)
    for j, name in enumerate(names):
        column = data[:, j]
        bad = np.isnan(column) | (np.isinf(column) & (name not in allowed))
        if bad.any():
            i = int(np.argmax(bad))
            raise ArtifactError(path, f"line {i + 2}: {name} = {column[i]!r} is not finite")
    if layout is not None and data.shape[0] > 1 and not np.all(np.diff(data[:, 0]) > 0):
        i = int(np.argmax(np.diff(data[:, 0]) <= 0))
        raise ArtifactError(path, f"{names[0]} does not rise at line {i + 3}")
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
    """Trajectory CSV as a dict of column name -> array, checked whole (:func:`read_columns`)."""
    if Path(path).name != "trajectory.csv":
        raise ArtifactError(path, "is not a trajectory.csv")
    return read_columns(path)
