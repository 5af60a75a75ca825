r"""The system's real body rolled on the centrodes of a solved extremal, in C or with scipy.

The curves are those of :mod:`.extremal_centrodes`, the body a described one
(:class:`.body_rolling.DescribedBody`: its rolling terms generated from its description); the
body starts at ``sigma = 0`` with ``sigma_dot = 1``, the extremal's initial velocity, hence the
same ``E0``.
There are two ways to roll it (:func:`roll_extremal`).

``"native"`` (the default wherever a C compiler works or the library is cached) integrates the
rolling system of ``numeric/rolling.c`` with the C DOP853 of the shooting. Since the rolling
parameter is the extremal's own time, the extremal's state is integrated alongside the rolling
state, ``dy/dt = f(y) sigma_dot`` (its ``q4`` *is* ``sigma``), and the jets are plain
arithmetic on ``y``, ``f(y)`` and ``(df/dy) f``, the generated forward-mode tangent
(``rhs_tangent`` with one direction). This is the right form, not merely the fast one:

* no interpolant of the extremal is evaluated during the rolling (the shooting's dense output,
  a polynomial of degree 7 per step accurate to ~1e-11, whose derivative is not ``f`` of its
  value); the curves met along the rolled path are those of a solution of the reduced ODEs to
  the integration's own tolerance, their derivatives consistent with them;
* ``y''`` is exact arithmetic (the chain rule on the generated program), not a complex step;
* the model and the body enter only through their generated code (``C_MODEL`` and the
  body's ``C_BODY``), as in the shooting; the rolling's geometry and its 1-DOF equation, the
  same for every model and body, are written once in C, operation for operation as
  :meth:`.body_rolling.DescribedBody.motion_at` and :func:`.extremal_centrodes.centrode_jets`,
  against which ``tests/test_native_rolling.py`` checks them (and the rolled motion against
  the scipy path).

The arrival and the stall are the terminal events of scipy's ``solve_ivp`` (directions +1 and
-1), detected by the integrator after each step and located on that step's interpolant by
Brent's zero finder to :data:`EVENT_XTOL`, as ``solve_ivp`` locates them. The rolled motion
``(sigma, u, w)(t)`` is then evaluated on the case's own curves, the jets of its solved
trajectory (the dense interpolant, as the scipy path and the checks of the curves use) at the
rolled ``sigma``: the sampling, the sharp minima and the detachment of
:func:`.rolled_motion.conclude`, and the extremal's reactions at the contact, are all taken on the
one representation of the track. That matters at a near-cusp of the fixed centrode (the
critical energy), where the normal reaction resolves the force on a tangent that turns by
~180 degrees within ~0.1 ms: there 1e-12 in the state (the co-integrated ``y`` against the
shooting's trajectory) moves ``F_N`` by ~1e-6 N, the indeterminacy of ``F_N`` at the critical
energy (:data:`.rolled_motion.REALIZATION_CONTACT_TOL`).

``"scipy"`` rolls the curves with the generic :func:`.curve_rolling.roll` (``solve_ivp``; ``y``
from the case's dense interpolant, ``y''`` by the complex step). It is the reference of the
native path, and the path where no C compiler works (``"auto"`` says so once
per process). The two agree to ~1e-12 s in the arrival time.
"""

from __future__ import annotations

import logging

import numpy as np

from ..core.solver_setting import BACKENDS
from ..core.state import REDUCED
from ..numeric import native
from ..numeric.compiled import CompiledModel
from ..postprocess.brent import find_zero
from .body_rolling import DescribedBody
from .curve_rolling import roll
from .extremal_centrodes import extremal_curves, jet_pairs
from .rolled_motion import (
    REALIZATION_ATOL,
    REALIZATION_RTOL,
    REALIZATION_TABLE_POINTS,
    RolledMotion,
    conclude,
    curve_trace,
    failed,
    horizon,
)
from .rolling import Branch

#: Step limit of the compiled rolling: an extremal rolls to its end in ~15-45 DOP853 steps at
#: rtol 1e-12; the horizon of 50 spans at that step size is ~2000 steps, so this only stops a
#: runaway integration (with a message), as the horizon stops a body that never arrives.
ROLLING_MAX_STEPS = 100_000

#: Arrival and stall located on the last step's interpolant to this [s] (absolute and
#: relative): the tolerance of scipy's ``solve_ivp`` for its events, 4 ulp.
EVENT_XTOL = 4 * float(np.finfo(float).eps)

#: Backends of :func:`roll_extremal`: those of the shooting (``BACKENDS`` of
#: :mod:`brachistochrone.core.solver_setting`).

#: Index of the rolling parameter in the rolling state: ``q4``, the extremal's time.
SIGMA = REDUCED.index("q4")

#: Whether this process has said that "auto" rolls with scipy (it says so once).
_warned = False


def rolling_backend(backend: str, compiled: CompiledModel, body: DescribedBody) -> str:
    """The backend ``"native"`` or ``"scipy"`` that ``backend`` means for ``compiled`` and
    ``body``.

    ``"auto"`` is native if the compiled library of the model and the body can be had (cached,
    or built by a working C compiler), otherwise scipy, saying so once per process on the logger
    ``brachistochrone``; a library that a working compiler fails to build is an error.
    """
    global _warned
    if backend not in BACKENDS:
        raise ValueError(
            f"backend: {backend!r} is not one of auto, native, scipy (auto: native if a C "
            "compiler works or the library is cached, else scipy)"
        )
    if backend != "auto":
        return backend
    try:
        native_rolling(compiled, body)  # build or load it now: one that does not load counts too
        return "native"
    except native.NativeBuildError:
        problem = native.compiler_problem()
        if problem is None:  # a compiler works: the build failed for a reason to fix
            raise
    if not _warned:
        _warned = True
        logging.getLogger("brachistochrone").warning(
            "warning: no working C compiler (%s): the rolling on the centrodes uses scipy's "
            "solve_ivp; install gcc or set $CC for the native integrator",
            problem,
        )
    return "scipy"


def native_rolling(compiled: CompiledModel, body: DescribedBody):
    """The compiled rolling of ``body`` on the centrodes of ``compiled``'s extremals."""
    return body.code.native(compiled._c_model())


def roll_extremal(
    result,
    compiled: CompiledModel,
    params,
    body: DescribedBody,
    backend: str = "auto",
    sigma_dot0: float = 1.0,
) -> RolledMotion:
    """Roll ``body`` (the system's real body) on the centrodes of the solved ``result``.

    ``params`` gives the model's parameter vector (``params.physical``); ``backend`` is
    ``"auto"``, ``"native"`` or ``"scipy"`` (see the module docstring and
    :func:`rolling_backend`); both give a :class:`~.rolled_motion.RolledMotion` with the same
    meaning, whose ``curves`` are the extremal's.
    """
    if rolling_backend(backend, compiled, body) == "scipy":
        return roll(extremal_curves(result, compiled, params), body, sigma_dot0)
    return _roll_native(result, compiled, params, body, sigma_dot0)


def _roll_native(result, compiled, params, body: DescribedBody, sigma_dot0: float) -> RolledMotion:
    """The rolling system of ``rolling.c`` from ``sigma = 0`` (see the module docstring)."""
    integrator = native_rolling(compiled, body)
    model_par = np.array(params.physical, dtype=float)
    par = np.concatenate([model_par, np.array(body.par, dtype=float)])
    curves = extremal_curves(result, compiled, params, integrator)
    branch = Branch(curves)
    s0, s1 = (float(v) for v in curves.span)
    if not sigma_dot0 > 0:
        return failed(f"sigma_dot0 = {sigma_dot0!r} is not positive", curves, body, branch)
    y0 = np.array(result.sol(s0), dtype=float)
    y0[SIGMA] = s0  # the extremal's time is the rolling parameter
    jet0 = jet_pairs(integrator.jets(y0[:, None], model_par)[:, 0].tolist())
    u0 = body.kinetic_speed(jet0, s0, branch, sigma_dot0)
    t_max = horizon(curves, body)
    shot = integrator.integrate(
        par,
        0.0,
        t_max,
        np.concatenate([y0, [u0, 0.0]]),
        rtol=REALIZATION_RTOL,
        atol=REALIZATION_ATOL,
        guard_index=SIGMA,
        guard=s1,
        max_steps=ROLLING_MAX_STEPS,
        dense=True,
    )
    if shot.status == native.NONFINITE:
        message = f"arithmetic failure in the rolling equation at t = {shot.t:.6g} s"
        return failed(message, curves, body, branch, shot.nfev)
    if shot.status not in (native.OK, native.GUARD):
        message = f"integration failed at t = {shot.t:.6g} s: {shot.message}"
        return failed(message, curves, body, branch, shot.nfev)
    if shot.status == native.OK:
        message = (
            f"neither arrived nor stalled by the horizon t = {t_max:.6g} s "
            f"(sigma = {shot.y[SIGMA]:.6g} of {s1:.6g})"
        )
        return failed(message, curves, body, branch, shot.nfev)
    t_end, status = _terminal_event(shot, s1, integrator.nmodel)
    rows = [SIGMA, integrator.nmodel, integrator.nmodel + 1]  # sigma, u, w

    def rolled(t):
        return shot.sol(t)[rows]

    trace = curve_trace(curves, rolled)  # evaluated on the case's curves at the rolled sigma
    return conclude(curves, body, branch, trace, status, t_end, shot.nfev, REALIZATION_TABLE_POINTS)


def _terminal_event(shot, sigma_end: float, u_index: int) -> tuple[float, int]:
    """``(t, status)`` of the first terminal event in the last step: 0 the arrival
    (``sigma`` rises to ``sigma_end``), 1 the stall (``u`` falls to 0)."""
    sol = shot.sol
    t_old, x_old, x_new = float(sol.t_old[-1]), sol.y_old[-1], shot.y
    events = []
    if x_old[SIGMA] - sigma_end <= 0.0 <= x_new[SIGMA] - sigma_end:
        events.append((lambda t: sol(t)[SIGMA] - sigma_end, 0))
    if x_old[u_index] >= 0.0 >= x_new[u_index]:
        events.append((lambda t: sol(t)[u_index], 1))
    roots = [
        (find_zero(g, t_old, shot.t, xtol=EVENT_XTOL, rtol=EVENT_XTOL), status)
        for g, status in events
    ]
    return min(roots)
