"""Runs whose energies hold no printed row, or no ``critical``: every reader of Table 1's
comparison says "not evaluated", the summary reads only the run's own cases and logs, and a
reading failure says "not what its rule wrote" only where the integrity record disagrees."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from brachistochrone.audit import table1 as table
from brachistochrone.core import catalog, integrity, run_plan
from brachistochrone.core.layouts import REMEDY, UNRECORDED_REMEDY, ArtifactError
from brachistochrone.core.verdicts import NO_PRINTED_ROW, NOT_EVALUATED
from brachistochrone.pipeline import summary, verify
from brachistochrone.reporting import numbers

HEADER = ",".join(catalog.TABLE1_VS_PAPER.columns) + "\n"


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """A working directory of a run (paths as the workflow names them: ``results/...``)."""
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_a_comparison_without_rows_is_valid_and_not_evaluated(workdir):
    path = Path("results/table1_vs_paper.csv")
    path.parent.mkdir(parents=True)
    catalog.TABLE1_VS_PAPER.write_rows(path, [])
    assert path.read_text() == HEADER
    rows = catalog.TABLE1_VS_PAPER.read(path)
    assert list(rows) == []
    found = numbers.table1(rows)
    assert (found["evaluated"], found["count"], found["worst"]) == (False, 0, None)
    assert found["not_evaluated"] == NO_PRINTED_ROW
    assert summary._table1(Path("results")) == [
        f"Table 1: {NOT_EVALUATED}: {NO_PRINTED_ROW} ({path})"
    ]
    assert verify.not_evaluated([str(path)]) == [f"{path}: Table 1 not evaluated: {NO_PRINTED_ROW}"]
    assert table.verdict_lines([]) == f"Table 1 cells: {NOT_EVALUATED}: {NO_PRINTED_ROW}\n"


def test_other_tables_still_need_rows(workdir):
    path = Path("results/claims.csv")
    path.parent.mkdir(parents=True)
    path.write_text(",".join(catalog.CLAIMS.columns) + "\n")
    with pytest.raises(ArtifactError, match="has no data rows"):
        catalog.CLAIMS.read(path)


def _recorded_claims(text: str) -> Path:
    """``results/claims.csv`` holding ``text``, recorded as rule claims's output."""
    path = Path("results/claims.csv")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    integrity.record_job("claims", [str(path)], [])
    return path


def test_a_file_as_its_rule_wrote_it_is_not_called_damaged(workdir):
    path = _recorded_claims(",".join(catalog.CLAIMS.columns) + "\n")
    with pytest.raises(ArtifactError) as caught:
        catalog.CLAIMS.read(str(path))
    message = str(caught.value)
    assert "has no data rows" in message
    assert "not what its rule wrote" not in message
    assert "this is what rule claims wrote" in message


def test_a_file_changed_since_its_rule_wrote_it_is_called_so(workdir):
    path = _recorded_claims(",".join(catalog.CLAIMS.columns) + "\na,b,c,holds,d\n")
    path.write_text(",".join(catalog.CLAIMS.columns) + "\n")  # truncated after the job
    with pytest.raises(ArtifactError) as caught:
        catalog.CLAIMS.read(str(path))
    assert str(caught.value).endswith(REMEDY)
    # the same, named by its absolute path inside the working directory
    with pytest.raises(ArtifactError, match="not what its rule wrote"):
        catalog.CLAIMS.read(str(path.resolve()))


def test_an_unrecorded_file_and_an_input_get_their_own_remedies(workdir):
    path = Path("results/claims.csv")
    path.parent.mkdir(parents=True)
    path.write_text("nonsense\n")
    with pytest.raises(ArtifactError) as caught:
        catalog.CLAIMS.read(str(path))
    assert str(caught.value).endswith(UNRECORDED_REMEDY)
    printed = Path("config/paper/table1.csv")
    printed.parent.mkdir(parents=True)
    printed.write_text("nonsense\n")
    with pytest.raises(ArtifactError, match="an input of the workflow, not made by a rule"):
        catalog.PAPER_TABLE1.read(str(printed))


def _solution(tree: Path, case: str, E0: float, above: bool) -> None:
    folder = tree / "cases" / f"E0={case}"
    folder.mkdir(parents=True)
    (folder / "solution.json").write_text(
        json.dumps({"case": case, "E0": E0, "above_critical": above})
    )


def _plan(cases, centrode_cases=()):
    trees = {"results": "as_printed", "results/variants/consistent": "consistent"}
    return run_plan.RunPlan(
        "results", "paper_figures", trees, cases=tuple(cases), centrode_cases=centrode_cases
    )


def test_the_summary_reads_only_the_runs_cases(workdir, monkeypatch):
    # SOLUTION's layout needs every key of a solve; the summary needs only these two
    monkeypatch.setattr(summary, "_read", lambda entry, path: _load(path))
    tree = Path("results/variants/consistent")
    _solution(tree, "45", 45.0, False)
    _solution(tree, "150", 150.0, True)  # Figure 6's case
    _solution(tree, "201", 201.0, True)  # left by an earlier run
    _solution(tree, "own_critical", 132.0, False)
    lines = summary._above_critical(_plan(["45"], centrode_cases=("150",)), str(tree))
    assert len(lines) == 1
    assert "E0 = 150 J (solved for Figure 6) above its critical energy" in lines[0]
    assert "201" not in lines[0]
    assert summary._above_critical(_plan(["45"]), str(tree)) == []


def _load(path):
    try:
        return json.loads(Path(path).read_text())
    except OSError:
        return None


def test_the_summary_reads_only_the_runs_logs(workdir):
    logs = Path("results/logs")
    logs.mkdir(parents=True)
    warning = "warning: no working C compiler; the shooting uses scipy"
    (logs / "solve_E0=201.log").write_text(warning + "\n")  # an earlier run's case
    (logs / "solve_E0=45.log").write_text("converged\n")
    plan = _plan(["45"])
    assert [p.name for p in summary._run_logs(plan, "results")] == ["solve_E0=45.log"]
    assert summary._backend(plan) == []
    (logs / "sweep.log").write_text(warning + "\n")
    assert summary._backend(plan) == [warning + " (in every job that shoots; see its log)"]


def _table_row(case, E0, above):
    return {"case": case, "E0": E0, "tf": 1.0, "p1f": 1.0, "p2f": 1.0, "p3f": 1.0,
            "above_critical": above}  # fmt: skip


def test_the_note_of_a_flagged_row_names_the_last_row_only_where_it_is_there():
    with_critical = [_table_row("150", 150.0, True), _table_row("own_critical", 132.0, False)]
    without = [_table_row("10", 10.0, False), _table_row("150", 150.0, True)]
    for fmt in (table.format_markdown, table.format_latex):
        assert "(the last row)" in fmt(with_critical)
        text = fmt(without)
        assert "the last row" not in text
        assert table.NO_CRITICAL_ROW in text


def test_no_partial_record_is_left_by_agreement(workdir):
    """Asking the records changes nothing on disk."""
    path = _recorded_claims("x\n")
    before = sorted(os.listdir("results/.records"))
    assert integrity.agreement(str(path)) == (integrity.AS_WRITTEN, "claims")
    assert sorted(os.listdir("results/.records")) == before
    assert integrity.agreement("elsewhere/file.csv") == (integrity.UNRECORDED, None)


def test_a_legend_groups_failures_with_the_range_of_their_numbers():
    from brachistochrone.reporting import map_figures

    def failed(reason):
        return ("consistent", (0.1, 0.2), float("nan"), float("nan"), 1.0, True, reason)

    rows = [
        failed("critical energy: the disk detaches at 31.2371 J (min F_N |v_b| = -364 N m/s)"),
        failed("critical energy: the disk detaches at 19.4792 J (min F_N |v_b| = -295 N m/s)"),
        failed("critical energy: the disk detaches at 24.1 J (elsewhere)"),
        failed("critical energy: min_t F_N < 0 throughout, its largest value over E0"),
    ]
    label = map_figures._failure_key(rows).get_label()
    assert "the disk detaches at 19.4792–31.2371 J (3)" in label
    assert r"$\mathrm{min}_t\,F_N$ < 0 throughout, its largest value over $E_0$ (1)" in label
    assert "..." not in label


def test_symbols_become_mathtext_once():
    from brachistochrone.reporting.plotting import as_math

    assert as_math("E0c falls below 0.01 J at R = 0.1") == "$E_{0c}$ falls below 0.01 J at R = 0.1"
    assert as_math("min_t F_N < 0 near E0 = 12 J") == r"$\mathrm{min}_t\,F_N$ < 0 near $E_0$ = 12 J"
    assert as_math("$E_{0c}$ and E0_x") == "$E_{0c}$ and E0_x"  # set already, or another word


def test_the_summary_names_what_needs_the_direct_method(workdir):
    """casadi is an extra: a run without it says which findings need make direct (a system's
    run: its target with the run's config), until both the comparison and the multistart
    verdicts are there; then it counts the verdicts by outcome."""
    results = Path("results")
    assert summary._direct(results, None) == [summary.WITHOUT_DIRECT]
    assert summary._direct(results, "ring") == [summary.WITHOUT_DIRECT_SYSTEM]
    assert "ERRATUM entry 4" in summary.WITHOUT_DIRECT and "make direct" in summary.WITHOUT_DIRECT
    assert "snakemake -j2 direct" in summary.WITHOUT_DIRECT_SYSTEM
    for entry in (catalog.DIRECT_COMPARISON, catalog.DIRECT_MULTISTART_VERDICTS):
        path = Path(entry.pattern.format(results=results))
        assert summary._direct(results, None) == [summary.WITHOUT_DIRECT], path
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("made\n")
    (damaged,) = summary._direct(results, None)
    assert "does not read as its verdicts" in damaged
    row = dict.fromkeys(catalog.DIRECT_MULTISTART_VERDICTS.layout.columns, 0.0)
    rows = [
        {**row, "model": "consistent", "case": c, "outcome": o, "verdict": o}
        for c, o in (("10", "no lower t_f"), ("90", "no lower t_f"), ("critical", "no minimum"))
    ]
    catalog.DIRECT_MULTISTART_VERDICTS.write_rows(path, rows)
    (line,) = summary._direct(results, None)
    assert line.startswith("multistart of the direct method, 3 cases: 2 no lower t_f, 1 no minimum")
