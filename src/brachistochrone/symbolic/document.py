"""A readable Markdown (with LaTeX) document of the derived formulas of one model variant.

A described system's document starts with the steps from its description to its state
equations, eqs. (3)-(17) (:func:`system_steps`): each quantity that
:func:`.system.mechanics` derived, printed as it was derived (nothing expanded, cancelled or
simplified, so that printing stays as fast as the derivation).
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

from .derivation import Derivation
from .system import Mechanics, christoffel


def _eq(lhs: str, expr) -> str:
    return f"$$ {lhs} = {sp.latex(expr)} $$\n"


#: A staged derivation's formula longer than this (operations) is named, not printed.
LONGEST = 300


def _eq_or_size(lhs: str, expr) -> str:
    n = sp.count_ops(expr)
    if n <= LONGEST:
        return _eq(lhs, expr)
    return f"$ {lhs} $: {n} operations, evaluated in stages (not printed).\n"


#: The heading of the steps of a described system (:func:`system_steps`).
STEPS = "## From the description to the state equations, eqs. (3)-(17)\n"
#: The subheadings of :func:`system_steps`, in order.
STEP_HEADINGS = (
    "### Positions of C and of the points, mass laws and relative velocities, eqs. (1)-(2)\n",
    "### Kinetic energy $T$, eqs. (3)-(4)\n",
    "### Metric $a_{ij}$, eq. (3)\n",
    "### Inverse metric $a^{ij}$, eq. (8)\n",
    "### Partial time derivative of the metric $\\partial a_{ij}/\\partial t$, eq. (7)\n",
    "### Christoffel symbols, eq. (7)\n",
    "### Potential energy $\\Pi$, eq. (5)\n",
    "### Reactive forces $Q^{var}_i$, eq. (10)\n",
    "### Non-potential forces $Q^w_i$, eq. (6)\n",
    "### Covariant forces $F_i$, eqs. (9) and (17)\n",
    "### Control moment $u_3$, eq. (15)\n",
    "### $c^\\delta$ and $d^{\\alpha\\delta}$, eq. (17)\n",
)


def _label(name: str) -> str:
    """A point's name as LaTeX text (its special characters escaped)."""
    special = {c: f"\\{c}" for c in "&%$#_{}"}
    special.update({"\\": "\\textbackslash{}", "~": "\\~{}", "^": "\\^{}"})
    return "\\text{" + "".join(special.get(c, c) for c in name) + "}"


def _zero(expr) -> bool:
    """Whether ``expr`` vanishes identically as seen after ``expand_mul`` (what is not seen
    to vanish is printed: a zero is never claimed where there is none)."""
    return sp.expand_mul(expr) == 0


def _coefficient(expr) -> str:
    text = sp.latex(expr)
    return f"\\left({text}\\right)" if isinstance(expr, sp.Add) else text


def _quadratic_form(a, p) -> str:
    """``1/2 a_ij p_i p_j`` written out as eq. (4) (the non-zero entries, ``i <= j``)."""
    terms = []
    for i in range(3):
        for j in range(i, 3):
            if a[i][j] == 0:
                continue
            monomial = sp.latex(p[i] ** 2) if i == j else f"{sp.latex(p[i])} {sp.latex(p[j])}"
            terms.append(("" if i == j else "2 ") + f"{_coefficient(a[i][j])} {monomial}")
    return "\\frac{1}{2} \\left(" + " + ".join(terms or ["0"]) + "\\right)"


def system_steps(name: str, mech: Mechanics) -> list[str]:
    """The section of the document of the system ``name`` from its description to its state
    equations, eqs. (3)-(17): the quantities of ``mech`` (:func:`.system.mechanics`), each
    under the equation it belongs to (:data:`STEP_HEADINGS`)."""
    q, p, heading = mech.q, mech.p, iter(STEP_HEADINGS)
    out = [
        STEPS,
        f"Derived by `brachistochrone.symbolic.system` from the description `{name}`. The "
        "coordinates $q^i$ (printed $q_{i}$) are $(x_C, y_C, \\varphi)$, the velocities are "
        "$\\dot q^i = p^i$ (eq. 16, printed $p_{i}$) and the time is $t = q^4$ (printed "
        "$q_{4}$). $\\mathrm{Rot}(q_3)$ turns the body frame $(\\xi, \\eta)$ into the fixed "
        "frame $(x, y)$. Each quantity is printed as it enters the next step: nothing is "
        "expanded, cancelled or simplified unless said.\n",
        next(heading),
        _eq("\\vec r_{C}", sp.Matrix(q[:2])),
    ]
    for point in mech.points:
        n = _label(point.name)
        out += [
            f"Point ${n}$ at $(\\xi, \\eta) = ({sp.latex(point.at[0])}, "
            f"{sp.latex(point.at[1])})$ in the body frame (`at`):\n",
            _eq(
                f"\\vec r_{{{n}}} = \\vec r_C + \\mathrm{{Rot}}(q_3) (\\xi, \\eta)^T",
                sp.Matrix(point.position),
            ),
            f"$$ m_{{{n}}} = {sp.latex(point.mass)}, \\qquad "
            f"\\dot m_{{{n}}} = {sp.latex(point.rate)} $$\n",
            _eq(f"\\vec v^{{rel}}_{{{n}}}", sp.Matrix(point.v_rel)),
        ]
    if not mech.points:
        out.append("The description has no points.\n")
    out += [
        next(heading),
        "$$ T = \\frac{1}{2} M_b |\\dot{\\vec r}_C|^2 + \\frac{1}{2} I_C \\dot q_3^2 + "
        "\\sum_l \\frac{1}{2} m_l |\\dot{\\vec r}_l|^2 $$\n",
        _eq(
            "\\frac{1}{2} M_b |\\dot{\\vec r}_C|^2 + \\frac{1}{2} I_C \\dot q_3^2",
            mech.body_kinetic,
        ),
    ]
    for point in mech.points:
        n = _label(point.name)
        out.append(_eq(f"\\frac{{1}}{{2}} m_{{{n}}} |\\dot{{\\vec r}}_{{{n}}}|^2", point.kinetic))
    out += [
        "$$ T = \\frac{1}{2} a_{ij} \\dot q^i \\dot q^j = "
        f"{_quadratic_form(mech.metric, p)} $$\n",
        next(heading),
        _eq("a_{ij}", sp.Matrix(mech.metric)),
        next(heading),
        "With $m$ the total mass, $S$ the first moment of the points about $C$ (body frame) "
        "and $D = m a_{33} - |S|^2$, so that $\\det a = m D$:\n",
        _eq("m", mech.total_mass),
        _eq("S", sp.Matrix(mech.first_moment)),
        _eq("D", mech.reduced_determinant),
    ]
    out += [_eq(f"a^{{{i + 1}{j + 1}}}", mech.inverse[i][j]) for i in range(3) for j in range(i, 3)]
    out += [
        next(heading),
        "The paper's $\\dot a_{ij}$ of eq. (7) is the partial derivative at fixed $q$ (the rest "
        "of the total derivative, $\\partial_k a_{ij} \\dot q^k$, is in the Christoffel "
        "symbols):\n",
        _eq("\\frac{\\partial a_{ij}}{\\partial t}", sp.Matrix(mech.metric_dt)),
        next(heading),
    ]
    first = [
        _eq(f"\\Gamma_{{{i + 1},{k + 1}{r + 1}}}", mech.christoffel_first[i][k][r])
        for i in range(3)
        for k in range(3)
        for r in range(k, 3)
        if not _zero(mech.christoffel_first[i][k][r])
    ]
    gamma = christoffel(mech)
    second = [
        _eq(f"\\Gamma^{{{dd + 1}}}_{{{k + 1}{r + 1}}}", gamma[dd][k][r])
        for dd in range(3)
        for k in range(3)
        for r in range(k, 3)
        if not _zero(gamma[dd][k][r])
    ]
    out.append(
        "First kind $\\Gamma_{i,kr} = \\frac{1}{2} (\\partial_k a_{ir} + \\partial_r a_{ik} "
        "- \\partial_i a_{kr})$, second kind $\\Gamma^\\delta_{kr} = a^{\\delta i} "
        "\\Gamma_{i,kr}$; both are symmetric in $k, r$ "
        + (
            "and those not listed ($k \\le r$) are zero:\n"
            if first or second
            else "and all of them are zero (the metric does not depend on $q$).\n"
        )
    )
    out += first + second
    out += [
        next(heading),
        _eq(
            "\\Pi = g \\left(M_b y_C + \\sum_l m_l y_l\\right)",
            mech.potential,
        ),
        next(heading),
        "$$ Q^{var}_i = \\sum_l \\dot m_l \\left(\\dot{\\vec r}_l + \\vec v^{rel}_l\\right) "
        "\\cdot \\frac{\\partial \\vec r_l}{\\partial q^i} $$\n",
    ]
    out += [_eq(f"Q^{{var}}_{{{i + 1}}}", e) for i, e in enumerate(mech.q_var)]
    out.append(next(heading))
    out += [_eq(f"Q^{{w}}_{{{i + 1}}}", e) for i, e in enumerate(mech.q_w)]
    out += [
        next(heading),
        "$F_i = -\\frac{\\partial a_{ij}}{\\partial t} \\dot q^j - \\Gamma_{i,kr} \\dot q^k "
        "\\dot q^r - \\frac{\\partial \\Pi}{\\partial q^i} + Q^w_i + Q^{var}_i$ (with "
        "$a^{\\delta i} \\Gamma_{i,kr} = \\Gamma^\\delta_{kr}$ the bracket of eq. 17), "
        "multiplied out (`expand_mul`), so that the $\\partial a_{ij}/\\partial t$ term and "
        "the $\\dot m_l \\dot{\\vec r}_l$ part of $Q^{var}_i$ cancel term by term:\n",
    ]
    out += [_eq(f"F_{{{i + 1}}}", e) for i, e in enumerate(mech.covariant)]
    out += [
        next(heading),
        _eq("u_3 = -\\frac{u_\\alpha \\dot q^\\alpha}{\\dot q^3}", mech.u3),
        next(heading),
        "$c^\\delta = a^{\\delta i} F_i$ and $d^{\\alpha\\delta} = a^{\\alpha\\delta} - "
        "a^{3\\delta} \\dot q^\\alpha / \\dot q^3$; the state equations below are "
        "$\\dot p^\\delta = c^\\delta + d^{\\alpha\\delta} u_\\alpha$ (eq. 16):\n",
    ]
    out += [_eq(f"c^{{{k + 1}}}", e) for k, e in enumerate(mech.c)]
    out += [_eq(f"d^{{{a + 1}{k + 1}}}", mech.d[a][k]) for a in range(2) for k in range(3)]
    return out


def _staged(d: Derivation) -> list[str]:
    """The sections (30)-(39) of a staged derivation: the stages, not their closed forms."""
    out = ["## Costates on the singular surface (30)-(31), in stages\n"]
    out += [_eq_or_size(sp.latex(s), e) for s, e in d.v_stage]
    out += [_eq(f"v_{a + 1}", e) for a, e in enumerate(d.v_alpha)]
    out += [_eq_or_size(sp.latex(s), e) for s, e in d.lambda_stage]
    out += [_eq(f"\\lambda_{a + 1}", e) for a, e in enumerate(d.lambda_alpha)]
    out += [
        "## Kelley matrix (39) and singular control (38)\n",
        "$K_{\\alpha\\beta} = \\{\\{H^\\alpha,H_0\\},H^\\beta\\}$, "
        "$b_\\alpha = \\{\\{H^\\alpha, H_0\\}, H_0\\}$ and $u = -K^{-1} b$, "
        "evaluated numerically in stages.\n",
        "## Reduced costate equations (21)\n",
        _eq_or_size("\\dot\\lambda_3", d.costate_rhs[2]),
        _eq_or_size("\\dot v_3", d.costate_rhs[6]),
        "## Terminal condition (37)\n",
        _eq_or_size("\\lambda_3(t_f)", d.lambda3_final),
    ]
    return out


def markdown(d: Derivation, steps: Sequence[str] = ()) -> str:
    """Render derivation ``d`` (equation numbers are the paper's); ``steps`` (the lines of
    :func:`system_steps`, a described system's) come before the state equations."""
    m = d.model
    names = [
        "\\dot q^1",
        "\\dot q^2",
        "\\dot q^3",
        "\\dot q^4",
        "\\dot p^1",
        "\\dot p^2",
        "\\dot p^3",
    ]
    out = [
        f"# Derived singular-arc TPBVP, model `{m.name}`\n",
        "Generated by `brachistochrone.symbolic.derivation` with sympy from the state equations; "
        "nothing below is typed by hand. Poisson bracket: "
        "$\\{A,B\\} = \\sum_i \\partial_{x_i}A\\,\\partial_{\\psi_i}B - "
        "\\partial_{\\psi_i}A\\,\\partial_{x_i}B$.\n",
        *steps,
        "## State equations (18)\n",
    ]
    out += [_eq(n, f) for n, f in zip(names, m.f, strict=True)]
    out += [
        "## Energy (12)\n",
        _eq("E", m.energy),
        "## Hamiltonian (20)\n",
        _eq("H", m.hamiltonian),
        "## Switching functions (23)\n",
    ]
    out += [_eq(f"H^{a + 1}", h) for a, h in enumerate(d.switching)]
    out.append(_eq("\\{H^1, H^2\\}", d.bracket_12))
    if d.v_stage or d.lambda_stage:
        return "\n".join(out + _staged(d))
    out.append("## Costates on the singular surface (30)-(31)\n")
    out += [_eq(f"v_{a + 1}", e) for a, e in enumerate(d.v_alpha)]
    out += [_eq(f"\\lambda_{a + 1}", e) for a, e in enumerate(d.lambda_alpha)]
    out += [
        "## Kelley matrix (39), $K_{\\alpha\\beta} = \\{\\{H^\\alpha,H_0\\},H^\\beta\\}$, "
        "on the singular surface\n"
    ]
    on_surface = {
        **dict(zip(m.costate[4:6], d.v_alpha, strict=True)),
        **dict(zip(m.costate[:2], d.lambda_alpha, strict=True)),
    }
    for a in range(2):
        for b in range(2):
            out.append(_eq(f"K_{{{a + 1}{b + 1}}}", sp.factor(d.kelley[a][b].subs(on_surface))))
    out += [
        "## Singular control (38)\n",
        "$u = -K^{-1} b$ with $b_\\alpha = \\{\\{H^\\alpha, H_0\\}, H_0\\}$ "
        "(evaluated numerically in stages; the closed form is long).\n",
        "## Reduced costate equations (21)\n",
        _eq("\\dot\\lambda_3", d.costate_rhs[2]),
        _eq("\\dot v_3", d.costate_rhs[6]),
        "## Terminal condition (37)\n",
        _eq("\\lambda_3(t_f)", d.lambda3_final),
    ]
    return "\n".join(out)
