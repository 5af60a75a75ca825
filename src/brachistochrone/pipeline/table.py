"""Rules of ``workflow/rules/table.smk``: Table 1 and its diff against the printed one."""

from __future__ import annotations

from ..core import catalog


def table1(*, solutions, csv, md, tex) -> None:
    """Table 1 from the solved cases, in the given (config) order."""
    from ..audit import table1 as table

    rows = [table.row_from_record(catalog.SOLUTION.read(p)) for p in solutions]
    catalog.TABLE1.write_rows(csv, [[r[c] for c in catalog.TABLE1.columns] for r in rows])
    catalog.TABLE1_MD.write(md, table.format_markdown(rows))
    catalog.TABLE1_TEX.write(tex, table.format_latex(rows))


def compare_table1(*, solutions, paper, comparison) -> None:
    """Diff regenerated Table 1 against the printed one; fail if any cell is off."""
    from ..audit import table1 as table

    rows = [table.row_from_record(catalog.SOLUTION.read(p)) for p in solutions]
    cells = table.compare(rows, catalog.PAPER_TABLE1.read(paper))
    catalog.TABLE1_VS_PAPER.write_rows(comparison, [c.row() for c in cells])
    text = table.verdict_lines(cells)
    print(text, end="")
    failed = sum(not c.passed for c in cells)
    if failed:
        raise SystemExit(
            f"Table 1 differs from the paper by more than "
            f"{table.MAX_LAST_DIGIT_UNITS:g} last-digit unit in {failed} cell(s); "
            f"see {comparison}"
        )
