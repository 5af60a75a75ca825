"""Records of the artifacts a job made, and the check that they are still what was made.

Each job records, the moment it has written its outputs, the SHA-256 of each output file
(and the file's ``stat`` signature, so that an untouched file need not be hashed again) in one
small JSON file under the run's ``.records/`` folder (:func:`record_job`). At the start of every
run the workflow compares the artifacts on disk with their records (:func:`check`): a file
that is missing, or whose content differs from what its rule wrote (changed, truncated,
overwritten), is named with its path and made again in the same run, with everything made
from it. The manifest of a run is written from the same records (:func:`manifest_lines`), so
it never lists a file whose content differs from what its rule wrote.

Standard library only: the parse of the workflow imports this module.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

#: Folder of the records of a run, inside its results folder.
RECORDS = ".records"

#: The two kinds of damage, in the words the check prints.
MISSING = "missing"
CHANGED = "changed since it was made"


def sha256_file(path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _signature(path) -> list:
    """What changes whenever a file's content can have changed (the kernel sets ctime)."""
    st = os.stat(path)
    return [st.st_size, st.st_mtime_ns, st.st_ctime_ns, st.st_ino]


def run_root(path) -> str | None:
    """The results folder of the run an artifact belongs to (``results`` for the paper's run,
    ``results/runs/<run>`` for another), or ``None`` for a path outside the results."""
    parts = PurePosixPath(path).parts
    if not parts or parts[0] not in ("results", "paper_figures"):
        return None
    if len(parts) > 2 and parts[1] == "runs":
        return f"results/runs/{parts[2]}"
    return "results"


def _record_path(root: str, outputs) -> Path:
    key = hashlib.sha256("\0".join(sorted(map(str, outputs))).encode()).hexdigest()[:20]
    return Path(root) / RECORDS / f"{key}.json"


def record_job(rule: str, outputs, inputs) -> None:
    """Record the outputs of a finished job: SHA-256 and stat signature of each file."""
    by_root: dict[str, list[str]] = {}
    for path in map(str, outputs):
        root = run_root(path)
        if root is not None and Path(path).is_file():
            by_root.setdefault(root, []).append(path)
    for root, paths in by_root.items():
        data = {
            "rule": rule,
            "outputs": {p: {"sha256": sha256_file(p), "stat": _signature(p)} for p in paths},
            "inputs": sorted(str(p) for p in inputs),
        }
        _write_json_atomic(_record_path(root, paths), data)


def _write_json_atomic(path: Path, data) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=path.parent, delete=False, suffix=".tmp") as fh:
        json.dump(data, fh, indent=1, sort_keys=True)
    os.replace(fh.name, path)


def records(root) -> dict[str, dict]:
    """Every recorded artifact of the run in ``root``: path -> its record entry (with
    ``rule`` and the record's own path added). A later record of the same path wins."""
    found: dict[str, dict] = {}
    files = sorted((Path(root) / RECORDS).glob("*.json"), key=lambda p: p.stat().st_mtime_ns)
    for path in files:
        try:
            data = json.loads(path.read_text())
        except (OSError, ValueError):
            continue  # a torn record is as good as none: its artifacts are checked otherwise
        for output, entry in data.get("outputs", {}).items():
            found[output] = {**entry, "rule": data.get("rule"), "record": str(path)}
    return found


@dataclass(frozen=True)
class Damage:
    path: str
    problem: str  # MISSING or CHANGED

    def __str__(self) -> str:
        return f"{self.path}: {self.problem}"


def check(root, manifest=None) -> list[Damage]:
    """Artifacts of the run in ``root`` that differ from what their rules wrote.

    Each recorded artifact is compared with its record: a missing file, or a file whose
    SHA-256 differs (hashed only if its stat signature changed since it was recorded). An
    artifact the manifest ``manifest`` lists but no record covers is compared with the
    manifest. Sorted by path.
    """
    damaged = {}
    recorded = records(root)
    for path, entry in recorded.items():
        if not Path(path).is_file():
            damaged[path] = MISSING
        elif _signature(path) != entry.get("stat") and sha256_file(path) != entry.get("sha256"):
            damaged[path] = CHANGED
    if manifest is not None and Path(manifest).is_file():
        for line in Path(manifest).read_text().splitlines():
            digest, _, path = line.partition("  ")
            if not path or path in recorded:
                continue
            if not Path(path).is_file():
                damaged[path] = MISSING
            elif sha256_file(path) != digest:
                damaged[path] = CHANGED
    return [Damage(p, damaged[p]) for p in sorted(damaged)]


#: What :func:`agreement` finds of a file against the record of the job that wrote it.
AS_WRITTEN, DIFFERS, UNRECORDED = "as written", "differs", "unrecorded"


def agreement(path) -> tuple[str, str | None]:
    """Whether the file at ``path`` is what its job wrote: ``(AS_WRITTEN, rule)`` where its
    SHA-256 is that of its record, ``(DIFFERS, rule)`` where it is not (or the file is gone),
    ``(UNRECORDED, None)`` where no record of its run names it (not made by a job of this
    workflow, or made before the job recorded it). ``path`` as the workflow names it
    (``results/...``), or absolute inside the working directory."""
    path = Path(path)
    if path.is_absolute():
        try:
            path = path.relative_to(Path.cwd())
        except ValueError:
            return UNRECORDED, None
    root = run_root(path.as_posix())
    entry = records(root).get(path.as_posix()) if root is not None else None
    if entry is None:
        return UNRECORDED, None
    if not path.is_file() or sha256_file(path) != entry.get("sha256"):
        return DIFFERS, entry.get("rule")
    return AS_WRITTEN, entry.get("rule")


def manifest_lines(paths, root) -> str:
    """``sha256sum`` lines ``<hex>  <path>`` of ``paths``, sorted by path, each hash verified.

    Raises
    ------
    ValueError
        If a file's content differs from what its rule wrote (its record), naming the file.
    """
    recorded = records(root)
    lines = []
    for path in sorted(set(map(str, paths))):
        digest = sha256_file(path)
        entry = recorded.get(path)
        if entry is not None and entry.get("sha256") != digest:
            raise ValueError(
                f"{path}: changed since it was made (by rule {entry.get('rule')}); "
                "run snakemake again to make it anew"
            )
        lines.append(f"{digest}  {path}\n")
    return "".join(lines)
