r"""Direct transcription of minimum-time problems: Radau collocation, IPOPT, mesh refinement.

A generic method (CasADi + IPOPT), independent of the shooting: no costate, no switching
function, no singular-control formula. A :class:`MinTimeProblem` is

.. math::

    \min t_f: \quad x' = f(x, u), \quad c(x, u) = 0, \quad b_0(x(0)) = 0, \quad
    b_f(x(t_f)) = 0,

with free controls and algebraic ones bound by the path constraints ``c``, every control
optionally bounded, ``|u_i| <= U`` (:attr:`MinTimeProblem.control_bound`, unbounded by default);
the paper's disk is one instance (:mod:`.direct_method`).

Transcription. ``t = t_f tau`` with ``tau`` in [0, 1] cut into intervals of widths ``h_k``; on
each the state is the polynomial of degree ``d`` through the interval start and the ``d``
Radau IIA nodes, and ``x' = f`` holds at the nodes (the Radau IIA Runge-Kutta scheme, order
``2d - 1`` on smooth solutions). The free controls are constant on each interval;
pointwise-collocated controls ring on singular arcs. The algebraic controls have a value at
each node, where the path constraints hold.

The first mesh is solved twice from the generic guess, directly and along a homotopy in a
small control penalty (:data:`DIRECT_PENALTY_HOMOTOPY`)
that ends at zero, and the shorter of the two unpenalised optima is refined: the NLP has
several local minima, and each start misses the best one on some cases.

Mesh refinement. From a uniform mesh, each level estimates the local error of every interval
(the ODE defect of the state polynomial midway between nodes, times ``h_k t_f``), bisects the
intervals whose error exceeds ``DIRECT_SPLIT_FRACTION`` of the largest (or
``DIRECT_DEFECT_TOL``), and re-solves warm-started from the previous level. It stops when
``t_f`` changes by at most ``DIRECT_TF_TOL`` between levels. The first level starts from the
problem's generic guess (:attr:`MinTimeProblem.guess`), with zero controls, on a uniform mesh
or on one given (:func:`graded_mesh`, fine where the controls are known to change fast).

One concept, the transcription with its mesh refinement, whose problem, defect, error estimate
and refinement share their arrays; hence longer than the house's ~300 lines.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

#: Collocation degree (Radau IIA, 3 nodes per interval: order 5 on smooth arcs).
DIRECT_DEGREE = 3
#: Intervals of the first, uniform mesh: enough for IPOPT to find the basin from the generic
#: guess on every default case (coarser meshes can converge to spurious stationary points).
DIRECT_INITIAL_INTERVALS = 40
#: Mesh refinement stops when t_f changes by at most this between levels [s]: the 1e-6 s
#: precision of the paper's Table 1 with a margin of ten.
DIRECT_TF_TOL = 1e-7
#: Intervals with an estimated local error above this fraction of the largest one are bisected.
DIRECT_SPLIT_FRACTION = 0.25
#: Intervals with an estimated local error below this are never bisected (state units).
DIRECT_DEFECT_TOL = 1e-9
#: Refinement gives up after this many levels or this many intervals.
DIRECT_MAX_LEVELS = 24
DIRECT_MAX_INTERVALS = 2000
#: Homotopy on the first mesh: solve with the penalty ``eps t_f int |u / u_ref|^2 dt`` for these
#: eps in turn, each warm-starting the next, the last zero (the true problem). From the generic
#: guess the penalised problem's basin is wide; without it, or with steps coarser than a
#: decade, IPOPT ends in poor local minima on some cases (seen at E0 = 30 J).
DIRECT_PENALTY_HOMOTOPY = (1.0, 1e-1, 1e-2, 1e-3, 1e-4, 0.0)
#: A refined level whose t_f rises by more than the last change (and this many DIRECT_TF_TOL)
#: has jumped to another local minimum of the NLP: refinement stops at the level before it.
DIRECT_JUMP_FACTOR = 10
#: IPOPT convergence tolerance (scaled NLP error): far below DIRECT_TF_TOL so that the NLP
#: error does not blur the mesh convergence; and its iteration cap.
DIRECT_NLP_TOL = 1e-10
DIRECT_NLP_MAX_ITER = 3000


class DirectError(RuntimeError):
    """The direct method did not converge; the message says at which level and why."""


@dataclass(frozen=True)
class MinTimeProblem:
    """A minimum-time problem ``min t_f: x' = f(x, u), c(x, u) = 0, b0(x(0)) = 0, bf(x(t_f)) = 0``.

    Attributes
    ----------
    name : str
        Label used in messages.
    dynamics : casadi.Function
        ``(x[n_x], u[n_u]) -> x'``. The first ``n_free`` controls are free (constant per
        interval), the remaining ones are algebraic (one value per node).
    path : casadi.Function
        ``(x, u) -> c`` equality path constraints, one per algebraic control.
    initial, final : casadi.Function
        ``x(0) -> b0`` and ``x(t_f) -> bf``: boundary residuals, zero when satisfied.
    n_free : int
        Number of free controls.
    guess : callable
        ``guess(tau) -> (x, t_f)``: generic initial guess of the states on the normalized times
        ``tau`` (shape ``(n_x, len(tau))``) and of ``t_f``; controls start at zero.
    tf_bounds : tuple of float
        Bounds on ``t_f`` [s].
    control_scale : float
        Typical size of the free controls (``u_ref`` of ``DIRECT_PENALTY_HOMOTOPY``).
    energy : casadi.Function, optional
        ``x -> E``, for :func:`control_work`.
    control_bound : float
        ``|u_i| <= control_bound`` for every control, free and algebraic, at every node
        (``inf``: unbounded).
    """

    name: str
    dynamics: ca.Function
    path: ca.Function
    initial: ca.Function
    final: ca.Function
    n_free: int
    guess: Callable
    tf_bounds: tuple = (1e-3, 1e2)
    control_scale: float = 1.0
    energy: ca.Function | None = None
    control_bound: float = math.inf

    @property
    def n_x(self) -> int:
        return self.dynamics.size1_in(0)

    @property
    def n_u(self) -> int:
        return self.dynamics.size1_in(1)


@dataclass
class DirectSolution:
    """Optimal point of one transcription (one mesh).

    ``mesh`` holds the interval boundaries in ``tau`` (``N + 1`` values), ``t`` the node times
    (``N d + 1``: interval starts and Radau nodes, the last node is ``t_f``), ``x`` the states at
    the nodes, ``u_free`` the free controls per interval, ``u_alg`` the algebraic controls per
    node (``N d``, no value at ``t = 0``).
    """

    tf: float
    mesh: np.ndarray
    t: np.ndarray
    x: np.ndarray
    u_free: np.ndarray
    u_alg: np.ndarray
    status: str
    success: bool
    iterations: int
    seconds: float
    errors: np.ndarray = field(default_factory=lambda: np.empty(0))

    @property
    def n_intervals(self) -> int:
        return self.mesh.size - 1

    def controls(self) -> np.ndarray:
        """All controls at the nodes ``t[1:]``: free ones repeated on their interval."""
        d = self.u_alg.shape[1] // self.n_intervals
        return np.vstack([np.repeat(self.u_free, d, axis=1), self.u_alg])


@dataclass
class MeshRefinement:
    """The refinement history and the finest solution."""

    levels: list  # dicts: level, intervals, tf, tf_change, max_error, status, iterations, seconds
    solution: DirectSolution
    converged: bool
    message: str


def radau(d: int = DIRECT_DEGREE):
    """Nodes ``tau`` (start 0 and the ``d`` Radau IIA nodes) and the derivative matrix.

    ``C[r, j]`` is the derivative at node ``j`` of the Lagrange polynomial of node ``r``, so
    ``x'(tau_j) = sum_r C[r, j] x_r / h`` on an interval of width ``h``.
    """
    tau = np.append(0.0, ca.collocation_points(d, "radau"))
    C = np.zeros((d + 1, d + 1))
    for r in range(d + 1):
        basis = _lagrange(tau, r)
        slope = np.polyder(basis)
        C[r] = slope(tau)
    return tau, C


def _lagrange(tau, r) -> np.poly1d:
    basis = np.poly1d([1.0])
    for s in range(tau.size):
        if s != r:
            basis *= np.poly1d([1.0, -tau[s]]) / (tau[r] - tau[s])
    return basis


def _node_times(mesh, tau) -> np.ndarray:
    starts, widths = mesh[:-1], np.diff(mesh)
    inner = (starts[:, None] + widths[:, None] * tau[None, 1:]).ravel()
    return np.concatenate([[mesh[0]], inner])


class TranscribedNLP:
    """The NLP of ``problem`` on one ``mesh`` with the homotopy's ``penalty`` weight, built once
    (one ``casadi.nlpsol``) and solved from any number of guesses (:meth:`solve`), as the starts
    of a multistart are (:mod:`.multistart`). ``max_iter`` caps IPOPT's iterations per solve;
    ``options`` are further IPOPT options (``{"acceptable_tol": 1e-8}``)."""

    def __init__(
        self,
        problem: MinTimeProblem,
        mesh,
        penalty: float = 0.0,
        max_iter: int = DIRECT_NLP_MAX_ITER,
        options: dict | None = None,
    ):
        tau, C = radau(DIRECT_DEGREE)
        d = DIRECT_DEGREE
        self.problem, self.tau = problem, tau
        self.mesh = mesh = np.asarray(mesh, dtype=float)
        N = mesh.size - 1
        n_x, n_u, n_f = problem.n_x, problem.n_u, problem.n_free
        n_a = n_u - n_f
        _check_affine(problem)
        widths = np.diff(mesh)
        X = ca.SX.sym("X", n_x, N * d + 1)
        Uf = ca.SX.sym("Uf", n_f, N)
        Ua = ca.SX.sym("Ua", n_a, N * d)
        tf = ca.SX.sym("tf")
        U = ca.vertcat(ca.repmat(Uf, d, 1).reshape((n_f, N * d)), Ua)
        nodes = X[:, 1:]
        rates = problem.dynamics.map(N * d)(nodes, U)
        defects = []
        for k in range(N):
            block = X[:, k * d : (k + 1) * d + 1]
            slopes = ca.mtimes(block, ca.DM(C[:, 1:]))
            defects.append(slopes - widths[k] * tf * rates[:, k * d : (k + 1) * d])
        g = ca.vertcat(
            ca.vec(ca.horzcat(*defects)),
            ca.vec(problem.path.map(N * d)(nodes, U)),
            problem.initial(X[:, 0]),
            problem.final(X[:, -1]),
        )
        w = ca.vertcat(ca.vec(X), ca.vec(Uf), ca.vec(Ua), tf)
        self.lbw = np.full(w.shape[0], -np.inf)
        self.ubw = np.full(w.shape[0], np.inf)
        self.lbw[-1], self.ubw[-1] = problem.tf_bounds
        n_states = n_x * (N * d + 1)
        self.lbw[n_states:-1] = -problem.control_bound
        self.ubw[n_states:-1] = problem.control_bound
        # Penalty of the homotopy: int |u / u_ref|^2 dt / t_f with piecewise-constant controls.
        effort = ca.mtimes(ca.sum1((Uf / problem.control_scale) ** 2), ca.DM(widths))
        self.solver = ca.nlpsol(
            "direct",
            "ipopt",
            {"x": w, "f": tf + penalty * tf * effort, "g": g},
            {
                "print_time": False,
                "ipopt.print_level": 0,
                "ipopt.sb": "yes",
                "ipopt.tol": DIRECT_NLP_TOL,
                "ipopt.max_iter": int(max_iter),
                **{f"ipopt.{k}": v for k, v in (options or {}).items()},
            },
        )
        self.shape = (n_x, n_f, n_a, N, d)

    def solve(self, x_guess, u_free_guess, u_alg_guess, tf_guess):
        """One IPOPT solve from the guess; a :class:`DirectSolution`."""
        n_x, n_f, n_a, N, d = self.shape
        w0 = np.concatenate(
            [
                np.asarray(x_guess, float).ravel(order="F"),
                np.asarray(u_free_guess, float).ravel(order="F"),
                np.asarray(u_alg_guess, float).ravel(order="F"),
                [tf_guess],
            ]
        )
        start = time.perf_counter()
        out = self.solver(x0=w0, lbx=self.lbw, ubx=self.ubw, lbg=0.0, ubg=0.0)
        seconds = time.perf_counter() - start
        stats = self.solver.stats()
        wopt = np.asarray(out["x"]).ravel()
        nX, nF = n_x * (N * d + 1), n_f * N
        tf_opt = float(wopt[-1])
        return DirectSolution(
            tf=tf_opt,
            mesh=self.mesh,
            t=tf_opt * _node_times(self.mesh, self.tau),
            x=wopt[:nX].reshape((n_x, N * d + 1), order="F"),
            u_free=wopt[nX : nX + nF].reshape((n_f, N), order="F"),
            u_alg=wopt[nX + nF : -1].reshape((n_a, N * d), order="F"),
            status=stats["return_status"],
            success=stats["return_status"] == "Solve_Succeeded",
            iterations=int(stats["iter_count"]),
            seconds=seconds,
        )


def transcribe(
    problem: MinTimeProblem, mesh, x_guess, u_free_guess, u_alg_guess, tf_guess, penalty=0.0
):
    """Build and solve the NLP of ``problem`` on ``mesh``; return a :class:`DirectSolution`."""
    nlp = TranscribedNLP(problem, mesh, penalty=penalty)
    return nlp.solve(x_guess, u_free_guess, u_alg_guess, tf_guess)


def _check_affine(problem: MinTimeProblem) -> None:
    """Check that the path constraints are linear and homogeneous in ``u`` (as eq. 11 is).

    Then they hold for ``u`` and any multiple of it: the constraint does not limit the size of
    the controls, only their direction, as the zero-power constraint (11) does.
    """
    x = ca.SX.sym("x", problem.n_x)
    u = ca.SX.sym("u", problem.n_u)
    path = problem.path(x, u)
    zero = ca.SX.zeros(problem.n_u)
    if ca.depends_on(ca.jacobian(path, u), u) or not ca.substitute(path, u, zero).is_zero():
        raise ValueError(f"{problem.name}: the path constraints are not linear in the controls")


def local_errors(problem: MinTimeProblem, sol: DirectSolution) -> np.ndarray:
    """Estimated local error per interval: ``h_k t_f max |p'(s) - f(p(s), u(s))|`` midway.

    ``p`` is the interval's state polynomial, ``u`` its free controls and the Lagrange
    interpolant of its algebraic controls through the nodes; ``s`` runs over the midpoints
    between consecutive nodes (the points collocation does not enforce).
    """
    tau, _ = radau(DIRECT_DEGREE)
    d = DIRECT_DEGREE
    mids = (tau[:-1] + tau[1:]) / 2
    basis = [_lagrange(tau, r) for r in range(d + 1)]
    value = np.array([[b(s) for s in mids] for b in basis])  # (d+1, d)
    slope = np.array([[np.polyder(b)(s) for s in mids] for b in basis])
    nodes_only = [_lagrange(tau[1:], r) for r in range(d)]
    alg = np.array([[b(s) for s in mids] for b in nodes_only])  # (d, d)
    f = problem.dynamics
    errors = np.empty(sol.n_intervals)
    widths = np.diff(sol.mesh)
    for k in range(sol.n_intervals):
        block = sol.x[:, k * d : (k + 1) * d + 1]
        ua = sol.u_alg[:, k * d : (k + 1) * d] @ alg
        uf = np.repeat(sol.u_free[:, [k]], d, axis=1)
        xs = block @ value
        rate = np.asarray(f.map(d)(xs, np.vstack([uf, ua])))
        defect = block @ slope / (widths[k] * sol.tf) - rate
        errors[k] = widths[k] * sol.tf * np.max(np.abs(defect))
    return errors


def _interpolate(sol: DirectSolution, mesh):
    """States and controls of ``sol`` on the nodes of a finer ``mesh`` (nested in sol.mesh)."""
    tau, _ = radau(DIRECT_DEGREE)
    d = DIRECT_DEGREE
    basis = [_lagrange(tau, r) for r in range(d + 1)]
    nodes_only = [_lagrange(tau[1:], r) for r in range(d)]
    tnew = _node_times(mesh, tau)
    old = sol.mesh
    owner = np.clip(np.searchsorted(old, tnew, side="right") - 1, 0, old.size - 2)
    x = np.empty((sol.x.shape[0], tnew.size))
    ua = np.empty((sol.u_alg.shape[0], tnew.size))
    for i, (s, k) in enumerate(zip(tnew, owner, strict=True)):
        local = (s - old[k]) / (old[k + 1] - old[k])
        x[:, i] = sol.x[:, k * d : (k + 1) * d + 1] @ np.array([b(local) for b in basis])
        ua[:, i] = sol.u_alg[:, k * d : (k + 1) * d] @ np.array([b(local) for b in nodes_only])
    new_owner = np.clip(np.searchsorted(old, mesh[:-1], side="right") - 1, 0, old.size - 2)
    return x, sol.u_free[:, new_owner], ua[:, 1:]


def bisected(mesh) -> np.ndarray:
    """``mesh`` with every interval cut in two: ``2N`` intervals nested in its ``N``."""
    mesh = np.asarray(mesh, dtype=float)
    return np.sort(np.concatenate([mesh, (mesh[:-1] + mesh[1:]) / 2]))


def warm_start(sol: DirectSolution, mesh) -> tuple:
    """The guess ``(x, u_free, u_alg, t_f)`` of :meth:`TranscribedNLP.solve` on a ``mesh``
    nested in ``sol.mesh``, from ``sol``'s polynomials (as each refinement level starts)."""
    return (*_interpolate(sol, mesh), sol.tf)


def states_at(sol: DirectSolution, tau) -> np.ndarray:
    """The states of ``sol`` at the normalised times ``tau`` in [0, 1] (``(n_x, len(tau))``),
    each from its interval's state polynomial."""
    nodes, _ = radau(DIRECT_DEGREE)
    d = DIRECT_DEGREE
    basis = [_lagrange(nodes, r) for r in range(d + 1)]
    tau = np.asarray(tau, dtype=float)
    owner = np.clip(np.searchsorted(sol.mesh, tau, side="right") - 1, 0, sol.mesh.size - 2)
    local = (tau - sol.mesh[owner]) / np.diff(sol.mesh)[owner]
    values = np.array([b(local) for b in basis])  # (d + 1, len(tau))
    blocks = np.stack([sol.x[:, k * d : (k + 1) * d + 1] for k in owner])  # (n, n_x, d + 1)
    return np.einsum("nxr,rn->xn", blocks, values)


def graded_mesh(n: int, power: float) -> np.ndarray:
    """``n`` intervals on [0, 1] graded towards ``tau = 0``: boundaries ``(i / n)^power``
    (``power = 1`` uniform; ``2`` makes the first interval ``1 / n`` of a uniform one's)."""
    if not (n >= 1 and power >= 1):
        raise ValueError(f"graded mesh: {n} intervals, power {power}; allowed n >= 1, power >= 1")
    return np.linspace(0.0, 1.0, n + 1) ** power


def refine(
    problem: MinTimeProblem,
    n_initial: int = DIRECT_INITIAL_INTERVALS,
    tf_tol: float = DIRECT_TF_TOL,
    max_levels: int = DIRECT_MAX_LEVELS,
    progress: Callable | None = None,
    mesh=None,
) -> MeshRefinement:
    """Solve ``problem`` on successively refined meshes until ``t_f`` converges, from a
    uniform mesh of ``n_initial`` intervals or from ``mesh`` (boundaries in ``tau``, 0 to 1).

    Returns
    -------
    MeshRefinement
        ``levels`` (one row per mesh), the finest ``solution``, whether ``t_f`` converged to
        ``tf_tol`` and a message. Raises :class:`DirectError` if IPOPT fails on a mesh.
        ``progress``, if given, is called with each level's row as it is solved.
    """
    tau, _ = radau(DIRECT_DEGREE)
    mesh = np.linspace(0.0, 1.0, n_initial + 1) if mesh is None else np.asarray(mesh, float)
    n_initial = mesh.size - 1
    x_guess, tf_guess = problem.guess(_node_times(mesh, tau))
    guess = (
        x_guess,
        np.zeros((problem.n_free, n_initial)),
        np.zeros((problem.n_u - problem.n_free, n_initial * DIRECT_DEGREE)),
        tf_guess,
    )
    starts = [transcribe(problem, mesh, *guess)]
    homotopy = guess
    for penalty in DIRECT_PENALTY_HOMOTOPY:
        step = transcribe(problem, mesh, *homotopy, penalty=penalty)
        if step.success:
            homotopy = (step.x, step.u_free, step.u_alg, step.tf)
    starts.append(step)
    solved = [s for s in starts if s.success]
    best = min(solved, key=lambda s: s.tf) if solved else starts[0]
    levels, previous, last_change = [], None, math.inf
    for level in range(max_levels):
        sol = best if level == 0 else transcribe(problem, mesh, *guess)
        row = {
            "level": level,
            "intervals": sol.n_intervals,
            "tf": sol.tf,
            "tf_change": math.inf if previous is None else sol.tf - previous.tf,
            "max_error": math.nan,
            "status": sol.status,
            "iterations": sol.iterations,
            "seconds": sol.seconds,
        }
        failure = None
        if not sol.success:
            failure = f"IPOPT did not solve level {level} ({sol.n_intervals} intervals): "
            failure += f"{sol.status} after {sol.iterations} iterations"
        elif previous is not None and row["tf_change"] > max(
            DIRECT_JUMP_FACTOR * tf_tol, last_change
        ):
            failure = (
                f"level {level} ({sol.n_intervals} intervals) jumped to another local minimum: "
                f"t_f rose by {row['tf_change']:.3g} s"
            )
            row["status"] = "rejected: jump"
        else:
            sol.errors = local_errors(problem, sol)
            row["max_error"] = float(sol.errors.max())
        levels.append(row)
        if progress is not None:
            progress(row)
        if failure is not None:
            if previous is None:
                raise DirectError(f"{problem.name}: {failure}")
            return MeshRefinement(
                levels, previous, False, f"t_f not converged to {tf_tol:g} s: {failure}"
            )
        last_change = abs(row["tf_change"])
        if last_change <= tf_tol:
            return MeshRefinement(
                levels, sol, True, f"t_f converged to {tf_tol:g} s in {level + 1} levels"
            )
        split = sol.errors > max(DIRECT_SPLIT_FRACTION * sol.errors.max(), DIRECT_DEFECT_TOL)
        if not split.any() or sol.n_intervals + split.sum() > DIRECT_MAX_INTERVALS:
            break
        mids = (mesh[:-1] + mesh[1:])[split] / 2
        new_mesh = np.sort(np.concatenate([mesh, mids]))
        guess = (*_interpolate(sol, new_mesh), sol.tf)
        mesh, previous = new_mesh, sol
    return MeshRefinement(
        levels,
        sol,
        False,
        f"t_f not converged to {tf_tol:g} s after {len(levels)} levels "
        f"({sol.n_intervals} intervals); last change {levels[-1]['tf_change']:.3g} s",
    )


def control_work(problem: MinTimeProblem, sol: DirectSolution) -> dict:
    """Energy the controls exchange: ``int dE/dp . (f(x, u) - f(x, 0)) dt`` by Radau quadrature.

    Zero for controls that do no work on ``E``. Returns the total [J], the part done in the
    first interval, and the energy at the end of the first interval [J].
    """
    d = DIRECT_DEGREE
    tau, _ = radau(d)
    weights = np.array([_lagrange(tau[1:], r).integ()(1.0) for r in range(d)])
    x = ca.SX.sym("x", problem.n_x)
    u = ca.SX.sym("u", problem.n_u)
    e = problem.energy(x)
    power = ca.Function(
        "power",
        [x, u],
        [ca.dot(ca.gradient(e, x), problem.dynamics(x, u) - problem.dynamics(x, 0))],
    )
    n = sol.t.size - 1
    values = np.asarray(power.map(n)(sol.x[:, 1:], sol.controls())).ravel().reshape(-1, d)
    per_interval = np.diff(sol.mesh) * sol.tf * (values @ weights)
    return {
        "work": float(per_interval.sum()),
        "work_first_interval": float(per_interval[0]),
        "energy_after_first_interval": float(problem.energy(sol.x[:, d])),
    }
