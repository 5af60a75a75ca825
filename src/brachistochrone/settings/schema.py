"""The configuration's JSON schema as the workflow, the validation and the generated documents
read it: ``workflow/schemas/config.schema.yaml`` with the paper's parameters filled in.

The schema's keys ``params.*`` and ``boundary.*`` state their type only: the meaning, the unit
and the sign of each are the paper's parameter of that name in ``config/systems/paper.yaml``
(:mod:`brachistochrone.core.meanings`), the one place they are written. :func:`load` adds to
each its ``description`` (:func:`~brachistochrone.core.meanings.description`, whose first
sentence a rejection quotes) and the bounds of its sign (``positive``: > 0, ``nonnegative``:
>= 0), so that every reader of the schema sees what it always did.

The names a map's axes and a curve's parameter may take (:func:`parameter_name_nodes`) are
the parameters of the run's system: :func:`load` allows the paper's, the names of
``config/systems/paper.yaml`` in its order; a run of a system of the user's checks its
configuration against :func:`with_parameter_names` of its own.

The keys that name a model (``model``, the ``models`` of each map and curve) state no list of
them either: :func:`load` fills their ``enum`` with the models of the run's system, its
description's derived equations and declared variants
(:attr:`~brachistochrone.core.description.SystemDescription.model_variants`), by default the
paper's (:func:`~brachistochrone.core.meanings.models`: ``as_printed``, ``consistent``).
"""

from __future__ import annotations

import copy
from pathlib import Path

from ..core import meanings
from ..core.params import RULES

#: The schema, relative to the repository's root.
SCHEMA = Path("workflow/schemas/config.schema.yaml")


class SchemaError(ValueError):
    """The schema states what paper.yaml states (a description or bounds of a paper's key), or
    misses one of its keys."""


#: Where the schema names a model: the key ``model`` and the items of the ``models`` of each
#: map and curve (paths of keys from the schema's root).
MODEL_KEYS = (
    ("properties", "model"),
    ("properties", "maps", "properties", "grids", "additionalProperties", "properties", "models",
     "items"),
    ("properties", "maps", "properties", "curves", "additionalProperties", "properties",
     "models", "items"),
)  # fmt: skip


def load(path: Path = SCHEMA, models=None) -> dict:
    """The schema in the file ``path``, the paper's parameters and the models filled in
    (:func:`complete`; ``models``: the run's system's, default the paper's)."""
    import yaml

    return complete(yaml.safe_load(Path(path).read_text()), models)


def complete(schema: dict, models=None) -> dict:
    """A copy of ``schema`` whose ``params`` and ``boundary`` keys carry the description and
    bounds of the paper's parameter of their name, and whose keys of a model
    (:data:`MODEL_KEYS`) allow ``models`` (default the paper's, read from ``paper.yaml``).

    Raises
    ------
    SchemaError
        If such a key already has a description, a bound or an enum (it would be a second
        copy of what a description states), or the schema lacks one of them.
    """
    out = copy.deepcopy(schema)
    names = list(meanings.models() if models is None else meanings.model_names(models))
    for keys in MODEL_KEYS:
        node = out
        for key in keys:
            node = node.get(key) if isinstance(node, dict) else None
        shown = ".".join(k for k in keys if k not in ("properties", "additionalProperties"))
        if node is None:
            raise SchemaError(f"the schema has no key {shown}; allowed: every key of a model")
        if "enum" in node:
            raise SchemaError(
                f"the schema's {shown} states an enum; allowed: its type only (the models are "
                "those of the run's system description)"
            )
        node["enum"] = list(names)
    for name, rule in RULES.items():
        section, key = rule.key.split(".")
        node = out["properties"][section]["properties"].get(key)
        if node is None:
            raise SchemaError(f"the schema has no key {rule.key}; allowed: every paper's key")
        own = [k for k in ("description", *rule.bounds, *meanings.SIGN_BOUNDS["positive"],
               *meanings.SIGN_BOUNDS["nonnegative"]) if k in node]  # fmt: skip
        if own:
            raise SchemaError(
                f"the schema's {rule.key} states {', '.join(sorted(set(own)))}; allowed: its "
                "type only (its words and sign are config/systems/paper.yaml's)"
            )
        node.update(rule.bounds)
        node["description"] = meanings.description(name)
    for node in parameter_name_nodes(out):
        if "enum" in node:
            raise SchemaError(
                "the schema's maps name their parameters; allowed: a type only (they are the "
                "parameters of the run's system, config/systems/paper.yaml's for the paper's)"
            )
    return with_parameter_names(out, meanings.parameters())


def parameter_name_nodes(schema: dict) -> list[dict]:
    """The schemas of the names of a map's axes and of a curve's parameter, in ``schema``."""
    maps = schema["properties"]["maps"]["properties"]
    return [
        maps["grids"]["additionalProperties"]["properties"]["axes"]["propertyNames"],
        maps["curves"]["additionalProperties"]["properties"]["parameter"],
    ]


def with_parameter_names(schema: dict, names, system: str | None = None) -> dict:
    """A copy of ``schema`` whose maps may vary the parameters ``names`` only (in their order);
    ``system`` names the system they are of in a refusal of an axis's name."""
    out = copy.deepcopy(schema)
    for node in parameter_name_nodes(out):
        node["enum"] = list(names)
    if system is not None:
        for node in parameter_name_nodes(out):
            node["description"] = f"the parameters of system {system}"
    return out
