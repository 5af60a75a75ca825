r"""Combinations of a system's parameters through which its equations carry them together, read
off its description with sympy: the candidates a fit of the parameters
(:mod:`brachistochrone.audit.parameter_fit`) estimates besides the parameters themselves.

Two come from the physics of eqs. (1)-(10), for any description:

``the total mass at t0``
    ``M_b + sum_l m_l(0)``: the metric of eq. (3) has ``a_11 = a_22`` = the total mass, the
    weight in eq. (5) is it times ``g``. Where the body's mass and the points' enter nowhere
    else (the paper's disk: its points sit on the rim, ``I_C = M R^2``, so ``a_33 = (M + 2 m)
    R^2``), the masses cannot be told apart, only this sum: ``M + 2 m0`` for the paper.
``the thrust of each point at t0``
    each component (along ``xi``, ``eta``) of ``m_l'(0) w_l(0)``, the reactive force
    ``m_l' v_l^rel`` of eq. (10) in the body frame, its sign taken off: the rate and the
    speed enter the thrust only as this product, the rate alone also through the mass law,
    weakly. ``k v_r`` for each of the paper's points (one combination: they are equal).

A combination is kept where it depends on two or more of the fitted parameters (one parameter
is no combination) and is not zero; equal ones are kept once, in the order above (the points'
in the description's order). Its name is its sympy expression in words, ``*`` as a space
(``M + 2 m0``, ``k v_r``, ``m0 v_r/tau``); its value and gradient are its expression and its
derivatives evaluated in floating point (:func:`sympy.lambdify`, as Python's arithmetic).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..core.description import SystemDescription
from ..core.expressions import TIME
from .system import parameter_symbols, to_sympy


@dataclass(frozen=True)
class Combination:
    """A combination of parameters: its ``name`` (words), ``what`` it is, its ``expression``
    in the parameters' symbols, and the names of the parameters it depends on."""

    name: str
    what: str
    expression: sp.Expr
    names: tuple

    def value(self, values: dict) -> float:
        """Its value at ``values`` (name -> number)."""
        return float(self._value(*(values[n] for n in self.names)))

    def gradient(self, values: dict) -> dict:
        """``d value / d name`` for each parameter it depends on, at ``values``."""
        args = [values[n] for n in self.names]
        return {n: d(*args) for n, d in zip(self.names, self._derivatives, strict=True)}

    @property
    def _value(self):
        return sp.lambdify(self._symbols, self.expression, modules="math")

    @property
    def _derivatives(self):
        return [
            sp.lambdify(self._symbols, sp.diff(self.expression, s), modules="math")
            for s in self._symbols
        ]

    @property
    def _symbols(self):
        by_name = {s.name: s for s in self.expression.free_symbols}
        return [by_name[n] for n in self.names]


def words(expression: sp.Expr) -> str:
    """A combination's name: sympy's expression with ``**`` as ``^`` and ``*`` as a space."""
    return str(expression).replace("**", "^").replace("*", " ")


def combinations(desc: SystemDescription, fitted) -> tuple:
    """The :class:`Combination` s of ``desc`` over the parameters ``fitted`` (module
    docstring), in their order: the total mass at ``t0``, then each point's thrust."""
    names = parameter_symbols(desc)
    t = sp.Symbol(TIME, real=True)
    at_start = {**names, TIME: t}
    masses = [to_sympy(p.mass.tree, at_start) for p in desc.points]
    total = to_sympy(desc.body.mass.tree, names) + sum(m.subs(t, 0) for m in masses)
    candidates = [("the total mass at t0", total)]
    for point, mass in zip(desc.points, masses, strict=True):
        rate = sp.diff(mass, t).subs(t, 0)
        for axis, w in zip(("xi", "eta"), point.v_rel, strict=True):
            thrust = rate * to_sympy(w.tree, at_start).subs(t, 0)
            if thrust.could_extract_minus_sign():  # a point that loses mass pushes along -w
                thrust = -thrust
            candidates.append((f"the thrust of point {point.name} along {axis} at t0", thrust))
    found, seen = [], set()
    for what, expression in candidates:
        expression = sp.simplify(expression)
        used = tuple(n for n in fitted if names[n] in expression.free_symbols)
        if len(used) < 2 or expression == 0 or expression in seen:
            continue
        seen.add(expression)
        found.append(Combination(words(expression), what, expression, used))
    return tuple(found)
