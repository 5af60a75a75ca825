r"""Evidence of the minimum: the direct method of :mod:`.direct_method` from many random starts.

The single direct solve starts from one straight-line guess; a lower local minimum of the NLP
elsewhere would go unseen. Here each case is solved again from ``starts`` random smooth paths
from ``q = 0`` to ``q_f`` (:func:`random_guesses`, drawn from one seed),

.. math::

    q_i(\tau) = q_{f,i} \tau + \sum_{k=1}^{K} c_{ik} \sin(k \pi \tau), \qquad
    c_{ik} \sim U(-1, 1)\, A\, s_i / k, \qquad
    t_{f0} = t_{f,\mathrm{line}}\, e^{U(\ln 1/4,\,\ln 4)},

(``K`` = :data:`MULTISTART_MODES`, ``A`` = :data:`MULTISTART_AMPLITUDE`, ``s_i`` the size of
the displacement in the coordinate's unit: the planar distance for ``q1, q2``, ``|q3_f|`` for
``q3``), with the velocities ``p = q' / t_{f0}`` of the same path and zero controls. Each start
is solved on the mesh the direct method's refinement ended on (``N`` intervals) and then again,
warm-started, on that mesh with every interval bisected (``2N``): ``|t_f(N) - t_f(2N)|`` is the
start's own mesh error. One NLP (one ``casadi.nlpsol``) per mesh serves every start of a job
(:class:`~.collocation.TranscribedNLP`), its IPOPT iterations capped per start.

The verdict of a case (:func:`verdict`) is decided from the solved starts alone (a failed start
changes none): no start lower than the extremal's ``t_f`` beyond its mesh error; or a lower
optimum, named with its numbers; or no minimum, where the lower ``t_f`` approaches the limit of
impulsive initial controls (:func:`brachistochrone.solving.impulsive.impulsive_infimum`).

A described system's multistart (:func:`multistart_system`) is the same three steps on its
problem; kept here with them, the module is ~330 lines.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .collocation import (
    DIRECT_DEGREE,
    MinTimeProblem,
    TranscribedNLP,
    _node_times,
    bisected,
    radau,
    states_at,
    warm_start,
)
from .direct_method import DIRECT_AGREE_TOL, system_problem

#: Sine modes per coordinate of a random start, and the amplitude of the first as a fraction of
#: the displacement (mode k has 1/k of it): paths that bend well away from the straight line and
#: back (up to ~0.9 of the displacement), but stay smooth enough for the first mesh to resolve.
MULTISTART_MODES = 3
MULTISTART_AMPLITUDE = 0.5
#: Range of the guessed t_f, as factors of the straight-line guess's (log-uniform in it).
MULTISTART_TF_FACTORS = (0.25, 4.0)
#: A start is lower than the extremal when its t_f is below the extremal's by more than its mesh
#: error plus this [s]: the direct method's own agreement tolerance (its mesh convergence, 1e-7
#: s, with a margin for the NLP's tolerance), so that an equal t_f never reads as lower.
MULTISTART_LOWER_TOL = DIRECT_AGREE_TOL
#: A lower t_f approaches the impulsive limit L when it closes all but this fraction of the gap
#: from the extremal's t_f down to L: with unbounded controls the infimum is reached only by an
#: impulse at t = 0+, which a mesh can only approximate by its finite first interval (the single
#: direct solves end 0.1-0.3 % of the gap above L); a distinct lower minimum would sit a finite
#: part of the gap above L, not within its last 5 %.
IMPULSIVE_APPROACH_FRACTION = 0.05

#: IPOPT's convergence tolerance (scaled NLP error) of a start, on either mesh: its share of
#: t_f is far below MULTISTART_LOWER_TOL (at 201 J the consistent model's starts end within
#: 1e-15 s of t_f solved to the direct method's DIRECT_NLP_TOL = 1e-10), and the warm-started
#: bisected mesh meets it in ~5 iterations where 1e-10 takes ~100 (a third of the target's time).
MULTISTART_NLP_TOL = 1e-8
#: IPOPT's options of a start: the tolerance above, and its "acceptable" point tightened. The
#: defaults accept a constraint violation of 1e-2 and any dual infeasibility, which no t_f here
#: could be trusted with; at these a point is feasible to 1e-10 (states of order 1, far below
#: MULTISTART_LOWER_TOL's effect on t_f) and near stationary. The singular arcs can make the
#: scaled KKT error stall above the tolerance (at 1e-10, on every warm-started bisected mesh of
#: the consistent model at 150 J); such a point counts as solved, and the start's mesh error
#: holds what it leaves of t_f.
MULTISTART_IPOPT = {
    "tol": MULTISTART_NLP_TOL,
    "acceptable_tol": 1e-6,
    "acceptable_constr_viol_tol": 1e-10,
    "acceptable_dual_inf_tol": 1e-6,
    "acceptable_compl_inf_tol": 1e-10,
    # A guard, not a limit a solve meets: 500 iterations take 4-25 s here (2 shared cores);
    # once MUMPS's factorisation ran for over 7 min inside one IPOPT solve (consistent model,
    # 10 J, tolerance 1e-10). A start stopped by it fails (IPOPT's status says so): the one
    # outcome that could depend on the machine.
    "max_cpu_time": 120.0,
}
#: IPOPT iterations at most on the bisected mesh, warm-started from the start's solution on N:
#: it converges in ~5; one that needs more than this has left the start's basin, and a mesh
#: error measured against another minimum would not be the start's (the start fails).
MULTISTART_FINE_MAX_ITER = 100
#: IPOPT's statuses of a solved start (the other statuses fail it).
IPOPT_SOLVED = ("Solve_Succeeded", "Solved_To_Acceptable_Level")
#: Status of a start in the multistart table.
SOLVED, FAILED = "solved", "failed"
#: Outcomes of a case's verdict.
NO_LOWER, LOWER_OPTIMUM = "no lower t_f", "lower optimum"
NO_MINIMUM, NONE_SOLVED = "no minimum", "no start solved"


@dataclass(frozen=True)
class Guess:
    """One random start: sine coefficients per coordinate (``(3, MULTISTART_MODES)`` [m, m,
    rad]) on the straight line to ``q_final``, and the guessed ``t_f`` [s]."""

    start: int
    q_final: tuple
    coefficients: np.ndarray
    tf: float

    def positions(self, tau) -> np.ndarray:
        """``q(tau)``, shape ``(3, len(tau))``: ``q(0) = 0`` and ``q(1) = q_final`` exactly."""
        tau = np.asarray(tau, dtype=float)
        k = np.arange(1, self.coefficients.shape[1] + 1)
        modes = np.sin(np.pi * k[:, None] * tau[None, :])
        q = np.asarray(self.q_final)[:, None] * tau[None, :] + self.coefficients @ modes
        q[:, tau == 0.0] = 0.0  # sin(k pi) is 1e-16, not 0: the ends exactly
        q[:, tau == 1.0] = np.asarray(self.q_final)[:, None]
        return q

    def states(self, tau) -> np.ndarray:
        """The disk's states ``(q1, q2, q3, t, p1, p2, p3)`` along the path, ``(7, len(tau))``."""
        tau = np.asarray(tau, dtype=float)
        k = np.arange(1, self.coefficients.shape[1] + 1)
        slopes = np.pi * k[:, None] * np.cos(np.pi * k[:, None] * tau[None, :])
        dq = np.asarray(self.q_final)[:, None] + self.coefficients @ slopes
        return np.vstack([self.positions(tau), self.tf * tau[None, :], dq / self.tf])


def random_guesses(q_final, tf_line: float, seed: int, starts: int) -> list[Guess]:
    """``starts`` random smooth paths from ``q = 0`` to ``q_final`` (the module's formula),
    the same for the same ``seed``; ``tf_line`` is the straight-line guess's t_f [s]."""
    q_final = tuple(float(v) for v in q_final)
    rng = np.random.default_rng(seed)
    size = np.array([math.hypot(*q_final[:2])] * 2 + [abs(q_final[2])])
    k = np.arange(1, MULTISTART_MODES + 1)
    low, high = (math.log(f) for f in MULTISTART_TF_FACTORS)
    guesses = []
    for start in range(starts):
        unit = rng.uniform(-1.0, 1.0, size=(3, MULTISTART_MODES))
        coefficients = unit * MULTISTART_AMPLITUDE * size[:, None] / k[None, :]
        tf = tf_line * math.exp(rng.uniform(low, high))
        guesses.append(Guess(start, q_final, coefficients, tf))
    return guesses


def straight_line_tf(problem: MinTimeProblem) -> float:
    """t_f of the problem's straight-line guess [s]."""
    return float(problem.guess(np.array([0.0, 1.0]))[1])


def solve_starts(
    problem: MinTimeProblem,
    mesh,
    guesses,
    extremal: Callable,
    max_iter: int,
    progress: Callable | None = None,
) -> list[dict]:
    """Solve each guess on ``mesh`` and on ``mesh`` bisected; one row per start.

    ``extremal(tau)`` gives the extremal's positions ``(3, len(tau))`` at normalised times, and
    its ``.tau`` the times at which the distance is measured. Row keys: ``start``, ``tf0``,
    ``mesh`` (intervals N), ``status`` (:data:`SOLVED` where IPOPT solved both meshes, else
    :data:`FAILED`), ``tf`` (on N; of a failed start too where IPOPT solved N, for the record:
    no verdict reads it), ``tf_fine`` (on 2N), ``mesh_error``,
    ``distance_to_extremal``, ``iterations`` (on N), ``iterations_fine`` (on 2N), ``ipopt``
    (IPOPT's statuses) and ``seconds`` (wall time of the start, for the log; not an artifact's).
    """
    tau_nodes, _ = radau(DIRECT_DEGREE)
    mesh = np.asarray(mesh, dtype=float)
    fine_mesh = bisected(mesh)
    coarse = TranscribedNLP(problem, mesh, max_iter=max_iter, options=MULTISTART_IPOPT)
    fine_iter = min(max_iter, MULTISTART_FINE_MAX_ITER)
    fine = TranscribedNLP(problem, fine_mesh, max_iter=fine_iter, options=MULTISTART_IPOPT)
    nodes = _node_times(mesh, tau_nodes)
    n = mesh.size - 1
    zeros_free = np.zeros((problem.n_free, n))
    zeros_alg = np.zeros((problem.n_u - problem.n_free, n * DIRECT_DEGREE))
    rows = []
    for guess in guesses:
        begin = time.perf_counter()
        sol = coarse.solve(guess.states(nodes), zeros_free, zeros_alg, guess.tf)
        statuses, refined = [sol.status], None
        if sol.status in IPOPT_SOLVED:
            refined = fine.solve(*warm_start(sol, fine_mesh))
            statuses.append(refined.status)
        solved = refined is not None and refined.status in IPOPT_SOLVED
        distance = math.nan
        if refined is not None:
            tau = extremal.tau
            distance = float(np.max(np.abs(states_at(sol, tau)[:3] - extremal(tau))))
        row = {
            "start": guess.start,
            "tf0": guess.tf,
            "mesh": n,
            "status": SOLVED if solved else FAILED,
            "tf": sol.tf if refined is not None else math.nan,
            "tf_fine": refined.tf if solved else math.nan,
            "mesh_error": abs(sol.tf - refined.tf) if solved else math.nan,
            "distance_to_extremal": distance,
            "iterations": sol.iterations,
            "iterations_fine": refined.iterations if refined is not None else 0,
            "ipopt": " / ".join(statuses),
            "seconds": time.perf_counter() - begin,
        }
        rows.append(row)
        if progress is not None:
            progress(row)
    return rows


def is_lower(row: dict, tf_extremal: float) -> bool:
    """A solved start whose t_f is below the extremal's beyond its mesh error."""
    return row["status"] == SOLVED and (
        tf_extremal - row["tf"] > row["mesh_error"] + MULTISTART_LOWER_TOL
    )


def verdict(rows, tf_extremal: float, limit: float = math.nan) -> dict:
    """The verdict of one case from its starts' ``rows`` (keys of :func:`solve_starts`).

    ``limit`` is the limit of impulsive initial controls [s] (NaN where not computed: it is
    needed only where a start is lower). Returns ``outcome`` (:data:`NO_LOWER`,
    :data:`LOWER_OPTIMUM`, :data:`NO_MINIMUM`; :data:`NONE_SOLVED` where every start failed),
    the sentence ``verdict``, and the numbers it states: ``solved``, ``failed``, the best start
    (lowest t_f of the lower ones, else of the solved ones) and ``bound``, by how much the
    lowest t_f lies below the extremal's (0 where none is below).
    """
    solved = [r for r in rows if r["status"] == SOLVED]
    out = {
        "tf_extremal": tf_extremal,
        "starts": len(rows),
        "failed": len(rows) - len(solved),
        "best_start": -1,
        "best_tf": math.nan,
        "best_mesh_error": math.nan,
        "best_distance": math.nan,
        "bound": math.nan,
        "tf_impulsive_limit": limit,
    }
    if not solved:
        return {**out, "outcome": NONE_SOLVED, "verdict": f"no start solved ({len(rows)} failed)"}
    lower = [r for r in solved if is_lower(r, tf_extremal)]
    best = min(lower or solved, key=lambda r: (r["tf"], r["start"]))
    out.update(
        best_start=best["start"],
        best_tf=best["tf"],
        best_mesh_error=best["mesh_error"],
        best_distance=best["distance_to_extremal"],
        bound=max(0.0, tf_extremal - best["tf"]),
    )
    if not lower:
        worst = max(r["mesh_error"] for r in solved) + MULTISTART_LOWER_TOL
        text = (
            "no start found a lower t_f than the extremal beyond the mesh error "
            f"(bound {out['bound']:.3g} s: the lowest of {len(solved)} solved starts, "
            f"t_f = {best['tf']:.9f} s against {tf_extremal:.9f} s; mesh error + tolerance "
            f"at most {worst:.3g} s)"
        )
        return {**out, "outcome": NO_LOWER, "verdict": text}
    gap = tf_extremal - limit
    if (
        math.isfinite(limit)
        and gap > MULTISTART_LOWER_TOL
        and (best["tf"] - limit <= IMPULSIVE_APPROACH_FRACTION * gap)
    ):
        text = (
            f"no minimum: a lower t_f approaches the impulsive limit {limit:.9f} s "
            f"(start {best['start']}: t_f = {best['tf']:.9f} s, {best['tf'] - limit:.3g} s "
            f"above it, {(best['tf'] - limit) / gap:.2%} of the gap from the extremal's "
            f"{tf_extremal:.9f} s; {len(lower)} of {len(solved)} solved starts lower)"
        )
        return {**out, "outcome": NO_MINIMUM, "verdict": text}
    text = (
        f"lower optimum: start {best['start']}, t_f = {best['tf']:.9f} s (mesh error "
        f"{best['mesh_error']:.3g} s) against the extremal's {tf_extremal:.9f} s, at "
        f"{best['distance_to_extremal']:.3g} (m, rad) from it; {len(lower)} of {len(solved)} "
        "solved starts lower"
    )
    return {**out, "outcome": LOWER_OPTIMUM, "verdict": text}


class Extremal:
    """The indirect extremal's positions as a function of normalised time, from its stored
    trajectory (``t`` uniform on [0, t_f], columns ``q1, q2, q3``): linear interpolation
    between its samples, which are measured at ``tau`` (the samples themselves)."""

    def __init__(self, t, q):
        t = np.asarray(t, dtype=float)
        self.tau = t / t[-1]
        self.q = np.asarray(q, dtype=float)

    def __call__(self, tau) -> np.ndarray:
        return np.vstack([np.interp(tau, self.tau, row) for row in self.q])


def multistart_system(
    system,
    E0: float,
    mesh,
    extremal: Extremal,
    tf_extremal: float,
    seed: int,
    starts: int,
    max_iter: int,
    limit: float = math.nan,
    progress: Callable | None = None,
) -> tuple[list[dict], dict]:
    """The multistart of a described system (``core.system.System``) at ``E0``: ``starts``
    random starts from ``seed`` (:func:`random_guesses` to the system's ``q_final``) on
    ``mesh`` and on it bisected (:func:`solve_starts`), and the case's :func:`verdict` against
    the indirect extremal (its positions ``extremal``, its ``tf_extremal``). What a rule calls
    with a system; ``limit`` is the limit of impulsive controls where a start is lower and one
    is known (NaN: the derived equations' controls do no work on the energy, so none).

    Returns the rows of the starts and the verdict."""
    problem = system_problem(E0, system)
    guesses = random_guesses(system.q_final, straight_line_tf(problem), seed, starts)
    rows = solve_starts(problem, mesh, guesses, extremal, max_iter, progress)
    return rows, verdict(rows, tf_extremal, limit)
