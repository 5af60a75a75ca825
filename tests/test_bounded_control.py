"""The printed model's minimum time under bounded controls (audit.bounded_control) and its
table in ERRATUM entry 4."""

from __future__ import annotations

import math

import numpy as np
import pytest
from test_erratum_derivation import FACTS
from test_report import inputs  # noqa: F401  (the report's synthetic inputs, a fixture)

from brachistochrone import solve
from brachistochrone.audit import bounded_control as bc
from brachistochrone.audit.collocation import graded_mesh
from brachistochrone.core import catalog
from brachistochrone.core.layouts import ArtifactError
from brachistochrone.reporting import departures
from brachistochrone.reporting.rendering import render
from brachistochrone.solving.impulsive import impulsive_infimum
from brachistochrone.symbolic.export import invariant_weight_value

#: The cheap case of the real solve: near the critical energy the bound arc is short and the
#: bisected meshes converge in two levels (~10 s per bound).
CHEAP_E0 = 201.0
BOUNDS = (1000.0, 5000.0)


@pytest.mark.slow
def test_bounded_tf_lies_between_the_limit_and_table1_and_falls_with_the_bound(compiled, params):
    """Table 1's extremal needs at most 771 N, so from 1000 N on it is feasible: the bounded
    minimum is at most its t_f, at least the infimum of unbounded controls, and a larger bound
    (a larger feasible set) gives a shorter t_f."""
    extremal = solve(CHEAP_E0, params, compiled=compiled)
    weight = invariant_weight_value(params.model, params.physical)
    limit = impulsive_infimum(CHEAP_E0, params, compiled, extremal.z, weight)
    runs = [bc.solve_bounded(CHEAP_E0, bound, params) for bound in BOUNDS]
    for run in runs:
        assert run.status == bc.CONVERGED and run.mesh_error <= bc.BOUNDED_TF_TOL
        assert limit + run.mesh_error < run.tf < extremal.tf - run.mesh_error
    assert runs[1].tf < runs[0].tf - runs[0].mesh_error - runs[1].mesh_error
    # the t_f fall with every bisection: the mesh error is the last fall
    for run in runs:
        changes = [level["tf_change"] for level in run.levels[1:]]
        assert all(c < 0 for c in changes) and abs(changes[-1]) == run.mesh_error


def test_bounded_problem_bounds_every_control_and_refuses_a_bad_bound(params):
    problem = bc.bounded_problem(90.0, 1000.0, params)
    assert problem.control_bound == 1000.0 and "|u| <= 1000" in problem.name
    for bad in (0.0, -5.0, math.inf, math.nan):
        with pytest.raises(ValueError, match="bound"):
            bc.bounded_problem(90.0, bad, params)


def test_graded_mesh_is_fine_towards_zero():
    mesh = graded_mesh(40, 2.0)
    assert mesh[0] == 0.0 and mesh[-1] == 1.0 and np.all(np.diff(mesh) > 0)
    assert np.diff(mesh)[0] == pytest.approx(1 / 40**2) and np.all(np.diff(mesh, 2) > 0)
    with pytest.raises(ValueError, match="power"):
        graded_mesh(40, 0.5)


# -- ERRATUM entry 4 --------------------------------------------------------------------------

#: Synthetic rows of bounded_control.csv (not real results): case, E0, bound, t_f, mesh error.
ROWS = (
    ("10", 10.0, 1000.0, 0.7614728, 1.1e-06),
    ("10", 10.0, 5000.0, 0.7552860, 4.0e-06),
    ("critical", 203.3218828, 1000.0, 0.2707497, 1.8e-08),
)
TABLE1_TF = {"10": 0.8720995, "critical": 0.3495936}
LIMIT = {"10": 0.7530970, "critical": 0.2667781}


def _erratum_inputs(inputs, tmp_path, bounded_rows=ROWS):  # noqa: F811
    files = {k: v for k, v in inputs[0].items() if k in departures.INPUTS}
    table = {"E0": [10.0, 250.25], "tf": [0.67, 0.317], "p1f": [0.17, 1.9]}
    table.update(p2f=[0.77, 1.35], p3f=[0.31, 4.0])
    catalog.TABLE1.write(tmp_path / "table1.csv", table)
    files["corrected_table1"] = str(tmp_path / "table1.csv")
    # the erratum's facts of the derivation (entries 9-11): a synthetic record, as
    # tests/test_erratum_derivation.py writes it
    facts = tmp_path / "derivation_facts.json"
    catalog.DERIVATION_FACTS.write(facts, FACTS)
    files["derivation_facts"] = str(facts)
    if bounded_rows is not None:
        rows = [
            dict(
                model="as_printed",
                case=case,
                E0=E0,
                bound_N=bound,
                tf=tf,
                mesh=320,
                mesh_error=error,
                status="converged",
                tf_table1=TABLE1_TF[case],
                tf_impulsive_limit=LIMIT[case],
            )
            for case, E0, bound, tf, error in bounded_rows
        ]
        catalog.DIRECT_BOUNDED.write_rows(tmp_path / "bounded.csv", rows)
        files["bounded"] = str(tmp_path / "bounded.csv")
    return files


def _entry4(text: str) -> str:
    return text.split("## 4.")[1].split("## 5.")[0]


def test_entry4_renders_the_bounded_table(inputs, tmp_path):  # noqa: F811
    text = render(departures.collect(_erratum_inputs(inputs, tmp_path)), departures.TEMPLATE)
    entry = _entry4(text)
    assert "| 10 | 1000 | 0.7614728 | 1.1e-06 | 320 | 0.8720995 | 0.7530970 | 93.0 % |" in entry
    assert "| 10 | 5000 | 0.7552860 | 4.0e-06 | 320 | 0.8720995 | 0.7530970 | 98.2 % |" in entry
    assert "| 203.322 | 1000 | 0.2707497 | 1.8e-08 |" in entry
    assert "lies between the impulsive limit and Table 1's t_f and falls towards" in entry
    assert "the limit as U grows (row 7 at" in entry
    # the critical case is the run's computed energy, named with the printed one it rounds to
    assert "critical energy, 203.3219 J, the printed 203.322 J to its digits" in entry
    assert "at most 4.0e-06 s" in entry and f"`{tmp_path / 'bounded.csv'}`" in entry


def test_entry4_says_where_the_bounded_tf_does_not_fall(inputs, tmp_path):  # noqa: F811
    rising = (ROWS[0], ("10", 10.0, 5000.0, 0.7700000, 4.0e-06))
    files = _erratum_inputs(inputs, tmp_path, rising)
    entry = _entry4(render(departures.collect(files), departures.TEMPLATE))
    assert "does not fall with U everywhere" in entry and "critical energy" not in entry


def test_entry4_keeps_todays_text_without_the_bounded_solves(inputs, tmp_path):  # noqa: F811
    """Without bounded_control.csv entry 4 is what it was: the bounded solves only add their
    bullet and their artifact."""
    without = _entry4(
        render(departures.collect(_erratum_inputs(inputs, tmp_path, None)), departures.TEMPLATE)
    )
    with_ = _entry4(render(departures.collect(_erratum_inputs(inputs, tmp_path)), "ERRATUM.md.j2"))
    assert "bounded" not in without and "U grows" not in without
    kept = [line for line in with_.splitlines() if not line.startswith("- **With bounded")]
    kept = [line for line in kept if not line.lstrip().startswith(("|", "(gap closed"))]
    assert "\n".join(kept).replace(f", `{tmp_path / 'bounded.csv'}`", "").split() == without.split()


def test_an_empty_bounded_table_is_refused(inputs, tmp_path):  # noqa: F811
    files = _erratum_inputs(inputs, tmp_path, ())
    with pytest.raises(ArtifactError, match="no data rows"):
        departures.collect(files)
