"""The README's commands are tests: every command of its section "Running parts of it", as
written, each in its own copy of a finished default run.

The commands are read from the section's fenced bash block, so the test follows the README.
``.venv/bin/`` is this test's venv (a link ``.venv`` in each copy to it); the jobs import the
copy's package (``PYTHONPATH``, tests/sandbox.py). A command that names a file of the user's
(``--configfile my.yaml``) gets one first (:data:`USER_FILES`). Each must end with status 0,
and a Snakemake command that names its targets must leave them on disk.
"""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
import time
from pathlib import Path

import pytest
import sandbox

pytestmark = pytest.mark.workflow

SECTION = "## Running parts of it"
#: The files of the user's that the section's commands name, as a user would write them: a run
#: of its own (other energies are no other physics, but a name keeps the paper's run apart).
USER_FILES = {"my.yaml": "run: mine\nenergies: [60]\n"}
#: The venv whose ``bin/`` the README's ``.venv/bin/`` stands for: this test's.
VENV = Path(sys.executable).parent.parent


def section_commands(section: str = SECTION) -> list[str]:
    """The commands of the first fenced bash block of a README section, comments stripped."""
    readme = (sandbox.ROOT / "README.md").read_text()
    start = readme.index(section + "\n")
    block = re.search(r"^```bash\n(.*?)^```$", readme[start:], flags=re.M | re.S)
    assert block, f"no bash block in {section!r}"
    lines = (re.sub(r"\s+#.*$", "", line).strip() for line in block.group(1).splitlines())
    return [line for line in lines if line]


COMMANDS = section_commands()


def named_targets(command: str) -> list[str]:
    """The files a ``snakemake`` command names as targets (arguments that are paths)."""
    words = shlex.split(command)
    if not words[0].endswith("/snakemake"):
        return []
    targets, skip = [], False
    for word in words[1:]:
        if skip:
            skip = False
        elif word.startswith("-"):
            skip = word in ("--config", "--configfile", "-j")
        elif "/" in word:
            targets.append(word)
    return targets


@pytest.fixture(scope="module")
def finished(snapshot, tmp_path_factory):
    """The default configuration run to its end (``snakemake -j2``), once for every worker."""

    def build(repo):
        sandbox.clone(snapshot, repo)
        proc = sandbox.snakemake(repo)
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]

    return sandbox.made_once(sandbox.shared_temp(tmp_path_factory) / "finished_default", build)


def test_the_section_has_its_commands():
    """The block was found and parsed: its commands start with the venv's tools."""
    assert len(COMMANDS) >= 5
    assert all(c.startswith((".venv/bin/snakemake ", ".venv/bin/python ")) for c in COMMANDS)
    named = {w for c in COMMANDS for w in re.findall(r"--configfile (\S+)", c)}
    assert named <= set(USER_FILES), f"the test writes no {sorted(named - set(USER_FILES))}"


@pytest.mark.parametrize("command", COMMANDS)
def test_readme_command_runs_as_written(command, finished, tmp_path):
    repo = sandbox.clone(finished, tmp_path / "run")
    (repo / ".venv").symlink_to(VENV, target_is_directory=True)
    for name, text in USER_FILES.items():
        if name in shlex.split(command):
            (repo / name).write_text(text)
    start = time.monotonic()
    proc = subprocess.run(
        ["bash", "-c", command],
        cwd=repo,
        env=sandbox.env_for(repo),
        capture_output=True,
        text=True,
        timeout=900,
    )
    took = time.monotonic() - start
    print(f"README command {command!r}: status {proc.returncode} in {took:.1f} s")
    assert proc.returncode == 0, (
        f"{command!r} ended with status {proc.returncode} after {took:.1f} s:\n"
        + proc.stdout[-2000:]
        + proc.stderr[-3000:]
    )
    for target in named_targets(command):
        assert (repo / target).is_file(), f"{command!r} left no {target}"
