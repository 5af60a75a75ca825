"""The two model variants side by side: t_f and final velocities per energy case."""

from __future__ import annotations

from ..core.params import MODELS

QUANTITIES = ("tf", "p1f", "p2f", "p3f")


def _values(record: dict) -> dict:
    p1, p2, p3 = record["p_final"]
    return {"tf": record["tf"], "p1f": p1, "p2f": p2, "p3f": p3}


def compare(pairs) -> list[dict]:
    """Rows of ``variants.csv`` (:data:`brachistochrone.core.catalog.VARIANTS`) from ``pairs``
    of solution records, one of each model per case.

    Each row holds each quantity under both models and ``(consistent - as_printed) /
    as_printed``.
    """
    rows = []
    for pair in pairs:
        records = {r["params"]["model"]: r for r in pair}
        if sorted(records) != sorted(MODELS):
            raise ValueError(f"variants: {[r['case'] for r in pair]} is not one case of each model")
        first, second = (records[m] for m in MODELS)
        if first["case"] != second["case"] or first["E0"] != second["E0"]:
            raise ValueError(f"variants: cases {first['case']} and {second['case']} differ")
        row = {"case": first["case"], "E0": first["E0"]}
        a, b = _values(first), _values(second)
        for q in QUANTITIES:
            row[f"{q}_{MODELS[0]}"], row[f"{q}_{MODELS[1]}"] = a[q], b[q]
            row[f"{q}_rel_diff"] = (b[q] - a[q]) / a[q]
        rows.append(row)
    return rows
