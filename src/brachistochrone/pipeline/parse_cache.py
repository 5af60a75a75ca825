"""A small cache for the work the workflow does each time Snakemake parses it.

Every ``snakemake`` call (also ``-n``, and every job on a cluster) parses the rules files,
which validate the configuration and read each rule's package sources off the imports. Both
results depend only on files whose content is known, so they are kept here between calls:
an entry is a JSON value stored under a key that hashes everything it was computed from, in
``.snakemake/brachistochrone/`` of the working directory (Snakemake's own folder, removed with
it; ``make clean`` does). Writes are atomic, so concurrent parses cannot leave a torn file; a
missing or unreadable cache only costs the time it saves.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path

#: Where the entries live, relative to the working directory.
DIRECTORY = Path(".snakemake") / "brachistochrone"


def key(*parts: str) -> str:
    """A cache key for the given texts (the inputs of the cached computation)."""
    return hashlib.sha256("\0".join(parts).encode()).hexdigest()[:32]


def load(name: str, directory: Path = DIRECTORY):
    """The JSON value stored under ``name``, or ``None``."""
    try:
        return json.loads((directory / f"{name}.json").read_text())
    except (OSError, ValueError):
        return None


def store(name: str, value, directory: Path = DIRECTORY) -> None:
    """Store ``value`` (JSON-serialisable) under ``name``; silently skip if not writable."""
    try:
        directory.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile("w", dir=directory, delete=False, suffix=".tmp") as fh:
            json.dump(value, fh)
        os.replace(fh.name, directory / f"{name}.json")
    except OSError:
        pass
