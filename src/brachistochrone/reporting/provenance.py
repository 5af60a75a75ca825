"""Provenance of a run: what made its artifacts.

The record names what made the artifacts: the configuration (and its SHA-256), the package
version, the git commit (and whether tracked files differed from it), the Python version and
the versions of the numerical dependencies. It holds nothing that differs between two clean
runs of the same commit in two directories (no absolute path, time, host or user), so that
the manifest (:mod:`brachistochrone.core.integrity`), which lists the SHA-256 of every artifact
and of the record itself, is the same bytes for the same inputs.
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import json
import platform
import subprocess
from pathlib import Path

#: Distributions whose versions can change the numbers or the files.
DEPENDENCIES = ("numpy", "scipy", "sympy", "matplotlib", "snakemake")


def config_sha256(config: dict) -> str:
    """SHA-256 of the configuration as canonical JSON (sorted keys, no whitespace)."""
    text = json.dumps(config, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode()).hexdigest()


def git_state(root) -> dict:
    """``{"commit": sha or None, "dirty": bool or None}`` of the git work tree at ``root``.

    ``None`` when ``root`` is not the top of a git work tree (a copy without ``.git``) or git
    is missing. ``dirty`` is whether tracked files differ from the commit (the generated
    results are git-ignored, so a run does not make its own tree dirty).
    """
    root = Path(root).resolve()

    def git(*args):
        return subprocess.run(
            ["git", "-C", str(root), *args], capture_output=True, text=True, check=True
        ).stdout.strip()

    try:
        if Path(git("rev-parse", "--show-toplevel")).resolve() != root:
            return {"commit": None, "dirty": None}
        commit = git("rev-parse", "HEAD")
        dirty = bool(git("status", "--porcelain", "--untracked-files=no"))
    except (OSError, subprocess.CalledProcessError):
        return {"commit": None, "dirty": None}
    return {"commit": commit, "dirty": dirty}


def versions(names=DEPENDENCIES) -> dict:
    """Installed version of each distribution in ``names``."""
    return {name: importlib.metadata.version(name) for name in names}


def record(config: dict, root, system: dict | None = None) -> dict:
    """The provenance record of a run of the workflow at ``root`` with ``config``; ``system``
    names the run's system: its name, the SHA-256 of its description and its parameter values
    by name (:meth:`brachistochrone.settings.system.RunSystem.record`; a system of the user's
    has those parameters, not the configuration's params)."""
    from .. import __version__

    found = {
        "config": config,
        "config_sha256": config_sha256(config),
        "package": {"name": "brachistochrone", "version": __version__},
        "git": git_state(root),
        "python": platform.python_version(),
        "dependencies": versions(),
    }
    return found if system is None else {**found, "system": system}
