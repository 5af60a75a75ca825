"""Rules of ``workflow/rules/manifest.smk``: the provenance record and the SHA-256 manifest."""

from __future__ import annotations

from ..core import catalog


def provenance(*, record: dict, provenance) -> None:
    """Write the provenance record (made at parse time by ``reporting.provenance.record``)."""
    catalog.PROVENANCE.write(provenance, record)


def manifest(*, artifacts, manifest) -> None:
    """Write the SHA-256 manifest of ``artifacts``, each checked against its job's record."""
    from ..core.integrity import manifest_lines, run_root

    catalog.MANIFEST.write(manifest, manifest_lines(artifacts, run_root(manifest)))
    print(f"{len(set(artifacts))} artifacts listed, each checked against its job's record")
