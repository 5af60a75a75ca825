"""The workflow as a module of a user's own Snakefile, as workflow/README.md shows it.

The Snakemake workflow catalog's usage: a folder of the user's holding only a ``Snakefile``
with the ``module`` block and a ``config/config.yaml`` of overrides, the repository a clone
beside it. Both files are taken from workflow/README.md (section "The workflow as a module"),
so the test follows what a user is told to write. The run must build Table 1 and its comparison with
the paper in the user's folder (the defaults filling in what the user's config leaves out,
the user's override reaching the jobs), print the summary from the user's ``onsuccess`` and
write nothing into the clone.
"""

from __future__ import annotations

import csv
import re
import subprocess
from pathlib import Path

import pytest
import sandbox

pytestmark = pytest.mark.workflow

SECTION = "## The workflow as a module"
TARGETS = ("paper_figures/table1.csv", "results/table1_vs_paper.csv")


def readme_blocks(section: str) -> dict[str, str]:
    """The fenced blocks of a section of workflow/README.md, by language (one each)."""
    readme = (sandbox.ROOT / "workflow" / "README.md").read_text()
    start = readme.index(section + "\n")
    end = readme.find("\n## ", start + len(section))
    body = readme[start : end if end >= 0 else None]
    return dict(re.findall(r"^```(\w+)\n(.*?)^```$", body, flags=re.M | re.S))


def tree_state(root: Path) -> dict[str, tuple[int, int]]:
    """Every file under ``root`` with its size and modification time, but Python's bytecode
    caches (Python's, not the workflow's: the jobs import the clone's package)."""
    return {
        str(p.relative_to(root)): (p.stat().st_size, p.stat().st_mtime_ns)
        for p in root.rglob("*")
        if p.is_file() and "__pycache__" not in p.parts
    }


@pytest.fixture(scope="module")
def deployed(tmp_path_factory):
    """The Snakefile and config of workflow/README.md in an empty folder with a clone in it,
    run for the targets; returns the user's folder, the clone's files before and after, the run."""
    base = tmp_path_factory.mktemp("module")
    user = base / "my-analysis"
    clone = sandbox.copy_repo(user / "replication")
    blocks = readme_blocks(SECTION)
    (user / "config").mkdir(parents=True)
    (user / "Snakefile").write_text(blocks["snakemake"])
    (user / "config" / "config.yaml").write_text(blocks["yaml"])
    before = tree_state(clone)
    # In the user's folder, with the clone's package importable (as workflow/README.md installs it).
    proc = subprocess.run(
        [str(sandbox.SNAKEMAKE), "-j2", *TARGETS],
        cwd=user,
        env=sandbox.env_for(clone),
        capture_output=True,
        text=True,
        timeout=900,
    )
    return user, before, tree_state(clone), proc


def test_readme_section_has_the_module_block_and_overrides_only():
    blocks = readme_blocks(SECTION)
    assert "module replication:" in blocks["snakemake"]
    assert '"replication/Snakefile"' in blocks["snakemake"]
    assert "use rule * from replication" in blocks["snakemake"]
    assert "energies" not in blocks["yaml"]  # the paper's seven cases come from the defaults


def test_module_builds_table1_and_its_comparison_in_the_users_folder(deployed):
    user, _before, _after, proc = deployed
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    for target in TARGETS:
        assert (user / target).is_file(), target
    with (user / "results" / "table1_vs_paper.csv").open() as fh:
        cells = list(csv.DictReader(fh))
    assert len(cells) == 29  # 7 rows x (t_f, p1, p2, p3) + the critical E0
    assert [c["verdict"] for c in cells] == ["holds"] * 29
    energies = [line.split(",")[0] for line in (user / TARGETS[0]).read_text().splitlines()[1:]]
    assert energies[:6] == ["10.0", "30.0", "60.0", "90.0", "150.0", "201.0"]


def test_users_override_reaches_the_jobs(deployed):
    """``solver.trajectory_points: 201`` of the user's config, the defaults' 2001 otherwise."""
    user, *_ = deployed
    for case in ("10", "critical"):
        lines = (user / "results" / "cases" / f"E0={case}" / "trajectory.csv").read_text()
        assert len(lines.splitlines()) == 1 + 201, case


def test_users_onsuccess_prints_the_summary(deployed):
    *_, proc = deployed
    assert "Summary of run 'paper' (finished):" in proc.stderr
    assert "Table 1 reproduced: 29 cells hold, 0 fail" in proc.stderr


def test_nothing_is_written_into_the_clone(deployed):
    _user, before, after, _proc = deployed
    assert before  # the clone's files were seen
    assert after == before
