"""Rules of ``workflow/rules/derive.smk``: the automated derivation of each model."""

from __future__ import annotations

from pathlib import Path


def derive(*, model: str, code, doc) -> None:
    """Derive the reduced TPBVP of ``model``; write its generated code and its document."""
    from ..symbolic.codegen import generate_source
    from ..symbolic.derivation import derive as derive_model
    from ..symbolic.document import markdown

    d = derive_model(model)
    Path(code).write_text(generate_source(d))
    Path(doc).write_text(markdown(d))
