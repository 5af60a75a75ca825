"""Tasks of rules ``provenance`` and ``manifest``."""

from __future__ import annotations

from pathlib import Path

from ..provenance import manifest, write_record


def provenance_task(record: dict, json_out) -> None:
    """Write the provenance record (made by :func:`~..provenance.record` at parse time)."""
    write_record(record, json_out)


def manifest_task(artifacts, manifest_out) -> None:
    """Write the SHA-256 manifest of ``artifacts``."""
    Path(manifest_out).write_text(manifest(artifacts))
