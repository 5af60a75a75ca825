"""Expressions of a system description: parsed, checked and evaluated, never run as code.

A system description (:mod:`.description`) writes its mass laws, inertia, positions,
relative velocities, forces and final position as short formulas in the parameters, such as
``m0*exp(-t/tau)`` or ``M*R**2/2``. Such a text is read with Python's own parser
(:func:`ast.parse` in mode ``"eval"``) and the syntax tree is walked against a short list of
what a formula may contain:

- numbers (integers and decimals; not ``True``/``False``, not complex);
- the declared parameters, and the variables the key allows: ``t`` (time, ``q4`` of eq. 16)
  in the mass laws, the relative velocities and the forces; ``q1``, ``q2``, ``q3`` (the
  coordinates of eq. 3) in the forces only;
- ``pi``;
- the binary operators ``+ - * / **``, the unary ``-`` and ``+``, parentheses;
- calls with one positional argument of the functions in :data:`FUNCTIONS`.

Anything else (attribute access, subscripts, other calls, keyword arguments, strings,
lambdas, comparisons, names that start with ``_`` ...) is refused before any other code sees
the text, with a :class:`DescriptionError` of one line that names the key, the value and what
is allowed. What is returned is a plain-data tree of nested tuples::

    ("num", 2)  ("num", 0.5)  ("sym", "M")  ("pi",)
    ("add", a, b)  ("sub", a, b)  ("mul", a, b)  ("div", a, b)  ("pow", a, b)  ("neg", a)
    ("call", "exp", a)

from which :mod:`brachistochrone.symbolic.system` builds sympy expressions node by node (no
text is ever given to ``sympify``), and which :func:`evaluate` computes with :mod:`math` for
the checks of a description, and :func:`gradient` differentiates exactly (forward mode) for
the sensitivities to the parameters of the final position.

The module is ~400 lines: the whitelist, the words of each refused construct, the evaluator
and its derivative belong together (a construct allowed here must be computable and
differentiable there).
"""

from __future__ import annotations

import ast
import keyword
import math
from dataclasses import dataclass

#: The functions a formula may call, each of one argument, and their :mod:`math` counterparts.
FUNCTIONS = {
    "sin": math.sin,
    "cos": math.cos,
    "tan": math.tan,
    "asin": math.asin,
    "acos": math.acos,
    "atan": math.atan,
    "sinh": math.sinh,
    "cosh": math.cosh,
    "tanh": math.tanh,
    "exp": math.exp,
    "log": math.log,
    "sqrt": math.sqrt,
}

#: Time: ``q4`` of eq. (16).
TIME = "t"

#: The generalized coordinates of eq. (3), which the forces may use.
COORDINATES = ("q1", "q2", "q3")

#: Names a parameter may not take: those a formula gives another meaning, and the names of
#: the state, costate and control symbols of the derived equations (eqs. 16, 20).
RESERVED = frozenset(
    {TIME, "pi", *FUNCTIONS, *COORDINATES, "q4", "p1", "p2", "p3", "u1", "u2", "u3"}
    | {f"lambda{i}" for i in range(1, 5)}
    | {f"v{i}" for i in range(1, 4)}
)

#: The longest formula read (a mass law is a few dozen characters; the bound keeps the
#: recursive walk far from Python's recursion limit).
MAX_LENGTH = 1000

_BINARY = {ast.Add: "add", ast.Sub: "sub", ast.Mult: "mul", ast.Div: "div", ast.Pow: "pow"}

#: What a few refused constructs are called in a message.
_REFUSED = {
    ast.Attribute: "attribute access",
    ast.Subscript: "a subscript",
    ast.Lambda: "a lambda",
    ast.Compare: "a comparison",
    ast.BoolOp: "a boolean operator",
    ast.IfExp: "a conditional expression",
    ast.List: "a list",
    ast.Tuple: "a tuple",
    ast.Dict: "a dict",
    ast.Set: "a set",
    ast.ListComp: "a comprehension",
    ast.SetComp: "a comprehension",
    ast.DictComp: "a comprehension",
    ast.GeneratorExp: "a comprehension",
    ast.JoinedStr: "a string",
    ast.NamedExpr: "an assignment",
    ast.Starred: "a starred expression",
    ast.Await: "await",
    ast.Yield: "yield",
    ast.YieldFrom: "yield",
}


class DescriptionError(ValueError):
    """A system description is refused; the message is one line naming the key, the value
    and what is allowed."""


def first_line(exc: BaseException) -> str:
    """The first line of an error's message (its type where it has none): what a one-line
    refusal quotes (the command line's, the workflow's)."""
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


@dataclass(frozen=True)
class Expression:
    """A checked formula.

    Attributes
    ----------
    text : str
        The formula as written (a number is written as YAML reads it).
    tree : tuple
        The checked tree (see the module docstring).
    names : frozenset of str
        The parameters and variables it uses (``pi`` and function names excluded).
    """

    text: str
    tree: tuple
    names: frozenset


def allowed_words(parameters, variables=()) -> str:
    """What a formula of a key may contain, in words (the end of every refusal)."""
    shown = ", ".join(parameters) if parameters else "none declared"
    symbols = ", ".join(variables)
    return (
        "allowed: numbers, + - * / **, parentheses, pi"
        + (f", {symbols}" if symbols else "")
        + f", the parameters ({shown}) and the functions {', '.join(FUNCTIONS)}"
    )


def parse(value, *, key: str, parameters, variables=(), note: str = "") -> Expression:
    """Check the formula ``value`` of ``key`` and return its tree.

    Parameters
    ----------
    value : str, int or float
        The formula (a YAML number is a formula too).
    key : str
        Where it stands in the description, e.g. ``points[0].mass``; named by a refusal.
    parameters : sequence of str
        The declared parameters, in declaration order.
    variables : sequence of str
        The variables this key may use besides the parameters (``t``, ``q1`` ...).
    note : str
        Said after the refusal of a name the key may not use, e.g. why not ``q1``.

    Raises
    ------
    DescriptionError
        If the value is not a formula of the allowed kind (one line: key, value, reason,
        what is allowed).
    """
    parameters = tuple(parameters)
    variables = tuple(variables)

    def refuse(reason: str, noted: bool = False):
        raise DescriptionError(
            f"{key}: {_show(value)} {reason}{' ' + note if noted and note else ''}; "
            + allowed_words(parameters, variables)
        )

    if isinstance(value, bool) or not isinstance(value, (str, int, float)):
        refuse("is not a formula")
    if not isinstance(value, str):
        if isinstance(value, float) and not math.isfinite(value):
            refuse("is not a finite number")
        return Expression(str(value), ("num", value), frozenset())
    if not value.strip():
        refuse("is empty")
    if len(value) > MAX_LENGTH:
        refuse(f"is longer than {MAX_LENGTH} characters")
    try:
        node = ast.parse(value.strip(), mode="eval").body
    except (SyntaxError, ValueError, MemoryError, RecursionError):
        refuse("is not a formula Python's parser reads")
    names: set[str] = set()
    allowed_names = set(parameters) | set(variables)

    def walk(node) -> tuple:
        if isinstance(node, ast.Constant):
            v = node.value
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                refuse("uses a string" if isinstance(v, (str, bytes)) else f"uses {v!r}")
            return ("num", v)
        if isinstance(node, ast.Name):
            name = node.id
            if name.startswith("_"):
                refuse(f"uses the name {name!r} (names may not start with _)")
            if name == "pi":
                return ("pi",)
            if name in FUNCTIONS:
                refuse(f"uses the function {name} without calling it")
            if name not in allowed_names:
                if name == TIME or name in COORDINATES:
                    refuse(f"uses {name}, which this key may not depend on", noted=True)
                refuse(f"uses the unknown symbol {name!r}", noted=True)
            names.add(name)
            return ("sym", name)
        if isinstance(node, ast.BinOp):
            op = _BINARY.get(type(node.op))
            if op is None:
                refuse(f"uses the operator {_operator(node.op)}")
            return (op, walk(node.left), walk(node.right))
        if isinstance(node, ast.UnaryOp):
            if isinstance(node.op, ast.USub):
                return ("neg", walk(node.operand))
            if isinstance(node.op, ast.UAdd):
                return walk(node.operand)
            refuse(f"uses the operator {_operator(node.op)}")
        if isinstance(node, ast.Call):
            func = node.func
            if not isinstance(func, ast.Name):
                refuse("uses attribute access" if isinstance(func, ast.Attribute) else "calls")
            if func.id.startswith("_"):
                refuse(f"calls {func.id!r} (names may not start with _)")
            if func.id not in FUNCTIONS:
                refuse(f"calls {func.id!r}, which is not one of the functions")
            if node.keywords:
                refuse(f"calls {func.id} with a keyword argument")
            if len(node.args) != 1 or isinstance(node.args[0], ast.Starred):
                refuse(f"calls {func.id} with {len(node.args)} arguments (one is allowed)")
            return ("call", func.id, walk(node.args[0]))
        refuse(f"uses {_REFUSED.get(type(node), type(node).__name__)}")

    try:
        tree = walk(node)
    except RecursionError:
        refuse("is nested too deeply")
    return Expression(value, tree, frozenset(names))


def evaluate(tree: tuple, values: dict) -> float:
    """The value of a checked ``tree`` at ``values`` (name -> number), with :mod:`math`.

    Returns NaN where the formula has no finite real value there (division by zero, a
    logarithm of a negative number, an overflow).
    """
    try:
        result = _evaluate(tree, values)
    except (ArithmeticError, ValueError):
        return math.nan
    return result if math.isfinite(result) else math.nan


def _evaluate(tree: tuple, values: dict) -> float:
    def power(a, b):
        result = a**b
        if isinstance(result, complex):
            raise ValueError("complex power")
        return result

    return fold(
        tree,
        number=float,
        symbol=lambda name: float(values[name]),
        pi=math.pi,
        call=lambda name, arg: float(FUNCTIONS[name](arg)),
        power=power,
    )


def gradient(tree: tuple, values: dict, names) -> tuple:
    """``d tree / d name`` for each of ``names`` at ``values`` (name -> number), exactly.

    Forward-mode differentiation of the checked tree (:func:`fold` on :class:`_Dual`
    numbers: the value and its gradient carried node by node by the chain rule), so the
    result is the derivative of the formula itself, not a difference quotient; a name the
    tree does not use has the derivative 0.
    """
    names = tuple(names)

    def symbol(name):
        seed = tuple(float(name == n) for n in names)
        return _Dual(float(values[name]), seed)

    found = fold(
        tree,
        number=lambda n: _Dual.constant(n, len(names)),
        symbol=symbol,
        pi=_Dual.constant(math.pi, len(names)),
        call=lambda name, arg: arg.call(name),
        power=lambda a, b: a.power(b),
    )
    return found.grad


#: ``d f(x) / dx`` of each function of :data:`FUNCTIONS`, from ``x`` and ``f(x)``.
_DERIVATIVES = {
    "sin": lambda x, f: math.cos(x),
    "cos": lambda x, f: -math.sin(x),
    "tan": lambda x, f: 1.0 + f * f,
    "asin": lambda x, f: 1.0 / math.sqrt(1.0 - x * x),
    "acos": lambda x, f: -1.0 / math.sqrt(1.0 - x * x),
    "atan": lambda x, f: 1.0 / (1.0 + x * x),
    "sinh": lambda x, f: math.cosh(x),
    "cosh": lambda x, f: math.sinh(x),
    "tanh": lambda x, f: 1.0 - f * f,
    "exp": lambda x, f: f,
    "log": lambda x, f: 1.0 / x,
    "sqrt": lambda x, f: 0.5 / f,
}


@dataclass(frozen=True)
class _Dual:
    """A number with its gradient with respect to some names (:func:`gradient`)."""

    value: float
    grad: tuple

    @classmethod
    def constant(cls, value, n: int) -> _Dual:
        return cls(float(value), (0.0,) * n)

    def _combine(self, other, da: float, db: float, value: float) -> _Dual:
        grad = tuple(da * x + db * y for x, y in zip(self.grad, other.grad, strict=True))
        return _Dual(value, grad)

    def __add__(self, other):
        return self._combine(other, 1.0, 1.0, self.value + other.value)

    def __sub__(self, other):
        return self._combine(other, 1.0, -1.0, self.value - other.value)

    def __mul__(self, other):
        return self._combine(other, other.value, self.value, self.value * other.value)

    def __truediv__(self, other):
        value = self.value / other.value
        return self._combine(other, 1.0 / other.value, -value / other.value, value)

    def __neg__(self):
        return _Dual(-self.value, tuple(-x for x in self.grad))

    def call(self, name: str) -> _Dual:
        f = FUNCTIONS[name](self.value)
        slope = _DERIVATIVES[name](self.value, f)
        return _Dual(f, tuple(slope * x for x in self.grad))

    def power(self, other) -> _Dual:
        """``self ** other``: ``b a^(b-1) da`` and, where the exponent varies,
        ``a^b log(a) db``."""
        a, b = self.value, other.value
        value = a**b
        if isinstance(value, complex):
            raise ValueError("complex power")
        db = value * math.log(a) if any(other.grad) else 0.0
        return self._combine(other, b * a ** (b - 1), db, value)


def fold(tree: tuple, *, number, symbol, pi, call, power):
    """The value of a checked tree, node by node: ``number(n)``, ``symbol(name)``, ``pi``,
    ``call(name, argument)`` and ``power(a, b)`` say what the leaves, the calls and ``**``
    are; + - * / and negation are the operators of the values (floats here, sympy
    expressions in :func:`brachistochrone.symbolic.system.to_sympy`)."""

    def value(node):
        kind = node[0]
        if kind == "num":
            return number(node[1])
        if kind == "sym":
            return symbol(node[1])
        if kind == "pi":
            return pi
        if kind == "neg":
            return -value(node[1])
        if kind == "call":
            return call(node[1], value(node[2]))
        a, b = value(node[1]), value(node[2])
        if kind == "add":
            return a + b
        if kind == "sub":
            return a - b
        if kind == "mul":
            return a * b
        if kind == "div":
            return a / b
        if kind == "pow":
            return power(a, b)
        raise ValueError(f"unknown node {kind!r}")

    return value(tree)


def valid_name(name) -> str | None:
    """Why ``name`` cannot be a parameter's name, or None if it can."""
    if not isinstance(name, str) or not name.isidentifier() or not name.isascii():
        return "is not a name (letters, digits and _, not starting with a digit)"
    if name.startswith("_"):
        return "starts with _"
    if keyword.iskeyword(name):
        return "is a Python keyword"
    if name in RESERVED:
        return "is reserved (t, pi, the functions, q1..q4, p1..p3, u1..u3, v1..v3, lambda1..4)"
    return None


def _operator(op) -> str:
    symbols = {
        ast.Mod: "%",
        ast.FloorDiv: "//",
        ast.MatMult: "@",
        ast.BitAnd: "&",
        ast.BitOr: "|",
        ast.BitXor: "^",
        ast.LShift: "<<",
        ast.RShift: ">>",
        ast.Invert: "~",
        ast.Not: "not",
    }
    return symbols.get(type(op), type(op).__name__)


def _show(value) -> str:
    text = repr(value) if isinstance(value, str) else str(value)
    return text if len(text) <= 80 else text[:77] + "..."
