"""The multistart of the direct method: its starts, one start against the single direct solve,
the verdict logic on synthetic rows, and the workflow's target ``direct`` on a small config."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("casadi")

import sandbox  # noqa: E402

from brachistochrone import Params, solve  # noqa: E402
from brachistochrone.audit import multistart as ms  # noqa: E402
from brachistochrone.audit.direct_method import disk_problem  # noqa: E402
from brachistochrone.core import catalog  # noqa: E402

#: The guess's ends are set exactly (not by sin(k pi) ~ 1e-16): equality to rounding.
ENDS_TOL = 1e-15

Q_FINAL = Params().q_final


def test_guesses_are_the_seeds_and_meet_the_boundary_conditions():
    first = ms.random_guesses(Q_FINAL, 0.5, seed=27, starts=12)
    again = ms.random_guesses(Q_FINAL, 0.5, seed=27, starts=12)
    other = ms.random_guesses(Q_FINAL, 0.5, seed=28, starts=12)
    assert len(first) == 12 and [g.start for g in first] == list(range(12))
    for a, b in zip(first, again, strict=True):
        assert np.array_equal(a.coefficients, b.coefficients) and a.tf == b.tf
    assert not np.array_equal(first[0].coefficients, other[0].coefficients)
    # fewer starts from the same seed are the first ones: chunks do not change the starts
    assert ms.random_guesses(Q_FINAL, 0.5, 27, 4)[3].tf == first[3].tf
    low, high = ms.MULTISTART_TF_FACTORS
    tau = np.linspace(0.0, 1.0, 101)
    for g in first:
        assert low * 0.5 <= g.tf <= high * 0.5
        x = g.states(tau)
        assert np.abs(x[:3, 0]).max() <= ENDS_TOL
        assert np.abs(x[:3, -1] - np.array(Q_FINAL)).max() <= ENDS_TOL
        assert x[3] == pytest.approx(g.tf * tau)  # the time state
        # the velocities are the path's: a finite difference of q over t = t_f tau
        slope = np.gradient(x[:3], g.tf * tau, axis=1)
        assert np.abs(slope[:, 1:-1] - x[4:, 1:-1]).max() <= 1e-2 * np.abs(x[4:]).max()
    # the starts differ from the straight line (the sine modes are there)
    assert max(np.abs(g.positions(tau) - np.outer(Q_FINAL, tau)).max() for g in first) > 0.1


def _row(start, tf, mesh_error=1e-7, status=ms.SOLVED, distance=0.0):
    return {
        "start": start,
        "status": status,
        "tf": tf if status == ms.SOLVED else math.nan,
        "mesh_error": mesh_error if status == ms.SOLVED else math.nan,
        "distance_to_extremal": distance if status == ms.SOLVED else math.nan,
    }


TF_EXT = 0.5


def test_verdict_no_lower_within_mesh_error():
    rows = [_row(0, TF_EXT + 1e-3), _row(1, TF_EXT - 5e-7, mesh_error=1e-6), _row(2, TF_EXT)]
    v = ms.verdict(rows, TF_EXT)
    assert v["outcome"] == ms.NO_LOWER and v["failed"] == 0
    assert v["verdict"].startswith(
        "no start found a lower t_f than the extremal beyond the mesh error (bound 5e-07 s"
    )
    assert v["best_start"] == 1 and v["bound"] == pytest.approx(5e-7)


def test_verdict_names_a_lower_optimum():
    rows = [_row(0, TF_EXT), _row(1, TF_EXT - 0.02, distance=0.3), _row(2, TF_EXT - 0.01)]
    v = ms.verdict(rows, TF_EXT, limit=0.4)
    assert v["outcome"] == ms.LOWER_OPTIMUM
    assert (v["best_start"], v["best_tf"], v["best_distance"]) == (1, TF_EXT - 0.02, 0.3)
    assert "start 1, t_f = 0.480000000 s" in v["verdict"] and "0.3 (m, rad)" in v["verdict"]
    # without an impulsive gain (the limit is the extremal, as for the consistent model)
    assert ms.verdict(rows, TF_EXT, limit=TF_EXT)["outcome"] == ms.LOWER_OPTIMUM


def test_verdict_no_minimum_near_the_impulsive_limit():
    limit = 0.4
    rows = [_row(0, limit + 1e-4, mesh_error=5e-5), _row(1, TF_EXT)]
    v = ms.verdict(rows, TF_EXT, limit=limit)
    assert v["outcome"] == ms.NO_MINIMUM
    assert v["verdict"].startswith(
        "no minimum: a lower t_f approaches the impulsive limit 0.400000000 s"
    )


def test_a_failed_start_changes_no_verdict():
    base = [_row(0, TF_EXT), _row(1, TF_EXT + 1e-2)]
    failed = _row(2, math.nan, status=ms.FAILED)
    for rows, limit in ((base, math.nan), ([*base[:1], _row(1, 0.4001)], 0.4)):
        before, after = ms.verdict(rows, TF_EXT, limit), ms.verdict([*rows, failed], TF_EXT, limit)
        assert after["outcome"] == before["outcome"] and after["best_tf"] == before["best_tf"]
        assert after["failed"] == before["failed"] + 1
    none = ms.verdict([failed], TF_EXT)
    assert none["outcome"] == ms.NONE_SOLVED and none["best_start"] == -1


@pytest.mark.slow
def test_a_start_reproduces_the_single_direct_solve():
    """Consistent model at 150 J: a random start on the direct solve's refined mesh ends at
    its t_f within the start's own mesh error, and on the indirect extremal."""
    from brachistochrone.audit.collocation import refine

    params = Params(model="consistent")
    problem = disk_problem(150.0, params)
    run = refine(problem)
    indirect = solve(150.0, params)
    extremal = ms.Extremal(indirect.t, indirect.y[:3])
    (guess,) = ms.random_guesses(params.q_final, ms.straight_line_tf(problem), 27, 1)
    (row,) = ms.solve_starts(problem, run.solution.mesh, [guess], extremal, max_iter=500)
    assert row["status"] == ms.SOLVED, row["ipopt"]
    assert row["mesh"] == run.solution.n_intervals
    assert abs(row["tf"] - run.solution.tf) <= row["mesh_error"] + ms.MULTISTART_LOWER_TOL
    assert row["distance_to_extremal"] <= 1e-3  # the same path: metres and radians
    assert ms.verdict([row], indirect.tf)["outcome"] == ms.NO_LOWER


@pytest.mark.slow
def test_a_start_four_times_too_slow_converges_to_the_extremal():
    """Issue 27: a start whose t_f0 is 4x the extremal's (the straight path, no modes) ends at
    the extremal's t_f within 1e-6 s (DIRECT_AGREE_TOL), on the extremal's path."""
    from brachistochrone.audit.collocation import refine

    params = Params(model="consistent")
    problem = disk_problem(150.0, params)
    run = refine(problem)
    indirect = solve(150.0, params)
    extremal = ms.Extremal(indirect.t, indirect.y[:3])
    flat = np.zeros((3, ms.MULTISTART_MODES))
    guess = ms.Guess(0, params.q_final, flat, 4.0 * indirect.tf)
    (row,) = ms.solve_starts(problem, run.solution.mesh, [guess], extremal, max_iter=500)
    assert row["status"] == ms.SOLVED, row["ipopt"]
    assert abs(row["tf"] - indirect.tf) <= ms.MULTISTART_LOWER_TOL == 1e-6
    assert row["distance_to_extremal"] <= 1e-3


#: Two cases (small.yaml), two starts each, one per job: 8 multistart jobs besides the direct
#: solves.
MULTISTART_CONFIG = (sandbox.TEST_CONFIGS / "multistart.yaml").read_text()


@pytest.mark.workflow
def test_target_direct_builds_the_multistart_tables(snapshot, tmp_path):
    repo = sandbox.clone(snapshot, tmp_path / "repo")
    small = sandbox.write_config(repo, sandbox.SMALL_CONFIG)
    multistart = sandbox.write_config(repo, MULTISTART_CONFIG, "multistart.yaml")
    proc = sandbox.snakemake(repo, "direct", "--configfile", small, multistart)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    table = catalog.DIRECT_MULTISTART.read(repo / "results/direct/multistart.csv")
    verdicts = catalog.DIRECT_MULTISTART_VERDICTS.read(
        repo / "results/direct/multistart_verdicts.csv"
    )
    keys = {(r["model"], r["case"], r["start"]) for r in table}
    assert keys == {(m, c, s) for m in ("as_printed", "consistent") for c in ("90", "150")
                    for s in (0, 1)}  # fmt: skip
    assert {(r["model"], r["case"]) for r in verdicts} == {(m, c) for m, c, _s in keys}
    assert all(r["starts"] == 2 for r in verdicts)
    outcomes = (ms.NO_LOWER, ms.LOWER_OPTIMUM, ms.NO_MINIMUM, ms.NONE_SOLVED)
    assert all(r["outcome"] in outcomes for r in verdicts)
