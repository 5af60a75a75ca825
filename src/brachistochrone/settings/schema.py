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


def load(path: Path = SCHEMA) -> dict:
    """The schema in the file ``path``, the paper's parameters filled in (:func:`complete`)."""
    import yaml

    return complete(yaml.safe_load(Path(path).read_text()))


def complete(schema: dict) -> dict:
    """A copy of ``schema`` whose ``params`` and ``boundary`` keys carry the description and
    bounds of the paper's parameter of their name.

    Raises
    ------
    SchemaError
        If such a key already has a description or a bound (it would be a second copy of the
        paper's words), or the schema lacks one of the paper's keys.
    """
    out = copy.deepcopy(schema)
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
