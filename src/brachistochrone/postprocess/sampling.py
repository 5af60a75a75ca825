"""Time grids that resolve sharp features: a uniform grid refined by bisection where needed.

Near the critical energy the fixed centrode has an almost-cusp: its tangent turns by ~180
degrees within ~1e-4 s, so ``F_T`` and ``F_N`` (the control resolved on that tangent, eq. 44)
change within fractions of a millisecond, and ``|F_T| / F_N`` grows by decades where ``F_N``
touches zero. A uniform grid either misses these or is huge; instead each interval of a
uniform grid is bisected until every monitored quantity changes by less than its allowed step
between neighbouring samples.
"""

from __future__ import annotations

import numpy as np


def refine(t, evaluate, steps, max_rounds: int, extra=()) -> np.ndarray:
    """Bisect the intervals of grid ``t`` until monitored quantities vary slowly.

    Parameters
    ----------
    t : array_like
        Initial grid, ascending.
    evaluate : callable
        ``evaluate(t) -> array (m, n)`` of the ``m`` monitored quantities on times ``t``.
    steps : sequence of m floats
        Largest allowed change of each quantity between neighbouring samples. Where a
        quantity is not finite at either end of an interval it does not ask for refinement.
    max_rounds : int
        Bisection rounds at most (each halves the intervals that are still too coarse), so the
        finest spacing is ``min(diff(t)) / 2**max_rounds``.
    extra : sequence of float
        Times inserted before refining (e.g. located extrema).

    Returns
    -------
    ndarray
        The refined grid, ascending, without duplicates; it contains ``t`` and ``extra``.
    """
    grid = np.unique(np.concatenate([np.asarray(t, dtype=float), np.asarray(extra, float)]))
    limit = np.asarray(steps, dtype=float)[:, None]
    for _ in range(max_rounds):
        values = np.atleast_2d(evaluate(grid))
        with np.errstate(invalid="ignore"):
            jump = np.abs(np.diff(values, axis=1))
        coarse = np.any(np.isfinite(jump) & (jump > limit), axis=0)
        if not coarse.any():
            break
        mid = 0.5 * (grid[:-1][coarse] + grid[1:][coarse])
        grid = np.unique(np.concatenate([grid, mid]))
    return grid
