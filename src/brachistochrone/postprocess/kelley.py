r"""Kelley's necessary condition for the first-order singular controls (eq. 39).

Sign convention. The Hamilton-Pontryagin function is ``H = -1 + lambda . f`` (eq. 20): the cost
multiplier is ``lambda0 = -1`` and the optimal control *maximises* ``H`` (Pontryagin's maximum
principle). Along the singular arc ``H^a = 0`` and, since ``{H^1, H^2} = 0`` identically
(checked by :mod:`.derivation`), ``dH^a/dt = {H^a, H0}`` does not contain ``u``; the second
derivative is affine in it,

.. math:: \frac{d^2 H^a}{dt^2} = \{\{H^a, H_0\}, H_0\} + K_{ab}\,u_b,
          \qquad K_{ab} = \frac{\partial}{\partial u_b}\frac{d^2 H^a}{dt^2}
          = \{\{H^a, H_0\}, H^b\}.

For a maximum principle the generalized Legendre-Clebsch (Kelley) condition of order one is
``(-1)^1 K <= 0`` (eq. 39), i.e. ``K`` positive semidefinite; the paper (after its ref. [10])
asks for ``K`` positive definite, the strict form checked here. Eq. (39) as printed sums the
entries, ``-sum_ab K_ab <= 0``, which is ``(1, 1) K (1, 1)^T >= 0`` and follows from the
matrix form; it is reported too.

``K`` is symmetric: the Jacobi identity with ``{H^1, H^2} = 0`` gives
``{{H^1, H0}, H^2} = {{H^2, H0}, H^1}``. Numerically the two differ by round-off only; the
eigenvalues are those of the symmetric part ``(K + K^T) / 2`` (``x^T K x > 0`` for all
``x != 0`` exactly when its smallest eigenvalue is positive), and the asymmetry is reported.
``K`` is taken from the generated ``kelley`` function (the automated derivation), never retyped.
Units: ``H`` is dimensionless, so ``K`` is in ``N^-2 s^-2``.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

#: ``K`` counts as positive definite where its smallest eigenvalue exceeds this fraction of
#: the largest eigenvalue magnitude along the trajectory: the generated ``K`` carries relative
#: round-off of ~1e-13 (its measured asymmetry is <= 4e-10 relative), so anything below 1e-9 of
#: the scale is indistinguishable from zero and does not count as positive.
EIGENVALUE_FLOOR = 1e-9


class KelleyError(RuntimeError):
    """Kelley's condition fails on a solved case; the message says where."""


def kelley_matrix(compiled, y, par) -> np.ndarray:
    """``K`` of eq. (39) on states ``y`` (shape ``(9, n)``), as an array ``(2, 2, n)``."""
    K11, K12, K21, K22, _b1, _b2 = compiled.along("kelley", y, par)
    return np.array([[K11, K12], [K21, K22]])


def eigenvalues(K) -> tuple[np.ndarray, np.ndarray]:
    """Smallest and largest eigenvalue of the symmetric part of ``K`` (shape ``(2, 2, n)``).

    Closed form for 2x2: ``tr/2 -+ sqrt(((K11 - K22)/2)^2 + s^2)`` with ``s = (K12 + K21)/2``.
    """
    half_trace = (K[0, 0] + K[1, 1]) / 2
    radius = np.hypot((K[0, 0] - K[1, 1]) / 2, (K[0, 1] + K[1, 0]) / 2)
    return half_trace - radius, half_trace + radius


@dataclass(frozen=True)
class KelleyCheck:
    """Verdict of Kelley's condition on one sampled trajectory."""

    positive_definite: bool  # eig_min > EIGENVALUE_FLOOR * scale at every sample
    eig_min: float  # smallest eigenvalue over the samples [N^-2 s^-2]
    t_eig_min: float  # where it occurs [s]
    eig_max: float  # largest eigenvalue over the samples [N^-2 s^-2]
    eq39_sum_min: float  # min over samples of sum_ab K_ab (eq. 39 needs >= 0)
    max_relative_asymmetry: float  # max |K12 - K21| / max(|K12|, |K21|)
    floor: float  # EIGENVALUE_FLOOR * scale used for the verdict
    samples: int

    def as_dict(self) -> dict:
        return asdict(self)


def check(t, K) -> KelleyCheck:
    """Kelley's condition (eq. 39) on samples ``t`` of ``K`` (shape ``(2, 2, n)``)."""
    t = np.asarray(t, dtype=float)
    lo, hi = eigenvalues(K)
    scale = float(np.max(np.abs(np.concatenate([lo, hi]))))
    floor = EIGENVALUE_FLOOR * scale
    off = np.maximum(np.abs(K[0, 1]), np.abs(K[1, 0]))
    with np.errstate(divide="ignore", invalid="ignore"):
        asym = np.where(off > 0, np.abs(K[0, 1] - K[1, 0]) / off, 0.0)
    i = int(np.argmin(lo))
    return KelleyCheck(
        positive_definite=bool(np.all(np.isfinite(lo)) and np.all(lo > floor)),
        eig_min=float(lo[i]),
        t_eig_min=float(t[i]),
        eig_max=float(np.max(hi)),
        eq39_sum_min=float(np.min(K.sum(axis=(0, 1)))),
        max_relative_asymmetry=float(np.max(asym)),
        floor=floor,
        samples=int(t.size),
    )


def require(result: KelleyCheck, case: str) -> None:
    """Raise :class:`KelleyError` unless ``K`` is positive definite at every sample."""
    if not result.positive_definite:
        raise KelleyError(
            f"case E0={case}: Kelley's condition (eq. 39) fails: the smallest eigenvalue of K "
            f"is {result.eig_min:.6g} N^-2 s^-2 at t = {result.t_eig_min:.9g} s "
            f"(needs > {result.floor:.3g}; {result.samples} samples)"
        )
