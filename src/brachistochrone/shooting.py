"""Backward shooting for the singular-arc TPBVP, with a cold start by continuation in E0.

Each shot integrates the nine reduced ODEs backward from ``t_f``. Two backends give the same
shooting map: ``"native"`` (default) runs DOP853 in C with the variational equations, so one
integration yields the residuals and their exact Jacobian (:mod:`.native`); ``"scipy"`` runs
:func:`scipy.integrate.solve_ivp` on the Python right-hand side with a forward-difference
Jacobian (the reference implementation, ~60x slower). Dense trajectories always come from
``solve_ivp`` (its interpolant is part of the result).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import native
from . import tolerances as tol
from .compiled import CompiledModel, compile_model
from .params import Params

#: Backends of :class:`Shooter` (see the module docstring).
BACKENDS = ("native", "scipy")


class SolveError(RuntimeError):
    """A shooting solve did not converge; the message says why and where."""


@dataclass
class ShootingResult:
    """Outcome of one shooting solve (modelled on scipy's ``OptimizeResult``).

    Attributes
    ----------
    E0 : float
        Initial energy [J].
    tf : float
        Minimum time [s].
    p_final : tuple of float
        ``(p1, p2, p3)`` at ``t_f`` [m/s, m/s, rad/s].
    success : bool
        Whether every boundary residual is at or below ``tolerances.RESIDUAL_TOL``.
    status : int
        0 converged, 1 iteration limit, 2 no descent (line search failed), 3 integration failed.
    message : str
        What happened, in words.
    residuals : tuple of float
        ``(q1(0)/a, q2(0)/a, q3(0), (E(0) - E0)/E0)`` at the returned unknowns.
    residual_norm : float
        Max-norm of ``residuals``.
    nit, nfev : int
        Newton iterations and trajectory integrations used.
    t, y : ndarray
        Dense trajectory: times ascending from 0 to ``tf`` and the nine reduced unknowns
        ``(q1, q2, q3, q4, p1, p2, p3, lambda3, v3)``, shape ``(9, len(t))`` (empty if failed).
    sol : callable or None
        Dense-output interpolant ``sol(t) -> y`` of the converged trajectory.
    """

    E0: float
    tf: float
    p_final: tuple
    success: bool
    status: int
    message: str
    residuals: tuple
    residual_norm: float
    nit: int
    nfev: int
    t: np.ndarray = field(repr=False, default_factory=lambda: np.empty(0))
    y: np.ndarray = field(repr=False, default_factory=lambda: np.empty((9, 0)))
    sol: object = field(repr=False, default=None)

    @property
    def z(self) -> np.ndarray:
        """Shooting unknowns ``(p1(tf), p2(tf), p3(tf), tf)``."""
        return np.array([*self.p_final, self.tf])


class IntegrationFailure(Exception):
    """The backward integration could not reach t = 0."""


@dataclass
class Shot:
    """End of one backward integration by the native backend (mimics ``solve_ivp``'s result).

    ``t = (t_f, 0)`` and ``y`` of shape ``(9, 2)`` hold the final and the initial state;
    ``sensitivity`` is ``dy(0)/dz`` of shape ``(9, 4)`` and ``sol`` the dense interpolant
    ``sol(t) -> y`` (:class:`~.native.DenseSolution`) when they were asked for.
    """

    t: np.ndarray
    y: np.ndarray
    sensitivity: np.ndarray | None
    nfev: int
    sol: object = None
    status: int = 0
    message: str = "success"


class Shooter:
    """Shooting map of one model and parameter set.

    The unknowns are ``z = (p1(tf), p2(tf), p3(tf), tf)``. From the final state (eq. 13, 36, 37)
    the nine reduced ODEs are integrated backward to ``t = 0``; the residuals are the initial
    position (eq. 12) and the initial energy.
    """

    def __init__(
        self,
        params: Params | None = None,
        compiled: CompiledModel | None = None,
        rtol: float = tol.RTOL,
        atol: float = tol.ATOL,
        backend: str = "native",
    ):
        if backend not in BACKENDS:
            raise ValueError(f"backend: {backend!r} is not one of {', '.join(BACKENDS)}")
        self.params = params or Params()
        self.compiled = compiled or compile_model(self.params.model)
        if self.compiled.name != self.params.model:
            raise ValueError(
                f"model: params ask for {self.params.model!r}, "
                f"compiled code is {self.compiled.name!r}"
            )
        self.rtol, self.atol = rtol, atol
        self.nfev = 0
        self._par = self.params.physical
        rhs = self.compiled.scalar.rhs
        par = self._par
        self._rhs = lambda t, y: rhs(t, y.tolist(), par)
        self.backend = backend
        self._native = self.compiled.native if backend == "native" else None
        self._par_array = np.array(par, dtype=float)

    def final_state(self, z) -> list:
        p1, p2, p3, tf = (float(v) for v in z)
        q1, q2, q3 = self.params.q_final
        lam3 = self.compiled.scalar.lambda3_final(p1, p2, p3, tf, self._par)
        return [q1, q2, q3, tf, p1, p2, p3, lam3, 0.0]

    def final_sensitivity(self, z, y_final) -> np.ndarray:
        """``dy/dz`` at the start of the backward flow, shape ``(9, 4)``.

        ``y(t_f)`` depends on ``p(t_f)`` directly and through ``lambda3`` (eq. 37); ``t_f`` is
        also the start time of the autonomous flow, which adds ``-f(y(t_f))`` to its column
        (``d/dt0 phi(0; t0, y) = -(d phi/dy) f(y)``).
        """
        p1, p2, p3, tf = (float(v) for v in z)
        grad = self.compiled.scalar.lambda3_final_grad(p1, p2, p3, tf, self._par)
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
                f"t_f = {tf:.6g} s is outside (0, m0/k = {self.params.mass_depletion_time:.6g} s)"
            )
        if abs(z[2]) <= tol.P3_GUARD:
            raise IntegrationFailure(f"p3(t_f) = {z[2]:.3g} is on the p3 = 0 guard")

        def p3_guard(t, y):
            return abs(y[6]) - tol.P3_GUARD

        p3_guard.terminal = True
        self.nfev += 1
        if self._native is not None:
            return self._shoot(z, sensitivity, dense)
        from scipy.integrate import solve_ivp  # the reference backend only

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

    def _shoot(self, z, sensitivity: bool, dense: bool) -> Shot:
        y_final = self.final_state(z)
        S0 = self.final_sensitivity(z, y_final) if sensitivity else None
        out = self._native.integrate(
            self._par_array,
            float(z[3]),
            0.0,
            y_final,
            S0,
            rtol=self.rtol,
            atol=self.atol,
            guard_index=6,
            guard=tol.P3_GUARD,
            max_steps=tol.MAX_STEPS,
            dense=dense,
        )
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
        r = self.residual(z, E0, sol)
        S = sol.sensitivity
        a = self.params.a
        grad = np.array(self.compiled.scalar.energy_grad(sol.y[:, -1].tolist(), self._par))
        return r, np.vstack([S[0] / a, S[1] / a, S[2], grad @ S / E0])

    def jacobian(self, z, r, E0: float) -> np.ndarray:
        """Forward-difference Jacobian of the residuals at ``z`` (four more integrations)."""
        J = np.empty((4, 4))
        for j in range(4):
            h = tol.FD_STEP * max(abs(z[j]), 0.1)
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
        self, z0, E0: float, maxiter: int = tol.MAX_NEWTON_ITER, min_iter: int = 0
    ) -> ShootingResult:
        """Damped Newton iteration on the shooting residuals from ``z0``.

        At least ``min_iter`` Newton steps are taken even if ``z0`` already meets the
        residual tolerance (to re-converge a solution under other integration settings).
        """
        z = np.asarray(z0, dtype=float).copy()
        start = self.nfev
        try:
            r, J = self._evaluate(z, E0, maxiter > 0)
        except IntegrationFailure as exc:
            return self._result(E0, z, None, 3, f"initial guess: {exc}", 0, start)
        for it in range(maxiter):
            if it >= min_iter and np.max(np.abs(r)) <= tol.RESIDUAL_TOL:
                return self._result(E0, z, r, 0, "converged", it, start)
            try:
                J = J if J is not None else self.jacobian(z, r, E0)
            except IntegrationFailure as exc:
                return self._result(E0, z, r, 3, f"iteration {it}: {exc}", it, start)
            dz = np.linalg.lstsq(J, -r, rcond=None)[0]
            norm = np.linalg.norm(r)
            step = 1.0
            while step >= 1.0 / 1024:
                trial = z + step * dz
                try:
                    # The native backend returns the Jacobian at the trial from the same shot.
                    r_trial, J = self._evaluate(trial, E0, True)
                except IntegrationFailure:
                    step /= 2
                    continue
                if np.linalg.norm(r_trial) < (1 - 1e-4 * step) * norm:
                    break
                # A forced step from a converged point may not lower round-off-level residuals.
                if it < min_iter and np.max(np.abs(r_trial)) <= tol.RESIDUAL_TOL:
                    break
                step /= 2
            else:
                return self._result(
                    E0,
                    z,
                    r,
                    2,
                    f"iteration {it}: no step along the Newton direction reduces "
                    f"the residual (|r| = {norm:.3g})",
                    it,
                    start,
                )
            z, r = trial, r_trial
        if np.max(np.abs(r)) <= tol.RESIDUAL_TOL:
            return self._result(E0, z, r, 0, "converged", maxiter, start)
        return self._result(
            E0,
            z,
            r,
            1,
            f"iteration limit {maxiter} reached (max |r| = {np.max(np.abs(r)):.3g})",
            maxiter,
            start,
        )

    def _evaluate(self, z, E0, want_jacobian: bool):
        """``(r, J)``; ``J`` is ``None`` unless the native backend computed it in the same shot."""
        if want_jacobian:
            return self.residual_jacobian(z, E0)
        return self.residual(z, E0), None

    def _result(self, E0, z, r, status, message, nit, start) -> ShootingResult:
        residuals = tuple(float(v) for v in r) if r is not None else (math.nan,) * 4
        return ShootingResult(
            E0=float(E0),
            tf=float(z[3]),
            p_final=tuple(float(v) for v in z[:3]),
            success=status == 0,
            status=status,
            message=message,
            residuals=residuals,
            residual_norm=float(np.max(np.abs(residuals))),
            nit=nit,
            nfev=self.nfev - start,
        )

    def trajectory(self, result: ShootingResult, n: int) -> ShootingResult:
        """Attach the dense trajectory on ``n`` points uniform in t to a converged result."""
        sol = self.integrate(result.z, dense=True)
        t = np.linspace(0.0, result.tf, n)
        y = sol.sol(t)
        result.t, result.y, result.sol = t, y, sol.sol
        return result

    # -- cold start ---------------------------------------------------------------------------

    def physical_guess(self, E0: float) -> np.ndarray:
        """Crude guess from E0 alone: straight-line uniform motion at the initial speed.

        All of ``E0`` is taken as translational kinetic energy, ``t_f`` is the chord of the
        displacement over that speed, and the final velocities are the average ones.
        """
        W0 = self.params.M + 2 * self.params.m0
        speed = math.sqrt(2 * E0 / W0)
        dq = np.array(self.params.q_final)
        tf = math.hypot(dq[0], dq[1]) / speed
        return np.array([*(dq / tf), tf])

    def anchor(self, E0: float, max_doublings: int = 8) -> ShootingResult:
        """Solve from :meth:`physical_guess` at E0, or at E0 * 2**j for the first j that works.

        The straight-line guess is good where kinetic energy dominates gravity and thrust, so
        the ladder climbs in energy until it converges; :meth:`continue_to` then walks back.
        """
        energy = E0
        for _ in range(max_doublings + 1):
            result = self.newton(self.physical_guess(energy), energy, maxiter=25)
            if result.success:
                return result
            energy *= 2
        raise SolveError(
            f"cold start: the physical guess converged at none of "
            f"E0 * 2**j, j = 0..{max_doublings} (E0 = {E0:g} J); last: {result.message}"
        )

    def continue_to(
        self,
        start: ShootingResult,
        E0: float,
        max_ratio: float = 1.5,
        min_ratio: float = 1.0 + 1e-6,
    ) -> ShootingResult:
        """Follow the extremal from ``start`` to ``E0`` with a secant predictor in log E0.

        The step in log E0 (at most ``log(max_ratio)``) is halved when Newton fails and
        lengthened by half after a step that converged in a few iterations.
        """
        path = [start]
        current = start
        target = math.log(E0)
        step = min(math.log(max_ratio), abs(target - math.log(current.E0)))
        while current.E0 != E0:
            log_e = math.log(current.E0)
            direction = math.copysign(1.0, target - log_e)
            step = min(step, abs(target - log_e))
            e_next = E0 if step == abs(target - log_e) else math.exp(log_e + direction * step)
            guess = current.z
            if len(path) >= 2:
                prev = path[-2]
                slope = (current.z - prev.z) / (log_e - math.log(prev.E0))
                guess = current.z + slope * (math.log(e_next) - log_e)
            result = self.newton(guess, e_next, maxiter=tol.CONTINUATION_NEWTON_ITER)
            if result.success:
                path.append(result)
                current = result
                if result.nit <= tol.CONTINUATION_EASY_ITER:  # lengthen only easy steps
                    step = min(step * 1.5, math.log(max_ratio))
            else:
                step /= 2
                if step < math.log(min_ratio):
                    raise SolveError(
                        f"continuation stalled at E0 = {current.E0:.9g} J towards {E0:g} J: "
                        f"{result.message}"
                    )
        return current


def solve(
    E0: float,
    params: Params | None = None,
    *,
    guess=None,
    n_points: int = 2001,
    compiled: CompiledModel | None = None,
    rtol: float = tol.RTOL,
    atol: float = tol.ATOL,
    backend: str = "native",
) -> ShootingResult:
    r"""Solve the brachistochrone TPBVP of the variable-mass disk for initial energy ``E0``.

    Find the singular extremal that takes the disk from rest position ``q(0) = 0`` with
    mechanical energy ``T + Pi = E0`` (eq. 12) to ``q(t_f) = (0.7 a, 0, pi/2)`` (eq. 13) in
    minimum time, under the state equations (18) with controls of zero total power (eq. 11).
    Pontryagin's maximum principle with first-order singular controls (eqs. 20-38, derived
    automatically, see :mod:`.derivation`) reduces it to nine ODEs in
    ``(q1, q2, q3, q4, p1, p2, p3, lambda3, v3)`` with ``v(t_f) = 0``, ``lambda4(t_f) = 0``,
    ``H(t_f) = 0``. They are shot backward from ``t_f`` on the unknowns
    ``(p1(t_f), p2(t_f), p3(t_f), t_f)`` until ``q(0) = 0`` and ``E(0) = E0``.

    Parameters
    ----------
    E0 : float
        Initial mechanical energy [J], > 0.
    params : Params, optional
        Parameters and model variant; default the paper's (eq. 40, ``as_printed``).
    guess : array_like of 4 floats, optional
        Starting unknowns. Without one, a cold start is made: a crude straight-line guess
        (:meth:`Shooter.physical_guess`) at an anchor energy, then continuation in E0.
    n_points : int
        Points of the returned dense trajectory, uniform in t.
    compiled : CompiledModel, optional
        Generated code to use (from the ``derive`` rule); derived in-process if omitted.
    rtol, atol : float
        Integration tolerances.
    backend : {"native", "scipy"}
        Integrator of the shots (see :mod:`.shooting`); both give the same ``t_f`` to ~1e-12 s.

    Returns
    -------
    ShootingResult
        ``tf``, ``p_final``, ``success``, ``message``, residuals, iteration counts and the
        trajectory ``t``, ``y``. A failed solve has ``success = False`` and no trajectory.

    Examples
    --------
    >>> from brachistochrone import solve
    >>> res = solve(10.0)
    >>> res.success, round(res.tf, 4)
    (True, 0.8721)
    """
    if not (E0 > 0 and math.isfinite(E0)):
        raise ValueError(f"E0: {E0!r} is not a positive finite energy [J]")
    shooter = Shooter(params, compiled, rtol=rtol, atol=atol, backend=backend)
    if guess is not None:
        result = shooter.newton(np.asarray(guess, dtype=float), E0)
    else:
        try:
            result = shooter.continue_to(shooter.anchor(E0), E0)
        except SolveError as exc:
            return ShootingResult(
                E0,
                math.nan,
                (math.nan,) * 3,
                False,
                3,
                str(exc),
                (math.nan,) * 4,
                math.nan,
                0,
                shooter.nfev,
            )
        result.nfev = shooter.nfev
    if result.success:
        shooter.trajectory(result, n_points)
    return result


def tolerance_halving(
    result: ShootingResult, params: Params | None = None, compiled: CompiledModel | None = None
) -> dict:
    """Re-solve from ``result`` with the integration tolerances halved; report the change.

    At least one Newton step is taken at the halved tolerances, so ``tf_delta`` measures the
    distance between the roots of the two shooting maps, not merely that ``result`` still
    passes the residual test.

    Returns ``{"tf_delta": |dt_f| [s], "p_final_delta": max |dp(t_f)|, "success": bool}``;
    ``tf_delta`` must stay below ``tolerances.TF_HALVING_TOL`` for a trustworthy ``t_f``.
    """
    half = Shooter(params, compiled, rtol=tol.RTOL / 2, atol=tol.ATOL / 2)
    again = half.newton(result.z, result.E0, min_iter=1)
    return {
        "success": bool(again.success),
        "tf_delta": abs(again.tf - result.tf),
        "p_final_delta": float(np.max(np.abs(np.subtract(again.p_final, result.p_final)))),
    }
