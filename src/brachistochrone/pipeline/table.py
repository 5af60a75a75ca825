"""Rules of ``workflow/rules/table.smk``: Table 1 and its diff against the printed one."""

from __future__ import annotations

from pathlib import Path

from ..core.artifacts import read_json, write_table


def table1(*, solutions, csv, md, tex) -> None:
    """Table 1 from the solved cases, in the given (config) order."""
    from ..audit import table1 as table

    rows = [table.row_from_record(read_json(p)) for p in solutions]
    write_table(csv, table.COLUMNS, [[r[c] for c in table.COLUMNS] for r in rows])
    Path(md).write_text(table.format_markdown(rows))
    Path(tex).write_text(table.format_latex(rows))


def compare_table1(*, solutions, paper, comparison) -> None:
    """Diff regenerated Table 1 against the printed one; fail if any cell is off."""
    from ..audit import table1 as table

    rows = [table.row_from_record(read_json(p)) for p in solutions]
    cells = table.compare(rows, table.read_paper_table(paper))
    write_table(comparison, table.COMPARISON_COLUMNS, [c.row() for c in cells])
    text = table.verdict_lines(cells)
    print(text, end="")
    failed = sum(not c.passed for c in cells)
    if failed:
        raise SystemExit(
            f"Table 1 differs from the paper by more than "
            f"{table.MAX_LAST_DIGIT_UNITS:g} last-digit unit in {failed} cell(s); "
            f"see {comparison}"
        )
