"""Where a solved extremal's normal reaction is least and its friction coefficient largest.

Both are sharp features near the critical energy (~1e-4 s wide): located on a fine grid of
the dense-output interpolant, then refined by bounded Brent minimisation (:mod:`.brent`).

The critical energy is also the zero of ``min_t N`` with ``N = F_N |v_b| = u1 y_b' - u2 x_b'``
(eq. 44 without the division by the base speed): where ``|v_b| > 0``, ``N`` and ``F_N`` have
the same sign at every instant, so ``min_t F_N = 0`` exactly where ``min_t N = 0``, at the same
``t``. ``N`` has no ``1/|v_b|`` (the near-cusp of the fixed centrode that makes ``F_N``
sharp), so its minimum is broad and varies smoothly, nearly linearly, with E0: what a
root-finder in E0 needs (:func:`min_normal_numerator`, :func:`normal_numerator_gradient`).
"""

from __future__ import annotations

import math

import numpy as np

from .brent import minimize_bounded
from .kinematics import fixed_centrode_velocity, friction_coefficient, reactions

#: Minima and maxima over t (of F_N, of |F_T|/F_N) are located to this [s] by bounded Brent.
T_STAR_XTOL = 1e-12

#: Grid on which the minimum of F_N (and the maximum of |F_T|/F_N) is first located before
#: Brent refines it: near the critical energy the minimum is ~1e-4 s wide on t_f ~ 0.35 s, so
#: 20001 points (~2e-5 s apart) put several samples inside it.
SEARCH_GRID = 20001

#: First grid of a sweep's later energies (:func:`tracked_extrema`): the features it locates
#: are at least ~2e-3 s wide below the critical energy (the dip of F_N within 1 N of its
#: minimum: 6.6e-3 s at E0c, 1e-2 s at E0c - 0.3 J, wider below), so 2001 points (~2e-4 s
#: apart) put ten or more in them, and the previous energy's extrema are sampled as well; the
#: fine grid's samples within TRACKED_WINDOW of its best one then decide (the spacings differ
#: by a factor 10, so a window of 15 fine steps either way holds the coarse bracket).
TRACKED_GRID = 2001
TRACKED_WINDOW = 15

#: Grid on which the minimum of N = F_N |v_b| is first located: N is smooth (its minimum is
#: ~0.01 s wide on t_f ~ 0.35 s at the critical energy), so 2001 points put ~50 in it.
NUMERATOR_GRID = 2001

#: Central differences of N in the state: step NUMERATOR_FD_STEP * max(|y_i|, 1), the cube
#: root of the double-precision epsilon (truncation h^2 against round-off eps/h: ~1e-11
#: relative to N's scale), ample for the derivative of a Newton iteration.
NUMERATOR_FD_STEP = 6e-6


def normal_reaction_along(result, compiled, params, t):
    """``(F_T, F_N)`` at times ``t`` of a converged solution (from its dense output)."""
    y = np.atleast_2d(result.sol(np.atleast_1d(t)).T).T
    par = params.physical
    return reactions(y, compiled.along("rhs", y, par), compiled.along("control", y, par))


def search_grid(result, compiled, params):
    """``(t, F_T, F_N)`` on the grid where the extrema are first located (both extrema of a
    solution may share one evaluation)."""
    t = np.linspace(0.0, result.tf, SEARCH_GRID)
    return (t, *normal_reaction_along(result, compiled, params, t))


def tracked_extrema(result, compiled, params, near=()):
    """``((t_star, F_N_min), (t_mu, mu_max))`` as :func:`min_normal_reaction` and
    :func:`max_friction` find them on the fine grid of :func:`search_grid`, for a solution
    whose extrema are known to be near the times ``near`` (the previous energy's, in a sweep),
    at a tenth of the cost.

    Each extremum is first located on :data:`TRACKED_GRID` uniform points with ``near``
    inserted (so a tracked feature is sampled whatever its width); then the fine grid's own
    samples within :data:`TRACKED_WINDOW` fine steps of it are evaluated, and the search of
    the fine grid runs on them: the same best sample, the same Brent bracket, the same result
    to the last bit. Where the best sample of that window lies on its edge (the extremum is
    elsewhere) the whole fine grid is evaluated instead.
    """
    t = np.linspace(0.0, result.tf, TRACKED_GRID)
    inside = [s for s in near if 0.0 < s < result.tf]
    if inside:
        t = np.union1d(t, inside)
    _F_T, F_N = normal_reaction_along(result, compiled, params, t)
    mu = friction_coefficient(_F_T, F_N)
    fine = np.linspace(0.0, result.tf, SEARCH_GRID)
    out = []
    for centre, finder, best in (
        (t[int(np.argmin(F_N))], min_normal_reaction, np.argmin),
        (t[int(np.argmax(mu))], max_friction, lambda v: np.argmax(friction_coefficient(*v))),
    ):
        j = int(np.searchsorted(fine, centre))
        lo, hi = max(j - TRACKED_WINDOW, 0), min(j + TRACKED_WINDOW, fine.size - 1)
        window = (
            fine[lo : hi + 1],
            *normal_reaction_along(result, compiled, params, fine[lo : hi + 1]),
        )
        k = int(best(window[2] if finder is min_normal_reaction else window[1:]))
        on_edge = (k == 0 and lo > 0) or (k == window[0].size - 1 and hi < fine.size - 1)
        grid = search_grid(result, compiled, params) if on_edge else window
        out.append(finder(result, compiled, params, grid))
    return tuple(out)


def min_normal_reaction(result, compiled, params, grid=None):
    """``(t_star, F_N(t_star))``: where and how low the normal reaction gets (``grid``: the
    :func:`search_grid` of this solution, if already evaluated)."""
    t, _F_T, F_N = grid if grid is not None else search_grid(result, compiled, params)
    i = int(np.argmin(F_N))
    lo, hi = t[max(i - 1, 0)], t[min(i + 1, t.size - 1)]
    if i in (0, t.size - 1):
        return float(t[i]), float(F_N[i])
    opt = minimize_bounded(
        lambda s: normal_reaction_along(result, compiled, params, s)[1][0],
        (lo, hi),
        xatol=T_STAR_XTOL,
    )
    return float(opt.x), float(opt.fun)


def max_friction(result, compiled, params, grid=None):
    """``(t, mu_max)``: where and how large ``|F_T| / F_N`` gets along a solution (``grid``:
    the :func:`search_grid` of this solution, if already evaluated)."""
    t, F_T, F_N = grid if grid is not None else search_grid(result, compiled, params)
    mu = friction_coefficient(F_T, F_N)
    i = int(np.argmax(mu))
    if not math.isfinite(mu[i]) or i in (0, t.size - 1):
        return float(t[i]), float(mu[i])

    def negative(s):
        F_T, F_N = normal_reaction_along(result, compiled, params, s)
        return -float(friction_coefficient(F_T, F_N)[0])

    with np.errstate(invalid="ignore"):  # where F_N reaches 0 inside the bracket, mu = inf
        opt = minimize_bounded(negative, (t[i - 1], t[i + 1]), xatol=T_STAR_XTOL)
    return float(opt.x), float(-opt.fun)


def locate_maximum(f, t, values, xatol: float) -> tuple[float, float]:
    """Refine the largest of ``values = f(t)`` (samples on grid ``t``) by bounded Brent search.

    Returns ``(t_max, f(t_max))``; an end-point maximum or a non-finite one is returned as
    sampled.
    """
    i = int(np.argmax(values))
    if i in (0, len(t) - 1) or not np.isfinite(values[i]):
        return float(t[i]), float(values[i])
    opt = minimize_bounded(lambda s: -f(s), (t[i - 1], t[i + 1]), xatol=xatol)
    if -opt.fun < values[i]:
        return float(t[i]), float(values[i])
    return float(opt.x), float(-opt.fun)


def unilateral_constraint(result, compiled, params, at_critical: bool) -> dict:
    """Whether the fixed centrode can realize the motion: ``min_t F_N`` (eq. 44) and a flag.

    The constraint is unilateral: where ``F_N < 0`` it would have to pull and the disk
    detaches, i.e. ``E0`` is above the critical energy. Such a case is kept (the extremal
    exists) but flagged ``above_critical`` with a warning. At the critical case itself
    (``at_critical``) ``min F_N = 0`` to the search tolerance, so its sign carries no
    information.

    Returns
    -------
    dict
        ``F_N_min`` [N], ``t_F_N_min`` [s], ``above_critical`` and ``warnings`` (sentences).
    """
    t_star, f_min = min_normal_reaction(result, compiled, params)
    above = not at_critical and f_min < 0
    warnings = []
    if above:
        warnings.append(
            f"E0 = {result.E0:.9g} J is above the critical energy of model {params.model}: the "
            "normal reaction of the "
            f"fixed centrode reaches min F_N = {f_min:.6g} N < 0 at t = {t_star:.6g} s, so the "
            "unilateral constraint would have to pull and the disk detaches; realizing this "
            "motion needs toothed centrodes (gears), as the paper notes, not rolling ones"
        )
    return {
        "F_N_min": f_min,
        "t_F_N_min": t_star,
        "above_critical": above,
        "warnings": warnings,
    }


def normal_numerator(y, compiled, params) -> np.ndarray:
    """``N = F_N |v_b| = u1 y_b' - u2 x_b'`` [N m/s] on states ``y`` of shape ``(9, n)``."""
    par = params.physical
    xb_dot, yb_dot = fixed_centrode_velocity(y, compiled.along("rhs", y, par))
    u1, u2 = compiled.along("control", y, par)
    return u1 * yb_dot - u2 * xb_dot


def min_normal_numerator(result, compiled, params) -> tuple[float, float]:
    """``(t_N, N(t_N))``: where ``N = F_N |v_b|`` is least along a converged solution (on
    :data:`NUMERATOR_GRID` points of its dense output, refined by bounded Brent)."""
    t = np.linspace(0.0, result.tf, NUMERATOR_GRID)
    values = normal_numerator(result.sol(t), compiled, params)
    i = int(np.argmin(values))
    if i in (0, t.size - 1):
        return float(t[i]), float(values[i])
    opt = minimize_bounded(
        lambda s: float(normal_numerator(result.sol(np.array([s])), compiled, params)[0]),
        (t[i - 1], t[i + 1]),
        xatol=T_STAR_XTOL,
    )
    return float(opt.x), float(opt.fun)


def normal_numerator_gradient(y, compiled, params) -> np.ndarray:
    """``dN/dy`` at one state ``y`` (9 values) by central differences
    (:data:`NUMERATOR_FD_STEP`)."""
    y = np.asarray(y, dtype=float)
    steps = NUMERATOR_FD_STEP * np.maximum(np.abs(y), 1.0)
    probes = np.repeat(y[:, None], 18, axis=1)
    probes[np.arange(9), np.arange(9)] += steps
    probes[np.arange(9), 9 + np.arange(9)] -= steps
    values = normal_numerator(probes, compiled, params)
    return (values[:9] - values[9:]) / (2 * steps)
