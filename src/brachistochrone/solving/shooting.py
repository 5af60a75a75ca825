"""The shooting map of the singular-arc TPBVP: final unknowns -> boundary residuals at t = 0.

The unknowns are ``z = (p1(tf), p2(tf), p3(tf), tf)``. From the final state (eqs. 13, 36, 37)
the nine reduced ODEs are integrated backward to ``t = 0``; the residuals are the initial
position (eq. 12) and the initial energy. Two backends give the same map: ``"native"`` runs
DOP853 in C with the variational equations, so one integration yields the residuals and their
exact Jacobian (:mod:`brachistochrone.numeric.native`); ``"scipy"`` runs
:func:`scipy.integrate.solve_ivp` on the Python right-hand side with a forward-difference
Jacobian (the reference implementation, :data:`SCIPY_SLOWDOWN` times slower). ``"auto"``
(default) is native where its library is cached or a C compiler works, otherwise scipy, saying
so once per process on stderr (:func:`choose_backend`).

The shooting map with its two backends and its Jacobian is one concept, which the backends'
shared checks (guard, step limit, refusals) keep in one place; hence longer than the house's
~300 lines.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from ..core import tolerances as tol
from ..core.defaults import DEFAULTS
from ..core.params import Params
from ..core.solver_setting import BACKENDS, SolverSetting
from ..core.system import System
from ..numeric import native
from ..numeric.compiled import CompiledModel
from . import newton as _newton
from .result import ShootingResult

#: The singular-surface formulas divide by p3 (eqs. 15, 17, 30, 31, 38); the integration stops
#: when |p3| falls below this [rad/s], far below any value on a solved extremal (>0.3 rad/s).
P3_GUARD = 1e-8

#: Step limit of one compiled backward integration: a converged extremal takes ~35 DOP853 steps
#: at rtol 1e-12; a Newton trial that needs 30 times more is far off the extremal (and would cost up
#: to seconds per shot), so it fails fast instead.
MAX_STEPS = 1_000

#: Newton iteration cap: from a continuation predictor 2-4 iterations suffice; 40 covers a
#: cold start from the crude physical guess.
MAX_NEWTON_ITER = 40

#: Relative forward-difference step of the shooting Jacobian (scipy backend): ~sqrt of the
#: integration noise (1e-12 relative), so truncation and noise errors are balanced at ~1e-6;
#: unknowns smaller than FD_STEP_FLOOR (in their units: m/s, rad/s, s) are perturbed as if
#: they were that large, so that a near-zero unknown still gets a step above the noise.
FD_STEP = 1e-6
FD_STEP_FLOOR = 0.1

#: Backends of :class:`ShootingMap` (see the module docstring): ``BACKENDS`` of
#: :mod:`brachistochrone.core.solver_setting`, the default first.
DEFAULT_BACKEND = DEFAULTS["solver"]["backend"]
#: Cost of a solve with scipy's solve_ivp over the native integrator, quoted in the warning of
#: the "auto" fallback: 0.32 s against 0.010 s for a cold start at 90 J with 2001 trajectory
#: points (medians of 5 each, interleaved, twice: 30x and 35x, on the 2-core development
#: machine; scipy's import, ~1 s once per process, not counted). A whole run of the pipeline
#: costs less than that factor: most of it is not shooting (2x for energies [90, 150]).
SCIPY_SLOWDOWN = 30
#: Whether this process has said that "auto" falls back to scipy (it says so once).
_warned = False
#: (model source, compiler, cache directory) for which "auto" chose the native backend.
_chose_native: set = set()


def choose_backend(backend: str, compiled: CompiledModel) -> str:
    """The backend ``"native"`` or ``"scipy"`` that ``backend`` means for ``compiled``.

    ``"auto"`` is native if the compiled integrator of the model is cached or a C compiler
    works (:func:`brachistochrone.numeric.native.available`), otherwise scipy, with one
    warning per process that names the cost, on the logger ``brachistochrone`` (on stderr
    where logging is not configured; a workflow job writes it to its log, and the run's summary
    says it once).
    """
    global _warned
    if backend not in BACKENDS:
        raise ValueError(
            f"backend: {backend!r} is not one of native, scipy, or auto (native if a C "
            "compiler works or the library is cached, else scipy)"
        )
    if backend != "auto":
        return backend
    model = getattr(compiled.scalar, "C_MODEL", None)
    # Chosen before in this process, for this model, compiler and cache, and loaded: no probe
    # and no hashing of the model's source on every solve.
    key = (model, native.compiler(), str(native.cache_dir()))
    if key in _chose_native and "native" in vars(compiled):
        return "native"
    problem = native.available(model) if model is not None else None
    if problem is None:
        try:
            _ = compiled.native  # build or load it now: a library that does not load counts too
            _chose_native.add(key)
            return "native"
        except native.NativeBuildError:
            problem = native.compiler_problem()
            if problem is None:  # a compiler works: the build failed for a reason to fix
                raise
    if not _warned:
        _warned = True
        logging.getLogger("brachistochrone").warning(
            "warning: no working C compiler (%s): the shooting uses scipy's solve_ivp, about "
            "%sx slower; install gcc or set $CC for the native integrator",
            problem,
            SCIPY_SLOWDOWN,
        )
    return "scipy"


def solver_record(solver: SolverSetting, compiled: CompiledModel) -> dict:
    """The keys of ``solver`` in a record made with it for ``compiled``
    (:meth:`~brachistochrone.core.solver_setting.SolverSetting.as_record`), ``backend_used``
    the backend its shots ran on (:func:`choose_backend`, which in one process chooses the
    same each time)."""
    return solver.as_record(choose_backend(solver.backend, compiled))


def depletion_words(params) -> str:
    """What the end of the points' mass is called: ``m0/k`` for the paper's disk, ``the end
    of point A's mass`` for a described system."""
    point = getattr(params, "depleted_point", None)
    return "m0/k" if point is None else f"the end of point {point}'s mass"


class IntegrationFailure(ArithmeticError):
    """The backward integration could not reach t = 0."""


@dataclass
class Shot:
    """End of one backward integration by the native backend (mimics ``solve_ivp``'s result).

    ``t = (t_f, 0)`` and ``y`` of shape ``(9, 2)`` hold the final and the initial state;
    ``sensitivity`` is ``dy(0)/dz`` of shape ``(9, 4)`` and ``sol`` the dense interpolant
    ``sol(t) -> y`` (:class:`~brachistochrone.numeric.native.DenseSolution`) when asked for.
    """

    t: np.ndarray
    y: np.ndarray
    sensitivity: np.ndarray | None
    nfev: int
    sol: object = None
    status: int = 0
    message: str = "success"


class ShootingMap:
    """Shooting map of one model and parameter set, or of one described system (a
    :class:`~brachistochrone.core.system.System`: its ``physical``, ``q_final``, ``a`` and
    ``mass_depletion_time`` are asked as those of a ``Params``; see the module docstring).

    ``nfev`` counts the backward integrations made through this map; ``solver`` is its
    setting (:class:`~brachistochrone.core.solver_setting.SolverSetting`, the backend as
    asked), ``backend`` the backend it runs on. The functions that solve build their maps from
    the run's setting (:meth:`of`).
    """

    @classmethod
    def of(
        cls, params: Params | System, compiled: CompiledModel, solver: SolverSetting
    ) -> ShootingMap:
        """The shooting map of ``params`` integrated with the tolerances and backend of
        ``solver``."""
        return cls(params, compiled, rtol=solver.rtol, atol=solver.atol, backend=solver.backend)

    def __init__(
        self,
        params: Params | System,
        compiled: CompiledModel,
        rtol: float = DEFAULTS["solver"]["rtol"],
        atol: float = DEFAULTS["solver"]["atol"],
        backend: str = DEFAULT_BACKEND,
    ):
        if compiled.name != params.model:
            raise ValueError(
                f"model: params ask for {params.model!r}, compiled code is {compiled.name!r}"
            )
        self.params = params
        self.compiled = compiled
        self.rtol, self.atol = rtol, atol
        self.nfev = 0
        self._par = self.params.physical
        rhs = self.compiled.scalar.rhs
        par = self._par
        self._rhs = lambda t, y: rhs(t, y.tolist(), par)
        #: The backend used, "native" or "scipy" (what "auto" chose).
        self.backend = choose_backend(backend, compiled)
        self.solver = SolverSetting(rtol, atol, backend)
        self._native = self.compiled.native if self.backend == "native" else None
        self._par_array = np.array(par, dtype=float)

    def final_state(self, z) -> list:
        p1, p2, p3, tf = (float(v) for v in z)
        q1, q2, q3 = self.params.q_final
        args = self.compiled.lambda3_final_args(p1, p2, p3, tf, self._par, (q1, q2, q3))
        lam3 = self.compiled.scalar.lambda3_final(*args)
        return [q1, q2, q3, tf, p1, p2, p3, lam3, 0.0]

    def final_sensitivity(self, z, y_final) -> np.ndarray:
        """``dy/dz`` at the start of the backward flow, shape ``(9, 4)``.

        ``y(t_f)`` depends on ``p(t_f)`` directly and through ``lambda3`` (eq. 37); ``t_f`` is
        also the start time of the autonomous flow, which adds ``-f(y(t_f))`` to its column
        (``d/dt0 phi(0; t0, y) = -(d phi/dy) f(y)``).
        """
        p1, p2, p3, tf = (float(v) for v in z)
        args = self.compiled.lambda3_final_args(p1, p2, p3, tf, self._par, self.params.q_final)
        grad = self.compiled.scalar.lambda3_final_grad(*args)
        S = np.zeros((9, 4))
        S[4, 0] = S[5, 1] = S[6, 2] = S[3, 3] = 1.0
        S[7, :] = grad
        S[:, 3] -= self.compiled.scalar.rhs(tf, y_final, self._par)
        return S

    def integrate(self, z, dense: bool = False, sensitivity: bool = False):
        """Integrate backward from ``tf`` to 0; raise :class:`IntegrationFailure` if it stops.

        With the native backend the result is a :class:`Shot` (end states, ``dy(0)/dz`` if
        ``sensitivity``, the interpolant ``sol`` if ``dense``); with scipy, ``solve_ivp``'s.
        """
        tf = float(z[3])
        if not (0.0 < tf < self.params.mass_depletion_time):
            raise IntegrationFailure(
                f"t_f = {tf:.6g} s is outside (0, {depletion_words(self.params)} = "
                f"{self.params.mass_depletion_time:.6g} s)"
            )
        if abs(z[2]) <= P3_GUARD:
            raise IntegrationFailure(f"p3(t_f) = {z[2]:.3g} is on the p3 = 0 guard")
        self.nfev += 1
        if self._native is not None:
            return self._shoot(z, sensitivity, dense)
        return self._shoot_scipy(z, tf, dense)

    def _shoot_scipy(self, z, tf: float, dense: bool):
        from scipy.integrate import solve_ivp  # the reference backend only

        def p3_guard(t, y):
            return abs(y[6]) - P3_GUARD

        p3_guard.terminal = True
        try:
            with np.errstate(all="raise"):
                sol = solve_ivp(
                    self._rhs,
                    (tf, 0.0),
                    self.final_state(z),
                    method="DOP853",
                    rtol=self.rtol,
                    atol=self.atol,
                    events=p3_guard,
                    dense_output=dense,
                )
        except (ZeroDivisionError, OverflowError, FloatingPointError, ValueError) as exc:
            raise IntegrationFailure(f"arithmetic failure in the right-hand side ({exc})") from exc
        if sol.status != 0:
            where = sol.t[-1]
            reason = "|p3| reached the guard" if sol.status == 1 else sol.message
            raise IntegrationFailure(f"integration stopped at t = {where:.6g} s: {reason}")
        return sol

    def _from_final(self, z, t: float, y_final, S0, dense: bool = False):
        """The native integration of the shot ``z`` from ``t_f`` (state ``y_final``, and
        sensitivity ``S0`` or ``None``) to ``t``, with the map's tolerances and guard."""
        return self._native.integrate(
            self._par_array,
            float(z[3]),
            float(t),
            y_final,
            S0,
            rtol=self.rtol,
            atol=self.atol,
            guard_index=6,
            guard=P3_GUARD,
            max_steps=MAX_STEPS,
            dense=dense,
        )

    def _shoot(self, z, sensitivity: bool, dense: bool) -> Shot:
        y_final = self.final_state(z)
        S0 = self.final_sensitivity(z, y_final) if sensitivity else None
        out = self._from_final(z, 0.0, y_final, S0, dense=dense)
        if out.status == native.NONFINITE:
            raise IntegrationFailure(
                f"arithmetic failure in the right-hand side at t = {out.t:.6g} s"
            )
        if out.status != native.OK:
            reason = "|p3| reached the guard" if out.status == native.GUARD else out.message
            raise IntegrationFailure(f"integration stopped at t = {out.t:.6g} s: {reason}")
        return Shot(
            t=np.array([float(z[3]), out.t]),
            y=np.column_stack([y_final, out.y]),
            sensitivity=out.S,
            nfev=out.nfev,
            sol=out.sol,
        )

    def residual(self, z, E0: float, sol=None) -> np.ndarray:
        """Boundary residuals ``(q1(0)/a, q2(0)/a, q3(0), (E(0) - E0)/E0)`` of the shot ``z``."""
        sol = sol if sol is not None else self.integrate(z)
        y0 = sol.y[:, -1]
        energy = self.compiled.scalar.energy(y0.tolist(), self._par)
        a = self.params.a
        return np.array([y0[0] / a, y0[1] / a, y0[2], (energy - E0) / E0])

    def residual_jacobian(self, z, E0: float) -> tuple[np.ndarray, np.ndarray | None]:
        """Residuals and, with the native backend, their exact Jacobian from one integration.

        ``dr/dz`` is read off the variational solution ``S = dy(0)/dz``: the position rows
        of ``S`` (scaled like the residuals) and ``grad E(y(0)) S / E0``. With the scipy
        backend the Jacobian is ``None`` (use :meth:`jacobian`).
        """
        if self._native is None:
            return self.residual(z, E0), None
        sol = self.integrate(z, sensitivity=True)
        y0 = sol.y[:, -1].tolist()
        scalar, a = self.compiled.scalar, self.params.a
        energy = scalar.energy(y0, self._par)
        r = np.array([y0[0] / a, y0[1] / a, y0[2], (energy - E0) / E0])
        S = sol.sensitivity
        J = np.empty((4, 4))
        J[:2] = S[:2] / a
        J[2] = S[2]
        J[3] = np.dot(scalar.energy_grad(y0, self._par), S) / E0
        return r, J

    def jacobian(self, z, r, E0: float) -> np.ndarray:
        """Forward-difference Jacobian of the residuals at ``z`` (four more integrations)."""
        J = np.empty((4, 4))
        for j in range(4):
            h = FD_STEP * max(abs(z[j]), FD_STEP_FLOOR)
            for step in (h, -h):
                zp = z.copy()
                zp[j] += step
                try:
                    J[:, j] = (self.residual(zp, E0) - r) / step
                    break
                except IntegrationFailure:
                    continue
            else:
                raise IntegrationFailure(f"Jacobian column {j}: both perturbed integrations failed")
        return J

    def newton(
        self, z0, E0: float, maxiter: int = MAX_NEWTON_ITER, min_iter: int = 0
    ) -> ShootingResult:
        """Damped Newton (:func:`~.newton.newton`) on the residuals at ``E0`` from ``z0``.

        At least ``min_iter`` Newton steps are taken even if ``z0`` already meets the
        residual tolerance (to re-converge a solution under other integration settings).
        """
        start = self.nfev

        def evaluate(z, want_jacobian: bool):
            if want_jacobian:
                return self.residual_jacobian(z, E0)
            return self.residual(z, E0), None

        out = _newton.newton(
            evaluate,
            z0,
            tol_residual=tol.RESIDUAL_TOL,
            maxiter=maxiter,
            jacobian=lambda z, r: self.jacobian(z, r, E0),
            min_iter=min_iter,
            failure=IntegrationFailure,
        )
        residuals = tuple(out.r.tolist()) if out.r is not None else (math.nan,) * 4
        x = out.x.tolist()
        return ShootingResult(
            E0=float(E0),
            tf=x[3],
            p_final=tuple(x[:3]),
            success=out.success,
            status=out.status,
            message=out.message,
            residuals=residuals,
            residual_norm=float(np.max(np.abs(residuals))),
            nit=out.nit,
            nfev=self.nfev - start,
            jacobian=out.J if out.success else None,
        )

    def trajectory(self, result: ShootingResult, n: int) -> ShootingResult:
        """Attach the dense trajectory on ``n`` points uniform in t to a converged result."""
        result.t, result.y, result.sol = self._dense(result.z, result.tf, n)
        return result

    def defer_trajectory(self, result: ShootingResult, n: int) -> ShootingResult:
        """Attach the dense trajectory of :meth:`trajectory`, integrated only when first read
        (``result.t``, ``result.y`` or ``result.sol``): a solve whose caller needs only
        ``t_f`` and ``p(t_f)`` costs no dense integration."""
        z, tf = result.z, result.tf
        result.defer_trajectory(lambda: self._dense(z, tf, n))
        return result

    def _dense(self, z, tf: float, n: int) -> tuple:
        sol = self.integrate(z, dense=True)
        t = np.linspace(0.0, tf, n)
        return t, sol.sol(t), sol.sol

    def energy_tangent(self, result: ShootingResult) -> np.ndarray:
        """``dz/dE0`` along the extremal family at a converged ``result`` (the shooting tangent).

        The residuals ``r(z, E0)`` vanish along the family, so ``J dz/dE0 = -dr/dE0``; only the
        energy residual ``(E(0) - E0)/E0`` depends on ``E0``, with ``d/dE0 = -E(0)/E0^2 =
        -(1 + r4)/E0``. ``J`` is the solve's own (exact with the native backend) or, where the
        solve has none, forward differences (:meth:`jacobian`, four integrations).
        """
        r = np.array(result.residuals)
        J = result.jacobian
        if J is None:
            J = self.jacobian(result.z, r, result.E0)
        rhs = np.zeros(4)
        rhs[3] = (1.0 + r[3]) / result.E0
        return np.linalg.solve(J, rhs)

    def state_sensitivity(self, z, t: float, beyond: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """``(y(t), dy(t)/dz)``: the state at time ``t`` of the shot ``z`` and its derivative
        with respect to the unknowns at fixed ``t`` (shape ``(9, 4)``).

        Native backend: the variational equations integrated backward from ``t_f`` to ``t``
        (exact for the discrete flow); scipy: forward differences of the state at ``t``
        (:data:`FD_STEP`, four more integrations). ``t`` lies in ``[0, t_f]``, or anywhere
        with ``beyond`` (the native backend only: the flow continued past the motion's ends).
        """
        z = np.asarray(z, dtype=float)
        tf = float(z[3])
        if not (0.0 <= t <= tf or (beyond and self._native is not None)):
            raise ValueError(f"t = {t!r} s is outside [0, t_f = {tf!r} s]")
        if self._native is None:
            y = self._state_scipy(z, t)
            S = np.empty((9, 4))
            for j in range(4):
                h = FD_STEP * max(abs(z[j]), FD_STEP_FLOOR)
                zp = z.copy()
                zp[j] += h
                S[:, j] = (self._state_scipy(zp, t) - y) / h
            return y, S
        y_final = self.final_state(z)
        S0 = self.final_sensitivity(z, y_final)
        if t == tf:
            return np.array(y_final), S0
        self.nfev += 1
        out = self._from_final(z, t, y_final, S0)
        if out.status != native.OK:
            raise IntegrationFailure(f"integration to t = {t:.6g} s stopped: {out.message}")
        return out.y, out.S

    def _state_scipy(self, z, t: float) -> np.ndarray:
        """The state at ``t`` of the shot ``z`` by the scipy backend (its dense output)."""
        return self.integrate(z, dense=True).sol(t)
