"""The state equations derived from a system description (issue 25), checked three ways.

- The paper's file gives today's ``consistent`` model exactly (against its equations frozen
  here as text, so that a later change of ``model.py`` cannot make the test vacuous), and
  departs from ``as_printed`` in the one term eq. (18) misprints.
- The Lagrange route of eqs. (3)-(17) (:mod:`brachistochrone.symbolic.system`) equals the
  Newton-Euler route with Meshchersky's thrust (:mod:`brachistochrone.symbolic.newton_euler`)
  for every file in ``config/systems/``: at 50 seeded random states in 30-digit arithmetic,
  and (slow) symbolically.
- The metric is the Hessian of a kinetic energy written out independently, and its inverse
  is the inverse.
"""

from __future__ import annotations

import math
import random

import mpmath
import pytest
import sympy as sp
from sandbox import ROOT

from brachistochrone.core.description import load, loads
from brachistochrone.symbolic.derivation import derive
from brachistochrone.symbolic.model import SymbolicModel, build, symbols
from brachistochrone.symbolic.newton_euler import accelerations
from brachistochrone.symbolic.system import (
    final_position,
    mechanics,
    models,
    parameter_symbols,
    state_equations,
)

SYSTEMS = ROOT / "config" / "systems"
FILES = sorted(SYSTEMS.glob("*.yaml"))

#: ``p1', p2', p3'`` of the model ``consistent`` as ``build("consistent")`` gave them when
#: issue 25 was worked on (``str`` of each expression), and of ``as_printed``.
FROZEN_CONSISTENT = (
    "(-k*v_r*(sin(q3) - cos(q3)) + u1)/(M - 2*k*q4 + 2*m0)",
    "(-g*(M - 2*k*q4 + 2*m0) + k*v_r*(sin(q3) + cos(q3)) + u2)/(M - 2*k*q4 + 2*m0)",
    "(R*k*v_r + (-p1*u1 - p2*u2)/p3)/(R**2*(M - 2*k*q4 + 2*m0))",
)
FROZEN_AS_PRINTED_P3 = "((-p1*u1 - p2*u2)/p3 + k*v_r/R)/(M - 2*k*q4 + 2*m0)"
FROZEN_ENERGY = "g*q2*(M - 2*k*q4 + 2*m0) + (M - 2*k*q4 + 2*m0)*(R**2*p3**2 + p1**2 + p2**2)/2"

#: Agreement of the two routes in 30-digit arithmetic (both are exact formulas; what is left
#: is rounding at 30 digits through a few dozen operations).
DIGITS = 30
AGREEMENT = 1e-25
STATES = 50


def frozen(text: str) -> sp.Expr:
    x, costate, u, par = symbols()
    names = {s.name: s for s in (*x, *costate, *u, *par)}
    return sp.sympify(text, locals=names)


@pytest.fixture(scope="module")
def paper():
    return state_equations(load(SYSTEMS / "paper.yaml"))


# -- the paper's system ----------------------------------------------------------------------


def test_the_frozen_equations_are_todays_consistent_model():
    model = build("consistent")
    assert tuple(map(str, model.f[4:])) == FROZEN_CONSISTENT
    assert str(build("as_printed").f[6]) == FROZEN_AS_PRINTED_P3


def test_the_paper_file_gives_the_consistent_model_exactly(paper):
    x, costate, u, par = symbols()
    assert (paper.x, paper.costate, paper.u, paper.par) == (x, costate, u, par)
    assert paper.f[:4] == (x[4], x[5], x[6], 1)
    for derived, text in zip(paper.f[4:], FROZEN_CONSISTENT, strict=True):
        assert sp.cancel(derived - frozen(text)) == 0, (derived, text)
    assert sp.expand(paper.energy - frozen(FROZEN_ENERGY)) == 0


def test_the_printed_model_departs_in_the_control_term_of_p3(paper):
    """Eq. (18) as printed lacks the R**2 of the rotational inertia (M + 2m) R**2 of eq. (4)
    in the control term -(u1 p1 + u2 p2)/p3 of p3'; the thrust term k v_r R/((M + 2m) R**2)
    = k v_r/((M + 2m) R) is the same."""
    x, _costate, u, par = symbols()
    R = par[4]
    printed = frozen(FROZEN_AS_PRINTED_P3)
    derived = paper.f[6]
    for a, b in zip(paper.f[4:6], (frozen(t) for t in FROZEN_CONSISTENT[:2]), strict=True):
        assert sp.cancel(a - b) == 0
    at_rest = {u[0]: 0, u[1]: 0}
    assert sp.cancel(derived.subs(at_rest) - printed.subs(at_rest)) == 0  # thrust: the same
    for ua in u:
        d_derived, d_printed = sp.diff(derived, ua), sp.diff(printed, ua)
        assert sp.cancel(d_derived - d_printed) != 0
        assert sp.cancel(d_derived * R**2 - d_printed) == 0  # the missing R**2


def test_the_paper_file_declares_the_printed_variant():
    found = models(load(SYSTEMS / "paper.yaml"))
    assert list(found) == ["as_printed", "consistent"]  # its derived equations: consistent
    assert found["as_printed"].f == build("as_printed").f
    assert list(models(load(SYSTEMS / "offset-centre.yaml"))) == ["derived"]


def test_the_final_position_stays_out_of_the_parameters(paper):
    desc = load(SYSTEMS / "paper.yaml")
    s = parameter_symbols(desc)
    assert final_position(desc) == (
        s["q1_final_over_a"] * s["a"],
        s["q2_final"],
        s["q3_final_over_pi"] * sp.pi,
    )
    assert not {s["a"], s["q2_final"]} & set(paper.par)


# -- every system ----------------------------------------------------------------------------


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_the_model_is_affine_in_the_controls(path):
    model = state_equations(load(path))
    assert all(sp.diff(fi, ua, ub) == 0 for fi in model.f for ua in model.u for ub in model.u)
    assert model.hamiltonian == -1 + sum(
        c * fi for c, fi in zip(model.costate, model.f, strict=True)
    )
    assert [s.name for s in model.par] == list(load(path).equation_parameters())


def numeric(expr, args):
    return sp.lambdify(args, expr, modules="mpmath")


def random_states(desc, count: int, seed: int):
    """States, times and controls where the masses are positive: q in a box, |p3| >= 0.2."""
    rng = random.Random(seed)
    values = desc.values()
    t_max = 10.0  # the files' mass laws are positive on [0, 10] s (m0 - k t: 25 s)
    for _ in range(count):
        q = [rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-math.pi, math.pi)]
        p = [rng.uniform(-3, 3), rng.uniform(-3, 3), rng.choice((-1, 1)) * rng.uniform(0.2, 5)]
        u = [rng.uniform(-50, 50), rng.uniform(-50, 50)]
        yield q, rng.uniform(0, t_max), p, u, values


def compare_routes(desc, seed: int = 25) -> float:
    """max |Lagrange - Newton-Euler| / max(1, |value|) over the random states."""
    model = state_equations(desc)
    ne = accelerations(desc)
    par = list(parameter_symbols(desc).values())
    x, _costate, u, _par = symbols()
    args = [*x, *u, *par]
    lagrange = [numeric(e, args) for e in model.f[4:]]
    newton = [numeric(e, args) for e in ne]
    worst = 0.0
    with mpmath.workdps(DIGITS):
        for q, t, p, uu, values in random_states(desc, STATES, seed):
            point = [mpmath.mpf(v) for v in (*q, t, *p, *uu, *values.values())]
            for fa, fb in zip(lagrange, newton, strict=True):
                a, b = fa(*point), fb(*point)
                worst = max(worst, float(abs(a - b) / max(1, abs(a))))
    return worst


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_newton_euler_equals_eq_17_numerically(path):
    worst = compare_routes(load(path))
    assert worst <= AGREEMENT, worst


def forced_system() -> str:
    """The offset-centre system with forces in t and q, a parameter named I as inertia, and
    points off both axes: the paths a file in config/systems does not take."""
    text = (SYSTEMS / "offset-centre.yaml").read_text()
    text = text.replace(
        "body: {mass: M, inertia: M*R**2/2}",
        "body: {mass: M, inertia: I}\nforces: [0.5*sin(t) - c*q1, -c*q2*cos(q3), -c*q3 + 0.1*t]",
    )
    text = text.replace(
        "parameters:\n",
        "parameters:\n"
        "  I: {value: 2.0, unit: kg m^2, description: inertia}\n"
        "  c: {value: 3.0, unit: N/m, description: stiffness}\n",
    )
    return text.replace("at: [0, R]", "at: [0.3*R, R/2]").replace(
        "v_rel: [-v_r, 0]", "v_rel: [-v_r, 0.2*v_r*exp(-t)]"
    )


def test_newton_euler_equals_eq_17_with_forces_in_q_and_t():
    desc = loads(forced_system(), source="forced.yaml")
    assert [str(s) for s in state_equations(desc).par] == [
        "I", "c", "M", "m0", "k", "m_B", "v_r", "R", "g"
    ]  # fmt: skip
    assert compare_routes(desc, seed=7) <= AGREEMENT


def vanishes(expr, angle) -> bool:
    """Whether a rational function of sin and cos of ``angle`` is identically zero: its
    numerator reduced modulo s**2 + c**2 - 1."""
    s, c = sp.Dummy("s"), sp.Dummy("c")
    numerator, _ = sp.fraction(sp.together(expr.subs({sp.sin(angle): s, sp.cos(angle): c})))
    numerator = sp.expand(numerator)
    if numerator == 0:
        return True
    return sp.rem(sp.Poly(numerator, s), sp.Poly(s**2 + c**2 - 1, s)).is_zero


@pytest.mark.slow
@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_newton_euler_equals_eq_17_symbolically(path):
    desc = load(path)
    model = state_equations(desc)
    for a, b in zip(accelerations(desc), model.f[4:], strict=True):
        assert vanishes(a - b, model.x[2])


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_the_metric_is_the_hessian_of_the_kinetic_energy(path):
    """T written out in components, independently of the metric's construction."""
    desc = load(path)
    mech = mechanics(desc)
    q1, q2, q3 = mech.q
    p1, p2, p3 = mech.p
    names = {**mech.par, "t": mech.t}
    from brachistochrone.symbolic.system import to_sympy

    kinetic = to_sympy(desc.body.mass.tree, names) * (p1**2 + p2**2) / 2
    kinetic += to_sympy(desc.body.inertia.tree, names) * p3**2 / 2
    for point in desc.points:
        xi, eta = (to_sympy(e.tree, names) for e in point.at)
        x = q1 + xi * sp.cos(q3) - eta * sp.sin(q3)
        y = q2 + xi * sp.sin(q3) + eta * sp.cos(q3)
        vx = sum(sp.diff(x, qi) * pi for qi, pi in zip(mech.q, mech.p, strict=True))
        vy = sum(sp.diff(y, qi) * pi for qi, pi in zip(mech.q, mech.p, strict=True))
        kinetic += to_sympy(point.mass.tree, names) * (vx**2 + vy**2) / 2
    for i in range(3):
        for j in range(3):
            hessian = sp.diff(kinetic, mech.p[i], mech.p[j])
            assert sp.trigsimp(sp.expand(hessian - mech.metric[i][j])) == 0, (i, j)
    assert sp.trigsimp(sp.expand(kinetic - mech.kinetic)) == 0
    inverse = sp.Matrix(mech.inverse) * sp.Matrix(mech.metric)
    for i in range(3):
        for j in range(3):
            assert vanishes(inverse[i, j] - (1 if i == j else 0), q3), (i, j)


def test_the_offset_centre_metric_is_not_diagonal_and_its_potential_turns():
    mech = mechanics(load(SYSTEMS / "offset-centre.yaml"))
    q3 = mech.q[2]
    assert sp.expand(mech.metric[0][2]) != 0 and sp.expand(mech.metric[1][2]) != 0
    assert sp.expand(sp.diff(mech.potential, q3)) != 0
    # Pi(q0) = g m_B R: the point B starts above C
    x, _c, _u, _p = symbols()
    at_start = {xi: 0 for xi in x[:4]}
    s = mech.par
    assert sp.expand(mech.potential.subs(at_start) - s["g"] * s["m_B"] * s["R"]) == 0


def test_the_paper_metric_is_diagonal():
    mech = mechanics(load(SYSTEMS / "paper.yaml"))
    assert [mech.metric[i][j] for i in range(3) for j in range(3) if i != j] == [0] * 6
    assert mech.first_moment == (0, 0)


def test_a_parameter_named_I_or_E_stays_a_parameter():
    text = (SYSTEMS / "uniform-exponential.yaml").read_text()
    text = text.replace("  a:", "  I: {value: 2.0, unit: kg m^2, description: inertia}\n  a:")
    text = text.replace("  a:", "  E: {value: 9.8, unit: m/s^2, description: gravity}\n  a:")
    text = text.replace("  a:", "  N: {value: 0.1, unit: N, description: a force}\n  a:")
    text = text.replace("  a:", "  S: {value: 1.0, unit: '1', description: a scale}\n  a:")
    text = text.replace("  a:", "  beta: {value: 2.0, unit: s, description: a time}\n  a:")
    text = text.replace("inertia: M*R**2/2", "inertia: I*S")
    text = text.replace("gravity: g ", "gravity: E ")
    text = text.replace("forces: [0, 0, 0]", "forces: [N*exp(-t/beta), 0, 0]")
    model = state_equations(loads(text, source="named.yaml"))
    names = {str(s) for s in model.par}
    assert {"I", "E", "N", "S", "beta"} <= names
    assert all(isinstance(s, sp.Symbol) for s in model.par)
    for fi in model.f:
        assert not fi.has(sp.I) and not fi.has(sp.E)
        assert not fi.atoms(sp.Function) - {*fi.atoms(sp.sin), *fi.atoms(sp.cos),
                                            *fi.atoms(sp.exp)}  # fmt: skip
    assert sp.Symbol("I", real=True) in model.f[6].free_symbols


# -- the derivation's precondition -----------------------------------------------------------


def test_controls_that_are_not_first_order_singular_are_refused():
    """{H^1, H^2} = -v2 when u2 acts on p2' through p1: eq. (26) cannot give the controls."""
    x, costate, u, par = symbols()
    q1, q2, q3, q4, p1, p2, p3 = x
    f = (p1, p2, p3, sp.Integer(1), u[0], p1 * u[1], sp.Integer(0))
    hamiltonian = -1 + sum(c * fi for c, fi in zip(costate, f, strict=True))
    model = SymbolicModel("synthetic", x, costate, u, par, f, p1**2 + p2**2, hamiltonian)
    with pytest.raises(ValueError, match=r"the controls are not first-order singular \(eq\. 26\)"):
        derive(model)


def test_the_readme_code_runs():
    text = (SYSTEMS / "README.md").read_text()
    code = text.split("```python\n", 1)[1].split("```", 1)[0]
    scope: dict = {}
    exec(compile(code, "config/systems/README.md", "exec"), scope)  # the docs' own code
    assert [s.name for s in scope["model"].par] == ["M", "m0", "tau", "v_r", "R", "g"]


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.stem)
def test_c_is_eq_17_as_written(path):
    """c^d = -a^id (d_t a_ij) p^j - Gamma^d_kr p^k p^r + a^id (-d_i Pi + Q^w_i + Q^var_i), with
    the Christoffel symbols of the second kind formed in full, at random states."""
    from brachistochrone.symbolic.system import christoffel

    desc = load(path)
    mech = mechanics(desc)
    gamma, inv, p = christoffel(mech), mech.inverse, mech.p
    literal = []
    for dd in range(3):
        term = -sum(inv[i][dd] * mech.metric_dt[i][j] * p[j] for i in range(3) for j in range(3))
        term -= sum(gamma[dd][k][r] * p[k] * p[r] for k in range(3) for r in range(3))
        term += sum(
            inv[i][dd] * (-sp.diff(mech.potential, mech.q[i]) + mech.q_w[i] + mech.q_var[i])
            for i in range(3)
        )
        literal.append(term)
    x, _costate, u, _par = symbols()
    args = [*x, *u, *mech.par.values()]
    pairs = [(numeric(a, args), numeric(b, args)) for a, b in zip(literal, mech.c, strict=True)]
    with mpmath.workdps(DIGITS):
        for q, t, pp, uu, values in random_states(desc, 10, seed=3):
            point = [mpmath.mpf(v) for v in (*q, t, *pp, *uu, *values.values())]
            for fa, fb in pairs:
                va, vb = fa(*point), fb(*point)
                assert abs(va - vb) <= AGREEMENT * max(1, abs(va))


def total_derivative_disagreement(desc) -> float:
    """max |p' read with a_ij' the total derivative - Newton-Euler| / max(1, |value|) over
    random states: the total reading adds -a^id (d_k a_ij p^k) p^j to eq. (17)'s c^d."""
    mech = mechanics(desc)
    model = state_equations(desc, mech)
    inv, p, q = mech.inverse, mech.p, mech.q
    extra = [
        sum(
            inv[i][dd] * sp.diff(mech.metric[i][j], q[k]) * p[k] * p[j]
            for i in range(3)
            for j in range(3)
            for k in range(3)
        )
        for dd in range(3)
    ]
    x, _costate, u, _par = symbols()
    args = [*x, *u, *mech.par.values()]
    total = [numeric(f - e, args) for f, e in zip(model.f[4:], extra, strict=True)]
    newton = [numeric(e, args) for e in accelerations(desc)]
    worst = 0.0
    with mpmath.workdps(DIGITS):
        for qq, t, pp, uu, values in random_states(desc, 10, seed=11):
            point = [mpmath.mpf(v) for v in (*qq, t, *pp, *uu, *values.values())]
            for fa, fb in zip(total, newton, strict=True):
                a, b = fa(*point), fb(*point)
                worst = max(worst, float(abs(a - b) / max(1, abs(b))))
    return worst


def test_the_total_derivative_counts_the_metric_twice():
    """The a_ij' of eqs. (7), (17) is the partial derivative (ERRATUM entry 10): read as the
    total one, a metric in q (the offset centre's a_13, a_23 in q3) departs from Newton-Euler;
    the paper's disk, whose metric depends on t only, cannot tell the readings apart."""
    assert total_derivative_disagreement(load(SYSTEMS / "offset-centre.yaml")) > 1e-3
    assert total_derivative_disagreement(load(SYSTEMS / "paper.yaml")) <= AGREEMENT
