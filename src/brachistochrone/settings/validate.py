"""From the workflow's configuration to typed parameters, and its validation.

:func:`check` validates a configuration against the JSON schema and then by the checks a
schema cannot express, and reports every violation at once, each as one line naming the key,
the value and what is allowed (jsonschema's own messages name neither the key nor the
alternatives in words). The workflow prints :func:`report` instead of a traceback. The words
are those with which :class:`brachistochrone.core.params.Params` rejects a value given in
Python: both build the line with :func:`~brachistochrone.core.params.not_allowed`.

:func:`read_command_line` first reads the values given with ``--config`` as a config file
would give them (Snakemake leaves every number inside a list or a mapping as text).

What the checks decide about the mass of the points, m(t) = m0 - k t (eq. 1): m0 > 0 and
k >= 0 are required (k = 0 is the constant-mass limit; k < 0 would mean particles are
absorbed, against eq. 2). Whether m stays positive over the motion, t_f < m0/k, depends on
t_f, which is known only after solving: for any depletion time m0/k some energies are
admissible (t_f falls towards 0 as E0 grows) and lower ones may not be. So no (m0, k) pair
is meaningless in itself; the solver refuses every trial t_f outside (0, m0/k), and a case
whose extremal would need a longer motion fails its job saying so.

The schema's violations and the checks a schema cannot make are one concept, the configuration's
validation in words; hence longer than the house's ~300 lines.
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Mapping

from ..core.cases import CRITICAL, case_key
from ..core.feasibility import feasibility_problems
from ..core.params import (
    Q3_NONZERO,
    RULES,
    ParameterError,
    allowed_number,
    from_sections,
    not_allowed,
    one_of,
    show,
    within,
)


class ConfigError(ValueError):
    """The configuration is not allowed; ``problems`` holds one line per violation."""

    def __init__(self, problems):
        self.problems = list(problems)
        super().__init__("\n".join(self.problems))


def check(config: dict, schema: dict | None = None, problem=None) -> None:
    """Validate ``config``; raise :class:`ConfigError` listing every violation.

    The schema (a JSON schema as a dict, draft 2020-12) is checked first; the semantic
    checks run only on a configuration the schema accepts, since they rely on its types.
    ``problem`` is the run's described system (:class:`brachistochrone.core.system.System`)
    where it is not the paper's: the energies are then checked against it, not against the
    paper's params.
    """
    problems = schema_problems(config, schema) if schema is not None else []
    if not problems:
        problems = semantic_problems(config, schema or {}, problem)
    if problems:
        raise ConfigError(problems)


def report(error: ConfigError) -> str:
    """The user-facing message of a rejected configuration (no traceback)."""
    n = len(error.problems)
    lines = [f"Invalid configuration ({n} problem{'s' if n > 1 else ''}):"]
    lines += [f"  - {p}" for p in error.problems]
    lines.append(
        "Every key is documented in workflow/schemas/config.schema.yaml and config/README.md."
    )
    return "\n".join(lines)


# -- values given on the command line --------------------------------------------------------


def read_command_line(config: dict, overrides: Mapping) -> None:
    """Read the text inside the lists and mappings of ``--config`` as YAML, in ``config``.

    Snakemake parses ``--config key=value`` by trying int, float, a boolean, then YAML with
    its BaseLoader, which keeps every scalar inside a list or mapping as text:
    ``energies=[45,120]`` arrives as ``["45", "120"]``, ``params={M: 30}`` as
    ``{"M": "30"}``. ``overrides`` is what Snakemake parsed (``workflow.config_settings.config``)
    and ``config`` the merged configuration, updated in place: each such text is replaced by
    what a config file would have given (YAML's safe loader: ``45`` a number, ``critical`` a
    word, ``1e-12`` text as in a file). A value at the top level (``E0=...``, ``model=...``) is
    left as Snakemake parsed it.
    """
    _read(config, overrides, nested=False)


def _read(config: dict, overrides: Mapping, nested: bool) -> None:
    for key, value in overrides.items():
        if isinstance(value, Mapping) and isinstance(config.get(key), dict):
            _read(config[key], value, nested=True)
        elif isinstance(value, (list, Mapping)) or (nested and isinstance(value, str)):
            config[key] = _as_yaml(value)


def _as_yaml(value):
    """A value of Snakemake's BaseLoader, its text leaves read by YAML's safe loader."""
    import yaml

    if isinstance(value, Mapping):
        return {k: _as_yaml(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_as_yaml(v) for v in value]
    if isinstance(value, str):
        try:
            read = yaml.safe_load(value)
        except yaml.YAMLError:
            return value
        # A scalar only: text that would read as a list or mapping stays the text it was.
        return read if isinstance(read, (str, int, float, bool)) or read is None else value
    return value


# -- schema violations, in words -------------------------------------------------------------


def schema_problems(config: dict, schema: dict) -> list[str]:
    """One line per schema violation: key, value, what is allowed (and the key's meaning)."""
    import jsonschema

    validator = jsonschema.validators.validator_for(schema)(schema)
    problems = []
    for error in validator.iter_errors(config):
        for line in _explain(error, schema):
            if line not in problems:
                problems.append(line)
    return problems


def _explain(error, root: dict) -> list[str]:
    path = list(error.absolute_path)
    key = _key(path)
    kind, sub = error.validator, error.schema
    if kind == "required":
        props = sub.get("properties", {})
        return [
            f"{_key(path + [name])} is missing; required: {allowed(props.get(name, {}))}"
            f"{_in_parentheses(meaning(props.get(name, {})))}"
            for name in error.validator_value
            if name not in error.instance
        ]
    if kind == "additionalProperties":
        known = list(sub.get("properties", {}))
        where = f"keys of {key}" if path else "top-level keys"
        return [
            f"{_key(path + [name])} is not a known key; allowed {where}: {', '.join(known)}"
            for name in error.instance
            if name not in known
        ]
    if kind == "uniqueItems":
        same = [_same(v) for v in error.instance]
        twice = [v for v, s in zip(error.instance, same, strict=True) if same.count(s) > 1]
        return [
            f"{key} = {show(error.instance)} is not allowed; allowed: each value at most once "
            f"(equal values: {', '.join(show(v) for v in twice)})"
        ]
    if "propertyNames" in error.schema_path:  # a name of a mapping of names (maps.grids)
        return [f"{key}: the name {show(error.instance)} is not allowed; allowed: "
                f"{allowed(sub)}{_in_parentheses(meaning(sub))}"]  # fmt: skip
    described = meaning(_at(root, path))
    return [not_allowed(key, error.instance, allowed(sub), described) + _hint(error.instance)]


def _same(value):
    """Equality as JSON schema's uniqueItems sees it (1 == 1.0, but true != 1)."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return ("number", float(value))
    return ("other", json.dumps(value, sort_keys=True))


def _key(path) -> str:
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "the configuration"


def _at(schema: dict, path) -> dict:
    """Sub-schema describing the value at ``path`` (for its description)."""
    for part in path:
        if isinstance(part, int):
            schema = schema.get("items", {})
        elif part in schema.get("properties", {}):
            schema = schema["properties"][part]
        else:  # a key of a mapping of names (the maps' grids, their axes)
            extra = schema.get("additionalProperties")
            schema = extra if isinstance(extra, dict) else {}
    return schema


def meaning(schema: dict) -> str:
    """The first sentence of a key's description (or nothing): the words in parentheses after
    a rejection; :data:`brachistochrone.core.params.RULES` holds the same for ``Params``."""
    text = " ".join(str(schema.get("description", "")).split())
    return re.split(r"\.\s+(?=[A-Z])", text)[0].rstrip(".")


def _in_parentheses(text: str) -> str:
    return f" ({text})" if text else ""


def allowed(schema: dict) -> str:
    """What a schema allows, in words."""
    if "const" in schema:
        return show(schema["const"])
    if "enum" in schema:
        return one_of(schema["enum"])
    for key in ("oneOf", "anyOf"):
        if key in schema:
            return " or ".join(allowed(s) for s in schema[key])
    kind = schema.get("type")
    if kind in ("number", "integer"):
        return allowed_number(schema, integer=kind == "integer")
    if kind == "array":
        lo, hi = schema.get("minItems", 0), schema.get("maxItems")
        if hi is not None:
            size = f"{lo} to {hi}"
        else:
            size = f"at least {lo}" if lo else "any number of"
        distinct = " distinct" if schema.get("uniqueItems") else ""
        return f"a list of {size}{distinct} items, each {allowed(schema.get('items', {}))}"
    if kind == "object":
        extra = schema.get("additionalProperties")
        if isinstance(extra, dict):
            names = schema.get("propertyNames", {})
            size = [f"{w} {schema[k]}" for k, w in (("minProperties", "at least"),
                    ("maxProperties", "at most")) if k in schema]  # fmt: skip
            keys = f"{' and '.join(size)} " if size else ""
            words = f"matching {names['pattern']}" if "pattern" in names else allowed(names)
            return f"a mapping of {keys}names ({words if names else 'any'}), each to " + (
                allowed(extra)
            )
        return "a mapping with the keys " + ", ".join(schema.get("properties", {}))
    if kind == "string" or "pattern" in schema:
        return f"a string matching {schema['pattern']}" if "pattern" in schema else "a string"
    if kind == "boolean":
        return "true or false"
    return "see the schema"


def _hint(value) -> str:
    """Advice for the usual YAML slips.

    PyYAML reads YAML 1.1, whose floats have a point in the mantissa and a sign in the
    exponent: ``1e6``, ``1.0e6`` and ``1e-12`` are text, ``1.0e+6`` and ``1.0e-12`` numbers.
    """
    if isinstance(value, str):
        exponential = re.fullmatch(r"([+-]?(?:\d+\.?\d*|\.\d+))[eE]([+-]?)(\d+)", value)
        if exponential:
            mantissa, sign, digits = exponential.groups()
            number = f"{mantissa if '.' in mantissa else mantissa + '.0'}e{sign or '+'}{digits}"
            if number != value:
                return f"; YAML reads {value} as text: write {number}"
        try:
            float(value)
        except ValueError:
            pass
        else:
            return "; a number in quotes is text: write it without quotes"
        if value.strip().lower() == CRITICAL and value != CRITICAL:
            return f"; write {CRITICAL} in lower case"
    return ""


# -- semantic checks -------------------------------------------------------------------------


def semantic_problems(config: dict, schema: dict | None = None, problem=None) -> list[str]:
    """Violations a schema cannot express, on a configuration of the schema's types."""
    schema = schema or {}
    problems = [
        not_allowed(_key(path), value, "a finite number", meaning(_at(schema, path)))
        for path, value in _numbers(config, [])
        if not math.isfinite(value)
    ]
    keys = [case_key(e) for e in config.get("energies", []) if _finite_or_word(e)]
    for key in dict.fromkeys(k for k in keys if keys.count(k) > 1):
        problems.append(
            f"energies = {show(config['energies'])} is not allowed; allowed: each energy at "
            f"most once (E0 = {key} appears {keys.count(key)} times)"
        )
    q3 = config.get("boundary", {}).get("q3_final_over_pi")
    if q3 == 0:
        rule = RULES["q3_final_over_pi"]
        problems.append(not_allowed(rule.key, q3, "a number other than 0", Q3_NONZERO))
    problems += map_problems(config.get("maps", {}), problem)
    if not problems:
        problems += physical_problems(config, problem)
    return problems


#: At most this many points in one map (a cluster's day at ~10 ms per point and model).
MAX_MAP_POINTS = 1_000_000


def map_problems(maps: dict, problem=None) -> list[str]:
    """What the schema cannot say about the maps: each axis rises from low to high (or is one
    value), within its parameter's range; a map of t_f has energies, one of E0c none; a curve
    runs between two values of its parameter's range. The ranges are the paper's (its
    parameters' rules), or, with ``problem`` a described system, what its description allows
    of each value with the others at the run's (:func:`_value_problems`)."""
    problems = []
    for name, spec in maps.get("grids", {}).items():
        key = f"maps.grids.{name}"
        count = 1
        for param, axis in spec.get("axes", {}).items():
            where = f"{key}.axes.{param}"
            low, high, points = axis["low"], axis["high"], axis["points"]
            count *= points
            for end in ("low", "high"):
                problems += _value_problems(f"{where}.{end}", param, axis[end], problem)
            if points == 1 and high != low:
                problems.append(not_allowed(f"{where}.high", high, f"{show(low)} (= low, "
                                            "since points = 1)"))  # fmt: skip
            if points > 1 and not high > low:
                problems.append(not_allowed(f"{where}.high", high, f"a number > low = "
                                            f"{show(low)} (points = {points})"))  # fmt: skip
        if problem is not None and len(spec.get("axes", {})) == 2 and not problems:
            problems += _corner_problems(f"{key}.axes", spec["axes"], problem)
        if count > MAX_MAP_POINTS:
            problems.append(not_allowed(f"{key}.axes", spec["axes"], f"at most {MAX_MAP_POINTS}"
                                        f" points in all (these axes give {count})"))  # fmt: skip
        energies = spec.get("energies", [])
        if spec.get("quantity") == "tf" and not energies:
            problems.append(not_allowed(f"{key}.energies", energies, "at least one energy [J] "
                                        "for a map of t_f (quantity: tf)"))  # fmt: skip
        if spec.get("quantity") == "E0c" and energies:
            problems.append(not_allowed(f"{key}.energies", energies, "[] for a map of the "
                                        "critical energy (quantity: E0c)"))  # fmt: skip
    for name, spec in maps.get("curves", {}).items():
        key = f"maps.curves.{name}"
        for end in ("start", "stop"):
            problems += _value_problems(f"{key}.{end}", spec["parameter"], spec[end], problem)
        if spec["stop"] == spec["start"]:
            problems.append(not_allowed(f"{key}.stop", spec["stop"], "a number other than "
                                        f"start = {show(spec['start'])}"))  # fmt: skip
    return problems


def _value_problems(key: str, param: str, value, problem=None) -> list[str]:
    """``[]`` if ``param`` may take ``value`` in a map or a curve, else its one line: within
    the paper's rule of ``param``, or (``problem`` a described system) what its description
    allows with the other parameters at the run's values, in the description's words."""
    if problem is None:
        rule = RULES[param]
        if within(value, rule.bounds):
            return []
        return [not_allowed(key, value, allowed_number(rule.bounds), rule.meaning)]
    from ..core.description import with_values
    from ..core.expressions import DescriptionError, first_line

    desc = problem.description
    try:
        with_values(desc, {param: value})
    except DescriptionError as exc:
        why = first_line(exc).removeprefix(f"{desc.name}: ")
        return [f"{key} = {show(value)} (system {desc.name}): {why}"]
    return []


def _corner_problems(key: str, axes: dict, problem) -> list[str]:
    """The first corner of a grid over two parameters of a described system that its
    description refuses (each value may be allowed alone, and two together not: a mass
    <= 0), as one line; ``[]`` if it allows all four."""
    from ..core.description import with_values
    from ..core.expressions import DescriptionError, first_line

    (x, ax), (y, ay) = axes.items()
    desc = problem.description
    for vx in (ax["low"], ax["high"]):
        for vy in (ay["low"], ay["high"]):
            try:
                with_values(desc, {x: vx, y: vy})
            except DescriptionError as exc:
                why = first_line(exc).removeprefix(f"{desc.name}: ")
                return [
                    f"{key} = {show(axes)} (system {desc.name}): at {x} = {show(vx)}, "
                    f"{y} = {show(vy)}: {why}"
                ]
    return []


def physical_problems(config: dict, problem=None) -> list[str]:
    """The necessary physical conditions (:mod:`brachistochrone.core.feasibility`) that the
    configured parameters break at an energy the default run solves: each configured energy,
    Figure 6's, the sweep's lowest and the critical energy's search start. The same lines as
    the solver's refusal (``brachistochrone.solve``, the CLI), before any job runs. (The
    parameter study's energies are checked by its own jobs: its k replaces params.k.)
    ``problem``: a described system checked instead of the paper's params."""
    sections = ("model", "params", "boundary")
    if problem is not None:
        params = problem
    elif not all(s in config for s in sections):
        return []
    else:
        try:
            params = from_sections(*(config[s] for s in sections))
        except ParameterError:
            return []  # the values themselves are refused above, one by one
    energies = [(f"energies[{i}]", e) for i, e in enumerate(config.get("energies", []))]
    figures = config.get("figures", {}).get("centrode_energies", [])
    energies += [(f"figures.centrode_energies[{i}]", e) for i, e in enumerate(figures)]
    energies += [("sweep.low", config.get("sweep", {}).get("low"))]
    energies += [("critical.search_start", config.get("critical", {}).get("search_start"))]
    return feasibility_problems(params, [(k, e) for k, e in energies if e is not None])


def _finite_or_word(energy) -> bool:
    return energy == CRITICAL or (isinstance(energy, (int, float)) and math.isfinite(energy))


def _numbers(value, path):
    """``(path, float)`` of every float leaf of a nested configuration."""
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _numbers(v, path + [k])
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _numbers(v, path + [i])
    elif isinstance(value, float):
        yield path, value
