"""The pipeline, run for real in a temporary copy of the repository."""

from __future__ import annotations

import csv
import json
import subprocess
from pathlib import Path

import pytest
import sandbox

pytestmark = pytest.mark.workflow


def run(cwd: Path, *args: str) -> subprocess.CompletedProcess:
    return sandbox.snakemake(cwd, *args)


#: What the default run of the tests builds: Table 1 against the paper and what the README's
#: findings are read from (brachistochrone.reporting.readme). The figures and the report are
#: left out: the small run (conftest) builds them with every rule; here they would add a third
#: of the run's time and check nothing more.
DEFAULT_TARGETS = [
    "paper_figures/table1.csv",
    *(
        f"results/{name}"
        for name in (
            "critical_energy.json",
            "variants/consistent/critical_energy.json",
            "table1_vs_paper.csv",
            "claims.csv",
            "variants.csv",
            "transversality.csv",
            "sweep_energy.csv",
            "realization.csv",
        )
    ),
]


@pytest.fixture(scope="module")
def default_run(tmp_path_factory):
    """The default config (the paper's seven cases, both models) up to its tables."""
    repo = sandbox.copy_repo(tmp_path_factory.mktemp("default"))
    proc = run(repo, *DEFAULT_TARGETS)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return repo, proc


def test_table1_matches_paper_on_default_config(default_run):
    """Regression of Table 1 against the paper (Table 1, after eq. 41), to one last digit."""
    repo, proc = default_run
    with (repo / "results" / "table1_vs_paper.csv").open() as fh:
        cells = list(csv.DictReader(fh))
    assert len(cells) == 29  # 7 rows x (t_f, p1, p2, p3) + the critical E0
    assert all(c["verdict"] == "holds" for c in cells)
    out = proc.stdout + proc.stderr
    assert "Table 1 cells: 29 holds, 0 fails" in out
    # the run ends with its summary, Table 1's verdict last (Snakemake adds two lines: the log
    # file and the elapsed time)
    last = out.rstrip().splitlines()[-4:]
    assert any(line.startswith("Table 1 reproduced: 29 cells hold, 0 fail") for line in last)
    crit = json.loads((repo / "results" / "critical_energy.json").read_text())
    assert f"{crit['E0c']:.3f}" == "203.322"


def test_table1_columns_and_order(default_run):
    repo, _ = default_run
    lines = (repo / "paper_figures" / "table1.csv").read_text().splitlines()
    assert lines[0] == "E0,tf,p1f,p2f,p3f"
    energies = [float(line.split(",")[0]) for line in lines[1:]]
    assert energies[:6] == [10.0, 30.0, 60.0, 90.0, 150.0, 201.0]
    assert 203.3 < energies[6] < 203.4


def test_readme_findings_are_the_default_runs(default_run):
    """The README states the findings of exactly this run (make readme writes them)."""
    from brachistochrone.reporting.readme import BEGIN, END, findings

    repo, _ = default_run
    readme = (sandbox.ROOT / "README.md").read_text()
    committed = readme[readme.index(BEGIN) : readme.index(END) + len(END)] + "\n"
    assert findings(repo / "results") == committed


def test_second_run_does_nothing(default_run):
    repo, _ = default_run
    proc = run(repo, "-n", *DEFAULT_TARGETS)
    assert proc.returncode == 0
    assert "Nothing to be done" in proc.stdout + proc.stderr


def test_other_energies_build_the_table_alone(tmp_path):
    repo = sandbox.copy_repo(tmp_path)
    (repo / "my.yaml").write_text("energies: [150, 12.5]\n")
    proc = run(repo, "paper_figures/table1.csv", "--configfile", "my.yaml")
    assert proc.returncode == 0, proc.stderr[-3000:]
    lines = (repo / "paper_figures" / "table1.csv").read_text().splitlines()
    assert [line.split(",")[0] for line in lines[1:]] == ["150.0", "12.5"]
    assert not (repo / "results" / "critical_energy.json").exists()  # not needed, not built
