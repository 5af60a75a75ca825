r"""The printed model's minimum time under bounded generalized forces (issue 27, item 2).

With unbounded controls eq. (18) as printed has no minimum: t_f approaches the limit of
impulsive initial controls (:func:`brachistochrone.solving.impulsive.impulsive_infimum`), an
instantaneous turn of the velocity at ``t = 0+``. Bounded forces,

.. math::

    |u_1|, |u_2| \le U \ \mathrm{[N]}, \qquad |u_3| \le U \ \mathrm{[N\,m]}, \qquad
    u_1 p_1 + u_2 p_2 + u_3 p_3 = 0 \ \text{(zero power, eq. 11)},

keep the velocity continuous, and the minimum exists: its t_f lies between the impulsive limit
and the extremal's (where the extremal's own controls stay within U, as Table 1's do at 1000
N), and falls with U towards the limit.

Transcription: the direct method's disk problem (:func:`.direct_method.disk_problem`) with the
bound on all three controls (:attr:`.collocation.MinTimeProblem.control_bound`), on a first
mesh graded towards ``t = 0`` (:func:`.collocation.graded_mesh`), where the bound is active
(the force turns the velocity in the first ~40 ms at 10 J and 1000 N), solved as the direct
method's first level is (the straight-line guess, directly and along the homotopy). That mesh
is then bisected whole, each level warm-started from the last, until t_f changes by at most
:data:`BOUNDED_TF_TOL` or the mesh has :data:`BOUNDED_MAX_INTERVALS` intervals (or a level
jumps to another local minimum, :data:`BOUNDED_JUMP_FACTOR`); the t_f's mesh error is its last
change, ``|t_f(N) - t_f(N / 2)|``.

Why not the direct method's local refinement: its error estimate is the ODE defect of the state
polynomials, blind to the error of the piecewise-constant controls where the bound arc meets
the singular one: at 10 J and 1000 N it stopped at 44 intervals with a change of 6e-8 s, 2.5e-5
s above the t_f of the same mesh bisected.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable

# The model solved: eq. (18) as printed, the one without a minimum under unbounded controls.
from ..core.params import Params
from .collocation import (
    DirectError,
    MinTimeProblem,
    TranscribedNLP,
    bisected,
    graded_mesh,
    refine,
    warm_start,
)
from .direct_method import disk_problem

#: The first mesh: this many intervals with boundaries (i / N)^power, so the first of them is
#: 1/N of a uniform one's (0.5 ms at 10 J): the bound arc of 1000 N gets ~10 intervals.
BOUNDED_INITIAL_INTERVALS = 40
BOUNDED_MESH_POWER = 2.0
#: Bisection stops when t_f changes by at most this [s] (the direct method's DIRECT_TF_TOL) or
#: when the mesh has this many intervals (the 2nd bisection of the first mesh). The changes fall
#: by 2.5-8 per bisection: at 160 intervals 4e-6 s at 10 J (1000 N), 2e-8 s at the critical
#: energy. Further bisection is not worth it: at 10 J the warm-started NLP of 320 intervals left
#: for a poor local minimum (t_f 0.12 s higher, after 350-750 iterations) at 2000 and 5000 N.
BOUNDED_TF_TOL = 1e-7
BOUNDED_MAX_INTERVALS = 160
#: A bisected level whose t_f rises by more than this many BOUNDED_TF_TOL (and more than the
#: last fall) has left for another local minimum of the NLP: the bisection stops at the level
#: before it (as the direct method's refinement does, with its DIRECT_JUMP_FACTOR).
BOUNDED_JUMP_FACTOR = 10
#: IPOPT's options on a warm-started bisected mesh: the barrier starts small and the start is
#: kept at the bounds it lies on. With IPOPT's default mu_init = 0.1 the barrier of the several
#: thousand bounded controls outweighs t_f (~0.3-0.9 s) and drives the start into the box's
#: interior: from 160 intervals on, IPOPT then ended at a t_f up to 1e-3 s higher
#: (Solved_To_Acceptable_Level after ~1500 iterations), where these converge in 25-90.
BOUNDED_WARM_START = {
    "mu_init": 1e-5,
    "warm_start_init_point": "yes",
    "warm_start_bound_push": 1e-9,
    "warm_start_mult_bound_push": 1e-9,
}
#: The statuses of a bounded solve (column ``status`` of ``bounded_control.csv``).
CONVERGED = "converged"
MESH_LIMIT = "mesh limit"


@dataclasses.dataclass(frozen=True)
class BoundedSolve:
    """One bounded-control solve: t_f on the finest mesh, its intervals and mesh error, its
    status (:data:`CONVERGED` or :data:`MESH_LIMIT`) and the levels (intervals, t_f, change,
    IPOPT status, iterations, seconds)."""

    tf: float
    intervals: int
    mesh_error: float
    status: str
    levels: list


def bounded_problem(E0: float, bound: float, params: Params | None = None) -> MinTimeProblem:
    """The disk problem of ``params.model`` at ``E0`` with ``|u_i| <= bound`` (N, N m)."""
    if not (bound > 0 and math.isfinite(bound)):
        raise ValueError(f"bound: {bound!r} is not a positive finite force [N]")
    problem = disk_problem(E0, params)
    return dataclasses.replace(
        problem, name=f"{problem.name[:-1]}, |u| <= {bound:g}]", control_bound=float(bound)
    )


def solve_bounded(
    E0: float, bound: float, params: Params | None = None, progress: Callable | None = None
) -> BoundedSolve:
    """Minimum t_f at ``E0`` under the ``bound`` on every control, by bisection of a graded
    mesh (module docstring); ``progress(row)`` is called with each level's row. Raises
    :class:`~.collocation.DirectError` where IPOPT does not solve a level, or where the first
    bisection already jumps (no mesh error to state)."""
    problem = bounded_problem(E0, bound, params)
    start = time.perf_counter()
    first = refine(
        problem, mesh=graded_mesh(BOUNDED_INITIAL_INTERVALS, BOUNDED_MESH_POWER), max_levels=1
    )
    sol = first.solution
    levels = [_level(sol, math.inf, time.perf_counter() - start)]
    if progress is not None:
        progress(levels[-1])
    change = math.inf
    while abs(change) > BOUNDED_TF_TOL and sol.n_intervals < BOUNDED_MAX_INTERVALS:
        mesh = bisected(sol.mesh)
        nlp = TranscribedNLP(problem, mesh, options=BOUNDED_WARM_START)
        finer = nlp.solve(*warm_start(sol, mesh))
        step = finer.tf - sol.tf
        levels.append(_level(finer, step, finer.seconds))
        if progress is not None:
            progress(levels[-1])
        if not finer.success:
            raise DirectError(
                f"{problem.name}: IPOPT did not solve the mesh of {finer.n_intervals} "
                f"intervals: {finer.status} after {finer.iterations} iterations"
            )
        last_fall = abs(change) if math.isfinite(change) else 0.0
        if step > max(BOUNDED_JUMP_FACTOR * BOUNDED_TF_TOL, last_fall):
            levels[-1]["status"] = "rejected: jump"
            if math.isinf(change):
                raise DirectError(
                    f"{problem.name}: the first bisection ({finer.n_intervals} intervals) "
                    f"jumped to another local minimum: t_f rose by {step:.3g} s"
                )
            break
        sol, change = finer, step
    status = CONVERGED if abs(change) <= BOUNDED_TF_TOL else MESH_LIMIT
    return BoundedSolve(sol.tf, sol.n_intervals, abs(change), status, levels)


def _level(sol, change: float, seconds: float) -> dict:
    return {
        "intervals": sol.n_intervals,
        "tf": sol.tf,
        "tf_change": change,
        "status": sol.status,
        "iterations": sol.iterations,
        "seconds": seconds,
    }
