"""What the derivation of the paper's disk shows about three printed equations, as facts.

The erratum (:mod:`brachistochrone.reporting.departures`) states three departures of the
printed text that only the derivation decides; this module reads each off the derived
formulas of :mod:`.system` and :mod:`.derivation` (nothing is typed in), for the record of
rule ``derivation_facts`` (``results/derivation_facts.json``):

eq. (37)
    ``lambda3(t_f)`` of each model, the printed model's (eq. 18 as printed, whose metric has
    no ``R^2``) and the derived one's, as text, whether the derived one becomes the printed
    one at ``R = 1`` (the metric without ``R^2``), and both evaluated at one solved case's
    ``p(t_f)`` and parameters (:func:`lambda3_at`).
eq. (4)
    the body's inertia ``I_C`` about ``C`` as the description gives it, and its ratio to
    ``M_b R^2``: 1 for a thin ring (all the mass on the rim, the ``(M + 2m) R^2`` of eq. 4),
    against the same ratio of a uniform disk, integrated here (:func:`uniform_disk_ratio`).
eqs. (7), (17)
    ``partial a_ij / partial t`` (the paper's ``a_ij dot``, the partial derivative), and how
    many of the ``partial a_ij / partial q^k`` are not zero: where none is, the total and the
    partial derivative of the metric are the same and the Christoffel symbols vanish, so the
    two readings of eq. (7) agree; where some are (a metric in ``q``), the total derivative
    would count ``partial_k a_ij q'^k q'^j`` twice (once more in ``Gamma q' q'``).
"""

from __future__ import annotations

import sympy as sp

from ..core.description import SystemDescription
from .derivation import Derivation
from .system import Mechanics, mechanics, to_sympy

#: The parameter that is the disk's radius in the paper's description (eq. 4's ``R``).
RADIUS = "R"


def uniform_disk_ratio() -> float:
    """``I_C / (M R^2)`` of a uniform disk about its centre, ``int r^2 dm / (M R^2)`` with
    ``dm = M 2 pi r dr / (pi R^2)``."""
    r, R, M = sp.symbols("r R M", positive=True)
    inertia = sp.integrate(r**2 * M * 2 * sp.pi * r / (sp.pi * R**2), (r, 0, R))
    return float(sp.simplify(inertia / (M * R**2)))


def _radius(mech: Mechanics) -> sp.Symbol:
    if RADIUS not in mech.par:
        raise ValueError(
            f"derivation facts: the description has no parameter {RADIUS!r} (the disk's "
            f"radius); allowed: a description of the paper's disk with parameters "
            f"{sorted(mech.par)} including {RADIUS!r}"
        )
    return mech.par[RADIUS]


def _number(expr: sp.Expr, what: str) -> float:
    """``expr`` as a float; a ratio that depends on anything is refused, naming it."""
    value = sp.simplify(expr)
    if value.free_symbols:
        raise ValueError(
            f"derivation facts: {what} = {value} is not a number (allowed: a body "
            "whose ratio does not depend on the parameters or the state)"
        )
    return float(value)


def metric_dq_nonzero(mech: Mechanics) -> int:
    """How many of the 27 ``partial a_ij / partial q^k`` are not zero."""
    dq = (sp.diff(mech.metric[i][j], qk) for i in range(3) for j in range(3) for qk in mech.q)
    return sum(1 for e in dq if sp.expand(e) != 0)


def _matrix_text(rows) -> str:
    return str([[str(e) for e in row] for row in rows]).replace("'", "")


def metric_facts(desc: SystemDescription, mech: Mechanics | None = None) -> dict:
    """The facts of eqs. (4), (7) and (17) about the description ``desc`` (module docstring)."""
    mech = mechanics(desc) if mech is None else mech
    R = _radius(mech)
    names = {**mech.par, "t": mech.t}
    body_mass = to_sympy(desc.body.mass.tree, names)
    inertia = to_sympy(desc.body.inertia.tree, names)
    a33 = mech.metric[2][2]
    return {
        "inertia": str(inertia),
        "body_mass": str(body_mass),
        "inertia_ratio": _number(inertia / (body_mass * R**2), "I_C / (M_b R^2)"),
        "uniform_disk_ratio": uniform_disk_ratio(),
        "a33": str(a33),
        "a33_ratio": _number(a33 / (mech.total_mass * R**2), "a_33 / (m R^2)"),
        "total_mass": str(mech.total_mass),
        "metric_dt": _matrix_text(mech.metric_dt),
        "metric_dq_nonzero": metric_dq_nonzero(mech),
        "metric_dq_count": 27,
    }


def lambda3_text(derivation: Derivation) -> str:
    """``lambda3(t_f)`` of eq. (37) as derived, as text (sympy's)."""
    return str(derivation.lambda3_final)


def reduces_at_unit_radius(derived: Derivation, printed: Derivation) -> bool:
    """Whether the derived ``lambda3(t_f)`` is the printed one where ``R = 1`` (the metric
    without ``R^2``), and not where ``R`` is not 1."""
    radius = [s for s in derived.model.par if s.name == RADIUS]
    if not radius:
        raise ValueError(f"derivation facts: model {derived.model.name} has no parameter R")
    difference = derived.lambda3_final - printed.lambda3_final
    return sp.simplify(difference.subs(radius[0], 1)) == 0 and sp.simplify(difference) != 0


def lambda3_at(derivation: Derivation, p_final, values: dict) -> float:
    """``lambda3(t_f)`` of ``derivation`` at the final velocities ``p_final`` and the
    parameter ``values`` (by name); an expression that needs more (``q(t_f)``, ``t_f``: a
    non-diagonal metric) is refused, naming what it needs."""
    expr = derivation.lambda3_final
    p = derivation.model.x[4:7]
    at = dict(zip(p, (sp.Float(v, 17) for v in p_final), strict=True))
    at.update({s: sp.Float(values[s.name], 17) for s in expr.free_symbols if s.name in values})
    value = expr.xreplace(at)
    if value.free_symbols:
        missing = ", ".join(sorted(s.name for s in value.free_symbols))
        raise ValueError(f"derivation facts: lambda3(t_f) needs {missing} beyond p(t_f)")
    return float(value)


def document_line(derivation: Derivation) -> str:
    """The line of eq. (37) in the derivation's document (:func:`.document.markdown`), by
    which a record of these facts is checked to say what that document shows."""
    return f"$$ \\lambda_3(t_f) = {sp.latex(derivation.lambda3_final)} $$"
