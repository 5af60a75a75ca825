"""Symbolic model of the variable-mass disk: state equations (18), energy (12), Hamiltonian (20).

The system is a disk of mass ``M`` and radius ``R`` carrying two rim points ``A`` and ``B`` whose
masses decrease as ``m(t) = m0 - k t`` (eq. 1) and which expel particles with relative speed
``v_r`` along ``-lambda`` and ``-mu`` (eq. 2). With ``q4 = t`` appended, the state is
``x = (q1, q2, q3, q4, p1, p2, p3)`` and the state equations are affine in the two controls
``u = (u1, u2)``: ``x' = f0(x) + g1(x) u1 + g2(x) u2``.

Two variants are provided, both derived by the same machinery (:mod:`.derivation`); their
names are the paper's models of ``config/systems/paper.yaml``
(:data:`~brachistochrone.core.params.MODELS`: its derived equations ``consistent`` and its
declared variant ``as_printed``):

``as_printed``
    Eq. (18) exactly as the paper prints it. Its control term in ``p3'`` is
    ``-(u1 p1 + u2 p2) / (p3 (M + 2m))``: it lacks the ``R**2`` that the rotational inertia
    ``(M + 2m) R**2`` of the kinetic energy (4) implies. Table 1 was computed with this model,
    so it is the default.
``consistent``
    The control moment ``u3 = -(u1 p1 + u2 p2) / p3`` (eq. 15) acts through the inertia
    ``(M + 2m) R**2`` of eq. (4); the thrust moment is unchanged.

Units: ``k`` is a mass rate in kg/s (eq. 40 prints "1/s", but only kg/s is consistent with
eq. 1), so ``m' = -k`` and the thrust magnitude is ``k v_r``.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..core.description import PRINTED
from ..core.params import MODELS, PARAM_NAMES


@dataclass(frozen=True)
class SymbolicModel:
    """Symbols and expressions of one model variant.

    Attributes
    ----------
    name : str
        Variant name, one of :data:`MODELS`.
    x : tuple of sympy.Symbol
        State ``(q1, q2, q3, q4, p1, p2, p3)``; ``q4`` is time.
    costate : tuple of sympy.Symbol
        Costate ``(lambda1, lambda2, lambda3, lambda4, v1, v2, v3)``, paired with ``x``.
    u : tuple of sympy.Symbol
        Controls ``(u1, u2)`` (eq. 14).
    par : tuple of sympy.Symbol
        Parameters in the order of :data:`PARAM_NAMES`.
    f : tuple of sympy.Expr
        Right-hand side of the state equations, affine in ``u``.
    energy : sympy.Expr
        Mechanical energy ``T + Pi`` of eq. (12), with ``Pi = (M + 2m) g q2``.
    hamiltonian : sympy.Expr
        ``H = -1 + costate . f`` (eq. 20, multiplier of the cost ``lambda0 = -1``).
    """

    name: str
    x: tuple
    costate: tuple
    u: tuple
    par: tuple
    f: tuple
    energy: sp.Expr
    hamiltonian: sp.Expr


def symbols():
    """Return the state, costate, control and parameter symbols shared by all variants."""
    x = sp.symbols("q1 q2 q3 q4 p1 p2 p3", real=True)
    costate = sp.symbols("lambda1 lambda2 lambda3 lambda4 v1 v2 v3", real=True)
    u = sp.symbols("u1 u2", real=True)
    par = sp.symbols(" ".join(PARAM_NAMES), positive=True)
    return x, costate, u, par


def build(name: str = PRINTED) -> SymbolicModel:
    """Build the symbolic model of variant ``name`` (see the module docstring)."""
    if name not in MODELS:
        raise ValueError(f"model: {name!r} is not one of {', '.join(MODELS)}")
    x, costate, u, par = symbols()
    q1, q2, q3, q4, p1, p2, p3 = x
    u1, u2 = u
    M, m0, k, v_r, R, g = par
    m = m0 - k * q4  # eq. (1)
    mdot = -k
    W = M + 2 * m  # total mass, eq. (4)
    control_moment = -(u1 * p1 + u2 * p2) / p3  # u3 of eq. (15)
    if name == PRINTED:
        p3dot = (-mdot * v_r / R + control_moment) / W  # eq. (18) as printed
    else:
        p3dot = (-mdot * v_r * R + control_moment) / (W * R**2)
    f = (
        p1,
        p2,
        p3,
        sp.Integer(1),
        (mdot * v_r * (sp.sin(q3) - sp.cos(q3)) + u1) / W,
        (-mdot * v_r * (sp.sin(q3) + sp.cos(q3)) - W * g + u2) / W,
        p3dot,
    )
    energy = W * (p1**2 + p2**2 + R**2 * p3**2) / 2 + W * g * q2  # eq. (12)
    hamiltonian = -1 + sum(c * fi for c, fi in zip(costate, f, strict=True))  # eq. (20)
    return SymbolicModel(name, x, costate, u, par, f, energy, hamiltonian)
