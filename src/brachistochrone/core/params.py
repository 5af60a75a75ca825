"""Parameters of the example: eq. (40), boundary conditions (12)-(13), model variant; what
values each may take, and the words that reject one.

The rules here are those of the workflow's configuration, and so is their wording: the
configuration's validation (:mod:`brachistochrone.settings.validate`) builds its messages with
:func:`not_allowed`, :func:`allowed_number` and :func:`one_of`. What each of the paper's
parameters means, its unit and its sign (hence its bounds) are written once, in
``config/systems/paper.yaml``: :data:`RULES` reads them (:mod:`.meanings`), and so does the
configuration's schema as the workflow loads it. So ``Params(M=-1)`` and a configuration with
``params: {M: -1}`` are rejected by the same line, ``params.M = -1 is not allowed; allowed: a
number > 0 (...)``, the words in parentheses the first sentence of M's description there.
"""

from __future__ import annotations

import functools
import json
import math
import numbers
from dataclasses import asdict, dataclass, fields
from typing import NamedTuple

from . import meanings
from .defaults import DEFAULTS

#: The paper's models, read from ``config/systems/paper.yaml`` (:func:`.meanings.models`: its
#: derived equations' name and its declared variants, in the order of their names); eq. (18)
#: as printed is typed in (:mod:`brachistochrone.symbolic.model`).
MODELS = meanings.models()

#: Physical parameters, in the order the generated code receives them (eq. 40).
PARAM_NAMES = ("M", "m0", "k", "v_r", "R", "g")


class ParameterError(ValueError):
    """A value is not allowed; ``problems`` holds one line per rejected value, each naming the
    key, the value and what is allowed."""

    def __init__(self, problems):
        self.problems = list(problems)
        super().__init__("\n".join(self.problems))


class Rule(NamedTuple):
    """What a number may be: its key in the configuration, its bounds (JSON-schema keywords:
    ``exclusiveMinimum``, ``minimum``, ``exclusiveMaximum``, ``maximum``) and its meaning (the
    first sentence of its description, the words in parentheses after a rejection)."""

    key: str
    bounds: dict
    meaning: str


#: The physical parameters' section of the configuration (``params``); the rest of the numeric
#: fields of :class:`Params` are the final position's (``boundary``).
PARAMS_SECTION = (*PARAM_NAMES, "a")
BOUNDARY_NAMES = ("q1_final_over_a", "q2_final", "q3_final_over_pi")


def paper_rule(name: str) -> Rule:
    """The rule of the paper's parameter ``name``: its key, the bounds of its sign and its
    meaning, all as ``config/systems/paper.yaml`` states them (:mod:`.meanings`)."""
    section = "params" if name in PARAMS_SECTION else "boundary"
    return Rule(f"{section}.{name}", meanings.bounds(name), meanings.meaning(name))


#: The rule of each numeric field of :class:`Params`, read from the paper's description.
RULES = {name: paper_rule(name) for name in (*PARAMS_SECTION, *BOUNDARY_NAMES)}

#: Why the final q3 may not be 0 (a rule a JSON schema does not state in words).
Q3_NONZERO = (
    "the controls (15) divide by dq3/dt, so q3 is strictly monotone along the motion and cannot "
    "return to its initial value 0, eq. 12"
)

#: The model variant: its key and meaning (the first sentence of its schema description).
MODEL_RULE = Rule("model", {}, "Model variant of eq. (18)")

#: The initial energy of a solve (an item of ``energies`` in the configuration, which also
#: allows the word critical and caps it at 1e6 J).
ENERGY_RULE = Rule("E0", {"exclusiveMinimum": 0}, "Initial mechanical energy [J], eq. (12)")

_P, _B = DEFAULTS["params"], DEFAULTS["boundary"]


@dataclass(frozen=True)
class Params:
    """Physical parameters (eq. 40) and boundary conditions (eqs. 12-13).

    Defaults are the paper's (:data:`brachistochrone.core.defaults.DEFAULTS`). Every value is
    checked (:data:`RULES`) and stored as a float: ``Params(M=20) == Params(M=20.0)``.

    Attributes
    ----------
    M, m0, k, v_r, R, g, a, q1_final_over_a, q2_final, q3_final_over_pi : float
        The paper's parameters: the meaning, unit and sign of each are those of its entry in
        ``config/systems/paper.yaml`` (:data:`RULES` reads them); q3_final_over_pi not 0.
    model : str
        Model variant, one of :data:`MODELS`.

    Raises
    ------
    ParameterError
        Naming every value that is not allowed, worded as the configuration's validation.
    """

    M: float = _P["M"]
    m0: float = _P["m0"]
    k: float = _P["k"]
    v_r: float = _P["v_r"]
    R: float = _P["R"]
    g: float = _P["g"]
    a: float = _P["a"]
    q1_final_over_a: float = _B["q1_final_over_a"]
    q2_final: float = _B["q2_final"]
    q3_final_over_pi: float = _B["q3_final_over_pi"]
    model: str = DEFAULTS["model"]

    def __post_init__(self):
        problems = []
        for name in (f.name for f in fields(self) if f.name in RULES):
            value = getattr(self, name)
            problem = number_problem(value, RULES[name])
            if not problem and name == "q3_final_over_pi" and value == 0:
                problem = not_allowed(RULES[name].key, value, "a number other than 0", Q3_NONZERO)
            if problem:
                problems.append(problem)
            else:
                object.__setattr__(self, name, float(value))
        if not (isinstance(self.model, str) and self.model in MODELS):
            problems.append(not_allowed("model", self.model, one_of(MODELS), MODEL_RULE.meaning))
        if problems:
            raise ParameterError(problems)

    @property
    def physical(self) -> tuple:
        """Parameters in the order of :data:`PARAM_NAMES`."""
        return (self.M, self.m0, self.k, self.v_r, self.R, self.g)

    @property
    def q_final(self) -> tuple:
        """Final position ``(q1, q2, q3)`` of eq. (13)."""
        return (self.q1_final_over_a * self.a, self.q2_final, self.q3_final_over_pi * math.pi)

    #: What the solver asks of a system (:mod:`.system`): g, and Pi(q0, t0) = W0 g q2(0) = 0.
    gravity = property(lambda self: self.g)
    initial_potential = property(lambda self: 0.0)

    @property
    def initial_mass(self) -> float:
        """The total mass ``W0`` at ``t0`` [kg] (eq. 4): the disk's and its points', as the
        paper's description ``config/systems/paper.yaml`` writes them, at these values."""
        from .system import start_mass

        return start_mass(paper_description_at(self.physical))

    @property
    def initial_metric(self) -> tuple:
        """``a_ij(q0, t0)`` of eq. (4) (the energy (12) of both models), from the paper's
        description at these values."""
        from .system import start_metric

        return start_metric(paper_description_at(self.physical))

    @property
    def mass_depletion_time(self) -> float:
        """Time at which the points' mass m0 - k t reaches zero [s] (inf if k = 0)."""
        return math.inf if self.k == 0 else self.m0 / self.k

    def as_dict(self) -> dict:
        return asdict(self)


@functools.lru_cache(maxsize=256)
def paper_description_at(physical: tuple):
    """The paper's description (``paper.yaml``) with the equation parameters ``physical``
    (:data:`PARAM_NAMES`, in order) set; cached, as every shot's energy asks it."""
    from .description import with_values
    from .system import paper_description

    return with_values(paper_description(), dict(zip(PARAM_NAMES, physical, strict=True)))


def from_sections(model: str, physical: dict, boundary: dict) -> Params:
    """:class:`Params` from the ``model``, ``params`` and ``boundary`` sections of a config."""
    return Params(model=model, **physical, **boundary)


def energy(E0) -> float:
    """``E0`` as a float if it is an allowed initial energy [J] (eq. 12); else raise.

    Raises
    ------
    ParameterError
        If ``E0`` is not a number, not finite or not positive (the message names ``E0``).
    """
    problem = number_problem(E0, ENERGY_RULE)
    if problem:
        raise ParameterError([problem])
    return float(E0)


# -- the words of a rejection (shared with the configuration's validation) ---------------------


def is_number(value) -> bool:
    """A real number, as JSON schema's ``type: number`` sees it (true and false are not)."""
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def number_problem(value, rule: Rule) -> str | None:
    """The line rejecting ``value`` under ``rule``, or None if it is allowed.

    In the order of the configuration's validation: the type and bounds first (the schema),
    then finiteness; so ``-inf`` breaks the bound ``> 0`` and ``inf`` is not finite.
    """
    if not is_number(value) or not within(value, rule.bounds):
        return not_allowed(rule.key, value, allowed_number(rule.bounds), rule.meaning)
    if not math.isfinite(value):
        return not_allowed(rule.key, value, "a finite number", rule.meaning)
    return None


def within(value, bounds: dict) -> bool:
    """Whether ``value`` meets JSON-schema ``bounds`` (NaN meets every bound, as in jsonschema)."""
    checks = {
        "exclusiveMinimum": lambda b: not value <= b,
        "minimum": lambda b: not value < b,
        "exclusiveMaximum": lambda b: not value >= b,
        "maximum": lambda b: not value > b,
    }
    return all(checks[name](bound) for name, bound in bounds.items())


def not_allowed(key: str, value, allowed: str, meaning: str = "") -> str:
    """``<key> = <value> is not allowed; allowed: <allowed> (<meaning>)``."""
    return f"{key} = {show(value)} is not allowed; allowed: {allowed}" + (
        f" ({meaning})" if meaning else ""
    )


def allowed_number(bounds: dict, integer: bool = False) -> str:
    """A number with JSON-schema ``bounds``, in words: ``a number > 0 and <= 1e+06``."""
    ops = (
        ("exclusiveMinimum", ">"),
        ("minimum", ">="),
        ("exclusiveMaximum", "<"),
        ("maximum", "<="),
    )
    words = [f"{op} {bound(bounds[name])}" for name, op in ops if name in bounds]
    return " ".join(["an integer" if integer else "a number", " and ".join(words)]).strip()


def one_of(values) -> str:
    """``one of "a", "b"``: each value as the YAML file writes it."""
    return "one of " + ", ".join(show(v) for v in values)


def bound(value) -> str:
    """A bound, short: ``1e+06``, ``1e-13``, ``0``, ``9.80665``."""
    text = format(value, "g")
    return text if float(text) == value else repr(value)


def show(value) -> str:
    """A value as it would be written in the YAML file (flow style), shortened."""
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif value is None:
        text = "null"
    elif isinstance(value, numbers.Integral):
        text = str(int(value))
    elif isinstance(value, numbers.Real):
        value = float(value)  # numpy's repr would be np.float64(...)
        if math.isnan(value):
            text = ".nan"
        elif math.isinf(value):
            text = ".inf" if value > 0 else "-.inf"
        else:
            text = repr(value)
    elif isinstance(value, str):
        text = json.dumps(value)
    elif isinstance(value, dict):
        text = "{" + ", ".join(f"{k}: {show(v)}" for k, v in value.items()) + "}"
    elif isinstance(value, (list, tuple)):
        text = "[" + ", ".join(show(v) for v in value) + "]"
    else:
        text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."
