"""Derive a model and load its generated code in this process (no workflow needed).

The derivation takes seconds of sympy; its result, the generated source, is kept in the cache
folder of the compiled integrator (:func:`brachistochrone.numeric.native.cache_dir`) under a
key that hashes everything it is made of: the model's name, the sources of the symbolic layer
and of the core modules it reads, and the version of sympy. So a second process (a test
session, the command line) loads it in milliseconds, and any change of those sources or of
sympy derives anew. The workflow does not use this cache: it derives once per run (rule
``derive``) and every job loads the stored code.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.metadata
import os
import tempfile
from pathlib import Path

from ..numeric.compiled import CompiledModel, from_source
from ..numeric.native import cache_dir

#: The sources whose text the generated code depends on (relative to the package).
SOURCES = (
    "symbolic/model.py",
    "symbolic/derivation.py",
    "symbolic/codegen.py",
    "core/params.py",
    "core/state.py",
)


def _key(name: str) -> str:
    package = Path(__file__).resolve().parents[1]
    parts = [name, importlib.metadata.version("sympy")]
    parts += [(package / source).read_text() for source in SOURCES]
    return hashlib.sha256("\0".join(parts).encode()).hexdigest()[:24]


def generated_source(name: str) -> str:
    """The generated module of model ``name``: from the cache, or derived (and cached)."""
    path = cache_dir() / "models" / f"{name}-{_key(name)}.py"
    try:
        return path.read_text()
    except OSError:
        pass
    from .codegen import generate_source  # sympy: only when deriving
    from .derivation import derive

    source = generate_source(derive(name))
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile("w", dir=path.parent, delete=False) as fh:
            fh.write(source)
        os.replace(fh.name, path)  # atomic: concurrent derivations race harmlessly
    except OSError:
        pass  # no writable cache: derive again next time
    return source


@functools.cache
def compile_model(name: str = "as_printed") -> CompiledModel:
    """The generated code of model ``name``, loaded (cached per process and on disk)."""
    return from_source(generated_source(name))
