"""A system description: one YAML file states a body, its variable-mass points and its loads.

The system is that of the paper's section 1, in general: a rigid body moving in the vertical
plane ``Oxy`` with its frame ``C xi eta`` (unit vectors ``lambda``, ``mu``) at its own centre
``C``, and material points ``l`` fixed in that frame whose masses ``m_l(t)`` vary (eq. 1) while
they expel particles at the relative velocity ``v_l^rel`` (eq. 2). The coordinates are
``q = (x_C, y_C, phi)`` (eq. 3), ``phi`` the angle from ``Ox`` to ``C xi``. A file states:

``name``, ``description``
    words, used in messages and reports;
``parameters``
    ``name: {value, unit, description}`` for every symbol the formulas use besides ``t``;
    values in SI (the unit is a label, never converted). Optional ``sign``: ``positive``
    (value > 0), ``nonnegative`` (value >= 0) or ``any`` (the default); the first two declare
    the symbol positive to sympy (a value 0 is then the limit, as the paper's ``k = 0``);
``body``
    ``{mass, inertia}``: ``M_b`` and ``I_C`` about ``C``, constants;
``points``
    a list of ``{name, at, mass, v_rel}``: the position ``(xi, eta)`` in the body frame
    (constants), the mass law ``m_l(t)`` and the relative velocity ``(xi, eta)`` of the
    expelled particles in the body frame (may use ``t``); the thrust is ``m_l' v_l^rel``;
``gravity``
    ``g``: uniform, along ``-y``, on the body and on every point, ``Pi = g (M_b y_C +
    sum m_l y_l)`` (eq. 5), a constant;
``forces`` (optional, default ``[0, 0, 0]``)
    the non-potential generalized forces ``Q^w`` of eq. (6), in ``t``, ``q1``, ``q2``,
    ``q3`` (no velocities);
``final``
    the final position ``q(t_f)`` of eq. (13), constants; the start is ``q(0) = 0`` with the
    energy ``E(0) = E0`` (eq. 12);
``variants`` (optional, default ``[]``)
    further variants of the equations beside the derived one: only ``as_printed`` (eq. 18 as
    the paper prints it, :mod:`brachistochrone.symbolic.model`), for a system whose equation
    parameters are the paper's ``(M, m0, k, v_r, R, g)``.
``derived`` (optional, default ``derived``)
    the name of the variant of the equations derived from the file (a word; the paper's
    ``consistent``), which the run's ``model``, the tree of its results and the tables'
    columns call it by. A system's models are this name and its ``variants``
    (:attr:`SystemDescription.model_variants`, in the order of their names), read from the
    file, never listed in code.

Formulas are checked by :mod:`.expressions` and evaluated only by its small evaluator. A file
that is not allowed is refused by :func:`load` with one line (:class:`DescriptionError`) that
names the key, the value and what is allowed, before anything else runs.

The module is ~500 lines: the format's keys, their checks and the words of every refusal are
kept in one place, so that the README's list of refusals has one source.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from . import meanings
from .expressions import COORDINATES, TIME, DescriptionError, Expression, evaluate, parse
from .expressions import valid_name as _name_problem
from .params import PARAM_NAMES

__all__ = [
    "DescriptionError",
    "Parameter",
    "Body",
    "Point",
    "SystemDescription",
    "load",
    "loads",
    "with_values",
    "REQUIRED",
    "OPTIONAL",
    "SIGNS",
    "VARIANTS",
    "PRINTED",
    "DERIVED",
]

#: The keys of a file: every one of REQUIRED must be there, and nothing besides OPTIONAL.
REQUIRED = ("name", "description", "parameters", "body", "points", "gravity", "final")
OPTIONAL = ("forces", "variants", "derived")

#: The keys of a parameter, of the body and of a point.
PARAMETER_KEYS, PARAMETER_OPTIONAL = ("value", "unit", "description"), ("sign",)
BODY_KEYS = ("mass", "inertia")
POINT_KEYS = ("name", "at", "mass", "v_rel")

#: What a parameter's ``sign`` allows, in words; ``any`` is the default.
SIGNS = {"positive": "a number > 0", "nonnegative": "a number >= 0", "any": "a finite number"}

#: The one variant a file may declare beside the derived equations: eq. (18) as the paper
#: prints it, typed in (:mod:`brachistochrone.symbolic.model`), the paper's departure.
PRINTED = "as_printed"
VARIANTS = (PRINTED,)

#: The name of the variant of the equations derived from the description where the file
#: names none (its key ``derived``).
DERIVED = meanings.DERIVED

#: What the name of the derived variant may be: a word (it names a tree of results and the
#: columns of tables), not one of the variants a file may declare.
_VARIANT_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*")

#: What a point's name may be: a word (it names the columns ``x_<name>``, ``y_<name>`` of its
#: path), and none of the names the tables give C, the body's centre, and the centrodes.
_POINT_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*")
RESERVED_POINT_NAMES = ("C", "b", "r0", "rf")

_NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")


@dataclass(frozen=True)
class Parameter:
    """A parameter: its value (SI), its unit (a label) and its meaning."""

    value: float
    unit: str
    description: str
    sign: str = "any"


@dataclass(frozen=True)
class Body:
    """The body: mass ``M_b`` and moment of inertia ``I_C`` about its centre ``C``."""

    mass: Expression
    inertia: Expression


@dataclass(frozen=True)
class Point:
    """A variable-mass point: position ``at`` and relative velocity ``v_rel`` in the body
    frame ``(xi, eta)``, mass law ``mass`` in ``t``."""

    name: str
    at: tuple
    mass: Expression
    v_rel: tuple


@dataclass(frozen=True)
class SystemDescription:
    """A checked system description (see the module docstring for the meaning of each field).

    ``sha256`` is that of the file's bytes and ``source`` its path; ``overrides`` the
    values :func:`with_values` set (empty for a file as loaded).
    """

    name: str
    description: str
    parameters: dict
    body: Body
    points: tuple
    gravity: Expression
    forces: tuple
    final: tuple
    variants: tuple
    sha256: str
    source: str
    overrides: dict = field(default_factory=dict)
    derived: str = DERIVED

    def values(self) -> dict:
        """``name -> value`` of every parameter, in declaration order."""
        return {name: p.value for name, p in self.parameters.items()}

    def equation_expressions(self) -> list:
        """``(key, expression)`` of every formula of the equations of motion (all but the
        final position)."""
        found = [("body.mass", self.body.mass), ("body.inertia", self.body.inertia)]
        for i, point in enumerate(self.points):
            found += [(f"points[{i}].at[{j}]", e) for j, e in enumerate(point.at)]
            found.append((f"points[{i}].mass", point.mass))
            found += [(f"points[{i}].v_rel[{j}]", e) for j, e in enumerate(point.v_rel)]
        found.append(("gravity", self.gravity))
        found += [(f"forces[{j}]", e) for j, e in enumerate(self.forces)]
        return found

    def equation_parameters(self) -> tuple:
        """The parameters the equations of motion use, in declaration order (the ``par`` of
        the derived model)."""
        used = set().union(*(e.names for _key, e in self.equation_expressions()))
        return tuple(name for name in self.parameters if name in used)

    def final_parameters(self) -> tuple:
        """The parameters used only by the final position (as the paper's ``a``)."""
        used = set().union(*(e.names for e in self.final))
        equation = set(self.equation_parameters())
        return tuple(name for name in self.parameters if name in used and name not in equation)

    def final_values(self) -> tuple:
        """The final position ``q(t_f)`` of eq. (13) at the parameters' values."""
        values = self.values()
        return tuple(evaluate(e.tree, values) for e in self.final)

    @property
    def model_variants(self) -> tuple:
        """The system's models: the variant of its derived equations (:attr:`derived`) and
        those the file declares, in the order of their names
        (:func:`~brachistochrone.core.meanings.model_names`); the one list of them."""
        return meanings.model_names((self.derived, *self.variants))

    def is_derived(self, variant: str) -> bool:
        """Whether ``variant`` is the one of the equations derived from the file."""
        return variant == self.derived


# -- reading ---------------------------------------------------------------------------------


class _Loader(yaml.SafeLoader):
    """PyYAML's safe loader, refusing a key written twice in one mapping (which it would
    otherwise overwrite silently)."""


def _mapping(loader, node, deep=False):
    seen = set()
    for key_node, _value in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in seen:
            raise DescriptionError(
                f"line {key_node.start_mark.line + 1}: the key {key!r} is written twice; "
                "allowed: each key once"
            )
        seen.add(key)
    return loader.construct_mapping(node, deep=deep)


_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)


def load(path) -> SystemDescription:
    """Read and check the system description in the YAML file ``path``.

    Raises
    ------
    DescriptionError
        One line, ``<file>: <key>: <value> <what is wrong>; allowed: <what is allowed>``.
    """
    path = Path(path)
    data = path.read_bytes()
    return loads(data, source=str(path))


def loads(data, source: str = "<string>") -> SystemDescription:
    """:func:`load` of the text (or bytes) ``data``; ``source`` names it in messages."""
    raw = data.encode() if isinstance(data, str) else bytes(data)
    label = Path(source).name
    try:
        try:
            document = yaml.load(raw.decode("utf-8"), Loader=_Loader)  # a SafeLoader
        except UnicodeDecodeError as error:
            raise DescriptionError(f"the file is not UTF-8 text ({error.reason})") from None
        except yaml.YAMLError as error:
            first = " ".join(str(error).split())
            raise DescriptionError(f"the file is not YAML: {first}") from None
        return _check(document, hashlib.sha256(raw).hexdigest(), source)
    except DescriptionError as error:
        raise DescriptionError(f"{label}: {error}") from None


def with_values(desc: SystemDescription, values: dict) -> SystemDescription:
    """``desc`` with the parameters ``values`` (name -> number) set, checked again (signs,
    the body's mass and inertia, the points' masses, the final position).

    Raises
    ------
    DescriptionError
        If a name is not a parameter of ``desc`` or a value is not allowed.
    """
    parameters = dict(desc.parameters)
    for name, value in values.items():
        if name not in parameters:
            raise DescriptionError(
                f"{desc.name}: {name!r} is not a parameter; allowed: {', '.join(parameters)}"
            )
        old = parameters[name]
        key = f"parameters.{name}.value"
        parameters[name] = dataclasses.replace(old, value=_value(value, key, old.sign))
    new = dataclasses.replace(
        desc, parameters=parameters, overrides={**desc.overrides, **dict(values)}
    )
    try:
        _check_values(new)
    except DescriptionError as error:
        raise DescriptionError(f"{desc.name}: {error}") from None
    return new


# -- the checks ------------------------------------------------------------------------------


def _keys(value, key: str, required, optional=()) -> dict:
    """``value`` as a mapping with every required key and no other than the optional."""
    where = f"{key}: " if key else ""
    if not isinstance(value, dict):
        raise DescriptionError(
            f"{where}{_show(value)} is not a mapping; allowed: a mapping with the keys "
            + ", ".join(required)
        )
    missing = [k for k in required if k not in value]
    if missing:
        raise DescriptionError(
            f"{where}the key {missing[0]} is missing; required: {', '.join(required)}"
            + (f" (optional: {', '.join(optional)})" if optional else "")
        )
    unknown = [k for k in value if k not in required and k not in optional]
    if unknown:
        raise DescriptionError(
            f"{where}the key {unknown[0]!r} is not known; allowed keys: "
            + ", ".join((*required, *optional))
        )
    return value


def _text(value, key: str, empty: bool = True) -> str:
    if not isinstance(value, str) or (not empty and not value.strip()):
        kind = "a string" if empty else "a string that is not empty"
        raise DescriptionError(f"{key}: {_show(value)} is not allowed; allowed: {kind}")
    return value


def _vector(value, key: str, n: int) -> list:
    if not isinstance(value, list) or len(value) != n:
        raise DescriptionError(
            f"{key}: {_show(value)} is not allowed; allowed: a list of {n} formulas"
        )
    return value


def _value(value, key: str, sign: str) -> float:
    """A parameter's value: a finite number within its sign (a string of a decimal number,
    as PyYAML reads ``1e-3``, counts as the number)."""
    if isinstance(value, str) and _NUMBER.fullmatch(value.strip()):
        value = float(value)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        ok = False
    else:
        try:
            value = float(value)
        except OverflowError:
            value = math.inf
        ok = math.isfinite(value) and (
            sign == "any" or (value > 0 if sign == "positive" else value >= 0)
        )
    if not ok:
        raise DescriptionError(
            f"{key}: {_show(value)} is not allowed; allowed: {SIGNS[sign]} (sign: {sign})"
        )
    return value


def _check(document, sha256: str, source: str) -> SystemDescription:
    top = _keys(document, "", REQUIRED, OPTIONAL)
    name = _text(top["name"], "name", empty=False)
    description = _text(top["description"], "description")

    declared = top["parameters"]
    if declared is None:
        declared = {}
    if not isinstance(declared, dict):
        raise DescriptionError(
            f"parameters: {_show(declared)} is not allowed; allowed: a mapping name -> "
            "{value, unit, description}"
        )
    parameters = {}
    for pname, entry in declared.items():
        problem = _name_problem(pname)
        if problem:
            raise DescriptionError(
                f"parameters: the name {_show(pname)} {problem}; allowed: a name such as M, m0, v_r"
            )
        key = f"parameters.{pname}"
        entry = _keys(entry, key, PARAMETER_KEYS, PARAMETER_OPTIONAL)
        sign = entry.get("sign", "any")
        if sign not in SIGNS:
            raise DescriptionError(
                f"{key}.sign: {_show(sign)} is not allowed; allowed: one of {', '.join(SIGNS)}"
            )
        parameters[pname] = Parameter(
            value=_value(entry["value"], f"{key}.value", sign),
            unit=_text(entry["unit"], f"{key}.unit"),
            description=_text(entry["description"], f"{key}.description"),
            sign=sign,
        )
    names = tuple(parameters)

    def formula(value, key, variables=(), note=""):
        return parse(value, key=key, parameters=names, variables=variables, note=note)

    constant = "(a constant: the parameters only)"
    raw_body = _keys(top["body"], "body", BODY_KEYS)
    body = Body(
        formula(raw_body["mass"], "body.mass", note=constant),
        formula(raw_body["inertia"], "body.inertia", note=constant),
    )

    raw_points = top["points"]
    if raw_points is None:
        raw_points = []
    if not isinstance(raw_points, list):
        raise DescriptionError(
            f"points: {_show(raw_points)} is not allowed; allowed: a list of "
            "{name, at, mass, v_rel}"
        )
    points, seen = [], {}
    for i, raw in enumerate(raw_points):
        key = f"points[{i}]"
        raw = _keys(raw, key, POINT_KEYS)
        pname = _text(raw["name"], f"{key}.name", empty=False)
        if not _POINT_NAME.fullmatch(pname) or pname in RESERVED_POINT_NAMES:
            raise DescriptionError(
                f"{key}.name: {_show(pname)} is not allowed; allowed: a word of letters, digits "
                "and _ that starts with a letter, other than "
                + ", ".join(RESERVED_POINT_NAMES)
                + " (C is the body's centre; b, r0, rf name the centrodes beside the points' "
                "paths in the tables)"
            )
        if pname in seen:
            raise DescriptionError(
                f"{key}.name: {_show(pname)} is the name of points[{seen[pname]}] too; "
                "allowed: a name not used by another point"
            )
        seen[pname] = i
        at = tuple(
            formula(v, f"{key}.at[{j}]", note=constant)
            for j, v in enumerate(_vector(raw["at"], f"{key}.at", 2))
        )
        if raw["mass"] is None:
            raise DescriptionError(
                f"{key}.mass: null is not allowed; allowed: a mass law m(t), a formula in t "
                "and the parameters (eq. 1)"
            )
        mass = formula(
            raw["mass"], f"{key}.mass", (TIME,), "(a mass law m(t) depends on t only, eq. 1)"
        )
        v_rel = tuple(
            formula(v, f"{key}.v_rel[{j}]", (TIME,), "(in the body frame, a function of t)")
            for j, v in enumerate(_vector(raw["v_rel"], f"{key}.v_rel", 2))
        )
        points.append(Point(pname, at, mass, v_rel))

    gravity = formula(top["gravity"], "gravity", note=constant)
    forces = tuple(
        formula(v, f"forces[{j}]", (TIME, *COORDINATES), "(Q^w of eq. 6, in q and t only)")
        for j, v in enumerate(_vector(top.get("forces", [0, 0, 0]), "forces", 3))
    )
    final = tuple(
        formula(v, f"final[{j}]", note="(q(t_f) of eq. 13 is a constant)")
        for j, v in enumerate(_vector(top["final"], "final", 3))
    )

    variants = top.get("variants", [])
    if not isinstance(variants, list) or any(v not in VARIANTS for v in variants):
        raise DescriptionError(
            f"variants: {_show(variants)} is not allowed; allowed: a list of " + ", ".join(VARIANTS)
        )
    if len(set(variants)) != len(variants):
        raise DescriptionError(
            f"variants: {_show(variants)} names a variant twice; allowed: each once"
        )
    derived = top.get("derived", DERIVED)
    if not (isinstance(derived, str) and _VARIANT_NAME.fullmatch(derived)) or derived in VARIANTS:
        raise DescriptionError(
            f"derived: {_show(derived)} is not allowed; allowed: a word of letters, digits and _ "
            "that starts with a letter (the name of the derived equations' variant), other than "
            + ", ".join(VARIANTS)
        )

    desc = SystemDescription(
        name=name,
        description=description,
        parameters=parameters,
        body=body,
        points=tuple(points),
        gravity=gravity,
        forces=forces,
        final=final,
        variants=tuple(variants),
        sha256=sha256,
        source=source,
        derived=derived,
    )
    if PRINTED in desc.variants and desc.equation_parameters() != PARAM_NAMES:
        raise DescriptionError(
            f"variants: {_show(variants)} is not allowed for equation parameters "
            f"({', '.join(desc.equation_parameters())}); allowed: {PRINTED} only where they "
            f"are the paper's ({', '.join(PARAM_NAMES)}), eq. (18)"
        )
    _check_values(desc)
    return desc


def _check_values(desc: SystemDescription) -> None:
    """The checks at the parameters' values: every formula finite at ``t = 0, q = 0``, the
    body's mass and inertia > 0, the points' masses >= 0 at ``t = 0``, a final position
    other than the start with a final angle other than 0."""
    values = desc.values()
    at_start = {**values, TIME: 0.0, **dict.fromkeys(COORDINATES, 0.0)}
    shown = ", ".join(f"{k} = {v!r}" for k, v in values.items())
    where = f"at t = 0, q = 0 and the given values ({shown})"
    numbers = {}
    for key, e in [*desc.equation_expressions()] + [
        (f"final[{j}]", e) for j, e in enumerate(desc.final)
    ]:
        number = evaluate(e.tree, at_start)
        if math.isnan(number):
            raise DescriptionError(
                f"{key}: {_show(e.text)} has no finite value {where}; allowed: a formula "
                "finite there"
            )
        numbers[key] = number
    for key, meaning in (("body.mass", "the body's mass M_b"), ("body.inertia", "I_C")):
        if not numbers[key] > 0:
            raise DescriptionError(
                f"{key}: {_show(getattr(desc.body, key.split('.')[1]).text)} = "
                f"{numbers[key]!r} at the given values ({shown}); allowed: a value > 0 "
                f"({meaning}; the metric of eq. 3 must be positive definite)"
            )
    for i, point in enumerate(desc.points):
        if numbers[f"points[{i}].mass"] < 0:
            raise DescriptionError(
                f"points[{i}].mass: {_show(point.mass.text)} = {numbers[f'points[{i}].mass']!r}"
                f" at t = 0 and the given values ({shown}); allowed: a mass >= 0"
            )
    final = tuple(numbers[f"final[{j}]"] for j in range(3))
    text = "[" + ", ".join(e.text for e in desc.final) + "]"
    if final == (0.0, 0.0, 0.0):
        raise DescriptionError(
            f"final: {text} = [0, 0, 0] is the start q(0) = 0 (eq. 12); allowed: a final "
            "position other than the start (eq. 13)"
        )
    if final[2] == 0.0:
        raise DescriptionError(
            f"final[2]: {_show(desc.final[2].text)} = 0 at the given values ({shown}); "
            "allowed: a final angle other than 0 (the control moment u3 of eq. 15 divides by "
            "dq3/dt, so q3 turns monotonically and cannot return to 0)"
        )


def _show(value) -> str:
    """A value as YAML writes it (short)."""
    if isinstance(value, str):
        text = repr(value)
    else:
        text = yaml.safe_dump(value, default_flow_style=True, width=1000).strip()
        text = text.removesuffix("...").strip()
    return text if len(text) <= 80 else text[:77] + "..."
