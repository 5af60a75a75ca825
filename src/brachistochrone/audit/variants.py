"""The models side by side: t_f and final velocities per energy case."""

from __future__ import annotations

from ..core.catalog import rel_diff_suffix
from ..core.params import MODELS

QUANTITIES = ("tf", "p1f", "p2f", "p3f")


def _values(record: dict) -> dict:
    p1, p2, p3 = record["p_final"]
    return {"tf": record["tf"], "p1f": p1, "p2f": p2, "p3f": p3}


def compare(groups, models=MODELS) -> list[dict]:
    """Rows of ``variants.csv`` (:data:`brachistochrone.core.catalog.VARIANTS`) from
    ``groups`` of solution records, one of each of ``models`` (the paper's, in the order of
    their names) per case.

    Each row holds each quantity under each model and, for each model after the first, its
    relative difference against the first (the paper's: ``(consistent - as_printed) /
    as_printed``, the columns ``<q>_rel_diff``; ``catalog.rel_diff_suffix``).
    """
    reference, *others = models
    rows = []
    for group in groups:
        records = {r["params"]["model"]: r for r in group}
        if sorted(records) != sorted(models) or len(group) != len(models):
            cases = [r["case"] for r in group]
            raise ValueError(f"variants: {cases} is not one case of each model")
        first = records[reference]
        for other in (records[m] for m in others):
            if first["case"] != other["case"] or first["E0"] != other["E0"]:
                raise ValueError(f"variants: cases {first['case']} and {other['case']} differ")
        row = {"case": first["case"], "E0": first["E0"]}
        values = {m: _values(records[m]) for m in models}
        for q in QUANTITIES:
            row.update({f"{q}_{m}": values[m][q] for m in models})
            for m in others:
                a = values[reference][q]
                row[f"{q}_{rel_diff_suffix(models, m)}"] = (values[m][q] - a) / a
        rows.append(row)
    return rows
