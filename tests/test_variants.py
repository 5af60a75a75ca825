"""The consistent model variant: same derivation, same identities, its own terminal lambda3."""

from __future__ import annotations

import re

import pytest
import sympy as sp

from brachistochrone import Params, solve
from brachistochrone.core.catalog import SOLUTION, VARIANTS
from brachistochrone.core.solver_setting import DEFAULT_SOLVER
from brachistochrone.pipeline.crosschecks import variants as variants_task
from brachistochrone.symbolic.compile import compile_model
from brachistochrone.symbolic.derivation import derive


@pytest.fixture(scope="module")
def consistent():
    return compile_model("consistent")


def test_consistent_terminal_lambda3():
    """H(t_f) = 0 with v = 0, lambda4 = 0 gives lambda3 = R^2 p3 / (p1^2 + p2^2 + R^2 p3^2)."""
    d = derive("consistent")
    p1, p2, p3 = d.model.x[4:]
    R = d.model.par[4]
    assert sp.simplify(d.lambda3_final - R**2 * p3 / (p1**2 + p2**2 + R**2 * p3**2)) == 0


def test_consistent_control_moment_acts_through_rotational_inertia():
    """p3' has the control term -(u . p) / (p3 (M + 2m) R^2) of eqs. (4) and (15)."""
    m = derive("consistent").model
    u1 = m.u[0]
    M, m0, k, _, R, _ = m.par
    W = M + 2 * (m0 - k * m.x[3])
    assert sp.simplify(sp.diff(m.f[6], u1) + m.x[4] / (m.x[6] * W * R**2)) == 0


def test_consistent_shooting_and_terminal_condition(consistent):
    params = Params(model="consistent")
    res = solve(90.0, params, compiled=consistent)
    assert res.success, res.message
    p1, p2, p3 = res.p_final
    R = params.R
    assert res.sol(res.tf)[7] == pytest.approx(R**2 * p3 / (p1**2 + p2**2 + R**2 * p3**2))
    # Different physics: the consistent disk is faster (the controls cannot waste energy).
    assert res.tf < solve(90.0).tf


def _record(tmp_path, name, model, case, E0, tf, p):
    path = tmp_path / name
    record = {"case": case, "E0": E0, "tf": tf, "p_final": p, "params": {"model": model}}
    record.update(success=True, status=0, message="converged", residuals=[0.0] * 4)
    record.update(residual_norm=0.0, nit=1, nfev=1, F_N_min=1.0, t_F_N_min=0.0)
    record.update(above_critical=False, warnings=[], **DEFAULT_SOLVER.as_record("native"))
    SOLUTION.write(path, record)
    return path


def test_variants_table(tmp_path):
    a = _record(tmp_path, "a.json", "as_printed", "10", 10.0, 0.8, [1.0, 2.0, 4.0])
    b = _record(tmp_path, "b.json", "consistent", "10", 10.0, 0.6, [1.5, 1.0, 5.0])
    out = tmp_path / "v.csv"
    variants_task(solutions=[a], variant_solutions=[b], variants=out)
    header, row = out.read_text().splitlines()
    values = dict(zip(header.split(","), row.split(","), strict=True))
    assert tuple(header.split(",")) == VARIANTS.columns
    assert float(values["tf_rel_diff"]) == pytest.approx(-0.25)
    assert float(values["p1f_rel_diff"]) == pytest.approx(0.5)
    assert float(values["p3f_consistent"]) == 5.0


def test_variants_table_rejects_mismatched_cases(tmp_path):
    a = _record(tmp_path, "a.json", "as_printed", "10", 10.0, 0.8, [1.0, 2.0, 4.0])
    b = _record(tmp_path, "b.json", "consistent", "30", 30.0, 0.6, [1.5, 1.0, 5.0])
    with pytest.raises(ValueError, match="cases 10 and 30 differ"):
        variants_task(solutions=[a], variant_solutions=[b], variants=tmp_path / "v.csv")
    with pytest.raises(ValueError, match="one case of each model"):
        variants_task(solutions=[a], variant_solutions=[a], variants=tmp_path / "v.csv")


@pytest.mark.workflow
def test_consistent_run_writes_its_own_folders(tmp_path):
    """`--config model=consistent` is the run "consistent": results/runs/consistent/ and
    paper_figures/runs/consistent/, beside the paper's run."""
    from sandbox import copy_repo, snakemake

    repo = copy_repo(tmp_path)
    proc = snakemake(repo, "-n", "--config", "model=consistent")
    assert proc.returncode == 0, proc.stderr[-2000:]
    out = proc.stdout
    assert "results/runs/consistent/cases/E0=10/solution.json" in out
    assert "results/runs/consistent/variants/as_printed/cases/E0=10/solution.json" in out
    assert "paper_figures/runs/consistent/sweep_energy.pdf" in out
    assert re.search(r"(^|[\s,])(results/cases|paper_figures/fig)", out) is None
