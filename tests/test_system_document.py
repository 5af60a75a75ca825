"""The derivation document of a described system shows every step from T to the state
equations, eqs. (3)-(17) (issue 25), for every file in ``config/systems/``.

The section is :func:`brachistochrone.symbolic.document.system_steps` of the system's
:func:`~brachistochrone.symbolic.system.mechanics` (fast: no TPBVP is derived); one test per
file checks that the document written by ``derive`` (from the shared cache,
``tests/conftest.py``) carries that section before the state equations. What is printed is
compared with quantities the test forms from the description itself.
"""

from __future__ import annotations

import re

import pytest
import sympy as sp
from sandbox import ROOT

from brachistochrone.core.description import load
from brachistochrone.symbolic.compile import derived, derived_system
from brachistochrone.symbolic.derivation import random_point
from brachistochrone.symbolic.document import system_steps
from brachistochrone.symbolic.system import christoffel, mechanics, to_sympy

FILES = sorted((ROOT / "config" / "systems").glob("*.yaml"))
SECTION = "## From the description to the state equations, eqs. (3)-(17)"

#: Each step's subheading (its equation numbers) and the left-hand sides printed under it.
STEPS = (
    ("### Positions of C and of the points", "eqs. (1)-(2)", ["\\vec r_{C} = "]),
    ("### Kinetic energy $T$", "eqs. (3)-(4)", ["$$ T = \\frac{1}{2} a_{ij}"]),
    ("### Metric $a_{ij}$", "eq. (3)", ["$$ a_{ij} = "]),
    ("### Inverse metric $a^{ij}$", "eq. (8)", ["$$ a^{13} = ", "$$ D = "]),
    (
        "### Partial time derivative of the metric",
        "eq. (7)",
        ["$$ \\frac{\\partial a_{ij}}{\\partial t} = "],
    ),
    ("### Christoffel symbols", "eq. (7)", ["\\Gamma^\\delta_{kr} = a^{\\delta i}"]),
    ("### Potential energy $\\Pi$", "eq. (5)", ["$$ \\Pi = "]),
    (
        "### Reactive forces $Q^{var}_i$",
        "eq. (10)",
        [f"$$ Q^{{var}}_{{{i}}} = " for i in (1, 2, 3)],
    ),
    ("### Non-potential forces $Q^w_i$", "eq. (6)", [f"$$ Q^{{w}}_{{{i}}} = " for i in (1, 2, 3)]),
    ("### Covariant forces $F_i$", "eqs. (9) and (17)", [f"$$ F_{{{i}}} = " for i in (1, 2, 3)]),
    ("### Control moment $u_3$", "eq. (15)", ["$$ u_3 = "]),
    (
        "### $c^\\delta$ and $d^{\\alpha\\delta}$",
        "eq. (17)",
        [f"$$ c^{{{k}}} = " for k in (1, 2, 3)]
        + [f"$$ d^{{{a}{k}}} = " for a in (1, 2) for k in (1, 2, 3)],
    ),
)


@pytest.fixture(scope="module", params=FILES, ids=lambda path: path.stem)
def system(request):
    desc = load(request.param)
    mech = mechanics(desc)
    return desc, mech, "\n".join(system_steps(desc.name, mech))


def _matrix(text: str, lhs: str) -> list[list[str]]:
    """The cells of the matrix printed as ``$$ lhs = \\left[\\begin{matrix}...`` in ``text``."""
    line = next(row for row in text.splitlines() if row.startswith(f"$$ {lhs} = \\left["))
    body = line.split("\\begin{matrix}", 1)[1].split("\\end{matrix}", 1)[0]
    return [row.split(" & ") for row in body.split("\\\\")]


def _described(desc):
    """Positions ``(xi, eta)`` and masses of the points, and ``g``, in the symbols of the
    mechanics, read from the description here."""
    mech = mechanics(desc)
    names = {**mech.par, "t": mech.t, "q1": mech.q[0], "q2": mech.q[1], "q3": mech.q[2]}
    points = [
        (tuple(to_sympy(e.tree, names) for e in pt.at), to_sympy(pt.mass.tree, names))
        for pt in desc.points
    ]
    return mech, points, to_sympy(desc.gravity.tree, names), to_sympy(desc.body.mass.tree, names)


def _same(a, b) -> bool:
    return sp.expand(a - b) == 0


def test_every_step_is_shown_in_order_with_its_equation(system):
    desc, _mech, text = system
    assert text.startswith(SECTION + "\n")
    at = 0
    for heading, equations, labels in STEPS:
        line = next(row for row in text.splitlines() if row.startswith(heading))
        assert line.endswith(equations), line
        start = text.index(line, at)
        end = text.find("\n### ", start + 1)
        block = text[start : end if end > 0 else len(text)]
        for label in labels:
            assert label in block, (heading, label)
        at = start
    for point in desc.points:
        assert f"$$ \\vec r_{{\\text{{{point.name}}}}} = " in text
        assert f"$$ \\frac{{1}}{{2}} m_{{\\text{{{point.name}}}}} |" in text


def test_the_metric_is_symmetric_and_a13_a23_follow_from_the_description(system):
    """``a_13 = sum_l m_l dx_l/dq3 = -sum_l m_l (xi sin q3 + eta cos q3)`` and
    ``a_23 = sum_l m_l dy_l/dq3 = sum_l m_l (xi cos q3 - eta sin q3)``."""
    desc, _mech, text = system
    mech, points, _g, _mb = _described(desc)
    cells = _matrix(text, "a_{ij}")
    assert len(cells) == 3 and all(len(row) == 3 for row in cells)
    assert all(cells[i][j] == cells[j][i] for i in range(3) for j in range(3))
    c, s = sp.cos(mech.q[2]), sp.sin(mech.q[2])
    a13 = -sum((m * (xi * s + eta * c) for (xi, eta), m in points), sp.Integer(0))
    a23 = sum((m * (xi * c - eta * s) for (xi, eta), m in points), sp.Integer(0))
    for (i, j), expected in (((0, 2), a13), ((1, 2), a23)):
        assert cells[i][j] == sp.latex(mech.metric[i][j])
        assert _same(mech.metric[i][j], expected), (i, j)
    if desc.name == "offset-centre":
        assert sp.expand(a13) != 0 and cells[0][2] != "0"
    if desc.name == "paper":
        assert sp.expand(a13) == 0 and cells[0][2] == cells[1][2] == "0"


def test_the_printed_potential_is_that_of_the_description(system):
    desc, _mech, text = system
    mech, points, g, body_mass = _described(desc)
    _q1, q2, q3 = mech.q
    y_points = [m * (q2 + xi * sp.sin(q3) + eta * sp.cos(q3)) for (xi, eta), m in points]
    expected = g * (body_mass * q2 + sum(y_points, sp.Integer(0)))
    assert _same(mech.potential, expected)
    line = next(row for row in text.splitlines() if row.startswith("$$ \\Pi = "))
    assert (
        line
        == f"$$ \\Pi = g \\left(M_b y_C + \\sum_l m_l y_l\\right) = {sp.latex(mech.potential)} $$"
    )
    dt = _matrix(text, "\\frac{\\partial a_{ij}}{\\partial t}")
    assert dt == [[sp.latex(e) for e in row] for row in mech.metric_dt]


def test_the_terms_of_t_sum_to_the_quadratic_form_of_the_metric(system):
    _desc, mech, _text = system
    total = mech.body_kinetic + sum((pt.kinetic for pt in mech.points), sp.Integer(0))
    assert _same(total, mech.kinetic)


def test_the_paper_rim_points_carry_r_squared():
    """Eq. (4): the rim points' ``|v_l|^2`` holds ``R^2 (q3')^2``, the ring ``I_C = M R^2``."""
    desc = load(ROOT / "config" / "systems" / "paper.yaml")
    text = "\n".join(system_steps(desc.name, mechanics(desc)))
    for name in ("A", "B"):
        line = next(
            row
            for row in text.splitlines()
            if row.startswith(f"$$ \\frac{{1}}{{2}} m_{{\\text{{{name}}}}} |")
        )
        assert "R^{2} p_{3}^{2}" in line, line
    body = next(row for row in text.splitlines() if row.startswith("$$ \\frac{1}{2} M_b"))
    assert "M R^{2} p_{3}^{2}" in body
    assert "eqs. (1)-(2)" in text and "- k q_{4} + m_{0}" in text  # eq. (1), t = q4


def test_the_christoffel_symbols_listed_are_those_that_are_not_zero(system):
    """At a random point, every ``Gamma^d_kr`` printed is non-zero, every other is zero."""
    _desc, mech, text = system
    listed = set(re.findall(r"\$\$ \\Gamma\^\{(\d)\}_\{(\d)(\d)\} = ", text))
    gamma = christoffel(mech)
    for d in range(3):
        for k in range(3):
            for r in range(k, 3):
                e = gamma[d][k][r]
                point = random_point(e.free_symbols, 7)
                value = abs(sp.N(e.xreplace(point), 30))
                shown = (str(d + 1), str(k + 1), str(r + 1)) in listed
                assert (value > 1e-20) == shown, (d, k, r, value)
    if mech.first_moment == (0, 0):
        assert not listed and "all of them are zero" in text
    else:  # offset-centre: Gamma^1_33 = d3 a_13 / m, Gamma^2_33 = d3 a_23 / m
        assert listed == {("1", "3", "3"), ("2", "3", "3")}


@pytest.mark.parametrize("path", FILES, ids=lambda path: path.stem)
def test_the_document_shows_the_steps_before_the_state_equations(path):
    desc = load(path)
    document = derived_system(desc).document
    steps = "\n".join(system_steps(desc.name, mechanics(desc)))
    assert f"\n{steps}\n## State equations (18)\n" in document


def test_the_typed_models_documents_have_no_such_section():
    for name in ("as_printed", "consistent"):
        document = derived(name).document
        assert SECTION not in document
        assert document.index("## State equations (18)") < 600
