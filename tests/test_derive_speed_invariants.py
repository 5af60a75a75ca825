"""The fast differentiation of the derivation builds the very expressions sympy's would.

:class:`~brachistochrone.symbolic.differentiation.Differentiator` stands in for ``sp.diff`` in the
Poisson brackets and in the tangents of the generated code, so that the generated source stays
byte for byte what ``sp.diff`` gives: its results must be the same expressions (the same
arguments in the same order, not only equal values).
"""

from __future__ import annotations

import random

import pytest
import sympy as sp

from brachistochrone.symbolic.derivation import poisson
from brachistochrone.symbolic.differentiation import Differentiator
from brachistochrone.symbolic.model import build

x, y = sp.symbols("x y", real=True)
a, b = sp.symbols("a b", positive=True)
t = sp.Symbol("t")
SYMBOLS = (x, y, a, b, t)

#: Expressions with the structures the rules distinguish: sums, products (two-factor ones with
#: a number, which sympy distributes), powers with a constant or a symbolic exponent,
#: functions of one argument, ``Abs`` (left to sympy), nestings of them, and expressions that
#: are not ``tame``.
EXPRESSIONS = (
    x,
    sp.Integer(3),
    3 * x + 2 * y - a / 2,
    x * y * a,
    2 * (x + y),
    (x + y) * (a - b) ** 2,
    x**3 + sp.sqrt(a * x**2 + b),
    a**x,
    (x + 1) ** (y + a),
    1 / (a + b * sp.exp(-t / a)),
    sp.sin(x) * sp.cos(y) ** 2 + sp.tan(a * x),
    sp.log(a + b * t) * sp.exp(x * y),
    sp.Abs(x - y) * x,
    sp.atan(x / a) + sp.asin(x / 2) + sp.tanh(y * b),
    sp.Float("0.7", 15) * a * x + sp.pi * y / 2,
    (x * sp.sin(y) + a) / (b - sp.cos(x) * y) ** 3,
    # not tame: sympy's products of 0 with an infinity are NaN, the rules give them to sympy
    sp.sqrt(sp.Integer(0) ** t) * x + y * t,
    sp.oo * x * y + a * x,
    sp.Symbol("z", zero=True) ** t * y + x,
    # left to sympy: undefined functions, unevaluated derivatives, piecewise and Max
    sp.Function("f")(x * y) * a,
    sp.Derivative(sp.Function("f")(x, y), y, x) * y,
    sp.Piecewise((x**2, x > 0), (y * x, True)) + sp.Max(x, y**2) * t,
)


def _same(left, right) -> bool:
    return left == right and sp.srepr(left) == sp.srepr(right)


@pytest.mark.parametrize("expr", EXPRESSIONS, ids=str)
def test_derivatives_are_sympys(expr):
    diff = Differentiator()
    for s in SYMBOLS:
        assert _same(diff(expr, s), sp.diff(expr, s)), (expr, s)
    assert diff.free_symbols(expr) == expr.free_symbols


def _random_expr(rng: random.Random, depth: int) -> sp.Expr:
    if depth == 0 or rng.random() < 0.2:
        return rng.choice([*SYMBOLS, sp.Integer(rng.randint(-3, 3)), sp.Rational(1, 3)])
    kind = rng.randrange(6)
    sub = [_random_expr(rng, depth - 1) for _ in range(rng.randint(2, 3))]
    if kind == 0:
        return sp.Add(*sub)
    if kind == 1:
        return sp.Mul(*sub)
    if kind == 2:
        return sub[0] ** rng.choice([2, -1, sp.Rational(1, 2), sub[1]])
    if kind == 3:
        return rng.choice([sp.sin, sp.cos, sp.exp])(sub[0]) * sub[1]
    if kind == 4:
        return sub[0] - sub[1] / (a + sub[0] ** 2)
    return rng.randint(1, 4) * sp.Add(*sub)


def test_derivatives_of_random_expressions_are_sympys():
    rng = random.Random(25)
    for _ in range(80):
        expr = _random_expr(rng, 3)
        diff = Differentiator()
        for s in SYMBOLS:
            assert _same(diff(expr, s), sp.diff(expr, s)), (expr, s)


def test_brackets_of_the_model_are_sympys():
    """``{H^a, H0}`` as the derivation forms it (one differentiator for all) and as the sum of
    ``sp.diff`` products it stands for."""
    m = build("as_printed")
    H = m.hamiltonian
    H0 = H.subs(dict.fromkeys(m.u, 0))
    diff = Differentiator()
    Ha = [diff(H, u) for u in m.u]
    assert all(_same(h, sp.diff(H, u)) for h, u in zip(Ha, m.u, strict=True))
    for h in Ha:
        plain = sp.Add(
            *(
                sp.diff(h, xi) * sp.diff(H0, pi) - sp.diff(h, pi) * sp.diff(H0, xi)
                for xi, pi in zip(m.x, m.costate, strict=True)
            )
        )
        assert _same(poisson(h, H0, m.x, m.costate, diff), plain)
        assert _same(poisson(h, H0, m.x, m.costate), plain)
