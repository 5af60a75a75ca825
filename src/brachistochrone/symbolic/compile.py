"""Derive a model and load its generated code in this process (no workflow needed)."""

from __future__ import annotations

import functools

from ..numeric.compiled import CompiledModel, from_source
from .codegen import generate_source
from .derivation import derive


@functools.cache
def compile_model(name: str = "as_printed") -> CompiledModel:
    """Derive model ``name`` symbolically and load its generated code (cached per process).

    About 2 s of sympy; the workflow instead derives once (rule ``derive``) and every job loads
    the stored code (:func:`brachistochrone.numeric.compiled.load_model`).
    """
    return from_source(generate_source(derive(name)))
