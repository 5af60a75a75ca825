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

#: The sources whose text the generated code and its document depend on (relative to the
#: package), and the distributions whose behaviour they depend on.
SOURCES = (
    "symbolic/model.py",
    "symbolic/derivation.py",
    "symbolic/codegen.py",
    "symbolic/document.py",
    "core/params.py",
    "core/state.py",
)
DISTRIBUTIONS = ("sympy", "mpmath")


def _key(name: str) -> str:
    package = Path(__file__).resolve().parents[1]
    parts = [name, *(importlib.metadata.version(d) for d in DISTRIBUTIONS)]
    parts += [(package / source).read_text() for source in SOURCES]
    return hashlib.sha256("\0".join(parts).encode()).hexdigest()[:24]


def _store(path: Path, text: str) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile("w", dir=path.parent, delete=False) as fh:
            fh.write(text)
        os.replace(fh.name, path)  # atomic: concurrent derivations race harmlessly
    except OSError:
        pass  # no writable cache: derive again next time


def derived(name: str) -> tuple[str, str, bool]:
    """``(generated source, document, from the cache)`` of model ``name``.

    From the cache when an earlier derivation of the same sources is there, else derived with
    sympy (seconds) and cached.
    """
    base = cache_dir() / "models" / f"{name}-{_key(name)}"
    code, doc = base.with_suffix(".py"), base.with_suffix(".md")
    try:
        return code.read_text(), doc.read_text(), True
    except OSError:
        pass
    from .codegen import generate_source  # sympy: only when deriving
    from .derivation import derive
    from .document import markdown

    d = derive(name)
    source, document = generate_source(d), markdown(d)
    _store(doc, document)
    _store(code, source)  # last: a cached source means a cached document
    return source, document, False


def generated_source(name: str) -> str:
    """The generated module of model ``name``: from the cache, or derived (and cached)."""
    return derived(name)[0]


@functools.cache
def compile_model(name: str = "as_printed") -> CompiledModel:
    """The generated code of model ``name``, loaded (cached per process and on disk)."""
    return from_source(generated_source(name))
