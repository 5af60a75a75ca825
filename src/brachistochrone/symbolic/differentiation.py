"""Derivatives of large expressions, the same as ``sp.diff`` gives, without its overhead.

The Poisson brackets of the derivation (:mod:`.derivation`) and the forward-mode tangents of
the generated C (:mod:`.codegen`) take thousands of partial derivatives of shared
subexpressions; :class:`Differentiator` takes each once and builds exactly the expression
``sp.diff`` would (``tests/test_derive_speed_invariants.py`` compares them by ``srepr``).
"""

from __future__ import annotations

import functools

import sympy as sp
from sympy.core.function import AppliedUndef, ArgumentIndexError


class Differentiator:
    """``sp.diff(expr, symbol)`` for a Symbol ``symbol``, memoized, the same expression.

    It applies the rules sympy's ``Derivative`` applies (``Add._eval_derivative``,
    ``Mul._eval_derivative_n_times``, ``Pow._eval_derivative``, ``Function._eval_derivative``)
    with the same operations in the same order, so it builds the same expression; what it leaves
    out is sympy's overhead around them, which is most of the time of a derivation: the free
    symbols of every subexpression recomputed at every level, a tree walk for unevaluated
    ``Derivative`` objects and an ``is_zero`` query on every result, and the products of a
    zero derivative with a cofactor, which sympy forms (``0 * c`` is ``0``, after asking
    whether ``c`` is finite: leaving them out needs the expression to be :meth:`tame`, and one
    that is not is given to ``sp.diff``). A subexpression of any other kind is given to
    ``sp.diff`` too. The derivatives and free symbols of the subexpressions are kept, so the
    derivatives of ``H0`` shared by the brackets (and the statements of the generated program,
    differentiated with and without the parameters) are taken once.
    """

    def __init__(self):
        self._free: dict = {}
        self._tame: dict = {}
        self._memo: dict = {}

    def tame(self, e) -> bool:
        """Whether no subexpression of ``e`` is an infinity or NaN, a power of 0, a symbol
        declared zero or not finite, or an unevaluated derivative: then a product of a zero
        factor and a subexpression (or the logarithm or reciprocal of a base) is 0, where
        sympy's ``Mul`` makes it NaN if the cofactor is infinite, and no derivative in a
        result is one sympy would rewrite into its canonical form."""
        found = self._tame.get(e)
        if found is None:
            if isinstance(e, (sp.Derivative, sp.Subs)):
                found = False
            elif isinstance(e, sp.Symbol):
                found = e.is_finite is not False and e.is_zero is not True
            elif not e.args:
                found = e.is_finite is not False  # numbers (oo, zoo, nan are not)
            else:
                found = all(self.tame(a) for a in e.args)
                if found and isinstance(e, sp.Pow):
                    found = e.base.is_zero is not True
            self._tame[e] = found
        return found

    def free_symbols(self, e) -> frozenset:
        """``e.free_symbols``, memoized for ``e`` and its subexpressions."""
        found = self._free.get(e)
        if found is None:
            if _structural(e):
                found = frozenset().union(*(self.free_symbols(a) for a in e.args))
            else:
                found = frozenset(e.free_symbols)
            self._free[e] = found
        return found

    def __call__(self, e, s: sp.Symbol):
        """``sp.diff(e, s)``."""
        key = (e, s)
        found = self._memo.get(key)
        if found is None:
            found = self._memo[key] = self._derivative(e, s)
        return found

    def _derivative(self, e, s):
        if not isinstance(s, sp.Symbol) or not self.tame(e):
            return sp.diff(e, s)
        if s not in self.free_symbols(e):
            return sp.S.Zero
        if isinstance(e, sp.Symbol):
            return sp.S.One  # e is s
        kind = type(e)
        if kind is sp.Add:
            return sp.Add(*[self(a, s) for a in e.args])
        if kind is sp.Mul:
            # Leibniz's rule as Mul._eval_derivative_n_times (n = 1) forms it, without its
            # terms of a zero derivative (a product with a zero factor, 0).
            args = e.args
            terms = []
            for i, a in enumerate(args):
                d = self(a, s)
                if d is not sp.S.Zero:
                    terms.append(sp.Mul(*args[:i], d, *args[i + 1 :]))
            return sp.Add(*terms)
        if kind is sp.Pow:
            base, exp = e.args
            dbase, dexp = self(base, s), self(exp, s)
            # e * (dexp * log(base) + dbase * exp / base), where 0 * log(base) is 0
            log_term = sp.S.Zero if dexp is sp.S.Zero else dexp * sp.log(base)
            base_term = sp.S.Zero if dbase is sp.S.Zero else dbase * exp / base
            return e * (log_term + base_term)
        if _plain_function(kind):
            terms = []
            for i, a in enumerate(e.args, 1):
                da = self(a, s)
                if da.is_zero:
                    continue
                try:
                    df = e.fdiff(i)
                except ArgumentIndexError:
                    df = sp.Function.fdiff(e, i)
                terms.append(df * da)
            return sp.Add(*terms)
        return sp.diff(e, s)


@functools.cache
def _own(kind, name: str):
    """The attribute ``name`` of the instances of class ``kind`` (from its MRO, not the one
    its metaclass may give the class itself, as ``FunctionClass.free_symbols``)."""
    return next(c.__dict__[name] for c in kind.__mro__ if name in c.__dict__)


@functools.cache
def _plain_function(kind) -> bool:
    """Whether an applied function of class ``kind`` is differentiated by
    ``Function._eval_derivative`` (the chain rule with its ``fdiff``)."""
    return (
        issubclass(kind, sp.Function)
        and not issubclass(kind, AppliedUndef)  # its derivatives are unevaluated ones
        and _own(kind, "_eval_derivative") is _own(sp.Function, "_eval_derivative")
        and _own(kind, "_eval_derivative_n_times") is _own(sp.Basic, "_eval_derivative_n_times")
        and _own(kind, "free_symbols") is _own(sp.Basic, "free_symbols")
    )


def _structural(e) -> bool:
    """Whether the free symbols of ``e`` are the union of those of its arguments."""
    kind = type(e)
    return kind in (sp.Add, sp.Mul, sp.Pow) or (
        isinstance(e, sp.Function) and _own(kind, "free_symbols") is _own(sp.Basic, "free_symbols")
    )
