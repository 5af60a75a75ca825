"""REPLICATION.md: written from the inputs, and never with a missing number."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from brachistochrone.reporting.replication import INPUTS, MissingNumber, write_report

ROOT = Path(__file__).resolve().parents[1]


def _csv(path: Path, header: str, *rows: str) -> str:
    path.write_text("\n".join([header, *rows]) + "\n")
    return str(path)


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
            "10,tf,0.8721,0.87209951,-0.005,PASSED",
            "critical,E0,203.322,203.3218828,-0.117,PASSED",
            "critical,tf,0.349594,0.3495935853,-0.415,PASSED",
        ),
        "variants": _csv(
            tmp_path / "v.csv",
            "case,E0,tf_as_printed,tf_consistent,tf_rel_diff",
            "10,10.0,0.8721,0.67,-0.2317",
        ),
        "transversality": _csv(
            tmp_path / "tr.csv",
            "model,case,E0,angle_deg,tf_rate_tangential,claim34_ratio_1,holds",
            "as_printed,10,10.0,9.2,0.026,0.25,False",
            "consistent,10,10.0,0.0,0.0,1.0,True",
        ),
        "direct": _csv(
            tmp_path / "d.csv",
            "model,case,tf_direct,tf_indirect,tf_diff,verdict,levels,intervals,converged,"
            "seconds,spin_share_initial,energy_after_first_interval,control_work,"
            "first_interval,tf_impulsive_limit",
            "as_printed,10,0.7532,0.8721,-0.1189,direct shorter,7,54,False,9.5,0.99999,39.9,"
            "29.9,1e-4,0.75310",
            "consistent,10,0.67002426,0.67002424,2.3e-08,agrees,3,75,True,4.2,0.1,10.0,0.0,"
            "0.01,nan",
        ),
        "claims": _csv(
            tmp_path / "cl.csv",
            "claim,paper,evidence,holds,where",
            "t_f falls as E0 rises,Table 1,all 7 rows,yes,",
        ),
        "sweep": _csv(
            tmp_path / "s.csv",
            "E0,tf,p1f,p2f,p3f,min_F_N,max_friction",
            "1.0,0.95,0.08,0.80,0.18,4.6,5.0",
            "100.0,0.54,0.9,1.86,2.0,350.0,1.0",
            "203.3,0.35,1.87,1.57,4.19,0.0,inf",
        ),
    }
    assert set(files) == set(INPUTS)
    figure = tmp_path / "fig.png"
    figure.write_bytes(b"\x89PNG not really")
    caption = tmp_path / "fig.rst"
    caption.write_text("**Figure X. A test figure.** It shows nothing.\n")
    return files, [str(figure)], [str(caption)]


def test_report_states_the_numbers(inputs, tmp_path):
    files, figures, captions = inputs
    out = tmp_path / "REPLICATION.md"
    write_report(files, figures, captions, out)
    text = out.read_text()
    assert "2 of 3 printed cells" not in text and "3 of 3 printed cells" in text
    assert "203.5000000 J as printed" in text and "250.2500000 J consistent" in text
    assert "23.17 %" in text
    assert "| as_printed | 10 | 0.75320000 | 0.87210000 |" in text
    assert "0.75310000" in text  # the impulsive limit
    assert "Figure X. A test figure." in text
    assert "p2(t_f) rises on [1, 100] J, falls on [100, 203.3] J" in text
    assert "k = 0.4 kg/s" in text


@pytest.mark.parametrize(
    ("key", "edit", "match"),
    [
        ("critical", lambda p: Path(p).unlink(), "file missing"),
        ("variants", lambda p: Path(p).write_text("case,E0\n10,10\n"), "tf_rel_diff"),
        (
            "direct",
            lambda p: Path(p).write_text(Path(p).read_text().replace(",0.75310", ",")),
            "tf_impulsive_limit",
        ),
        ("sweep", lambda p: Path(p).write_text("E0,tf\n"), "no rows"),
        (
            "critical",
            lambda p: Path(p).write_text(json.dumps({"params": {"R": 0.5, "k": 0.4}})),
            "E0c",
        ),
    ],
)
def test_report_fails_on_missing_number(inputs, tmp_path, key, edit, match):
    files, figures, captions = inputs
    edit(files[key])
    out = tmp_path / "REPLICATION.md"
    with pytest.raises(MissingNumber, match=match):
        write_report(files, figures, captions, out)
    assert not out.exists()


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
        + "    output:\n        'REPLICATION.md',\n"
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
