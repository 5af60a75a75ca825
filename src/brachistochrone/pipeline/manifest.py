"""Rules of ``workflow/rules/manifest.smk``: the provenance record and the SHA-256 manifest."""

from __future__ import annotations

from ..core import catalog


def provenance(*, record: dict, code, solver, provenance) -> None:
    """Write the provenance record (made at parse time by ``reporting.provenance.record``)
    with the run's ``solver`` setting and the backend ``"auto"`` resolves to in its jobs (for
    the generated code ``code`` of the configured model, as every job that shoots resolves it:
    same compiler, same cache)."""
    from ..core.solver_setting import SolverSetting
    from ..numeric.compiled import load_model
    from ..solving.shooting import solver_record

    setting = solver_record(SolverSetting.from_config(solver), load_model(code))
    catalog.PROVENANCE.write(provenance, {**record, **setting})


def manifest(*, artifacts, manifest) -> None:
    """Write the SHA-256 manifest of ``artifacts``, each checked against its job's record."""
    from ..core.integrity import manifest_lines, run_root

    catalog.MANIFEST.write(manifest, manifest_lines(artifacts, run_root(manifest)))
    print(f"{len(set(artifacts))} artifacts listed, each checked against its job's record")
