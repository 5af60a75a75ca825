"""Derive a model and load its generated code in this process (no workflow needed).

The derivation takes seconds of sympy; its result, the generated source, is kept in the cache
folder of the compiled integrator (:func:`brachistochrone.numeric.native.cache_dir`) under a
key that hashes everything it is made of: the model's name, the sources of the symbolic layer
and of the core modules it reads, and the version of sympy. So a second process (a test
session, the command line, the ``derive`` job of every later run) loads it in milliseconds,
and any change of those sources or of sympy derives anew.

A cache entry is checked like an artifact: the generated source and the document are each
written atomically, then a record of their SHA-256 (written last, so that a recorded entry is
a complete one). An entry is used only if its record is there, both hashes match and the
source compiles. A damaged one (garbage appended by an interrupted write, a file truncated or
deleted) is named (by the ``derive`` job, or on the logger ``brachistochrone``), discarded and
derived anew, so the same run repairs it.

A described system (:mod:`brachistochrone.core.system`) is a model too: a description and a
variant. Its derived equations (:func:`brachistochrone.symbolic.system.state_equations`) are
cached under a key that adds to the above the description's bytes (their SHA-256), the
variant and the sources that read and derive a description (:data:`SYSTEM_SOURCES`); the
parameter values, those of the file and those set with ``--set``
(:func:`~brachistochrone.core.description.with_values`), never enter it: they are the
runtime vector ``par``. The variant ``as_printed`` is eq. (18) as printed whatever the file
(the file only declares that its parameters are the paper's), so it is the model
``as_printed`` itself (:func:`compile_model`), derived once for every system.
"""

from __future__ import annotations

import functools
import hashlib
import importlib.metadata
import json
import logging
import os
import tempfile
from pathlib import Path
from typing import NamedTuple

from ..core.description import PRINTED, SystemDescription
from ..core.system import System, model_name
from ..numeric.compiled import CompiledModel, from_source
from ..numeric.native import cache_dir

#: The sources whose text the generated code and its document depend on (relative to the
#: package), and the distributions whose behaviour they depend on.
SOURCES = (
    "symbolic/model.py",
    "symbolic/derivation.py",
    "symbolic/differentiation.py",
    "symbolic/codegen.py",
    "symbolic/document.py",
    "core/params.py",
    "core/state.py",
)
DISTRIBUTIONS = ("sympy", "mpmath")
#: The further sources of a described system's derivation (its key only).
SYSTEM_SOURCES = (
    "symbolic/system.py",
    "core/description.py",
    "core/expressions.py",
    "core/system.py",
)


def _key(name: str, extra: tuple = ()) -> str:
    package = Path(__file__).resolve().parents[1]
    parts = [name, *(importlib.metadata.version(d) for d in DISTRIBUTIONS)]
    parts += [(package / source).read_text() for source in SOURCES]
    parts += list(extra)
    return hashlib.sha256("\0".join(parts).encode()).hexdigest()[:24]


def _system_key(desc: SystemDescription, variant: str) -> str:
    return _key(model_name(desc, variant), (variant, desc.sha256, *_system_sources()))


def _store(path: Path, text: str) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile("w", dir=path.parent, delete=False) as fh:
            fh.write(text)
        os.replace(fh.name, path)  # atomic: concurrent derivations race harmlessly
    except OSError:
        pass  # no writable cache: derive again next time


def _sha256(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


class Derived(NamedTuple):
    """A model's generated source and document, and where they came from."""

    source: str
    document: str
    cached: bool  # taken from the cache
    discarded: str | None = None  # why a damaged cache entry was discarded first


def _cached(base: Path) -> tuple[str, str] | str | None:
    """The source and document of the cache entry ``base``, if it is whole; ``None`` if there
    is none; else why it is damaged (its files are removed)."""
    files = {suffix: base.with_suffix(suffix) for suffix in (".py", ".md", ".sha256")}
    if not any(path.exists() for path in files.values()):
        return None
    try:
        record = json.loads(files[".sha256"].read_text())
        source, document = files[".py"].read_text(), files[".md"].read_text()
        if record != {"py": _sha256(source), "md": _sha256(document)}:
            raise ValueError("its content differs from its recorded SHA-256")
        compile(source, str(files[".py"]), "exec")
    except (OSError, ValueError, SyntaxError) as exc:
        problem = f"{exc.strerror}: {exc.filename}" if isinstance(exc, OSError) else exc
        for path in files.values():
            path.unlink(missing_ok=True)
        return f"cached derivation {base.name} was damaged ({problem}): discarded, derived anew"
    return source, document


def cache_entry(name: str) -> Path:
    """Where the cache entry of model ``name`` for the present sources lives (its files are
    this path with the suffixes ``.py``, ``.md`` and ``.sha256``)."""
    return cache_dir() / "models" / f"{name}-{_key(name)}"


def derived(name: str) -> Derived:
    """The generated source and document of model ``name``.

    From the cache when a whole entry of an earlier derivation of the same sources is there,
    else derived with sympy (seconds) and cached.
    """
    return _derived(cache_entry(name), lambda: name)


def _derived(base: Path, model, steps=None) -> Derived:
    """The entry ``base`` from the cache, or derived from ``model()`` (a model's name or a
    :class:`~.model.SymbolicModel`, made only when deriving) and cached; ``steps()``, if
    given, are the document's lines before the state equations (called after ``model()``)."""
    cached = _cached(base)
    if isinstance(cached, tuple):
        return Derived(*cached, cached=True)
    from .codegen import generate_source  # sympy: only when deriving
    from .derivation import derive
    from .document import markdown

    d = derive(model())
    source, document = generate_source(d), markdown(d, steps()) if steps else markdown(d)
    _store(base.with_suffix(".py"), source)
    _store(base.with_suffix(".md"), document)
    # last: a recorded entry is a complete one
    _store(
        base.with_suffix(".sha256"), json.dumps({"py": _sha256(source), "md": _sha256(document)})
    )
    return Derived(source, document, cached=False, discarded=cached)


def system_cache_entry(desc: SystemDescription, variant: str | None = None) -> Path:
    """Where the cache entry of ``variant`` of the system ``desc`` (default: its derived
    equations) lives (as :func:`cache_entry`; ``as_printed`` is the model ``as_printed``'s
    entry)."""
    variant = desc.derived if variant is None else variant
    if not desc.is_derived(variant):
        return cache_entry(variant)
    return (
        cache_dir() / "models" / f"system-{model_name(desc, variant)}-{_system_key(desc, variant)}"
    )


def system_cached(desc: SystemDescription, variant: str | None = None) -> bool:
    """Whether the derivation of ``variant`` of ``desc`` is in the cache (a whole entry)."""
    return isinstance(_cached(system_cache_entry(desc, variant)), tuple)


def derived_system(desc: SystemDescription, variant: str | None = None) -> Derived:
    """The generated source and document of ``variant`` of the system ``desc`` (default: its
    derived equations): from the cache, or derived (eqs. 3-17, then 20-39) and cached; the
    document shows the steps of eqs. (3)-(17) (:func:`.document.system_steps`). The derived
    equations are named as the file names them (:func:`~brachistochrone.core.system.model_name`:
    ``paper.yaml``'s are the model ``consistent`` of the default run, whose tree the
    workflow's ``derive`` job makes this way)."""
    variant = desc.derived if variant is None else variant
    if not desc.is_derived(variant):
        return derived(variant)
    name = model_name(desc, variant)
    return _derived_from(desc, name, system_cache_entry(desc, variant))


def _derived_from(desc: SystemDescription, name: str, base: Path) -> Derived:
    """The equations of ``desc`` derived by eqs. (3)-(17), named ``name``, at entry ``base``."""
    made = {}

    def model():
        import dataclasses

        from .system import mechanics, state_equations

        made["mechanics"] = mech = mechanics(desc)
        return dataclasses.replace(state_equations(desc, mech), name=name)

    def steps():
        from .document import system_steps

        return system_steps(desc.name, made["mechanics"])

    return _derived(base, model, steps)


def _system_sources() -> list[str]:
    package = Path(__file__).resolve().parents[1]
    return [(package / source).read_text() for source in SYSTEM_SOURCES]


def generated_source(name: str) -> str:
    """The generated module of model ``name``: from the cache, or derived (and cached)."""
    found = derived(name)
    if found.discarded:
        logging.getLogger("brachistochrone").warning("%s", found.discarded)
    return found.source


@functools.cache
def compile_model(name: str = PRINTED) -> CompiledModel:
    """The generated code of model ``name``, loaded (cached per process and on disk)."""
    return from_source(generated_source(name))


#: Loaded systems of this process, by (description SHA-256, variant).
_systems: dict = {}


def compile_system(system: System | SystemDescription, variant: str | None = None) -> CompiledModel:
    """The generated code of a described system (a :class:`~brachistochrone.core.system.System`,
    or a description and ``variant``, default its derived equations), loaded (cached per
    process and on disk; the parameter values are not part of it)."""
    if isinstance(system, System):
        desc, variant = system.description, system.variant if variant is None else variant
    else:
        desc, variant = system, system.derived if variant is None else variant
    if not desc.is_derived(variant):
        return compile_model(variant)
    key = (desc.sha256, variant)
    if key not in _systems:
        found = derived_system(desc, variant)
        if found.discarded:
            logging.getLogger("brachistochrone").warning("%s", found.discarded)
        _systems[key] = from_source(found.source)
    return _systems[key]
