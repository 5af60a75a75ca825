"""Tasks of rules ``table1`` and ``compare_table1``."""

from __future__ import annotations

from pathlib import Path

from .. import table
from ..results_io import read_json, write_table


def table1_task(solutions, csv_out, md_out, tex_out) -> None:
    """Table 1 from the solved cases, in the given (config) order."""
    rows = [table.row_from_record(read_json(p)) for p in solutions]
    write_table(csv_out, table.COLUMNS, [[r[c] for c in table.COLUMNS] for r in rows])
    Path(md_out).write_text(table.format_markdown(rows))
    Path(tex_out).write_text(table.format_latex(rows))


def compare_task(solutions, paper_csv, csv_out) -> None:
    """Diff regenerated Table 1 against the printed one; raise if any cell is off."""
    rows = [table.row_from_record(read_json(p)) for p in solutions]
    cells = table.compare(rows, table.read_paper_table(paper_csv))
    write_table(
        csv_out,
        ("case", "cell", "paper", "regenerated", "last_digit_units", "verdict"),
        [
            [
                c.case,
                c.column,
                c.printed,
                c.regenerated,
                f"{c.units:+.3f}",
                "PASSED" if c.passed else "FAILED",
            ]
            for c in cells
        ],
    )
    lines = []
    for case in dict.fromkeys(c.case for c in cells):
        mine = [c for c in cells if c.case == case]
        verdict = "PASSED" if all(c.passed for c in mine) else "FAILED"
        worst = max(mine, key=lambda c: abs(c.units))
        detail = "  ".join(f"{c.column}={c.regenerated:.7g}({c.units:+.2f})" for c in mine)
        lines.append(f"E0={case}: {verdict}  {detail}  worst {worst.column} {worst.units:+.2f}")
    n_pass = sum(c.passed for c in cells)
    lines.append(f"{n_pass} passed, {len(cells) - n_pass} failed")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if n_pass != len(cells):
        raise SystemExit(
            f"Table 1 differs from the paper by more than "
            f"{table.MAX_LAST_DIGIT_UNITS:g} last-digit unit in "
            f"{len(cells) - n_pass} cell(s); see {csv_out}"
        )
