"""Task of rule ``variants``: t_f and final velocities of both model variants per E0."""

from __future__ import annotations

from ..model import MODELS
from ..results_io import read_json, write_table

QUANTITIES = ("tf", "p1f", "p2f", "p3f")
COLUMNS = ("case", "E0") + tuple(
    f"{q}_{suffix}" for q in QUANTITIES for suffix in (*MODELS, "rel_diff")
)


def _values(record: dict) -> dict:
    p1, p2, p3 = record["p_final"]
    return {"tf": record["tf"], "p1f": p1, "p2f": p2, "p3f": p3}


def variants_task(solutions, variant_solutions, csv_out) -> None:
    """One row per case: each quantity under both models and ``(consistent - as_printed) /
    as_printed``. Both lists are in config order; each record names its model."""
    rows = []
    for path_a, path_b in zip(solutions, variant_solutions, strict=True):
        records = {r["params"]["model"]: r for r in (read_json(path_a), read_json(path_b))}
        if sorted(records) != sorted(MODELS):
            raise ValueError(f"variants: {path_a} and {path_b} are not one case of each model")
        first, second = (records[m] for m in MODELS)
        if first["case"] != second["case"] or first["E0"] != second["E0"]:
            raise ValueError(f"variants: {path_a} and {path_b} are not the same energy")
        row = {"case": first["case"], "E0": first["E0"]}
        a, b = _values(first), _values(second)
        for q in QUANTITIES:
            row[f"{q}_{MODELS[0]}"], row[f"{q}_{MODELS[1]}"] = a[q], b[q]
            row[f"{q}_rel_diff"] = (b[q] - a[q]) / a[q]
        rows.append([row[c] for c in COLUMNS])
    write_table(csv_out, COLUMNS, rows)
