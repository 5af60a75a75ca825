"""Brent's methods for a function of one variable: a bounded minimum, a bracketed zero, and
the sharp minima of a sampled function refined by the first.

:func:`minimize_bounded` (golden section + parabolas) has the algorithm and the arithmetic of
:func:`scipy.optimize.minimize_scalar` with ``method="bounded"``
(``scipy.optimize._optimize._minimize_scalar_bounded``, BSD-3-Clause, Copyright (c) 2001-2002
Enthought, Inc. 2003, SciPy Developers), statement for statement, so the results are the same
to the last bit (``tests/test_extrema.py`` checks it against scipy). :func:`find_zero` is
Brent's zero finder (bisection, secant and inverse quadratic interpolation, R. P. Brent,
*Algorithms for Minimization without Derivatives*, 1973, ch. 4) with the tolerance of
:func:`scipy.optimize.brentq` (``xtol + rtol |x|``); ``tests/test_brent_zero.py`` checks that
it finds scipy's zeros within that tolerance (nearly always to the last bit). They are kept
here because they are all the solve, analysis and realization jobs need of ``scipy.optimize``,
whose import costs those short jobs a large part of their run time.
"""

from __future__ import annotations

from dataclasses import dataclass
from math import sqrt

import numpy as np


@dataclass(frozen=True)
class BoundedMinimum:
    """``x`` and ``fun = f(x)`` at the minimum found; ``status`` 0 converged, 1 ``maxiter``
    evaluations reached, 2 a NaN was met; ``nfev`` evaluations of ``f``."""

    x: float
    fun: float
    status: int
    nfev: int

    @property
    def success(self) -> bool:
        return self.status == 0


def minimize_bounded(func, bounds, xatol: float = 1e-5, maxiter: int = 500) -> BoundedMinimum:
    """Minimise ``func`` on the interval ``bounds = (x1, x2)`` to the absolute tolerance
    ``xatol`` in ``x``, with at most ``maxiter`` evaluations (scipy's defaults)."""
    x1, x2 = bounds
    if not (np.isfinite(x1) and np.isfinite(x2)):
        raise ValueError("Optimization bounds must be finite scalars.")
    if x1 > x2:
        raise ValueError("The lower bound exceeds the upper bound.")
    flag = 0
    sqrt_eps = sqrt(2.2e-16)
    golden_mean = 0.5 * (3.0 - sqrt(5.0))
    a, b = x1, x2
    fulc = a + golden_mean * (b - a)
    nfc, xf = fulc, fulc
    rat = e = 0.0
    x = xf
    fx = func(x)
    num = 1
    fu = np.inf

    ffulc = fnfc = fx
    xm = 0.5 * (a + b)
    tol1 = sqrt_eps * np.abs(xf) + xatol / 3.0
    tol2 = 2.0 * tol1

    while np.abs(xf - xm) > (tol2 - 0.5 * (b - a)):
        golden = 1
        # Check for parabolic fit
        if np.abs(e) > tol1:
            golden = 0
            r = (xf - nfc) * (fx - ffulc)
            q = (xf - fulc) * (fx - fnfc)
            p = (xf - fulc) * q - (xf - nfc) * r
            q = 2.0 * (q - r)
            if q > 0.0:
                p = -p
            q = np.abs(q)
            r = e
            e = rat

            # Check for acceptability of parabola
            if (np.abs(p) < np.abs(0.5 * q * r)) and (p > q * (a - xf)) and (p < q * (b - xf)):
                rat = (p + 0.0) / q
                x = xf + rat

                if ((x - a) < tol2) or ((b - x) < tol2):
                    si = np.sign(xm - xf) + ((xm - xf) == 0)
                    rat = tol1 * si
            else:  # do a golden-section step
                golden = 1

        if golden:  # do a golden-section step
            if xf >= xm:
                e = a - xf
            else:
                e = b - xf
            rat = golden_mean * e

        si = np.sign(rat) + (rat == 0)
        x = xf + si * np.maximum(np.abs(rat), tol1)
        fu = func(x)
        num += 1

        if fu <= fx:
            if x >= xf:
                a = xf
            else:
                b = xf
            fulc, ffulc = nfc, fnfc
            nfc, fnfc = xf, fx
            xf, fx = x, fu
        else:
            if x < xf:
                a = x
            else:
                b = x
            if (fu <= fnfc) or (nfc == xf):
                fulc, ffulc = nfc, fnfc
                nfc, fnfc = x, fu
            elif (fu <= ffulc) or (fulc == xf) or (fulc == nfc):
                fulc, ffulc = x, fu

        xm = 0.5 * (a + b)
        tol1 = sqrt_eps * np.abs(xf) + xatol / 3.0
        tol2 = 2.0 * tol1

        if num >= maxiter:
            flag = 1
            break

    if np.isnan(xf) or np.isnan(fx) or np.isnan(fu):
        flag = 2
    return BoundedMinimum(x=xf, fun=fx, status=flag, nfev=num)


#: Relative tolerance of :func:`find_zero`: scipy's brentq default and least value, 4 ulp.
ZERO_RTOL = 4 * float(np.finfo(float).eps)


def find_zero(
    func, a: float, b: float, xtol: float = 2e-12, rtol: float = ZERO_RTOL, maxiter: int = 100
) -> float:
    """A zero of ``func`` in ``[a, b]``, where ``func(a)`` and ``func(b)`` differ in sign.

    Brent's method: the bracket ``[b, c]`` around the zero shrinks by secant or inverse
    quadratic steps where they fall well inside it and converge fast enough, otherwise by
    bisection; it stops when the bracket is within ``xtol + rtol |b|`` (``b`` the best point).

    Raises
    ------
    ValueError
        If ``func(a)`` and ``func(b)`` have the same sign.
    RuntimeError
        If ``maxiter`` iterations do not reach the tolerance.
    """
    fa, fb = float(func(a)), float(func(b))
    if fa == 0.0:
        return float(a)
    if fb == 0.0:
        return float(b)
    if (fa > 0.0) == (fb > 0.0):
        raise ValueError(f"f(a) = {fa!r} and f(b) = {fb!r} must differ in sign")
    a, b = float(a), float(b)
    c, fc = a, fa
    step = last = b - a
    for _ in range(maxiter):
        if (fb > 0.0) == (fc > 0.0):  # keep the zero between b and c
            c, fc = a, fa
            step = last = b - a
        if abs(fc) < abs(fb):  # b is the best point
            a, b, c = b, c, b
            fa, fb, fc = fb, fc, fb
        tol = 0.5 * (xtol + rtol * abs(b))
        half = 0.5 * (c - b)
        if abs(half) <= tol or fb == 0.0:
            return b
        if abs(last) >= tol and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:  # secant
                p, q = 2.0 * half * s, 1.0 - s
            else:  # inverse quadratic interpolation through a, b, c
                q, r = fa / fc, fb / fc
                p = s * (2.0 * half * q * (q - r) - (b - a) * (r - 1.0))
                q = (q - 1.0) * (r - 1.0) * (s - 1.0)
            if p > 0.0:
                q = -q
            p = abs(p)
            if 2.0 * p < min(3.0 * half * q - abs(tol * q), abs(last * q)):
                last, step = step, p / q  # accept the interpolation
            else:
                step = last = half  # bisect
        else:
            step = last = half  # bisect
        a, fa = b, fb
        b += step if abs(step) > tol else (tol if half > 0.0 else -tol)
        fb = float(func(b))
    raise RuntimeError(f"no zero within {xtol} + {rtol} |x| after {maxiter} iterations")


def refined_minima(func, x, values, xatol: float, prominence: float) -> list[tuple[float, float]]:
    """Local minima of samples ``values = func(x)``, each refined by bounded Brent search.

    Only minima deeper than ``prominence`` (relative to ``max |values|``) than both neighbours
    count: a constant quantity evaluated in floating point has round-off minima everywhere, a
    sharp feature between samples shows as a clear dip at the nearest sample. Each is refined
    on the interval of its two neighbours to ``xatol``; returns ``(x, func(x))`` per minimum
    (the sample itself where the search finds nothing lower).
    """
    values = np.asarray(values, dtype=float)
    if values.size < 3:
        return []
    depth = prominence * float(np.max(np.abs(values)))
    mid = values[1:-1]
    inner = np.flatnonzero((mid < values[:-2] - depth) & (mid < values[2:] - depth)) + 1
    out = []
    for i in inner:
        opt = minimize_bounded(func, (x[i - 1], x[i + 1]), xatol=xatol)
        out.append((float(opt.x), float(opt.fun)) if opt.fun < values[i] else (x[i], values[i]))
    return out
