"""Task of rule ``claims``: the paper's statements checked against the computed cases."""

from __future__ import annotations

import csv

from ..claims import CLAIM_COLUMNS, check_all
from ..columns import read_columns, read_json


def claims_task(summaries, reactions, csv_out) -> None:
    """Write ``claims.csv`` (claim, paper, evidence, holds, where), one row per statement."""
    records = [read_json(p) for p in summaries]
    curves = [read_columns(p) for p in reactions]
    with open(csv_out, "w", newline="") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(CLAIM_COLUMNS)
        for claim in check_all(records, curves):
            writer.writerow(claim.row())
