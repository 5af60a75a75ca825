"""Caches checked like artifacts: a damaged entry of the derivation cache is named, discarded
and derived anew in the same call (issue 17), whatever the damage."""

from __future__ import annotations

import os
import types

import pytest

from brachistochrone.symbolic import codegen, derivation, document
from brachistochrone.symbolic import compile as compiling

#: What the stand-in derivation makes (the cache's logic, not sympy, is under test here).
SOURCE = "MODEL = 'as_printed'\n\n\ndef rhs(t, y, par):\n    return y\n"
DOCUMENT = "# the derivation\n"


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """An empty cache folder and a stand-in for the seconds of sympy, counting its calls."""
    monkeypatch.setenv("BRACHISTOCHRONE_CACHE", str(tmp_path))
    calls = []
    monkeypatch.setattr(
        derivation, "derive", lambda name: calls.append(name) or types.SimpleNamespace()
    )
    monkeypatch.setattr(codegen, "generate_source", lambda d: SOURCE)
    monkeypatch.setattr(document, "markdown", lambda d: DOCUMENT)
    return tmp_path / "models", calls


def entry(folder, suffix: str):
    (path,) = folder.glob(f"as_printed-*{suffix}")
    return path


def test_a_whole_entry_is_taken_from_the_cache(cache):
    folder, calls = cache
    first = compiling.derived("as_printed")
    assert (first.source, first.document, first.cached, first.discarded) == (
        SOURCE, DOCUMENT, False, None)  # fmt: skip
    again = compiling.derived("as_printed")
    assert again.cached and again.source == SOURCE and calls == ["as_printed"]


def _append(path):
    path.write_text(path.read_text() + "garbage ((\n")


def _truncate(path):
    path.write_text(path.read_text()[: len(path.read_text()) // 2])


DAMAGES = {
    "garbage appended to the code": (".py", _append),
    "the code truncated": (".py", _truncate),
    "the document truncated": (".md", _truncate),
    "the code deleted": (".py", lambda p: p.unlink()),
    "the record deleted": (".sha256", lambda p: p.unlink()),
    "the record garbled": (".sha256", _append),
}


@pytest.mark.parametrize("damage", DAMAGES)
def test_a_damaged_entry_is_named_discarded_and_derived_anew(cache, damage):
    folder, calls = cache
    compiling.derived("as_printed")
    suffix, how = DAMAGES[damage]
    how(entry(folder, suffix))
    repaired = compiling.derived("as_printed")
    assert not repaired.cached and repaired.source == SOURCE and len(calls) == 2
    assert repaired.discarded and "as_printed-" in repaired.discarded
    assert "discarded, derived anew" in repaired.discarded
    again = compiling.derived("as_printed")  # the cache is whole again
    assert again.cached and again.discarded is None and len(calls) == 2


def test_code_that_does_not_compile_is_never_taken(cache, monkeypatch):
    """An entry whose hashes match but whose code is not Python (a derivation bug) is refused."""
    folder, calls = cache
    monkeypatch.setattr(codegen, "generate_source", lambda d: "def broken(:\n")
    compiling.derived("as_printed")
    monkeypatch.setattr(codegen, "generate_source", lambda d: SOURCE)
    repaired = compiling.derived("as_printed")
    assert not repaired.cached and repaired.source == SOURCE
    assert "was damaged (invalid syntax (" in repaired.discarded


# -- the native integrator's library --------------------------------------------------------------


@pytest.fixture
def library(tmp_path, monkeypatch, compiled):
    """The native library of the printed model built afresh into an empty cache folder."""
    from brachistochrone.numeric import native

    monkeypatch.setenv("BRACHISTOCHRONE_CACHE", str(tmp_path))
    monkeypatch.setattr(native, "_loaded", {})
    model = compiled.scalar.C_MODEL
    native.build(model)
    return native, model, native.library_path(model)


def _replaced(path, data: bytes) -> None:
    """``path`` now holds ``data``, as a new file: the library the fixture built is mapped into
    this process, and writing into that file would end the process with SIGBUS."""
    new = path.with_name(path.name + ".new")
    new.write_bytes(data)
    os.replace(new, path)


LIBRARY_DAMAGES = {
    "truncated": lambda p: _replaced(p, p.read_bytes()[: p.stat().st_size // 2]),
    "garbage appended": lambda p: _replaced(p, p.read_bytes() + b"garbage"),
    "its record deleted": lambda p: p.with_name(p.name + ".sha256").unlink(),
}


@pytest.mark.slow
@pytest.mark.parametrize("damage", LIBRARY_DAMAGES)
def test_a_damaged_library_is_named_discarded_and_built_anew(library, damage, caplog, monkeypatch):
    native, model, path = library
    whole = path.read_bytes()
    LIBRARY_DAMAGES[damage](path)
    monkeypatch.setattr(native, "_loaded", {})
    with caplog.at_level("WARNING", logger="brachistochrone"):
        native.build(model)
    assert f"cached integrator {path} is damaged" in caplog.text
    assert "discarded, built anew" in caplog.text
    assert path.read_bytes() == whole  # the same sources build the same bytes
    caplog.clear()
    monkeypatch.setattr(native, "_loaded", {})
    native.build(model)  # whole again: taken as it is
    assert "damaged" not in caplog.text


@pytest.mark.slow
def test_a_damaged_library_without_a_compiler_is_named(library, monkeypatch):
    native, model, path = library
    LIBRARY_DAMAGES["garbage appended"](path)
    monkeypatch.setattr(native, "_loaded", {})
    monkeypatch.setattr(native, "compiler_problem", lambda: "'cc' not found")
    with pytest.raises(native.NativeBuildError, match="is damaged and no C compiler works here"):
        native.build(model)
