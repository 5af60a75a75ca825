"""Table 1: regenerated rows and their cell-by-cell comparison with the printed table."""

from __future__ import annotations

from dataclasses import dataclass
from decimal import Decimal

from ..core import verdicts
from ..core.cases import COMPUTED
from ..core.catalog import TABLE1_COLUMNS

#: A regenerated Table 1 cell passes when it is within this many units of the paper's last
#: printed digit. Not half a unit: the paper's solver was accurate to ~1e-6, so a correct value
#: can sit up to ~0.7 of a last digit away from a printed one.
MAX_LAST_DIGIT_UNITS = 1.0

HEADERS = {
    "E0": "E_0 [J]",
    "tf": "t_f [s]",
    "p1f": "p_f^1 [m/s]",
    "p2f": "p_f^2 [m/s]",
    "p3f": "p_f^3 [rad/s]",
}


def row_from_record(record: dict) -> dict:
    """Table row (``TABLE1_COLUMNS``) from a solution JSON record."""
    p1, p2, p3 = record["p_final"]
    return {
        "above_critical": record.get("above_critical", False),
        "case": record["case"],
        "E0": record["E0"],
        "tf": record["tf"],
        "p1f": p1,
        "p2f": p2,
        "p3f": p3,
    }


#: The mark of a row above its model's own critical energy, and the note that explains it.
ABOVE = {"markdown": " †", "latex": r"$^\dagger$"}
ABOVE_NOTE = (
    "above this model's own critical energy ({where}): the normal reaction of the fixed "
    "centrode would have to pull, so rolling centrodes cannot realize it (toothed ones can)"
)
#: Where the note says the critical energy is: its row where the table has one, else what it is.
CRITICAL_ROW = "the last row"
NO_CRITICAL_ROW = "where min_t F_N first reaches zero; the case `critical` is not configured"


def _above_note(rows) -> str:
    has_row = any(r["case"] in COMPUTED for r in rows)
    return ABOVE_NOTE.format(where=CRITICAL_ROW if has_row else NO_CRITICAL_ROW)


def _cells(row, digits: int, kind: str) -> list[str]:
    cells = [f"{row[c]:.{digits}f}" for c in TABLE1_COLUMNS]
    if row.get("above_critical"):
        cells[0] += ABOVE[kind]
    return cells


def format_markdown(rows, digits: int = 6) -> str:
    """Table 1 in Markdown; a row above the model's critical energy is marked and explained."""
    head = "| " + " | ".join(f"${HEADERS[c]}$" for c in TABLE1_COLUMNS) + " |"
    rule = "|" + "---:|" * len(TABLE1_COLUMNS)
    body = ["| " + " | ".join(_cells(r, digits, "markdown")) + " |" for r in rows]
    note = [f"\n{ABOVE['markdown'].strip()} {_above_note(rows)}."] if _flagged(rows) else []
    return "\n".join([head, rule, *body, *note]) + "\n"


def format_latex(rows, digits: int = 6) -> str:
    """Table 1 as a LaTeX tabular; a row above the critical energy is marked and explained."""
    lines = [
        r"\begin{tabular}{" + "r" * len(TABLE1_COLUMNS) + "}",
        r"\hline",
        " & ".join(f"${HEADERS[c]}$" for c in TABLE1_COLUMNS) + r" \\",
        r"\hline",
    ]
    lines += [" & ".join(_cells(r, digits, "latex")) + r" \\" for r in rows]
    lines += [r"\hline", r"\end{tabular}"]
    if _flagged(rows):
        lines += ["", f"{ABOVE['latex']} {_above_note(rows)}."]
    return "\n".join(lines) + "\n"


def _flagged(rows) -> bool:
    return any(r.get("above_critical") for r in rows)


def last_digit_unit(printed: str) -> float:
    """Unit of the last printed digit: ``"0.8721"`` -> 1e-4."""
    return float(Decimal(1).scaleb(Decimal(printed).as_tuple().exponent))


@dataclass(frozen=True)
class CellComparison:
    case: str
    column: str
    printed: str
    regenerated: float
    units: float  # (regenerated - printed) / unit of the last printed digit

    @property
    def passed(self) -> bool:
        return abs(self.units) <= MAX_LAST_DIGIT_UNITS

    def row(self) -> list:
        """Its row of ``table1_vs_paper.csv`` (``core.catalog.TABLE1_VS_PAPER``)."""
        return [
            self.case,
            self.column,
            self.printed,
            self.regenerated,
            f"{self.units:+.3f}",
            verdicts.verdict(self.passed),
        ]


def compare(rows, paper_rows, columns=TABLE1_COLUMNS) -> list[CellComparison]:
    """Compare regenerated rows with the printed ones, matching on ``case``.

    Rows the paper does not list are skipped. ``columns`` defaults to every column; E0 of a
    numeric case is an input, equal by construction, and is compared only for ``critical``.
    """
    printed = {r["case"]: r for r in paper_rows}
    cells = []
    for row in rows:
        paper = printed.get(row["case"])
        if paper is None:
            continue
        for column in columns:
            if column == "E0" and row["case"] != "critical":
                continue
            value = float(row[column])
            units = (value - float(paper[column])) / last_digit_unit(paper[column])
            cells.append(CellComparison(row["case"], column, paper[column], value, units))
    return cells


def verdict_lines(cells) -> str:
    """One line per case with its verdict and cells, then the count of each cell verdict:
    ``Table 1 cells: 29 holds, 0 fails``."""
    lines = []
    for case in dict.fromkeys(c.case for c in cells):
        mine = [c for c in cells if c.case == case]
        verdict = verdicts.verdict(all(c.passed for c in mine))
        worst = max(mine, key=lambda c: abs(c.units))
        detail = "  ".join(f"{c.column}={c.regenerated:.7g}({c.units:+.2f})" for c in mine)
        lines.append(f"E0={case}: {verdict}  {detail}  worst {worst.column} {worst.units:+.2f}")
    if not cells:
        return f"Table 1 cells: {verdicts.NOT_EVALUATED}: {verdicts.NO_PRINTED_ROW}\n"
    n = verdicts.count(verdicts.verdict(c.passed) for c in cells)
    lines.append(
        f"Table 1 cells: {n[verdicts.HOLDS]} {verdicts.HOLDS}, {n[verdicts.FAILS]} {verdicts.FAILS}"
    )
    return "\n".join(lines) + "\n"
