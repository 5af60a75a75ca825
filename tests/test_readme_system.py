"""The README's section "Your own system" is what the program does: its example is the system
of ``config/systems/offset-centre.yaml``, the numbers it quotes are those the command line
prints for it, and the refusals it quotes are, line for line, what the command line prints for
the bad files it names (run as a user runs them: a subprocess in the folder of the file).

The section's Snakemake command (``--config system=...``) is run by the workflow's own tests of
that key, not here.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys

import pytest
import yaml
from sandbox import ROOT, cli, snakemake

from brachistochrone.core.description import loads

SECTION = "## Your own system"
SYSTEM = ROOT / "config" / "systems" / "offset-centre.yaml"
#: The numbers the section quotes were printed by the native backend on the machine of the
#: benchmarks; scipy's backend (no C compiler) takes the same steps and agrees to ~1e-11 s
#: (the Quick start's promise), so they must hold to that, not to the last digit.
QUOTED_AGREEMENT = 1e-10
#: The bad files whose refusals the section quotes, each a change of the example's file text.
BAD = {
    "a mass law __import__('os')": ("mass: m0 - k*t,", "mass: __import__('os'),"),
    "an unknown symbol": ("mass: m0 - k*t,", "mass: m0 - kappa*t,"),
    "an unknown key": ("gravity: g\n", "gravity: g\ncolour: red\n"),
}


def section() -> str:
    readme = (ROOT / "README.md").read_text()
    start = readme.index(SECTION + "\n")
    end = readme.find("\n## ", start + len(SECTION))
    return readme[start:end]


def block(language: str) -> str:
    """The first fenced block of the section in ``language`` ('' for a plain block)."""
    lines = section().splitlines(keepends=True)
    fences = [i for i, line in enumerate(lines) if line.startswith("```")]
    for start, end in zip(fences[::2], fences[1::2], strict=True):  # opening, closing
        if lines[start].strip() == "```" + language:
            return "".join(lines[start + 1 : end])
    raise AssertionError(f"no {language or 'plain'} block in {SECTION!r}")


def without_prose(data):
    """A description's data without its words (``description`` keys), which the example trims."""
    if isinstance(data, dict):
        return {k: without_prose(v) for k, v in data.items() if k != "description"}
    if isinstance(data, list):
        return [without_prose(v) for v in data]
    return data


def test_the_example_is_the_offset_centre_system():
    example = block("yaml")
    assert without_prose(yaml.safe_load(example)) == without_prose(
        yaml.safe_load(SYSTEM.read_text())
    )
    desc = loads(example, source="README.md")  # valid as written
    assert desc.name == "offset-centre"


def quoted(name: str) -> float:
    """The number the section quotes for the JSON key ``name``."""
    return float(re.search(rf'`"{name}":\s+([-+0-9.e]+)`', section()).group(1))


@pytest.mark.slow  # the first call of a session may derive and compile the system (~15 s)
@pytest.mark.parametrize("command", ["solve 60", "critical"])
def test_the_quoted_numbers_are_printed(command):
    assert f"brachistochrone {command} --system config/systems/offset-centre.yaml" in section()
    proc = cli(*command.split(), "--system", str(SYSTEM))
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert out["success"] is True and out["system"]["name"] == "offset-centre"
    for key in ("tf",) if command.startswith("solve") else ("E0c", "t_star"):
        assert abs(out[key] - quoted(key)) <= QUOTED_AGREEMENT * abs(out[key]), key


def test_the_quoted_refusals_are_printed(tmp_path):
    lines = block("").splitlines()
    assert len(lines) == len(BAD)
    text = SYSTEM.read_text()
    printed = []
    for what, (old, new) in BAD.items():
        assert text.count(old) == 1, what
        (tmp_path / "bad.yaml").write_text(text.replace(old, new))
        proc = subprocess.run(
            [sys.executable, "-m", "brachistochrone", "solve", "60", "--system", "bad.yaml"],
            cwd=tmp_path,
            env={**os.environ, "PYTHONPATH": str(ROOT / "src")},
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert proc.returncode == 2, (what, proc.stderr)
        assert proc.stdout == "" and len(proc.stderr.splitlines()) == 1, (what, proc.stderr)
        printed.append(proc.stderr.strip())
    assert printed == lines


def test_the_quoted_workflow_refusal_is_printed():
    """The section's refusal by the workflow (its ``text`` block) is what ``snakemake`` prints
    for the value it names, before any job (a dry run of the repository itself)."""
    quoted = block("text").splitlines()
    proc = snakemake(
        ROOT, "-n", "--config", "system=config/systems/offset-centre.yaml", "run=offset",
        "params={m_B: -1}", "energies=[30]", timeout=120,
    )  # fmt: skip
    assert proc.returncode != 0
    printed = [line for line in proc.stderr.splitlines() if line.strip()]
    assert quoted and all(line in printed for line in quoted), (quoted, proc.stderr[-2000:])
