"""REPLICATION.md: numbers from the inputs, prose from the template, never a missing number."""

from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from brachistochrone.core.verdicts import FAILS, HOLDS, VERDICTS
from brachistochrone.pipeline.deps import package_sources
from brachistochrone.reporting import replication
from brachistochrone.reporting.replication import (
    INPUTS,
    TEMPLATE,
    MissingNumber,
    collect_numbers,
    render,
    write_report,
)

ROOT = Path(__file__).resolve().parents[1]


def _csv(path: Path, header: str, *rows: str) -> str:
    path.write_text("\n".join([header, *rows]) + "\n")
    return str(path)


DIRECT_HEADER = (
    "model,case,tf_direct,tf_indirect,tf_diff,tf_rel_diff,levels,intervals,mesh_verdict,"
    "verdict,outcome,spin_share_initial,energy_after_first_interval,control_work,"
    "first_interval,tf_impulsive_limit"
)
DIRECT_SHORTER = (
    "as_printed,10,0.7532,0.8721,-0.1189,-0.1363,7,54,fails,fails,direct shorter,0.99999,"
    "39.9,29.9,1e-4,0.75310"
)
DIRECT_AGREES = (
    "consistent,10,0.67002426,0.67002424,2.3e-08,3.4e-08,3,75,holds,holds,agrees,0.1,10.0,"
    "0.0,0.01,nan"
)


@pytest.fixture
def inputs(tmp_path):
    """A small, complete and consistent set of report inputs (not real results)."""
    params = {"R": 0.5, "k": 0.4}
    (tmp_path / "c.json").write_text(json.dumps({"E0c": 203.5, "params": params}))
    (tmp_path / "cv.json").write_text(json.dumps({"E0c": 250.25, "params": params}))
    files = {
        "critical": str(tmp_path / "c.json"),
        "critical_variant": str(tmp_path / "cv.json"),
        "table1_vs_paper": _csv(
            tmp_path / "t1.csv",
            "case,cell,paper,regenerated,last_digit_units,verdict",
            "10,tf,0.8721,0.87209951,-0.005,holds",
            "critical,E0,203.322,203.3218828,-0.117,holds",
            "critical,tf,0.349594,0.3495935853,-0.415,holds",
        ),
        "variants": _csv(
            tmp_path / "v.csv",
            "case,E0,tf_as_printed,tf_consistent,tf_rel_diff",
            "10,10.0,0.8721,0.67,-0.2317",
        ),
        "transversality": _csv(
            tmp_path / "tr.csv",
            "model,case,E0,angle_deg,tf_rate_tangential,claim34_ratio_1,verdict",
            "as_printed,10,10.0,9.2,0.026,0.25,fails",
            "consistent,10,10.0,0.0,0.0,1.0,holds",
        ),
        "direct": _csv(tmp_path / "d.csv", DIRECT_HEADER, DIRECT_SHORTER, DIRECT_AGREES),
        "claims": _csv(
            tmp_path / "cl.csv",
            "claim,paper,evidence,verdict,where",
            "t_f falls as E0 rises,Table 1,all 7 rows,holds,",
            "the friction coefficient |F_T|/F_N grows,Fig. 4,a pipe | here,fails,nowhere",
        ),
        "sweep": _csv(
            tmp_path / "s.csv",
            "E0,tf,p1f,p2f,p3f,min_F_N,max_friction",
            "1.0,0.95,0.08,0.80,0.18,4.6,5.0",
            "100.0,0.54,0.9,1.86,2.0,350.0,1.0",
            "203.3,0.35,1.87,1.57,4.19,0.0,inf",
        ),
        "realization": _csv(
            tmp_path / "r.csv",
            "model,case,E0,tf,t_rolled,rolled_minus_tf,max_position_error_m,max_angle_error_rad,"
            "min_F_N_rolled,detaches",
            "as_printed,10,10.0,0.87,0.70,-0.17,1e-15,2e-16,15.4,False",
            "as_printed,201,201.0,0.35,0.32,-0.03,1e-15,3e-16,-33.1,True",
            "consistent,10,10.0,0.67,0.67,-7.8e-13,8e-16,2e-16,56.5,False",
            "consistent,201,201.0,0.32,0.32,9.1e-14,2e-16,2e-16,-770.6,True",
        ),
    }
    assert set(files) == set(INPUTS)
    figure = tmp_path / "fig.png"
    figure.write_bytes(b"\x89PNG not really")
    caption = tmp_path / "fig.rst"
    caption.write_text("**Figure X. A test figure.** It shows nothing.\n")
    return files, [str(figure)], [str(caption)]


def _flat(text: str) -> str:
    """The text with its line breaks as spaces (the template wraps its paragraphs)."""
    return " ".join(text.split())


def _write(inputs, tmp_path):
    files, figures, captions = inputs
    out, numbers = tmp_path / "REPLICATION.md", tmp_path / "numbers.json"
    write_report(files, figures, captions, out, numbers)
    return out.read_text(), json.loads(numbers.read_text())


def test_report_states_the_numbers(inputs, tmp_path):
    text, _ = _write(inputs, tmp_path)
    assert "2 of 3 printed cells" not in text and "3 of 3 printed cells" in text
    assert "203.5000000 J as printed" in text and "250.2500000 J consistent" in text
    assert "23.17 %" in text
    assert "| as_printed | 10 | 0.75320000 | 0.87210000 |" in text
    assert "0.75310000" in text  # the impulsive limit
    assert "Figure X. A test figure." in text
    assert "p2(t_f) rises on [1, 100] J, falls on [100, 203.3] J" in text
    assert "k = 0.4 kg/s" in text
    # the findings summarise the direct method's margin, relative and absolute
    flat = _flat(text)
    assert "shorter in 1 of 1, by 0.119 to 0.119 s (13.6 % to 13.6 % of the indirect t_f)" in flat
    assert "- fails: the friction coefficient |F_T|/F_N grows; nowhere." in text


def test_verdicts_are_the_words_of_core_verdicts(inputs, tmp_path):
    text, _ = _write(inputs, tmp_path)
    for old in ("PASSED", "FAILED", "| yes |", "| no |", "True", "False"):
        assert old not in text
    assert "| 10 | tf | 0.8721 | 0.87209951 | -0.005 | holds |" in text
    assert "| fails | direct shorter | 7 / 54 | fails |" in text
    assert "| holds | agrees | 3 / 75 | holds |" in text
    assert "`holds`, `fails` or `not evaluated`" in text


def test_table_cells_escape_pipes(inputs, tmp_path):
    """A claim quoting |F_T|/F_N does not split its Markdown table row."""
    text, _ = _write(inputs, tmp_path)
    row = next(line for line in text.splitlines() if line.startswith("| the friction"))
    assert row.count("|") - row.count(r"\|") == 5  # four cells


def test_numbers_file_holds_what_the_report_states(inputs, tmp_path):
    text, numbers = _write(inputs, tmp_path)
    files, figures, captions = inputs
    assert numbers == json.loads(json.dumps(collect_numbers(files, figures, captions)))
    assert numbers["table1"]["verdicts"] == {HOLDS: 3, FAILS: 0, "not evaluated": 0}
    assert numbers["direct"]["models"][0]["shorter_by_rel"] == {"min": 0.1363, "max": 0.1363}
    assert numbers["units"]["E0_difference"] == pytest.approx(203.322 - 203.5)
    assert numbers["sweep"]["unbounded_points"] == 1
    assert render(numbers) == text


def test_same_inputs_give_the_same_bytes(inputs, tmp_path):
    files, figures, captions = inputs
    outputs = []
    for run in ("a", "b"):
        report, numbers = tmp_path / f"{run}.md", tmp_path / f"{run}.json"
        write_report(files, figures, captions, report, numbers)
        outputs.append((report.read_bytes(), numbers.read_bytes()))
    assert outputs[0] == outputs[1]
    assert b"NaN" not in outputs[0][1] and b"Infinity" not in outputs[0][1]


def _sections(text: str) -> list[str]:
    return re.findall(r"^## .+$", text, flags=re.MULTILINE)


def test_template_renders_every_section(inputs, tmp_path):
    sections = _sections(TEMPLATE.read_text())
    assert len(sections) >= 9
    text, _ = _write(inputs, tmp_path)
    assert _sections(text) == sections


def test_direct_section_without_a_shorter_case(inputs, tmp_path):
    """Only agreeing direct solves: no impulsive-limit table, every section still there."""
    files, _, _ = inputs
    _csv(Path(files["direct"]), DIRECT_HEADER, DIRECT_AGREES)
    text, numbers = _write(inputs, tmp_path)
    assert numbers["direct"]["shorter"] == [] and numbers["direct"]["max_tf_above_limit"] is None
    assert "impulsive limit" not in text
    assert _sections(text) == _sections(TEMPLATE.read_text())


#: Traces of an empty or unformatted value in a rendered sentence.
EMPTY = [
    r"\bNone\b",
    r"\bnan\b",
    r"\binf\b",
    r"\{\{|\}\}|\{%",
    r"\|\s*\|",  # an empty table cell
    r"\(\s*\)",
    r"\[\s*,|,\s*\]",
    r"\S  +\S",  # a gap where a value was
    r" [,.;:]",  # a value missing before punctuation
    r"\d\.\d{10,}",  # a float printed without a filter
]


def test_no_sentence_with_an_empty_value(inputs, tmp_path):
    text, _ = _write(inputs, tmp_path)
    for line in text.splitlines():
        if line.startswith("|---"):
            continue
        for pattern in EMPTY:
            assert not re.search(pattern, line), f"{pattern!r} in: {line}"


@pytest.mark.parametrize(
    ("edit", "match"),
    [
        (lambda n: n["variants"].update(R=None), "None"),
        (lambda n: n["variants"].update(R="0.5"), "not a number"),
        (lambda n: n["table1"]["cells"][0].update(case=""), "empty value"),
        (lambda n: n["sweep"].update(points=float(n["sweep"]["points"])), "with a filter"),
        (lambda n: n.pop("claims"), "claims"),
    ],
)
def test_template_refuses_an_empty_or_raw_value(inputs, edit, match):
    """Rendering fails, naming the value, rather than write an empty or unformatted one."""
    files, figures, captions = inputs
    numbers = collect_numbers(files, figures, captions)
    edit(numbers)
    with pytest.raises(Exception, match=match):
        render(numbers)


@pytest.mark.parametrize(
    ("name", "args", "text"),
    [
        ("fixed", (0.8721, 6), "0.872100"),
        ("signed", (0.427, 3), "+0.427"),
        ("sig", (203.3218828, 4), "203.3"),
        ("sci", (2.33e-8, 2), "+2.33e-08"),
        ("pct", (0.2317, 2), "23.17 %"),
        ("cell", ("|F_T|",), r"\|F_T\|"),
    ],
)
def test_filters(name, args, text):
    assert replication.FILTERS[name](*args) == text


@pytest.mark.parametrize("value", [None, math.nan, math.inf, True, "1.0"])
def test_number_filters_refuse_what_is_not_a_finite_number(value):
    with pytest.raises(ValueError, match="report template"):
        replication.fixed(value, 3)


def _bad_verdict(path):
    Path(path).write_text(Path(path).read_text().replace(",holds", ",PASSED", 1))


@pytest.mark.parametrize(
    ("key", "edit", "match"),
    [
        ("critical", lambda p: Path(p).unlink(), "c.json: file missing"),
        (
            "variants",
            lambda p: Path(p).write_text("case,E0,tf_as_printed,tf_consistent\n10,10,0.8,0.6\n"),
            "v.csv: column 'tf_rel_diff'",
        ),
        (
            "direct",
            lambda p: Path(p).write_text(Path(p).read_text().replace(",0.75310", ",")),
            "d.csv: column 'tf_impulsive_limit'",
        ),
        (
            "direct",
            lambda p: Path(p).write_text(Path(p).read_text().replace(",7,", ",,")),
            "d.csv: column 'levels'",
        ),
        ("sweep", lambda p: Path(p).write_text("E0,tf\n"), "s.csv: no rows"),
        (
            "critical",
            lambda p: Path(p).write_text(json.dumps({"params": {"R": 0.5, "k": 0.4}})),
            "c.json: key 'E0c'",
        ),
        ("table1_vs_paper", _bad_verdict, "t1.csv: column 'verdict': 'PASSED' is not a verdict"),
        ("claims", _bad_verdict, "cl.csv: column 'verdict'"),
        (
            "transversality",
            lambda p: Path(p).write_text(Path(p).read_text().replace("verdict", "holds")),
            "tr.csv: column 'verdict' missing",
        ),
    ],
)
def test_report_fails_on_missing_number(inputs, tmp_path, key, edit, match):
    files, figures, captions = inputs
    edit(files[key])
    out, numbers = tmp_path / "REPLICATION.md", tmp_path / "numbers.json"
    with pytest.raises(MissingNumber, match=match):
        write_report(files, figures, captions, out, numbers)
    assert not out.exists() and not numbers.exists()


def test_report_fails_on_a_missing_figure_or_caption(inputs, tmp_path):
    files, figures, captions = inputs
    Path(captions[0]).unlink()
    with pytest.raises(MissingNumber, match="fig.rst: caption file missing"):
        collect_numbers(files, figures, captions)
    Path(figures[0]).unlink()
    with pytest.raises(MissingNumber, match="fig.png: figure missing"):
        collect_numbers(files, figures, captions)


def test_the_template_is_a_source_of_the_report_rule():
    """Editing the prose re-runs the report (PACKAGE_DATA counts in the rule's package input)."""
    script = ROOT / "workflow" / "scripts" / "replication_report.py"
    sources = package_sources(script, ROOT / "src" / "brachistochrone")
    assert str(TEMPLATE) in sources
    assert all(w in VERDICTS for w in (HOLDS, FAILS))


@pytest.mark.workflow
def test_report_rule_fails_on_missing_number(inputs, tmp_path):
    """The workflow's own script, run by Snakemake, fails the job and leaves no report."""
    files, figures, captions = inputs
    Path(files["direct"]).write_text(Path(files["direct"]).read_text().replace("0.7532", ""))
    lines = [f"        {k}={v!r}," for k, v in files.items()]
    script = ROOT / "workflow" / "scripts" / "replication_report.py"
    (tmp_path / "Snakefile").write_text(
        "rule replication_report:\n    input:\n"
        + "\n".join(lines)
        + f"\n        figures={figures!r},\n        captions={captions!r},\n"
        + "    output:\n        report='REPLICATION.md',\n        numbers='numbers.json',\n"
        + "    log:\n        'report.log',\n"
        + f"    script:\n        {str(script)!r}\n"
    )
    proc = subprocess.run(
        [str(Path(sys.executable).with_name("snakemake")), "-j1", "REPLICATION.md"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT / "src")},
    )
    assert proc.returncode != 0
    assert "MissingNumber" in proc.stderr and "tf_direct" in proc.stderr
    assert "tf_direct" in (tmp_path / "report.log").read_text()
    assert not (tmp_path / "REPLICATION.md").exists()
    assert not (tmp_path / "numbers.json").exists()
