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

For a described system (:class:`~brachistochrone.core.system.System`) that is not the paper's
disk, ``g = a_ij(q0, t0) p^i`` and the claim (34) are formed with the system's own metric at
the start (:attr:`~brachistochrone.core.system.System.initial_metric`; eqs. 33-34), which need
not be diagonal; the paper's disk is checked as above.

The claim holds when the residual is below :data:`PARALLEL_TOL`;
the ``verdict`` column says so in the words of :mod:`brachistochrone.core.verdicts`.
"""

from __future__ import annotations

import math

import numpy as np

from ..core.params import Params
from ..core.system import System
from ..core.verdicts import verdict
from ..numeric.compiled import CompiledModel
from ..symbolic.export import energy_gradient

#: v(0) counts as parallel to grad_p E when the sine of their angle is below this: costates of
#: an extremal integrated at rtol = 1e-12 carry errors ~1e-10 relative.
PARALLEL_TOL = 1e-8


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
        The columns of ``transversality.csv`` (:data:`brachistochrone.core.catalog.TRANSVERSALITY`)
        except ``model``, ``case`` and ``E0``.
    """
    y0 = [float(v) for v in y0]
    par = params.physical
    _, _, v1, v2 = compiled.scalar.costates(y0, par)
    v = np.array([v1, v2, y0[8]])
    if isinstance(params, System) and params.paper is not None:
        params = params.paper  # the paper's disk: eq. (4)
    if isinstance(params, System):
        a = np.array(params.initial_metric)
        g = a @ np.array(y0[4:7])  # eq. (33): a_ij(q0, t0) p^i
        claim = (v @ np.linalg.inv(a)[:, 2]) / y0[6] * g  # eq. (34)
    else:
        g = np.array(energy_gradient(params.model)(y0[:7], par), dtype=float)
        claim = metric_claim(y0, params)
    tangential = v - (v @ g) / (g @ g) * g
    residual = float(np.linalg.norm(tangential) / np.linalg.norm(v))
    # atan2(|v x g|, v.g), not acos of the cosine: near 0 the cosine is 1 - angle^2/2, so acos
    # cannot resolve an angle below sqrt(2 ulp) = 2.1e-8 rad (1.2e-6 degrees).
    angle = math.atan2(float(np.linalg.norm(np.cross(v, g))), float(v @ g))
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
        "angle_deg": math.degrees(angle),
        "residual": residual,
        "tf_rate_tangential": float(np.linalg.norm(tangential)),
        "claim34_ratio_1": float(v[0] / claim[0]),
        "claim34_ratio_2": float(v[1] / claim[1]),
        "claim34_ratio_3": float(v[2] / claim[2]),
        "verdict": verdict(residual <= PARALLEL_TOL),
    }
