"""Table 1 formatting and the cell-by-cell comparison with the printed table."""

from __future__ import annotations

from pathlib import Path

import pytest

from brachistochrone.audit import table1 as table
from brachistochrone.core.catalog import PAPER_TABLE1, TABLE1_VS_PAPER
from brachistochrone.core.verdicts import FAILS, HOLDS

PAPER = Path(__file__).resolve().parents[1] / "config" / "paper" / "table1.csv"


@pytest.mark.parametrize(
    ("printed", "unit"), [("0.8721", 1e-4), ("1.84264", 1e-5), ("203.322", 1e-3), ("10", 1.0)]
)
def test_last_digit_unit(printed, unit):
    assert table.last_digit_unit(printed) == pytest.approx(unit)


def test_paper_table_is_complete():
    rows = PAPER_TABLE1.read(PAPER)
    assert [r["case"] for r in rows] == ["10", "30", "60", "90", "150", "201", "critical"]
    assert all(set(table.TABLE1_COLUMNS) <= set(r) for r in rows)


def _row(case, **cells):
    base = {"case": case, "E0": 10.0, "tf": 0.8721, "p1f": 0.142251, "p2f": 1.020697}
    return {**base, "p3f": 0.308147, **cells}


def test_compare_passes_within_one_unit_and_fails_beyond():
    paper = PAPER_TABLE1.read(PAPER)
    near = table.compare([_row("10", tf=0.8721 + 0.9e-4)], paper)
    far = table.compare([_row("10", tf=0.8721 + 1.1e-4)], paper)
    assert [c.column for c in near] == ["tf", "p1f", "p2f", "p3f"]  # E0 is an input there
    assert all(c.passed for c in near)
    assert not far[0].passed and far[0].units == pytest.approx(1.1)


def test_compare_skips_cases_the_paper_does_not_list_and_checks_critical_energy():
    paper = PAPER_TABLE1.read(PAPER)
    assert table.compare([_row("12.5")], paper) == []
    crit = table.compare([_row("critical", E0=203.3219)], paper)
    assert crit[0].column == "E0" and crit[0].units == pytest.approx(-0.1, abs=1e-9)


def test_formats_have_one_line_per_row():
    rows = [_row("10"), _row("30", E0=30.0)]
    assert len(table.format_markdown(rows).splitlines()) == 4
    assert table.format_latex(rows).count(r"\\") == 3


def test_cell_verdicts_are_holds_or_fails():
    """table1_vs_paper.csv and the job log state verdicts in the words of core.verdicts."""
    paper = PAPER_TABLE1.read(PAPER)
    near = table.compare([_row("10", tf=0.8721 + 0.9e-4)], paper)
    far = table.compare([_row("10", tf=0.8721 + 1.1e-4)], paper)
    assert [c.row()[-1] for c in near] == [HOLDS] * 4
    assert far[0].row()[-1] == FAILS
    assert len(far[0].row()) == len(TABLE1_VS_PAPER.columns)
    assert TABLE1_VS_PAPER.columns[-1] == "verdict"
    lines = table.verdict_lines(near + far).splitlines()
    assert lines[0].startswith("E0=10: fails  tf=")  # one cell of the case fails
    assert lines[-1] == "Table 1 cells: 7 holds, 1 fails"
    assert table.verdict_lines(near).splitlines()[0].startswith("E0=10: holds  ")
