"""The performance tables of benchmarks/README.md: rendered by the README step (``make readme``)
from results/benchmarks.csv, beside the README's findings."""

from __future__ import annotations

from pathlib import Path

import pytest

from brachistochrone.core import catalog
from brachistochrone.core.layouts import ArtifactError
from brachistochrone.reporting import formatting, readme
from brachistochrone.reporting.readme import (
    BEGIN,
    BENCHMARKS_BEGIN,
    BENCHMARKS_END,
    END,
    RUN_ITEM,
    SOLVE_ITEMS,
    TABLES_README,
    benchmark_tables,
    main,
    performance,
    with_performance,
)

ROOT = Path(__file__).resolve().parents[1]
TABLES = ROOT / TABLES_README
RUN_DETAIL = "2026-12-16 13:20 to 13:45 UTC; load average 1.5 before, 2.4 after; 2 cores"


def _row(section, item, case="", runs="3", median="", **cells) -> dict:
    """A row of the benchmarks' table (every cell text, as the benchmarks write it)."""
    out = dict.fromkeys(catalog.BENCHMARKS.columns, "")
    out.update(section=section, item=item, case=case, runs=runs, median_s=median)
    out.update(min_s=cells.pop("low", median), max_s=cells.pop("high", median), **cells)
    return out


#: A small table: solve before targets (the README orders the tables itself), a case without
#: a warm start, a row not measured (nan), a detail with a ``|``, a section of no known kind.
ROWS = [
    _row("solve", SOLVE_ITEMS["native"], "90", median="0.0091", detail="8 shots"),
    _row("solve", SOLVE_ITEMS["scipy"], "90", median="0.3588", ratio_to_shooting="39.4"),
    _row("solve", SOLVE_ITEMS["warm"], "90", median="0.0081"),
    _row("solve", SOLVE_ITEMS["native"], "critical", median="0.0072", detail="6 shots"),
    _row("solve", "critical energy search", "critical", "1", "2.05", detail="32 solves"),
    _row("solve", RUN_ITEM, runs="1", median="5.0", detail=RUN_DETAIL),
    _row("targets", "no-op snakemake -j2 -n", median="3.66", ratio_to_shooting="1.36",
         detail="1.36x the trivial 40-rule workflow (2.70 s); target <= 1.4x: met"),
    _row("jobs", "rule sweep", "1 job", "1", "10.15",
         detail="10.15 s in all; 101.5 ms per energy, goal <= 15 ms per energy: missed"),
    _row("direct", "collocation baseline", "120", median="0.299", ratio_to_shooting="37.1"),
    _row("direct", "collocation baseline", "150", median="nan", detail="failed: IPOPT"),
    _row("claims", "the |F_T|/F_N check", median="12.5"),
]  # fmt: skip


@pytest.fixture
def table(tmp_path) -> Path:
    path = tmp_path / "benchmarks.csv"
    catalog.BENCHMARKS.write_rows(path, ROWS)
    return path


def test_tables_in_their_order_with_their_runs(table):
    tables = benchmark_tables(catalog.BENCHMARKS.read(table))
    assert [t["section"] for t in tables] == ["targets", "jobs", "solve", "direct", "claims"]
    solve = tables[2]
    assert solve["run"]["detail"] == RUN_DETAIL
    assert RUN_ITEM not in [r["item"] for r in solve["rows"]]
    assert [c["case"] for c in solve["cases"]] == ["90", "critical"]
    assert solve["cases"][1]["warm"] is None
    assert [r["item"] for r in solve["others"]] == ["critical energy search"]
    assert tables[3]["rows"][1]["median"] is None  # nan: not measured


def test_rendered_tables(table):
    text = performance(table)
    assert text.startswith(BENCHMARKS_BEGIN + "\n") and text.endswith(BENCHMARKS_END + "\n")
    lines = text.splitlines()
    assert lines.index("| target (issue 18) | measured | result |") < lines.index(
        "| E0 [J] | cold start, native | cold start, scipy | warm start | shots |"
    )
    assert (
        "| no-op snakemake -j2 -n | 3.66 s (median of 3) | 1.36x the trivial 40-rule workflow "
        "(2.70 s); target <= 1.4x: met |"
    ) in lines
    assert "| 90 | 9.1 ms | 358.8 ms | 8.1 ms | 8 shots |" in lines
    assert "| critical | 7.2 ms | - | - | 6 shots |" in lines
    assert "- critical energy search, case critical: 2.05 s (median of 1); 32 solves" in lines
    assert f"Section `solve`: {RUN_DETAIL}." in lines
    assert "| collocation baseline | 120 | 299.0 ms | 37.1 | - |" in lines
    assert "| collocation baseline | 150 | - | - | failed: IPOPT |" in lines
    assert r"| the \|F_T\|/F_N check | - | 12.50 s | - |" in lines
    assert any(
        line.startswith("| rule sweep | 1 | 10.15 s | 10.15 s | 10.15 s in all") for line in lines
    )


def test_tables_replace_only_their_section(table):
    text = TABLES.read_text()
    assert text.count(BENCHMARKS_BEGIN) == 1 and text.count(BENCHMARKS_END) == 1
    new = with_performance(text, table)
    head, tail = text.index(BENCHMARKS_BEGIN), text.index(BENCHMARKS_END) + len(BENCHMARKS_END)
    assert new.startswith(text[:head]) and new.endswith(text[tail:])
    assert performance(table) in new
    assert with_performance(new, table) == new  # rendering again changes nothing


def test_the_tables_live_in_the_benchmarks_readme_only():
    """The README holds the findings, benchmarks/README.md the tables, each once."""
    text = (ROOT / "README.md").read_text()
    assert text.count(BEGIN) == 1 and text.count(END) == 1
    assert BENCHMARKS_BEGIN not in text and BENCHMARKS_END not in text
    assert BEGIN not in TABLES.read_text()


FINDINGS = f"{BEGIN}\n- the findings\n{END}\n"


@pytest.fixture
def files(tmp_path, monkeypatch):
    """A README and a benchmarks README with their markers and stale sections, the findings
    rendered as :data:`FINDINGS` (no run needed); the arguments of the README step."""
    monkeypatch.setattr(readme, "findings", lambda results: FINDINGS)
    (tmp_path / "README.md").write_text(f"# R\n\n{BEGIN}\n- stale\n{END}\n\nafter\n")
    tables = tmp_path / "benchmarks" / "README.md"
    tables.parent.mkdir()
    tables.write_text(f"# B\n\n{BENCHMARKS_BEGIN}\nstale\n{BENCHMARKS_END}\n\nafter\n")
    return tmp_path, [
        "--tables",
        str(tables),
        str(tmp_path / "results"),
        str(tmp_path / "README.md"),
    ]


def test_readme_step_writes_each_section_into_its_file(files, table, capsys):
    root, args = files
    assert main(["--benchmarks", str(table), *args]) == 1  # check: both are stale
    err = capsys.readouterr().err
    assert "README.md: differs from the findings" in err
    assert "benchmarks/README.md: differs from the tables of" in err
    assert main(["--write", "--benchmarks", str(table), *args]) == 0
    assert (root / "README.md").read_text() == f"# R\n\n{FINDINGS}\nafter\n"
    assert (root / "benchmarks" / "README.md").read_text() == (
        f"# B\n\n{performance(table)}\nafter\n"
    )
    assert main(["--benchmarks", str(table), *args]) == 0  # check: both agree now
    (root / "benchmarks" / "README.md").write_text(
        (root / "benchmarks" / "README.md").read_text().replace("8 shots", "9 shots")
    )
    assert main(["--benchmarks", str(table), *args]) == 1  # a hand-edited table is found
    err = capsys.readouterr().err
    assert (
        "benchmarks/README.md: differs" in err and "README.md: differs from the findings" not in err
    )


def test_readme_step_without_the_benchmarks_keeps_the_tables(files, tmp_path, capsys):
    root, args = files
    before = (root / "benchmarks" / "README.md").read_text()
    assert main(["--write", "--benchmarks", str(tmp_path / "absent.csv"), *args]) == 0
    assert "absent.csv is absent, so the performance tables of" in capsys.readouterr().out
    assert (root / "benchmarks" / "README.md").read_text() == before
    assert FINDINGS in (root / "README.md").read_text()


def test_readme_step_names_a_file_without_its_markers(files, table, capsys):
    root, args = files
    (root / "benchmarks" / "README.md").write_text("# B\n")
    assert main(["--write", "--benchmarks", str(table), *args]) == 1
    assert "benchmarks/README.md has no line '<!-- benchmarks:" in capsys.readouterr().err
    assert "stale" in (root / "README.md").read_text()  # nothing written


def test_absent_table_leaves_the_readme(tmp_path):
    assert with_performance("anything", tmp_path / "benchmarks.csv") is None


def test_damaged_table_is_named(tmp_path, capsys):
    path = tmp_path / "benchmarks.csv"
    path.write_text("section,item\nsolve,x\n")
    with pytest.raises(ArtifactError, match="benchmarks.csv: has the columns section, item"):
        with_performance(TABLES.read_text(), path)


def test_readme_step_without_results_says_so(tmp_path, capsys):
    assert main([str(tmp_path / "results"), str(tmp_path / "README.md")]) == 1
    err = capsys.readouterr().err
    assert err.startswith("make readme: ") and "run `snakemake -j2` first" in err


def test_duration_filter():
    assert formatting.duration(0.0577) == "57.7 ms"
    assert formatting.duration(3.761) == "3.76 s"
    with pytest.raises(ValueError, match="duration"):
        formatting.duration(float("nan"))
