"""Task of rule ``derive``: the reduced TPBVP as generated code and a document."""

from __future__ import annotations

from pathlib import Path

from ..codegen import generate_source
from ..derivation import derive
from ..derivation_doc import markdown


def derive_task(model: str, code_out, doc_out) -> None:
    """Derive the reduced TPBVP of ``model``; write generated code and its document."""
    d = derive(model)
    Path(code_out).write_text(generate_source(d))
    Path(doc_out).write_text(markdown(d))
