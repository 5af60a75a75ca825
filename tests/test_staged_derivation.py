"""The derivation and code generation of described systems (the staged route of
:mod:`brachistochrone.symbolic.derivation`): the staged solution is on the singular surface,
the generated Python and C agree, and forces that depend on ``q1`` are served."""

from __future__ import annotations

import ctypes
import subprocess
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from brachistochrone.core.description import load, loads
from brachistochrone.numeric.compiled import from_source
from brachistochrone.numeric.native import compiler, compiler_problem
from brachistochrone.symbolic.codegen import generate_source
from brachistochrone.symbolic.derivation import derive, poisson, random_point
from brachistochrone.symbolic.document import markdown
from brachistochrone.symbolic.system import state_equations

SYSTEMS = Path(__file__).resolve().parents[1] / "config" / "systems"
STAGED = ("uniform-exponential", "offset-centre")

#: H^a and {H^a, H0} at a point, relative to the sum of their terms' sizes, with the stages
#: evaluated to 30 digits: zero to ~25 digits, so 1e-20 leaves margin for the cancellation.
SURFACE_TOL = 1e-20
#: Python (math) against C (libm) of the same staged program: the same operations in the same
#: order, apart from the last bits of exp, log... and of the compiler's constant folding.
PY_C_REL_TOL = 1e-12
#: The full canonical flow against the reduced surface after a short integration at
#: rtol = 1e-12 (the invariants drift by ~1e-10 relative).
FLOW_TOL = 1e-8

#: Reduced states (q1, q2, q3, q4, p1, p2, p3, lambda3, v3) away from p3 = 0, not on any
#: solution, for pointwise comparisons.
STATES = (
    [0.1, -0.05, 0.4, 0.2, 0.6, 0.9, 1.3, 0.35, 0.02],
    [0.3, 0.2, 1.1, 1.5, -0.4, 0.7, 2.1, -0.2, 0.05],
    [-0.2, 0.1, 2.5, 3.0, 1.2, -0.3, -0.9, 0.6, -0.1],
)


def _model(name: str, text: str | None = None):
    desc = load(SYSTEMS / f"{name}.yaml") if text is None else loads(text, source="test.yaml")
    return desc, state_equations(desc)


@pytest.fixture(scope="module", params=("paper", *STAGED))
def derived(request):
    desc, model = _model(request.param)
    return request.param, desc, derive(model)


@pytest.fixture(scope="module", params=STAGED)
def generated(request):
    desc, model = _model(request.param)
    d = derive(model)
    return desc, d, generate_source(d)


def _relative(exprs, point) -> float:
    """``max |e| / sum |terms of e|`` over ``exprs`` at ``point`` (30 digits)."""
    worst = 0.0
    for e in exprs:
        terms = [sp.N(t.xreplace(point), 30) for t in sp.Add.make_args(sp.expand_mul(e))]
        worst = max(worst, float(abs(sum(terms)) / sum(abs(t) for t in terms)))
    return worst


def test_the_routes():
    """Closed forms for the paper's disk (diagonal, linear mass laws), stages otherwise."""
    assert not derive(_model("paper")[1]).v_stage
    for name in STAGED:
        d = derive(_model(name)[1])
        assert len(d.v_stage) == len(d.lambda_stage) == 6


def test_the_staged_solution_is_on_the_singular_surface(derived):
    """v (eq. 30) and lambda (eq. 31) of the stages, put back: H^a = 0 and {H^a, H0} = 0."""
    name, _desc, d = derived
    m = d.model
    lam1, lam2, _lam3, _lam4, v1, v2, _v3 = m.costate
    H0 = m.hamiltonian.xreplace(dict.fromkeys(m.u, 0))
    free = {*m.x, *m.costate, *m.par} - {lam1, lam2, v1, v2}
    for seed in range(3):
        point = random_point(free, 100 + seed)
        point[m.x[6]] += 1  # p3 away from 0
        for s, e in d.v_stage:
            point[s] = sp.N(e.xreplace(point), 40)
        point.update(
            {v: sp.N(e.xreplace(point), 40) for v, e in zip((v1, v2), d.v_alpha, strict=True)}
        )
        for s, e in d.lambda_stage:
            point[s] = sp.N(e.xreplace(point), 40)
        point.update(
            {
                v: sp.N(e.xreplace(point), 40)
                for v, e in zip((lam1, lam2), d.lambda_alpha, strict=True)
            }
        )
        assert _relative(d.switching, point) < SURFACE_TOL, name
        dots = [poisson(h, H0, m.x, m.costate) for h in d.switching]
        assert _relative(dots, point) < SURFACE_TOL, name


def test_the_documents_of_described_systems_are_written(derived):
    name, _desc, d = derived
    text = markdown(d)
    assert "\\{H^1, H^2\\} = 0" in text and "Terminal condition (37)" in text, name


def _c_rhs(c_model: str, tmp: Path):
    """The generated C ``rhs`` compiled alone (a one-function wrapper), as a ctypes call."""
    (tmp / "model.h").write_text(c_model)
    wrapper = tmp / "wrapper.c"
    wrapper.write_text(
        '#include <math.h>\n#define NDIR 1\n#include "model.h"\n'
        "void eval_rhs(const double *y, const double *par, double *dy) { rhs(y, par, dy); }\n"
    )
    library = tmp / "rhs.so"
    command = [compiler(), "-O0", "-shared", "-fPIC", "-ffp-contract=off", "-o", str(library)]
    subprocess.run([*command, str(wrapper), "-lm"], check=True, capture_output=True, timeout=600)
    fn = ctypes.CDLL(str(library)).eval_rhs
    fn.restype = None
    return fn


def test_python_and_c_agree_on_the_reduced_rhs(generated, tmp_path):
    desc, d, source = generated
    if compiler_problem() is not None:
        pytest.skip(f"no C compiler: {compiler_problem()}")
    compiled = from_source(source)
    par = [desc.values()[p.name] for p in d.model.par]
    assert len(par) == int(compiled.scalar.C_MODEL.split("MODEL_NPAR ")[1].split()[0])
    fn = _c_rhs(compiled.scalar.C_MODEL, tmp_path)
    c_par = (ctypes.c_double * len(par))(*par)
    for y in STATES:
        out = (ctypes.c_double * 9)()
        fn((ctypes.c_double * 9)(*y), c_par, out)
        python = np.array(compiled.scalar.rhs(0.0, y, par), dtype=float)
        vector = np.array(compiled.along("rhs", np.array(y)[:, None], par))[:, 0]
        assert np.all(np.isfinite(python))
        np.testing.assert_allclose(list(out), python, rtol=PY_C_REL_TOL, atol=0)
        np.testing.assert_allclose(vector, python, rtol=PY_C_REL_TOL, atol=0)


def test_forces_that_depend_on_q1_are_served():
    """With ``Q^w_1 = N q1``, lambda1 is not a constant of the motion, yet eq. (31) still gives
    the costates of the full canonical flow (eq. 21) along it: the reduction does not need it."""
    text = (SYSTEMS / "uniform-exponential.yaml").read_text()
    text = text.replace("  a:", "  N: {value: 3.0, unit: N/m, description: a spring}\n  a:")
    text = text.replace("forces: [0, 0, 0]", "forces: [-N*q1, 0, 0]")
    desc, model = _model("uniform-exponential", text)
    assert any(fi.has(model.x[0]) for fi in model.f)
    compiled = from_source(generate_source(derive(model)))
    par = [desc.values()[p.name] for p in model.par]
    for y0 in STATES:  # a short arc: the singular control of a random state is regular there
        lam1, lam2, v1, v2 = compiled.scalar.costates(y0, par)
        z0 = [*y0[:7], lam1, lam2, y0[7], 0.0, v1, v2, y0[8]]
        sol = solve_ivp(
            compiled.scalar.full_rhs, (0.0, 0.05), z0, args=(par,), rtol=1e-12, atol=1e-12
        )
        assert sol.success
        z = sol.y[:, -1]
        y = [*z[:7], z[9], z[13]]
        on_surface = np.array(compiled.scalar.costates(y, par))
        np.testing.assert_allclose(z[[7, 8, 11, 12]], on_surface, rtol=FLOW_TOL, atol=FLOW_TOL)
        assert abs(z[7] - lam1) > 1e3 * FLOW_TOL  # lambda1 changed: not a constant of the motion
