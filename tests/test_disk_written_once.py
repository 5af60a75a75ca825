"""The disk is written once (issue 26, "Done when"): outside the descriptions
(config/systems/paper.yaml), the one place that declares eq. (18) as printed as the paper's
departure (symbolic/model.py, with the erratum's facts of it, symbolic/facts.py) and the test
fixtures that freeze today's equations (tests/), no source file of the package writes the
disk's total mass M + 2m, the ring's inertia M R^2, the rim points C -/+ R (cos q3, sin q3) or
eq. (18)'s thrust m' v_r (sin q3 - cos q3), m' v_r / R.

The sources are parsed, not matched as text: every arithmetic expression of every module (and
every string constant that parses as one) is read into sympy, names and attributes as symbols
(``params.M`` is ``M``), so ``2*m0 + M``, ``self.M + m0 * 2`` and ``M + 2 * m`` are one
expression; its sub-expressions are searched for the shapes above. The test is checked against
expressions that must be found, so that a shape that reads nothing is a failure too.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest
import sympy as sp
from sandbox import ROOT

PACKAGE = ROOT / "src" / "brachistochrone"

#: Where the disk may be written, and why.
ALLOWED = {
    "symbolic/model.py": "eq. (18) as printed, typed in: the paper's departure, declared once",
    "symbolic/facts.py": "the erratum's facts of eqs. (4), (18): the ratio I_C / (M R^2)",
}

M, R, k, v_r = sp.symbols("M R k v_r")
MASSES = sp.symbols("m m0 m_0")
RATES = (k, sp.Symbol("mdot"), sp.Symbol("m_dot"))
ANGLES = (sp.cos, sp.sin)
#: The shapes' names.
TOTAL, RING = "the total mass M + 2m", "the ring's inertia M R^2"
RIM = "a rim point C -/+ R (cos, sin)"
THRUST = "eq. (18)'s thrust m' v_r (sin - cos), m' v_r / R"


def _symbol(node) -> sp.Symbol:
    name = node.id if isinstance(node, ast.Name) else node.attr
    return sp.Symbol(name)


def to_sympy(node):
    """The expression of an AST node, or an opaque symbol where it is not arithmetic."""
    if isinstance(node, ast.BinOp):
        a, b = to_sympy(node.left), to_sympy(node.right)
        ops = {ast.Add: sp.Add, ast.Sub: lambda x, y: x - y, ast.Mult: sp.Mul}
        ops.update({ast.Div: lambda x, y: x / y, ast.Pow: lambda x, y: x**y})
        return ops[type(node.op)](a, b) if type(node.op) in ops else sp.Dummy()
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        a = to_sympy(node.operand)
        return -a if isinstance(node.op, ast.USub) else a
    if isinstance(node, ast.Constant) and type(node.value) in (int, float):
        return sp.nsimplify(node.value)
    if isinstance(node, (ast.Name, ast.Attribute)):
        return _symbol(node)
    if isinstance(node, ast.Call) and isinstance(node.func, (ast.Name, ast.Attribute)):
        name = _symbol(node.func).name
        if name in ("cos", "sin", "sqrt") and len(node.args) == 1:
            return getattr(sp, name)(to_sympy(node.args[0]))
    return sp.Dummy()


def shapes(expr) -> set[str]:
    """The disk's shapes among the sub-expressions of ``expr``."""
    found = set()
    for sub in sp.preorder_traversal(expr):
        args = set(sub.args)
        if isinstance(sub, sp.Add):
            if M in args and any(2 * m in args for m in MASSES):
                found.add(TOTAL)
            for term in sub.args:
                factors = set(sp.Mul.make_args(term))
                if (R in factors or -R in factors or {R, -1} <= factors) and any(
                    isinstance(f, ANGLES) for f in factors
                ):
                    found.add(RIM)
        if isinstance(sub, sp.Mul):
            if M in args and R**2 in args:
                found.add(RING)
            if any(r in args for r in RATES) and v_r in args:
                trig = any(
                    isinstance(a, sp.Add) and any(isinstance(t, ANGLES) for t in a.atoms(*ANGLES))
                    for a in args
                )
                if trig or 1 / R in args:
                    found.add(THRUST)
    return found


def expressions(source: str):
    """``(line, sympy expression)`` of every maximal arithmetic expression of ``source`` and of
    every string constant of it that parses as one."""
    tree = ast.parse(source)
    for node in ast.walk(tree):
        if isinstance(node, (ast.BinOp, ast.UnaryOp)):
            yield node.lineno, to_sympy(node)
        elif isinstance(node, ast.Constant) and isinstance(node.value, str):
            text = node.value.strip()
            if text and any(op in text for op in "+-*/") and "\n" not in text:
                try:
                    parsed = ast.parse(text, mode="eval").body
                except SyntaxError:
                    continue
                if isinstance(parsed, (ast.BinOp, ast.UnaryOp)):
                    yield node.lineno, to_sympy(parsed)


def found_in(source: str) -> set[tuple[int, str]]:
    return {(line, shape) for line, expr in expressions(source) for shape in shapes(expr)}


@pytest.mark.parametrize(
    ("source", "shape"),
    [
        ("W0 = params.M + 2 * params.m0", TOTAL),
        ("W0 = 2*m + M", TOTAL),
        ("x = (M + m0 * 2 - 2 * k * t) * g", TOTAL),
        ("I = self.M * self.R**2", RING),
        ("I = (M + 2 * m) * R ** 2", TOTAL),
        ("xA = q1 - R * np.cos(q3)", RIM),
        ("yB = y[1] + params.R * sin(q3)", RIM),
        ("F = k * v_r * (np.sin(q3) - np.cos(q3))", THRUST),
        ("M3 = mdot * v_r / R", THRUST),
        ("BODY = ('M', 'M*R**2')", RING),
    ],
)  # fmt: skip
def test_the_search_finds_each_shape(source, shape):
    assert shape in {s for _line, s in found_in(source)}


@pytest.mark.parametrize(
    "source",
    [
        "x = q1 + xi * c - eta * s",  # a described point, at its (xi, eta)
        "x = x_C + radius * np.cos(ring)",  # Figure 6's outline through the farthest point
        "W = body + sum(masses)",
        "thrust = params.k * params.v_r * math.sqrt(2 + c / params.R**2) / params.M",
    ],
)
def test_the_search_leaves_other_expressions_alone(source):
    assert found_in(source) == set()


def test_no_source_file_writes_the_disk():
    written = []
    for path in sorted(PACKAGE.rglob("*.py")):
        relative = path.relative_to(PACKAGE).as_posix()
        if relative in ALLOWED:
            continue
        for line, shape in sorted(found_in(path.read_text())):
            written.append(f"src/brachistochrone/{relative}:{line}: {shape}")
    assert not written, "the disk written outside its description:\n" + "\n".join(written)


def test_the_allowed_places_still_exist():
    for relative in ALLOWED:
        assert (PACKAGE / relative).is_file(), relative
    assert Path(ROOT / "config" / "systems" / "paper.yaml").is_file()
