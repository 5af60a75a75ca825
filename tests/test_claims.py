"""Checks of the paper's statements on synthetic summaries with known verdicts."""

from __future__ import annotations

import numpy as np
import pytest

from brachistochrone.audit import claims
from brachistochrone.core import verdicts
from brachistochrone.core.catalog import CLAIMS
from brachistochrone.core.verdicts import FAILS, HOLDS, NOT_EVALUATED, VERDICTS


def summary(E0, tf=1.0, p=(1.0, 1.0, 1.0), F_N_min=10.0, F_N_mean=20.0, case=None, **kw):
    base = {
        "case": case or f"{E0:g}",
        "E0": E0,
        "tf": tf,
        "p_final": list(p),
        "F_N_min": F_N_min,
        "F_N_mean": F_N_mean,
        "F_N_max": 100.0,
        "t_F_N_min": 0.5,
        "F_T_at_F_N_min": 50.0,
        "mu_at_F_N_min": 50.0 / F_N_min if F_N_min > 0 else None,
        "mu_max": 50.0 / F_N_min if F_N_min > 0 else None,
        "kelley": {"positive_definite": True, "eig_min": 1.0, "t_eig_min": 0.1},
    }
    base.update(kw)
    return base


def test_monotone_claim_reports_where_it_holds():
    s = [summary(E, F_N_min=v) for E, v in ((10, 1.0), (30, 3.0), (60, 2.0), (90, 1.0))]
    c = claims.monotone(s, lambda r: r["F_N_min"], True, "falls", "p", "min F_N")
    assert c.verdict == FAILS
    assert c.where == "only for E0 from 30 to 90 J"
    c = claims.monotone(s[2:], lambda r: r["F_N_min"], True, "falls", "p", "min F_N")
    assert c.verdict == HOLDS


def test_monotone_claim_sorts_by_energy_and_needs_two_cases():
    s = [summary(90, tf=0.5), summary(10, tf=0.9)]
    assert claims.monotone(s, lambda r: r["tf"], True, "c", "p", "t_f").verdict == HOLDS
    assert claims.monotone(s[:1], lambda r: r["tf"], True, "c", "p", "t").verdict == NOT_EVALUATED


def test_rises_then_falls():
    def case(E, v):
        return summary(E, p=(0, v, 0))

    def key(r):
        return r["p_final"][1]

    up_down = [case(10, 1.0), case(30, 2.0), case(60, 1.5)]
    assert claims.rises_then_falls(up_down, key, "c", "p", "p2").verdict == HOLDS
    only_up = [case(10, 1.0), case(30, 2.0), case(60, 2.5)]
    assert claims.rises_then_falls(only_up, key, "c", "p", "p2").verdict == FAILS


def test_reaction_zero_at_critical_and_unbounded_friction():
    s = [summary(100, F_N_min=40.0), summary(203.3, F_N_min=1e-7, case="critical")]
    zero = claims.reaction_zero_at_critical(s)
    assert zero.verdict == HOLDS
    s[1]["F_N_min"] = 1.0  # 1 N of 100 N is not zero
    assert claims.reaction_zero_at_critical(s).verdict == FAILS
    assert claims.reaction_zero_at_critical(s[:1]).verdict == NOT_EVALUATED
    s[1].update(F_N_min=-1e-7, mu_at_F_N_min=None, mu_max=None)
    unbounded, across = claims.friction_unbounded(s)
    assert unbounded.verdict == HOLDS
    assert across.verdict == HOLDS  # inf at the lower F_N, 1.25 at the higher one
    s[1]["F_T_at_F_N_min"] = 0.0  # 0/0: no divergence is shown
    assert claims.friction_unbounded(s)[0].verdict == FAILS


def test_pointwise_comparison_of_normal_reactions():
    t = np.linspace(0.0, 1.0, 11)
    s = [summary(10), summary(20), summary(30)]
    curves = [{"t": t, "F_N": 3.0 - t}, {"t": t, "F_N": 2.0 - t}, {"t": t, "F_N": 2.5 - 2 * t}]
    rows = claims.reaction_decreases(s, curves)
    pointwise = rows[-1]
    assert pointwise.verdict == FAILS
    assert "10->20 J: 1.000" in pointwise.evidence
    assert pointwise.where.endswith("10->20 J")


def test_check_all_rows_have_a_verdict():
    s = [summary(E, tf=1 / E, p=(E, E, E)) for E in (10, 20, 30)]
    curves = [{"t": np.linspace(0, 1 / E, 5), "F_N": np.full(5, 10.0)} for E in (10, 20, 30)]
    rows = claims.check_all(s, curves)
    assert len(rows) == 11
    assert all(r.verdict in VERDICTS for r in rows)
    assert all(len(r.row()) == len(CLAIMS.columns) for r in rows)


def test_verdict_words_are_one_closed_set():
    """core.verdicts: a bool becomes holds/fails; a reader accepts those three words only."""
    assert VERDICTS == ("holds", "fails", "not evaluated")
    assert verdicts.verdict(True) == HOLDS and verdicts.verdict(np.bool_(False)) == FAILS
    assert verdicts.passed(HOLDS) and not verdicts.passed(FAILS)
    assert not verdicts.passed(NOT_EVALUATED)
    for old in ("PASSED", "yes", "True", "agrees", ""):
        with pytest.raises(ValueError, match=f"claims.csv: {old!r} is not a verdict"):
            verdicts.check(old, "claims.csv")
    assert verdicts.count([HOLDS, FAILS, HOLDS]) == {HOLDS: 2, FAILS: 1, NOT_EVALUATED: 0}
