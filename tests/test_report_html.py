"""The Snakemake report (``snakemake --report report.html``), as the run's summary and the
README recommend it, built with the runtime requirements only (what ``make replicate``
installs), holding every table and figure of the run; and rendered by a real browser."""

from __future__ import annotations

import re
import shutil
import subprocess

import pytest
import sandbox

from brachistochrone.core import catalog, run_plan

pytestmark = pytest.mark.workflow

#: Packages of requirements/dev.txt that the runtime-only Python must not see.
DEV_ONLY = ("pytest", "ruff", "snakefmt", "xdist", "casadi")
#: Flags of headless Chromium on this closed network (no background connections).
CHROMIUM_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--virtual-time-budget=10000",
)
#: The categories of the report (the rules' report() flags).
CATEGORIES = (
    "Findings",
    "Table 1",
    "Figures 2-6",
    "Realization by centrodes",
    "Audit",
    "The paper corrected (consistent)",
)


@pytest.fixture(scope="module")
def built(small_run, tmp_path_factory):
    """A copy of the small run and its report, built by the runtime-only Python."""
    repo = sandbox.clone(small_run, tmp_path_factory.mktemp("report") / "repo")
    python = sandbox.runtime_python(tmp_path_factory.mktemp("runtime") / "venv")
    proc = subprocess.run(
        [str(python), "-m", "snakemake", "--configfile", "test.yaml", "--report", "report.html"],
        cwd=repo,
        env=sandbox.env_for(repo),
        capture_output=True,
        text=True,
        timeout=600,
    )
    return repo, python, proc


def reported(repo) -> list[str]:
    """Every table and figure of the run that the report must show: the run's CSV tables and
    PNG figures of the catalog (not the per-case tables behind them), and its two reports."""
    trees = {"results": "as_printed", "results/variants/consistent": "consistent"}
    plan = run_plan.RunPlan("results", "paper_figures", trees, cases=())
    reports = {plan.path(catalog.REPLICATION), plan.path(catalog.ERRATUM)}
    return [
        p
        for p in run_plan.artifacts(plan, ("run", "compared", "tree", "figtree"))
        if (p.endswith((".csv", ".png")) or p in reports) and (repo / p).is_file()
    ]


def test_the_runtime_python_has_no_development_package(built):
    _repo, python, _proc = built
    for name in DEV_ONLY:
        found = subprocess.run([str(python), "-c", f"import {name}"], capture_output=True)
        assert found.returncode != 0, f"{name} is importable in the runtime-only Python"


def test_the_report_builds_from_the_runtime_requirements(built):
    repo, _python, proc = built
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    assert "Report created" in proc.stdout + proc.stderr
    assert (repo / "report.html").stat().st_size > 100_000


def test_the_report_holds_every_table_and_figure(built):
    repo, _python, _proc = built
    html = (repo / "report.html").read_text()
    expected = reported(repo)
    assert len(expected) >= 20, expected  # both papers' Table 1 and figures, the audit, reports
    missing = [p for p in expected if p.rsplit("/", 1)[-1] not in html]
    assert not missing, f"not in the report: {missing}"
    for category in CATEGORIES:
        assert category in html


@pytest.mark.skipif(
    shutil.which("chromium") is None, reason="no chromium (apt-get install chromium)"
)
def test_a_browser_renders_the_report(built, tmp_path):
    """Headless Chromium runs the report's scripts: its navigation shows every category."""
    repo, _python, _proc = built
    page = f"file://{repo / 'report.html'}"
    profile = f"--user-data-dir={tmp_path / 'profile'}"
    dom = subprocess.run(
        ["chromium", *CHROMIUM_FLAGS, profile, "--dump-dom", page],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert dom.returncode == 0, dom.stderr[-2000:]
    raw = (repo / "report.html").read_text()
    # the rendered page has elements its source does not: the navigation and the rule graph
    assert "<canvas" in dom.stdout and "<canvas" not in raw
    assert len(re.findall(r"<a\b", dom.stdout)) > len(re.findall(r"<a\b", raw))
    for category in CATEGORIES:
        assert category in dom.stdout
    shot = tmp_path / "report.png"
    subprocess.run(
        ["chromium", *CHROMIUM_FLAGS, profile, "--window-size=1400,1000",
         f"--screenshot={shot}", page],
        capture_output=True,
        timeout=120,
    )  # fmt: skip
    assert shot.is_file() and shot.stat().st_size > 20_000
