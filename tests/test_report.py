"""REPLICATION.md: numbers from the inputs, prose from the template, never a missing number.

Every section of the report has its tests of numbers and of missing inputs; hence longer than
the house's ~300 lines."""

from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from brachistochrone.core import catalog
from brachistochrone.core.layouts import ArtifactError
from brachistochrone.core.solver_setting import DEFAULT_SOLVER
from brachistochrone.core.verdicts import FAILS, HOLDS, VERDICTS
from brachistochrone.pipeline.deps import package_sources
from brachistochrone.reporting import formatting
from brachistochrone.reporting.numbers import INPUTS, MissingNumber, collect
from brachistochrone.reporting.rendering import TEMPLATE, render, write_report

ROOT = Path(__file__).resolve().parents[1]


def _rows(entry, path: Path, *rows: dict) -> str:
    """A table of ``entry``'s layout: the given cells, 0.0 in every other number column."""
    full = [{c: row.get(c, 0.0) for c in entry.columns} for row in rows]
    entry.write_rows(path, full)
    return str(path)


def _direct(model, case, tf_direct, tf_indirect, tf_diff, rel, levels, intervals, verdict,
            outcome, spin, energy, work, first, limit) -> dict:  # fmt: skip
    return dict(
        model=model, case=case, tf_direct=tf_direct, tf_indirect=tf_indirect, tf_diff=tf_diff,
        tf_rel_diff=rel, levels=levels, intervals=intervals, mesh_verdict=verdict,
        verdict=verdict, outcome=outcome, spin_share_initial=spin,
        energy_after_first_interval=energy, control_work=work, first_interval=first,
        tf_impulsive_limit=limit,
    )  # fmt: skip


DIRECT_SHORTER = _direct(
    "as_printed", "10", 0.7532, 0.8721, -0.1189, -0.1363, 7, 54, "fails", "direct shorter",
    0.99999, 39.9, 29.9, 1e-4, 0.75310,
)  # fmt: skip
DIRECT_AGREES = _direct(
    "consistent", "10", 0.67002426, 0.67002424, 2.3e-08, 3.4e-08, 3, 75, "holds", "agrees",
    0.1, 10.0, 0.0, 0.01, math.nan,
)  # fmt: skip


@pytest.fixture
def inputs(tmp_path):
    """A small, complete and consistent set of report inputs (not real results), each written
    by its catalog entry."""
    params = {"R": 0.5, "k": 0.4}
    critical = dict(t_star=0.18, F_N_min=0.0, tf=0.35, p_final=[1.0, 1.0, 4.0], params=params)
    critical.update(DEFAULT_SOLVER.as_record("native"))
    catalog.CRITICAL_ENERGY.write(tmp_path / "c.json", {"E0c": 203.5, **critical})
    catalog.CRITICAL_ENERGY.write(tmp_path / "cv.json", {"E0c": 250.25, **critical})
    cell = ("case", "cell", "paper", "regenerated", "last_digit_units", "verdict")
    files = {
        "critical": str(tmp_path / "c.json"),
        "critical_variant": str(tmp_path / "cv.json"),
        "table1_vs_paper": _rows(
            catalog.TABLE1_VS_PAPER,
            tmp_path / "t1.csv",
            dict(zip(cell, ("10", "tf", "0.8721", 0.87209951, "-0.005", "holds"), strict=True)),
            dict(
                zip(
                    cell, ("critical", "E0", "203.322", 203.3218828, "-0.117", "holds"), strict=True
                )
            ),  # fmt: skip
            dict(
                zip(
                    cell,
                    ("critical", "tf", "0.349594", 0.3495935853, "-0.415", "holds"),
                    strict=True,
                )
            ),  # fmt: skip
        ),
        "variants": _rows(
            catalog.VARIANTS,
            tmp_path / "v.csv",
            dict(case="10", E0=10.0, tf_as_printed=0.8721, tf_consistent=0.67, tf_rel_diff=-0.2317),
        ),
        "transversality": _rows(
            catalog.TRANSVERSALITY,
            tmp_path / "tr.csv",
            dict(
                model="as_printed",
                case="10",
                E0=10.0,
                angle_deg=9.2,
                tf_rate_tangential=0.026,
                claim34_ratio_1=0.25,
                verdict="fails",
            ),
            dict(
                model="consistent",
                case="10",
                E0=10.0,
                angle_deg=0.0,
                tf_rate_tangential=0.0,
                claim34_ratio_1=1.0,
                verdict="holds",
            ),
        ),  # fmt: skip
        "direct": _rows(
            catalog.DIRECT_COMPARISON, tmp_path / "d.csv", DIRECT_SHORTER, DIRECT_AGREES
        ),
        "multistart": _rows(
            catalog.DIRECT_MULTISTART_VERDICTS,
            tmp_path / "ms.csv",
            dict(
                model="as_printed",
                case="10",
                E0=10.0,
                tf_extremal=0.8721,
                starts=12,
                failed=3,
                best_start=4,
                best_tf=0.7532,
                bound=0.1189,
                outcome="no minimum",
                verdict="no minimum: a lower t_f approaches the impulsive limit 0.753100000 s",
            ),
            dict(
                model="consistent",
                case="10",
                E0=10.0,
                tf_extremal=0.67,
                starts=12,
                failed=0,
                best_start=0,
                best_tf=0.67,
                outcome="no lower t_f",
                verdict="no start found a lower t_f than the extremal beyond the mesh error "
                "(bound 0 s)",
            ),
        ),  # fmt: skip
        "claims": _rows(
            catalog.CLAIMS,
            tmp_path / "cl.csv",
            dict(
                claim="t_f falls as E0 rises",
                paper="Table 1",
                evidence="all 7 rows",
                verdict="holds",
                where="",
            ),
            dict(
                claim="the friction coefficient |F_T|/F_N grows",
                paper="Fig. 4",
                evidence="a pipe | here",
                verdict="fails",
                where="nowhere",
            ),
        ),  # fmt: skip
        "sweep": _rows(
            catalog.SWEEP,
            tmp_path / "s.csv",
            dict(E0=1.0, tf=0.95, p1f=0.08, p2f=0.80, p3f=0.18, min_F_N=4.6, max_friction=5.0),
            dict(E0=100.0, tf=0.54, p1f=0.9, p2f=1.86, p3f=2.0, min_F_N=350.0, max_friction=1.0),
            dict(
                E0=203.3, tf=0.35, p1f=1.87, p2f=1.57, p3f=4.19, min_F_N=0.0, max_friction=math.inf
            ),
        ),  # fmt: skip
        "realization": _rows(
            catalog.REALIZATION,
            tmp_path / "r.csv",
            *(
                dict(
                    model=m,
                    case=c,
                    E0=e,
                    tf=tf,
                    t_rolled=tr,
                    rolled_minus_tf=d,
                    max_position_error_m=pe,
                    max_angle_error_rad=ae,
                    min_F_N_rolled=f,
                    detaches=det,
                )
                for m, c, e, tf, tr, d, pe, ae, f, det in (
                    ("as_printed", "10", 10.0, 0.87, 0.70, -0.17, 1e-15, 2e-16, 15.4, False),
                    ("as_printed", "201", 201.0, 0.35, 0.32, -0.03, 1e-15, 3e-16, -33.1, True),
                    ("consistent", "10", 10.0, 0.67, 0.67, -7.8e-13, 8e-16, 2e-16, 56.5, False),
                    ("consistent", "201", 201.0, 0.32, 0.32, 9.1e-14, 2e-16, 2e-16, -770.6, True),
                )
            ),
        ),  # fmt: skip
        "parameter_fit": _rows(
            catalog.PARAMETER_FIT,
            tmp_path / "fit.csv",
            *(
                dict(param=n, paper=v, estimate=e, std=s, identifiable=i)
                for n, v, e, s, i in (
                    ("M", 20.0, 19.9999, math.inf, False),
                    ("m0", 10.0, 10.00005, math.inf, False),
                    ("g", 9.80665, 9.806647, 2.6e-06, True),
                    ("M + 2 m0", 40.0, 39.9998, 6.7e-05, True),
                )
            ),
        ),  # fmt: skip
        "parameter_directions": _rows(
            catalog.PARAMETER_DIRECTIONS,
            tmp_path / "dirs.csv",
            dict(rank=1, singular_value=1.6e7, separable=True, combination="+1.000 dg/g", g=1.0),
            dict(
                rank=2,
                singular_value=4e-9,
                separable=False,
                combination="+0.707 dM/M -0.707 dm0/m0",
                M=0.707,
                m0=-0.707,
            ),
        ),  # fmt: skip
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
    # the fit: which g the table was computed with, read off the estimate and its error
    assert "computed with g = 9.80665, not 9.81 (1290 standard errors away)" in flat


def test_report_states_the_multistart_verdicts(inputs, tmp_path):
    text, numbers = _write(inputs, tmp_path)
    assert "### Multistart: is the extremal the minimum?" in text
    assert (
        "| as_printed | 10 | 12 | 3 | no minimum: a lower t_f approaches the impulsive limit "
        "0.753100000 s |"
    ) in text
    assert "- `consistent`: 12 starts over 1 cases, 0 failed; no lower t_f in 1." in _flat(text)
    assert numbers["multistart"]["models"][0]["failed"] == 3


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
    assert numbers == json.loads(json.dumps(collect(files, figures, captions)))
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
    _rows(catalog.DIRECT_COMPARISON, Path(files["direct"]), DIRECT_AGREES)
    del files["multistart"]  # its verdicts name the impulsive limit too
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
    numbers = collect(files, figures, captions)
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
    assert formatting.FILTERS[name](*args) == text


@pytest.mark.parametrize("value", [None, math.nan, math.inf, True, "1.0"])
def test_number_filters_refuse_what_is_not_a_finite_number(value):
    with pytest.raises(ValueError, match="report template"):
        formatting.fixed(value, 3)


def _bad_verdict(path):
    Path(path).write_text(Path(path).read_text().replace(",holds", ",PASSED", 1))


def _replace(old: str, new: str):
    def edit(path):
        Path(path).write_text(Path(path).read_text().replace(old, new, 1))

    return edit


@pytest.mark.parametrize(
    ("key", "edit", "match"),
    [
        ("critical", lambda p: Path(p).unlink(), "c.json: cannot be read"),
        (
            "variants",
            lambda p: Path(p).write_text("case,E0,tf_as_printed,tf_consistent\n10,10,0.8,0.6\n"),
            "v.csv: has the columns case, E0, tf_as_printed, tf_consistent; expected",
        ),
        # a shorter case without its impulsive limit: a number the report cannot give
        ("direct", _replace(",0.7531,", ",nan,"), "d.csv: as_printed 10: no impulsive limit"),
        ("direct", _replace(",7,", ",,"), "d.csv: line 2: levels is empty"),
        (
            "sweep",
            lambda p: Path(p).write_text(",".join(catalog.SWEEP.columns) + "\n"),
            "s.csv: has no data rows",
        ),  # fmt: skip
        ("critical", lambda p: Path(p).write_text('{"params": {"R": 0.5}}'), "c.json: has no key"),
        ("table1_vs_paper", _bad_verdict, "t1.csv: line 2: verdict: 'PASSED' is not a verdict"),
        ("claims", _bad_verdict, "cl.csv: line 2: verdict"),
        ("transversality", _replace("verdict", "holds"), "tr.csv: has the columns"),
    ],
)
def test_report_fails_on_missing_number(inputs, tmp_path, key, edit, match):
    """A damaged input (ArtifactError) or a number it cannot give (MissingNumber, a kind of
    it): the report fails naming the file and the problem, and writes nothing."""
    files, figures, captions = inputs
    edit(files[key])
    out, numbers = tmp_path / "REPLICATION.md", tmp_path / "numbers.json"
    with pytest.raises(ArtifactError, match=match):
        write_report(files, figures, captions, out, numbers)
    assert not out.exists() and not numbers.exists()


def test_report_fails_on_a_missing_figure_or_caption(inputs, tmp_path):
    files, figures, captions = inputs
    Path(captions[0]).unlink()
    with pytest.raises(MissingNumber, match="fig.rst: caption file missing"):
        collect(files, figures, captions)
    Path(figures[0]).unlink()
    with pytest.raises(MissingNumber, match="fig.png: figure missing"):
        collect(files, figures, captions)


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
    _replace(",0.7532,", ",,")(files["direct"])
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
    assert "ArtifactError" in proc.stderr and "tf_direct is empty" in proc.stderr
    assert "tf_direct" in (tmp_path / "report.log").read_text()
    assert not (tmp_path / "REPLICATION.md").exists()
    assert not (tmp_path / "numbers.json").exists()


def test_without_the_direct_method_its_section_says_not_evaluated(inputs, tmp_path):
    """The default run has no direct method (an optional extra): the report says so and how to
    run it, every section is still there, and no number of it is invented."""
    files, figures, captions = inputs
    del files["direct"]
    text, numbers = _write((files, figures, captions), tmp_path)
    assert numbers["direct"] is None and "direct" not in numbers["sources"]
    assert "not evaluated in this run" in _flat(text) and "make direct" in text
    assert "| as_printed | 10 | 0.75320000" not in text
    assert _sections(text) == _sections(TEMPLATE.read_text())
