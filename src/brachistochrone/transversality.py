r"""Transversality at the initial time (eqs. 28-29, 32-34), evaluated on solved extremals.

At ``t0`` the position and time are fixed (eq. 32), so (28)-(29) reduce to
``v_j(t0) dp^j(t0) = 0`` for every velocity variation that keeps the initial energy (12), i.e.
for every ``dp`` with ``a_ij p^i dp^j = 0`` (eq. 33). That holds if and only if ``v(t0)`` is
parallel to the energy gradient ``grad_p E = a_ij p^i`` (eq. 34 claims it does). We evaluate

* ``v(t0)``: ``v3`` from the reduced state, ``v1, v2`` from the singular surface (eq. 30, the
  generated ``costates``);
* ``g = dE/dp`` at ``t0`` from the model's energy (symbolic gradient);
* the angle between ``v`` and ``g`` and the residual ``|v - (v.g) g / |g|^2| / |v|`` (its sine);
* ``|v_tan|``, the tangential part of ``v``: with the cost multiplier ``lambda0 = -1`` (eq. 20)
  ``v(t0) = -dt_f/dp(t0)``, so ``|v_tan|`` [s per m/s] is the first-order rate at which
  ``t_f`` could be lowered by turning the initial velocity on the energy surface;
* the paper's claim (34), ``v_j = (v_d a^{3d} / p^3) a_ij p^i`` with the metric of eq. (4),
  as the ratio of each side's components.

The claim holds when the residual is below :data:`PARALLEL_TOL`.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import sympy as sp

from .compiled import CompiledModel
from .model import build
from .params import Params

#: v(0) counts as parallel to grad_p E when the sine of their angle is below this: costates of
#: an extremal integrated at rtol = 1e-12 carry errors ~1e-10 relative.
PARALLEL_TOL = 1e-8

COLUMNS = (
    "model",
    "case",
    "E0",
    "p1_0",
    "p2_0",
    "p3_0",
    "v1_0",
    "v2_0",
    "v3_0",
    "grad1",
    "grad2",
    "grad3",
    "angle_deg",
    "residual",
    "tf_rate_tangential",
    "claim34_ratio_1",
    "claim34_ratio_2",
    "claim34_ratio_3",
    "holds",
)


@functools.cache
def _energy_gradient(model: str):
    m = build(model)
    gradient = [sp.diff(m.energy, p) for p in m.x[4:]]
    return sp.lambdify([m.x, m.par], gradient, modules="math")


def metric_claim(y0, params: Params) -> np.ndarray:
    """Right side of eq. (34) as a covector: ``(v_d a^{3d} / p^3) a_ij p^i`` with eq. (4).

    With the diagonal metric ``a = W diag(1, 1, R^2)`` of eq. (4) this is
    ``v3 / (R^2 p3) * (p1, p2, R^2 p3)``.
    """
    p1, p2, p3, v3 = y0[4], y0[5], y0[6], y0[8]
    R = params.R
    return v3 / (R**2 * p3) * np.array([p1, p2, R**2 * p3])


def check_initial(y0, compiled: CompiledModel, params: Params) -> dict:
    """Transversality at ``t0`` of the extremal whose reduced state at ``t = 0`` is ``y0``.

    Parameters
    ----------
    y0 : sequence of 9 floats
        ``(q1, q2, q3, q4, p1, p2, p3, lambda3, v3)`` at ``t = 0``.

    Returns
    -------
    dict
        The entries of :data:`COLUMNS` except ``model``, ``case`` and ``E0``.
    """
    y0 = [float(v) for v in y0]
    par = params.physical
    _, _, v1, v2 = compiled.scalar.costates(y0, par)
    v = np.array([v1, v2, y0[8]])
    g = np.array(_energy_gradient(params.model)(y0[:7], par), dtype=float)
    tangential = v - (v @ g) / (g @ g) * g
    residual = float(np.linalg.norm(tangential) / np.linalg.norm(v))
    cosine = float(np.clip(v @ g / (np.linalg.norm(v) * np.linalg.norm(g)), -1.0, 1.0))
    claim = metric_claim(y0, params)
    return {
        "p1_0": y0[4],
        "p2_0": y0[5],
        "p3_0": y0[6],
        "v1_0": float(v[0]),
        "v2_0": float(v[1]),
        "v3_0": float(v[2]),
        "grad1": float(g[0]),
        "grad2": float(g[1]),
        "grad3": float(g[2]),
        "angle_deg": math.degrees(math.acos(cosine)),
        "residual": residual,
        "tf_rate_tangential": float(np.linalg.norm(tangential)),
        "claim34_ratio_1": float(v[0] / claim[0]),
        "claim34_ratio_2": float(v[1] / claim[1]),
        "claim34_ratio_3": float(v[2] / claim[2]),
        "holds": residual <= PARALLEL_TOL,
    }


@functools.cache
def invariant_weight(model: str) -> sp.Expr:
    """Weight ``c`` of the form ``K = W (p1^2 + p2^2 + c p3^2) / 2`` the controls conserve.

    The control terms of the state equations are ``(u1, u2, -(u1 p1 + u2 p2) / (c p3)) / W``,
    so ``dK/dp . (control terms) = 0``: the controls turn ``p`` on a level set of ``K``.
    ``c = R^2`` makes ``K`` the kinetic energy of eq. (4) (``consistent``); eq. (18) as printed
    has ``c = 1``, so its controls conserve ``|p|^2``, not the energy.
    """
    m = build(model)
    p1, p3 = m.x[4], m.x[6]
    u1 = m.u[0]
    translational = sp.diff(m.f[4], u1)  # 1 / W
    moment = sp.simplify(-sp.diff(m.f[6], u1) * p3 / p1)  # 1 / (W c)
    return sp.simplify(translational / moment)


def impulsive_infimum(E0: float, params: Params, compiled: CompiledModel, z_start, steps=8):
    """``t_f`` when an impulsive control at ``t = 0+`` may first turn ``p`` on its level set of K.

    With unbounded controls the initial velocity can be turned instantly along the level set
    of ``K`` (:func:`invariant_weight`) through ``p(0)``, so the infimum over ``E(p(0)) = E0``
    starts from the largest ``K`` on that energy ellipsoid, ``K* = E0 max(1, c / R^2)``. On a
    level set of ``K`` the singular surface gives ``v || dK/dp``, which is transversality
    there, so the limit is the extremal shot to ``q(0) = 0``, ``K(p(0)) = K*``: reached here by
    continuation in the target ``K`` from the extremal ``z_start = (p(t_f), t_f)`` of E0.
    Where ``c = R^2`` (controls conserve E) it is the extremal itself.
    """
    from scipy.optimize import root

    from .shooting import Shooter, SolveError

    values = dict(zip(build(params.model).par, params.physical, strict=True))
    c = float(invariant_weight(params.model).subs(values))
    ratio = max(1.0, c / params.R**2)
    if ratio == 1.0:
        return float(z_start[3])
    shooter = Shooter(params, compiled, backend="scipy")
    W0 = params.M + 2 * params.m0

    def start_state(z):
        return shooter.integrate(z).y[:, -1]

    def K(y):
        return W0 * (y[4] ** 2 + y[5] ** 2 + c * y[6] ** 2) / 2 + W0 * params.g * y[1]

    z = np.asarray(z_start, dtype=float)
    K_first = K(start_state(z))
    for target in np.linspace(K_first, ratio * E0, steps + 1)[1:]:

        def residual(zz, target=target):
            y = start_state(zz)
            return [y[0] / params.a, y[1] / params.a, y[2], (K(y) - target) / target]

        out = root(residual, z, method="hybr", options={"xtol": 1e-13})
        if not out.success or max(abs(v) for v in out.fun) > 1e-9:
            raise SolveError(f"impulsive infimum at E0 = {E0!r} J: {out.message}")
        z = out.x
    return float(z[3])
