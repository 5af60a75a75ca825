"""The README's commands are tests: every command of its section "Running parts of it", as
written, each in its own copy of a finished run.

The commands are read from the section's fenced bash block, so the test follows the README.
``.venv/bin/`` is this test's venv (a link ``.venv`` in each copy to it); the jobs import the
copy's package (``PYTHONPATH``, tests/sandbox.py). A command that names a file of the user's
(``--configfile my.yaml``) gets one first (:data:`USER_FILES`). Each must end with status 0,
and a Snakemake command that names its targets must leave them on disk.

The finished run is the small configuration's (conftest ``small_run``, made once for the
suite), in a copy whose ``config/config.yaml`` is that configuration (and the reduced maps of
tests/test_maps_workflow.py): so each command runs as written, on the configuration the copy
holds, for what ``make test`` can afford. In a finished
run of the paper's default configuration the same commands took 304 s in all on two loaded
cores (the run itself 64 s, ``--config model=consistent`` 69 s, ``--configfile my.yaml`` 74 s,
``maps`` 52 s), more than the whole suite's budget.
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
import yaml
from snakemake.utils import update_config
from test_maps_workflow import MAPS as REDUCED_MAPS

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
def finished(small_run, tmp_path_factory):
    """The small run, its configuration written into the copy's ``config/config.yaml`` (the
    defaults with the small configuration merged over them, as Snakemake merged them for the
    run; the maps reduced as tests/test_maps_workflow.py reduces them): a finished run of the
    configuration that the copy holds."""
    repo = sandbox.clone(small_run, tmp_path_factory.mktemp("readme") / "finished")
    config = yaml.safe_load((repo / "config" / "config.yaml").read_text())
    update_config(config, yaml.safe_load(sandbox.SMALL_CONFIG))
    config["maps"] = REDUCED_MAPS  # the target maps of no rule of the small run
    (repo / "config" / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    return repo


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
