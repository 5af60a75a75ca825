"""What each of the paper's parameters means, read from the one place it is written: the
paper's system description ``config/systems/paper.yaml``.

Each parameter there (M, m0, k, v_r, R, g, a and the boundary keys q1_final_over_a,
q2_final, q3_final_over_pi) has a ``unit``, a ``description`` and a ``sign``. Everything
else that speaks of them reads them here: the rules of
:class:`~brachistochrone.core.params.Params` and the meaning its rejections quote, the
configuration's schema (:func:`brachistochrone.settings.schema.load` adds each key's
description and bounds), ``config/config.yaml`` and ``config/README.md`` generated from it,
the command line's ``--help`` and the map figures' axis labels.

The paper's models are read here too (:func:`models`): the names of the variants of its
equations, its derived ones (the key ``derived``, ``consistent``) and those it declares
(``variants``, ``as_printed``), in the order of their names (:func:`model_names`, the one rule
of that order, which :class:`~brachistochrone.core.description.SystemDescription` follows for
every system). No list of the paper's models is written anywhere else: ``Params``' rule of
``model``, the schema's enums, the tables' columns and the figures' curves read this one.

A description's first clause (up to its first comma) says what the parameter is; the unit
follows it in the words shown to people (:func:`phrase`): ``disk mass, eq. (40)`` of unit
``kg`` reads ``disk mass [kg], eq. (40)``. Its first sentence is the meaning a rejection
quotes; the sentences after it are remarks, shown where the whole description is (the
schema, ``config/README.md``).

Where the file is: in the repository that holds this package (``src/brachistochrone/core/``,
three folders below its root), found from this file and never from the working directory. So
the command line run anywhere and the workflow used as a module of another Snakefile read the
same file as the workflow itself. It is not package data: the file is the workflow's input as
well (the configuration's ``system`` names it, a run records its SHA-256), one file in one
place, and the package is installed editable from its repository (``pip install -e .``).
"""

from __future__ import annotations

import functools
import re
from pathlib import Path

#: The paper's system description, found from this file (module docstring).
PAPER_FILE = Path(__file__).resolve().parents[3] / "config" / "systems" / "paper.yaml"

#: The bounds of each ``sign`` of a description (JSON-schema keywords, as
#: :class:`~brachistochrone.core.params.Rule` holds them).
SIGN_BOUNDS = {"positive": {"exclusiveMinimum": 0}, "nonnegative": {"minimum": 0}, "any": {}}

#: The unit of a pure number in a description; shown ``-`` in words, nothing in a label.
DIMENSIONLESS = "1"

#: The name of the variant of a system's derived equations where its file names none (the
#: key ``derived`` of a description).
DERIVED = "derived"


class MeaningError(RuntimeError):
    """The paper's description is missing, or a parameter of it lacks a unit or words."""


@functools.cache
def _document(path: Path) -> dict:
    """The YAML document of the description at ``path``, read once per process."""
    import yaml

    if not path.is_file():
        raise MeaningError(
            f"{path} is missing: the meanings of the paper's parameters are read from it "
            "(install the package editable from its repository: pip install -e .)"
        )
    return yaml.safe_load(path.read_text()) or {}


def model_names(names) -> tuple:
    """Model names in the one order of models: that of their names, each once (so that no
    order of them is written anywhere: a system's models, the tables' columns, the figures'
    curves and the messages follow it)."""
    return tuple(sorted(set(names)))


@functools.cache
def models(path: Path | None = None) -> tuple:
    """The paper's models, ``("as_printed", "consistent")`` (:func:`model_names` of the keys
    ``derived`` and ``variants`` of ``paper.yaml``, or of the description at ``path``)."""
    top = _document(Path(path) if path is not None else PAPER_FILE)
    return model_names((derived(path), *(top.get("variants") or ())))


def derived(path: Path | None = None) -> str:
    """The name of the paper's derived equations, ``consistent`` (the key ``derived`` of
    ``paper.yaml``, or of the description at ``path``): the corrected paper's model."""
    top = _document(Path(path) if path is not None else PAPER_FILE)
    return top.get("derived", DERIVED)


@functools.cache
def parameters(path: Path | None = None) -> dict:
    """``name -> {"unit", "description", "sign"}`` of the parameters of ``paper.yaml`` (or of
    the description at ``path``), in the file's order.

    Raises
    ------
    MeaningError
        If the file is missing or a parameter has no unit or no description (one line).
    """
    path = Path(path) if path is not None else PAPER_FILE
    found = {}
    for name, entry in _document(path).get("parameters", {}).items():
        if not (isinstance(entry, dict) and entry.get("unit") and entry.get("description")):
            raise MeaningError(f"{path.name}: parameters.{name} has no unit or no description")
        words = " ".join(str(entry["description"]).split())
        found[name] = {
            "unit": str(entry["unit"]),
            "description": words,
            "sign": entry.get("sign", "any"),
        }
    return found


def unit_text(unit: str) -> str:
    """A unit in words: ``kg``; a pure number ``-``."""
    return "-" if unit == DIMENSIONLESS else unit


def sentences(text: str) -> list[str]:
    """The sentences of a description (a full stop, a space and a capital end one)."""
    return [s.rstrip(".") for s in re.split(r"\.\s+(?=[A-Z])", text)]


def _with_unit(sentence: str, unit: str) -> str:
    """``sentence`` with `` [unit]`` after its first clause (up to its first comma)."""
    head, comma, rest = sentence.partition(", ")
    return f"{head} [{unit_text(unit)}]{comma}{rest}"


def phrase(name: str, path: Path | None = None) -> str:
    """The first sentence of the description of ``name``, its unit after the first clause:
    ``disk mass [kg], eq. (40)`` (the command line's help)."""
    entry = parameters(path)[name]
    return _with_unit(sentences(entry["description"])[0], entry["unit"])


def meaning(name: str, path: Path | None = None) -> str:
    """:func:`phrase` with a capital: ``Disk mass [kg], eq. (40)``, the words in parentheses
    after a rejection of ``name``."""
    return _capital(phrase(name, path))


def description(name: str, path: Path | None = None) -> str:
    """The whole description of ``name`` as the schema gives it: :func:`meaning`, then its
    remarks, each a sentence (``Disk mass [kg], eq. (40).``)."""
    entry = parameters(path)[name]
    first, *rest = sentences(entry["description"])
    return " ".join(_capital(s) + "." for s in [_with_unit(first, entry["unit"]), *rest])


def bounds(name: str, path: Path | None = None) -> dict:
    """The JSON-schema bounds of ``name``'s sign: ``{"exclusiveMinimum": 0}`` for positive."""
    return dict(SIGN_BOUNDS[parameters(path)[name]["sign"]])


def unit(name: str, path: Path | None = None) -> str:
    """The unit of ``name``, as the file writes it (``m/s^2``, ``1``)."""
    return parameters(path)[name]["unit"]


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]
