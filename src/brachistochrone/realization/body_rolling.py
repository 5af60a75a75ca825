r"""A described body rolled on a pair of curves: the rolling equation from the generated terms.

The body is the system's real one (its description, :mod:`brachistochrone.core.description`):
its metric ``a(q, t)`` (eq. 3), the partial time derivative ``d_t a``, its active generalized
forces ``F`` (gravity from the potential, the description's forces, the thrust and mass-change
terms of eq. 10) and the covariant forces ``c`` of Lagrange's equations, all generated from the
description (:mod:`brachistochrone.symbolic.rolling_code`, loaded as
:class:`~brachistochrone.numeric.rolling_body.CompiledBody`). Nothing of a particular body is
written here; the geometry (the pose ``(C, phi)``, ``d = C - b`` and ``phi'`` from the curves'
jets) is that of :func:`.rolling.pose`.

The 1-DOF equation
------------------
On the curves the pose is ``q = Q(sigma)`` with ``Q' = phi' V``, ``V = (-d_y, d_x, 1)``
(``v_C = omega J d``: the contact is the instantaneous centre). So ``q' = omega V`` with
``omega = phi' sigma_dot`` and ``T = 1/2 q'^T a q' = 1/2 K omega^2``, ``K = V^T a V`` (the
inertia about the contact, generalized). The kinetic speed ``u = sign(phi') sqrt(K) omega`` has
``T = u^2 / 2``; Lagrange's equations ``a q'' + G(q', q') + (d_t a) q' = F + R``, with the
reaction ``R`` of the track doing no work (``V . R = 0``), give
``dT/dt = q' . F - 1/2 q'^T (d_t a) q'`` (:mod:`brachistochrone.symbolic.rolling_code`), i.e.

.. math::
    \dot\sigma = \frac{u}{|\varphi'| \sqrt K}, \qquad
    \dot u = \operatorname{sign}(\varphi') \frac{V\cdot F}{\sqrt K}
             - \frac{u}{2}\, \frac{V^T (\partial_t a) V}{K},

regular where ``u`` passes through zero. Where the body is the paper's disk this is the
equation of the disk written by hand (``K = W (|d|^2 + rho^2)``, ``u = sqrt(W) u_disk``),
the test fixture ``tests/rolling_fixture.py``, which checks it so.

Reaction. ``omega = sign u / sqrt K``, so ``omega_dot = sign (u_dot / sqrt K - u K_dot /
(2 K^{3/2}))`` with ``K_dot = 2 V^T a V_dot + V^T a' V`` (``a'`` the total derivative along the
motion, generated), ``V_dot = (-d_dot_y, d_dot_x, 0)``, ``d_dot = v_C - b' sigma_dot``. Then
``q'' = omega_dot V + omega V_dot`` and the generalized reaction is the residual of Lagrange's
equations, ``R = a q'' - c(q, q', t)``: the force on C is ``(R_1, R_2)``, resolved on the base
tangent as eq. (44) (``F_T``, ``F_N``), and ``V . R = R_3 + d x (R_1, R_2)`` (the moment about
the contact) vanishes if the 1-DOF equation is right: its residual is reported.

Energy. ``E = T + Pi = u^2 / 2 + Pi(q, t)``; ``E' = q' . N - 1/2 q'^T (d_t a) q' + d_t Pi`` with
``N = F + grad Pi`` the non-potential forces; the right-hand side is integrated alongside
(``w``) and ``E - E(0) - w`` is the balance reported.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..numeric.rolling_body import CompiledBody
from .rolling import Branch, _cross, contact_state, pose


def _form(B: dict, m: str, v, w):
    """``v^T M w`` for the symmetric matrix ``M`` whose entries are ``B[m + "11"]``, ..."""
    m11, m12, m13 = B[m + "11"], B[m + "12"], B[m + "13"]
    m22, m23, m33 = B[m + "22"], B[m + "23"], B[m + "33"]
    return (
        v[0] * (m11 * w[0] + m12 * w[1] + m13 * w[2])
        + v[1] * (m12 * w[0] + m22 * w[1] + m23 * w[2])
        + v[2] * (m13 * w[0] + m23 * w[1] + m33 * w[2])
    )


@dataclass(frozen=True)
class DescribedBody:
    """A described body at given parameter values, as the rolling asks it.

    Attributes
    ----------
    code : CompiledBody
        Its generated rolling terms.
    par : tuple of float
        The values of ``code.parameters``.
    depletion_time : float
        When a point's mass runs out [s] (the horizon of the rolling is cut there).
    """

    code: CompiledBody
    par: tuple
    depletion_time: float = math.inf

    def kinetic_speed(self, jet, sigma, branch: Branch, sigma_dot: float, t: float = 0.0):
        """``u = sqrt(K) |phi'| sigma_dot`` (``T = u^2 / 2``) at one ``sigma``."""
        C, phi, d, dphi = pose(jet, sigma, branch)
        V = (-d[1], d[0], 1.0)
        B = self.code.terms(t, (C[0], C[1], phi), (0.0, 0.0, 0.0), self.par)
        return float(sigma_dot * abs(dphi) * math.sqrt(_form(B, "a", V, V)))

    def points(self, C, phi) -> dict:
        """``{name: (x, y)}`` of the description's points at poses ``(C, phi)`` (arrays)."""
        return self.code.points((C[0], C[1], phi), self.par)

    def motion_at(self, t, sigma, u, jet, branch: Branch) -> dict:
        """Everything at ``(t, sigma, u)`` given the curves' jets there (floats or arrays;
        the keys of the hand-written body's of ``tests/rolling_fixture.py``; see the module
        docstring)."""
        b1 = jet[1]
        C, phi, d, dphi = pose(jet, sigma, branch)
        q = (C[0], C[1], phi)
        V = (-d[1], d[0], 1.0 + 0.0 * d[0])
        zero = 0.0 * d[0]
        sign = np.sign(dphi)
        B0 = self.code.terms(t, q, (zero, zero, zero), self.par)
        K = _form(B0, "a", V, V)
        root = np.sqrt(K)
        omega = sign * u / root
        sigma_dot = u / (np.abs(dphi) * root)
        p = (omega * V[0], omega * V[1], omega * V[2])
        B = self.code.terms(t, q, p, self.par)
        VF = V[0] * B["F1"] + V[1] * B["F2"] + V[2] * B["F3"]
        Vat = _form(B, "at", V, V)
        u_dot = sign * VF / root - 0.5 * u * Vat / K
        v_C = (p[0], p[1])
        d_dot = (v_C[0] - b1[0] * sigma_dot, v_C[1] - b1[1] * sigma_dot)
        V_dot = (-d_dot[1], d_dot[0], zero)
        K_dot = 2 * _form(B, "a", V, V_dot) + _form(B, "ad", V, V)
        omega_dot = sign * (u_dot / root - 0.5 * u * K_dot / (K * root))
        acc = tuple(omega_dot * V[i] + omega * V_dot[i] for i in range(3))
        a = ((B["a11"], B["a12"], B["a13"]), (B["a12"], B["a22"], B["a23"]))
        a += ((B["a13"], B["a23"], B["a33"]),)
        R = tuple(
            a[i][0] * acc[0] + a[i][1] * acc[1] + a[i][2] * acc[2] - B[f"c{i + 1}"]
            for i in range(3)
        )
        power = p[0] * B["N1"] + p[1] * B["N2"] + p[2] * B["N3"]
        return contact_state(
            (R[0], R[1]),
            b1,
            C=C,
            phi=phi,
            dphi=dphi,
            sigma_dot=sigma_dot,
            u_dot=u_dot,
            omega=omega,
            v_C=v_C,
            moment_residual=R[2] + _cross(d, (R[0], R[1])),
            energy=u**2 / 2 + B["Pi"],
            energy_rate=power - 0.5 * omega**2 * Vat + B["Pi_t"],
        )
