r"""``solve()`` against a direct-collocation baseline, side by side in one run (issue 18, item 6).

The section ``direct`` of ``benchmarks/run.py`` (its rows into ``results/benchmarks.csv``); alone,
from the repository root (about a minute), it prints a table of medians and ratios::

    .venv/bin/python benchmarks/run.py --sections direct
    .venv/bin/python benchmarks/solve_vs_collocation.py --models as_printed,consistent

The shooting
    :func:`brachistochrone.solve` from a cold start (the generated code derived beforehand, as
    the ``solve`` rule loads it), which returns ``t_f`` and ``p(t_f)``; a second row also reads
    the 2001-point dense trajectory that the ``solve`` rule writes.
The baseline
    The same minimum-time problem transcribed directly: the state equations (18) of the model
    on CasADi symbols (``symbolic.export.state_equations_on``, through
    ``audit.direct_method.disk_problem``, with the control moment ``u3`` bound to ``u1, u2``
    by the zero-power constraint (11)), ``t = t_f tau`` and ``N`` = :data:`INTERVALS` uniform
    intervals in ``tau``, Hermite-Simpson collocation in separated form on each,

    .. math:: x_m = \tfrac12 (x_k + x_{k+1}) + \tfrac{h t_f}{8} (f_k - f_{k+1}), \qquad
              x_{k+1} - x_k = \tfrac{h t_f}{6} (f_k + 4 f_m + f_{k+1}),

    minimise ``t_f`` subject to eqs. (12), (13) at the ends, solved by IPOPT (MUMPS) to
    :data:`NLP_TOL`. ``u1, u2`` are constant on each interval (collocated pointwise they ring
    on the singular arcs and IPOPT does not converge from the generic guess, as the audit
    found with Radau), scaled by ``(M + 2 m0) g``; ``u3`` has a value at each of the three
    collocation points of an interval, where (11) holds. The guess is the audit's straight-line
    uniform motion with ``u2 = (M + 2 m0) g`` (gravity held, no work: ``p2 = 0`` on it) and
    ``t_f`` is bounded below by the fastest possible arrival
    (:func:`brachistochrone.core.feasibility.fastest_arrival`), above by ``0.999 m0/k``. The
    NLP is built once per energy outside the timings (as the shooting's model is); each timed
    run is one IPOPT solve from the guess.

Each energy alternates the two, :data:`SHOTS_PER_ROUND` calls of ``solve()`` and one IPOPT
solve per round, so that a change of the machine's load hits both; medians over the rounds.
The baseline's ``t_f`` is reported with its difference from the shooting's: for the
consistent model the two agree where IPOPT finds the extremal's basin; for the printed model
the transcription reaches shorter times than the extremal (its controls can trade spin for
speed; see the audit's direct method), so the row compares cost, not answers.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time

import common
import numpy as np

from brachistochrone import Params, solve
from brachistochrone.core.feasibility import fastest_arrival
from brachistochrone.core.params import MODELS
from brachistochrone.symbolic.compile import compile_model

#: Section of these rows in results/benchmarks.csv.
SECTION = "direct"
#: The issue's energies [J] and intervals of the baseline.
ENERGIES = (90.0, 120.0, 150.0)
INTERVALS = 200
#: IPOPT's tolerance (scaled NLP error) and iteration cap: those of the audit's direct method.
NLP_TOL = 1e-10
NLP_MAX_ITER = 3000
#: Rounds per energy, and solve() calls per round (a solve takes ~1 ms, an IPOPT solve ~0.2 s).
ROUNDS = 5
SHOTS_PER_ROUND = 20
#: Points of the dense trajectory the solve rule writes.
TRAJECTORY_POINTS = 2001


def hermite_simpson(E0: float, params: Params, intervals: int = INTERVALS):
    """``(solve_nlp, guess)``: the baseline's NLP at ``E0`` (see the module docstring), and the
    keyword arguments of one solve from the guess."""
    import casadi as ca

    from brachistochrone.audit.direct_method import disk_problem

    problem = disk_problem(E0, params)
    N, nx, h = intervals, problem.n_x, 1.0 / intervals
    X, Xm = ca.SX.sym("X", nx, N + 1), ca.SX.sym("Xm", nx, N)
    U = ca.SX.sym("U", 2, N)  # free controls u1, u2 per interval, in units of the scale
    U3 = ca.SX.sym("U3", 3, N)  # u3 at the start, middle and end of each interval
    tf = ca.SX.sym("tf")
    scale = problem.control_scale
    f, power = problem.dynamics.map(N), problem.path.map(N)
    controls = [scale * ca.vertcat(U, U3[i, :]) for i in range(3)]
    nodes = (X[:, :-1], Xm, X[:, 1:])
    fk, fm, fk1 = (f(x, u) for x, u in zip(nodes, controls, strict=True))
    g = ca.vertcat(
        ca.vec(Xm - (X[:, :-1] + X[:, 1:]) / 2 - h * tf / 8 * (fk - fk1)),
        ca.vec(X[:, 1:] - X[:, :-1] - h * tf / 6 * (fk + 4 * fm + fk1)),
        *(ca.vec(power(x, u)) for x, u in zip(nodes, controls, strict=True)),
        problem.initial(X[:, 0]),
        problem.final(X[:, -1]),
    )
    w = ca.vertcat(ca.vec(X), ca.vec(Xm), ca.vec(U), ca.vec(U3), tf)
    options = {
        "print_time": False,
        "ipopt.print_level": 0,
        "ipopt.sb": "yes",
        "ipopt.tol": NLP_TOL,
        "ipopt.max_iter": NLP_MAX_ITER,
    }
    nlp = ca.nlpsol("hermite_simpson", "ipopt", {"x": w, "f": tf, "g": g}, options)
    tau = np.linspace(0.0, 1.0, N + 1)
    x_nodes, tf_guess = problem.guess(tau)
    x_mid, _ = problem.guess((tau[:-1] + tau[1:]) / 2)
    held = np.tile([0.0, 1.0], N)  # u2 = (M + 2 m0) g on the guess: gravity held, no work
    w0 = np.concatenate(
        [x_nodes.ravel(order="F"), x_mid.ravel(order="F"), held, np.zeros(3 * N), [tf_guess]]
    )
    lower, upper = np.full(w.shape[0], -np.inf), np.full(w.shape[0], np.inf)
    lower[-1] = fastest_arrival(params, E0)
    upper[-1] = problem.tf_bounds[1]
    return nlp, {"x0": w0, "lbx": lower, "ubx": upper, "lbg": 0.0, "ubg": 0.0}


def row(item, case, times, tf=None, tf_shooting=None, ratio=None, detail="") -> dict:
    """One row of results/benchmarks.csv (:func:`common.row`)."""
    diff = None if tf_shooting is None else tf - tf_shooting
    return common.row(
        SECTION, item, case, len(times), common.spread(times),
        tf=tf, tf_minus_shooting=diff, ratio_to_shooting=ratio, detail=detail,
    )  # fmt: skip


def measure(model: str, E0: float, rounds: int, shots: int, intervals: int) -> list[dict]:
    """The rows of one model and energy: solve(), solve() with its trajectory, the baseline."""
    params, compiled = Params(model=model), compile_model(model)
    result = solve(E0, params, compiled=compiled)  # the native library loaded, untimed
    if not result.success:
        raise RuntimeError(f"shooting failed at {model} {E0:g} J: {result.message}")
    start = time.perf_counter()
    nlp, guess = hermite_simpson(E0, params, intervals)
    build = time.perf_counter() - start
    plain, dense, direct, out = [], [], [], None
    for _ in range(rounds):
        start = time.perf_counter()
        for _ in range(shots):
            solve(E0, params, compiled=compiled)
        plain.append((time.perf_counter() - start) / shots)
        start = time.perf_counter()
        for _ in range(shots):
            solve(E0, params, compiled=compiled, n_points=TRAJECTORY_POINTS).y  # noqa: B018
        dense.append((time.perf_counter() - start) / shots)
        start = time.perf_counter()
        out = nlp(**guess)
        direct.append(time.perf_counter() - start)
    stats = nlp.stats()
    tf_direct = float(np.asarray(out["x"]).ravel()[-1])
    base = statistics.median(plain)
    case = f"{model} E0={E0:g}"
    return [
        row(
            "solve() cold start (native), t_f and p(t_f) only",
            case,
            plain,
            tf=result.tf,
            detail=f"{result.nit} Newton iterations, {result.nfev} shots; median of "
            f"{rounds} rounds of {shots} calls",
        ),
        row(
            f"solve() cold start (native), with the {TRAJECTORY_POINTS}-point trajectory read",
            case,
            dense,
            tf=result.tf,
            ratio=statistics.median(dense) / base,
            detail="ratio: to solve() without the trajectory",
        ),
        row(
            f"direct collocation: CasADi + IPOPT, Hermite-Simpson, N = {intervals}",
            case,
            direct,
            tf=tf_direct,
            tf_shooting=result.tf,
            ratio=statistics.median(direct) / base,
            detail=f"IPOPT {stats['return_status']} in {stats['iter_count']} iterations; NLP "
            f"built in {build:.2f} s (not timed); ratio: to solve() without the trajectory",
        ),
    ]


def table(rows: list[dict]) -> str:
    lines = [
        f"{'case':24} {'solve() [ms]':>13} {'+traj. [ms]':>12} {'HS N=200 [ms]':>14} "
        f"{'ratio':>7} {'tf_HS - tf [s]':>15}  IPOPT"
    ]
    for i in range(0, len(rows), 3):
        plain, dense, direct = rows[i : i + 3]
        lines.append(
            f"{plain['case']:24} {1e3 * float(plain['median_s']):13.3f} "
            f"{1e3 * float(dense['median_s']):12.3f} {1e3 * float(direct['median_s']):14.1f} "
            f"{float(direct['ratio_to_shooting']):7.0f} "
            f"{float(direct['tf_minus_shooting']):15.3e}  {direct['detail'].split(';')[0]}"
        )
    return "\n".join(lines)


def run(context) -> list[dict]:
    """The section's rows: both models at :data:`ENERGIES`, ``context.direct_runs`` rounds."""
    rows = []
    for model in MODELS:
        for E0 in ENERGIES:
            rows += measure(model, E0, context.direct_runs, SHOTS_PER_ROUND, INTERVALS)
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--models", default="as_printed", help="comma-separated models")
    parser.add_argument(
        "--energies", default=",".join(f"{e:g}" for e in ENERGIES), help="energies [J]"
    )
    parser.add_argument("--rounds", type=int, default=ROUNDS)
    parser.add_argument("--shots", type=int, default=SHOTS_PER_ROUND)
    parser.add_argument("--intervals", type=int, default=INTERVALS)
    args = parser.parse_args(argv)
    rows = []
    for model in args.models.split(","):
        for E0 in (float(e) for e in args.energies.split(",")):
            rows += measure(model, E0, args.rounds, args.shots, args.intervals)
            print(f"[{SECTION}] {model} {E0:g} J done", file=sys.stderr, flush=True)
    print(table(rows))
    return 0 if all(math.isfinite(float(r["median_s"])) for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
