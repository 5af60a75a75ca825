"""From the workflow's configuration to typed parameters, and its validation.

:func:`check` validates a configuration against the JSON schema and then by the checks a
schema cannot express, and reports every violation at once, each as one line naming the key,
the value and what is allowed (jsonschema's own messages name neither the key nor the
alternatives in words). The workflow prints :func:`report` instead of a traceback.

What the checks decide about the mass of the points, m(t) = m0 - k t (eq. 1): m0 > 0 and
k >= 0 are required (k = 0 is the constant-mass limit; k < 0 would mean particles are
absorbed, against eq. 2). Whether m stays positive over the motion, t_f < m0/k, depends on
t_f, which is known only after solving: for any depletion time m0/k some energies are
admissible (t_f falls towards 0 as E0 grows) and lower ones may not be. So no (m0, k) pair
is meaningless in itself; the solver refuses every trial t_f outside (0, m0/k), and a case
whose extremal would need a longer motion fails its job saying so.
"""

from __future__ import annotations

import json
import math
import re

from ..core.cases import CRITICAL, case_key


class ConfigError(ValueError):
    """The configuration is not allowed; ``problems`` holds one line per violation."""

    def __init__(self, problems):
        self.problems = list(problems)
        super().__init__("\n".join(self.problems))


def check(config: dict, schema: dict | None = None) -> None:
    """Validate ``config``; raise :class:`ConfigError` listing every violation.

    The schema (a JSON schema as a dict, draft 2020-12) is checked first; the semantic
    checks run only on a configuration the schema accepts, since they rely on its types.
    """
    problems = schema_problems(config, schema) if schema is not None else []
    if not problems:
        problems = semantic_problems(config, schema or {})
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
            f"{_key(path + [name])} is missing; required: {_allowed(props.get(name, {}))}"
            f"{_meaning(props.get(name, {}))}"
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
            f"{key} = {_show(error.instance)} is not allowed; allowed: each value at most once "
            f"(equal values: {', '.join(_show(v) for v in twice)})"
        ]
    return [
        f"{key} = {_show(error.instance)} is not allowed; allowed: {_allowed(sub)}"
        f"{_meaning(_at(root, path))}{_hint(error.instance)}"
    ]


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
        else:
            schema = schema.get("properties", {}).get(part, {})
    return schema


def _meaning(schema: dict) -> str:
    """First sentence of the key's description, in parentheses (or nothing)."""
    text = " ".join(str(schema.get("description", "")).split())
    text = re.split(r"\.\s+(?=[A-Z])", text)[0].rstrip(".")
    return f" ({text})" if text else ""


def _allowed(schema: dict) -> str:
    """What a schema allows, in words."""
    if "const" in schema:
        return _show(schema["const"])
    if "enum" in schema:
        return "one of " + ", ".join(_show(v) for v in schema["enum"])
    for key in ("oneOf", "anyOf"):
        if key in schema:
            return " or ".join(_allowed(s) for s in schema[key])
    kind = schema.get("type")
    if kind in ("number", "integer"):
        noun = "a number" if kind == "number" else "an integer"
        bounds = [
            f"{op} {_number(schema[name])}"
            for name, op in (
                ("exclusiveMinimum", ">"),
                ("minimum", ">="),
                ("exclusiveMaximum", "<"),
                ("maximum", "<="),
            )
            if name in schema
        ]
        return " ".join([noun, " and ".join(bounds)]).strip()
    if kind == "array":
        lo, hi = schema.get("minItems", 0), schema.get("maxItems")
        if hi is not None:
            size = f"{lo} to {hi}"
        else:
            size = f"at least {lo}" if lo else "any number of"
        distinct = " distinct" if schema.get("uniqueItems") else ""
        return f"a list of {size}{distinct} items, each {_allowed(schema.get('items', {}))}"
    if kind == "object":
        return "a mapping with the keys " + ", ".join(schema.get("properties", {}))
    if kind == "string":
        return "a string"
    if kind == "boolean":
        return "true or false"
    return "see the schema"


def _number(value) -> str:
    """A bound, short: ``1e+06``, ``1e-13``, ``0``, ``9.80665``."""
    text = format(value, "g")
    return text if float(text) == value else repr(value)


def _hint(value) -> str:
    """Advice for the usual YAML slips."""
    if isinstance(value, str):
        if re.fullmatch(r"[+-]?\d+(\.\d*)?[eE][+-]?\d+", value) and "." not in value:
            mantissa, _, exponent = value.lower().partition("e")
            return f"; YAML reads {value} as text: write {mantissa}.0e{exponent}"
        try:
            float(value)
        except ValueError:
            pass
        else:
            return "; a number in quotes is text: write it without quotes"
        if value.strip().lower() == CRITICAL and value != CRITICAL:
            return f"; write {CRITICAL} in lower case"
    return ""


def _show(value) -> str:
    """A value as it would be written in the YAML file (flow style), shortened."""
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif value is None:
        text = "null"
    elif isinstance(value, float):
        text = (
            ".nan"
            if math.isnan(value)
            else ((".inf" if value > 0 else "-.inf") if math.isinf(value) else repr(value))
        )
    elif isinstance(value, str):
        text = json.dumps(value)
    elif isinstance(value, dict):
        text = "{" + ", ".join(f"{k}: {_show(v)}" for k, v in value.items()) + "}"
    elif isinstance(value, (list, tuple)):
        text = "[" + ", ".join(_show(v) for v in value) + "]"
    else:
        text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


# -- semantic checks -------------------------------------------------------------------------


def semantic_problems(config: dict, schema: dict | None = None) -> list[str]:
    """Violations a schema cannot express, on a configuration of the schema's types."""
    schema = schema or {}
    problems = [
        f"{_key(path)} = {_show(value)} is not allowed; allowed: a finite number"
        f"{_meaning(_at(schema, path))}"
        for path, value in _numbers(config, [])
        if not math.isfinite(value)
    ]
    keys = [case_key(e) for e in config.get("energies", []) if _finite_or_word(e)]
    for key in dict.fromkeys(k for k in keys if keys.count(k) > 1):
        problems.append(
            f"energies = {_show(config['energies'])} is not allowed; allowed: each energy at "
            f"most once (E0 = {key} appears {keys.count(key)} times)"
        )
    q3 = config.get("boundary", {}).get("q3_final_over_pi")
    if q3 == 0:
        problems.append(
            "boundary.q3_final_over_pi = 0 is not allowed; allowed: a number other than 0 "
            "(the controls (15) divide by dq3/dt, so q3 is strictly monotone along the motion "
            "and cannot return to its initial value 0, eq. 12)"
        )
    return problems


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
