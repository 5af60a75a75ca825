"""Every numerical constant of the package's methods, in one place, each with its reason.

Grouped by method: integration, Newton, cold start and continuation, critical energy and the
extrema along a solution, Kelley's condition, the paper's claims, transversality, the direct
method. The test suite's own tolerances are in ``tests/conftest.py``.
"""

import sys

# -- backward integration (DOP853) -------------------------------------------------------------

#: The relative and absolute tolerances of the backward integration are configuration
#: (``solver.rtol``, ``solver.atol``); their defaults are in :mod:`.defaults`.

#: The singular-surface formulas divide by p3 (eqs. 15, 17, 30, 31, 38); the integration stops
#: when |p3| falls below this [rad/s], far below any value on a solved extremal (>0.3 rad/s).
P3_GUARD = 1e-8

#: Step limit of one compiled backward integration: a converged extremal takes ~35 DOP853 steps
#: at rtol 1e-12; a Newton trial that needs 30 times more is far off the extremal (and would cost up
#: to seconds per shot), so it fails fast instead.
MAX_STEPS = 1_000

# -- Newton on the shooting residuals ------------------------------------------------------------

#: Shooting converges when every boundary residual (q1, q2 in units of a, q3 in rad, and the
#: energy residual relative to E0) is at or below this: far below the paper's printed 6 digits,
#: and attainable because the residual map is evaluated with a fixed integration.
RESIDUAL_TOL = 1e-10

#: Newton iteration cap: from a continuation predictor 2-4 iterations suffice; 40 covers a
#: cold start from the crude physical guess.
MAX_NEWTON_ITER = 40

#: Backtracking line search: a step is accepted when it lowers |r| by at least this fraction
#: of the step length (Armijo's sufficient decrease, the usual 1e-4), and the step is halved at
#: most down to NEWTON_MIN_STEP (ten halvings; a Newton direction that needs more is useless).
NEWTON_SUFFICIENT_DECREASE = 1e-4
NEWTON_MIN_STEP = 1.0 / 1024

#: Relative forward-difference step of the shooting Jacobian (scipy backend): ~sqrt of the
#: integration noise (1e-12 relative), so truncation and noise errors are balanced at ~1e-6;
#: unknowns smaller than FD_STEP_FLOOR (in their units: m/s, rad/s, s) are perturbed as if
#: they were that large, so that a near-zero unknown still gets a step above the noise.
FD_STEP = 1e-6
FD_STEP_FLOOR = 0.1

#: t_f must agree to this [s] when rtol and atol are halved (the promise of the replication).
TF_HALVING_TOL = 1e-9

# -- cold start and continuation in E0 -----------------------------------------------------------

#: The straight-line guess is tried at E0 * 2**j for j = 0..ANCHOR_DOUBLINGS (256 E0 at most:
#: from 1 J the ladder reaches the energies where kinetic energy dominates), each with at most
#: ANCHOR_NEWTON_ITER Newton iterations (a guess that needs more is in the wrong basin).
ANCHOR_DOUBLINGS = 8
ANCHOR_NEWTON_ITER = 25

#: Continuation steps in log E0: at most log(CONTINUATION_MAX_RATIO) (a factor 1.5 keeps the
#: secant predictor within Newton's basin on every default case), lengthened by the factor
#: CONTINUATION_GROWTH after an easy step, halved after a failed one, and given up below
#: log(CONTINUATION_MIN_RATIO) (a step of 1e-6 relative in E0 that still fails means the
#: extremal ends there).
CONTINUATION_MAX_RATIO = 1.5
CONTINUATION_MIN_RATIO = 1.0 + 1e-6
CONTINUATION_GROWTH = 1.5

#: Continuation in E0: a Newton solve from the secant predictor that has not converged after
#: this many iterations is abandoned and the step halved (converging ones take 3-8 on the
#: default and k = 0 ... 1 kg/s cases; a failing one used to spend 15 iterations with ~100
#: line-search shots before the step was halved). The step grows only after solves that took
#: at most CONTINUATION_EASY_ITER iterations, so it does not oscillate across the boundary
#: of the predictor's basin.
CONTINUATION_NEWTON_ITER = 10
CONTINUATION_EASY_ITER = 4

# -- critical energy and extrema along a solution -----------------------------------------------

#: Critical energy: root of min_t F_N(E0) = 0 located to this [J], well below the paper's
#: printed 1e-3 J (absolute), and to 4 machine epsilons relative (Brent's finest); and the
#: minimum over t located to this [s].
CRITICAL_ENERGY_XTOL = 1e-9
CRITICAL_ENERGY_RTOL = 4 * sys.float_info.epsilon
T_STAR_XTOL = 1e-12

#: The upward bracketing of the critical energy gives up above this energy [J]: at 1e4 J the
#: disk crosses 0.7 m in ~20 ms, far beyond any energy where the constraint still pushes.
CRITICAL_E_MAX = 1e4

#: Grid on which the minimum of F_N (and the maximum of |F_T|/F_N) is first located before
#: Brent refines it: near the critical energy the minimum is ~1e-4 s wide on t_f ~ 0.35 s, so
#: 20001 points (~2e-5 s apart) put several samples inside it.
SEARCH_GRID = 20001

# -- Kelley's condition (eq. 39) -----------------------------------------------------------------

#: ``K`` counts as positive definite where its smallest eigenvalue exceeds this fraction of
#: the largest eigenvalue magnitude along the trajectory: the generated ``K`` carries relative
#: round-off of ~1e-13 (its measured asymmetry is <= 4e-10 relative), so anything below 1e-9 of
#: the scale is indistinguishable from zero and does not count as positive.
EIGENVALUE_FLOOR = 1e-9

# -- the paper's claims --------------------------------------------------------------------------

#: ``min_t F_N`` counts as zero when below this fraction of the case's largest ``F_N``. The
#: critical energy is located to 1e-9 J and ``d(min F_N)/dE0`` is ~ -30 N/J there, and the
#: critical case is re-solved and re-integrated, which moves ``min F_N`` by ~1e-6 N (~1e-9 of
#: the ~770 N scale); 1e-6 of the scale (< 1 mN) keeps a wide margin and stays five orders
#: below the next case of Table 1 (64 N at 201 J).
ZERO_REACTION_REL_TOL = 1e-6

#: "Grows without bound" needs ``|F_T|`` to stay away from zero where ``F_N -> 0``, so that
#: ``|F_T| / F_N`` diverges like ``1 / F_N``: at least this fraction of the case's largest F_N.
TANGENTIAL_FRACTION = 0.1

#: Normalised times ``s = t / t_f`` on which the curves F_N of neighbouring energies are
#: compared (1e-3 of the motion apart: finer than any feature but the near-cusp).
COMPARISON_POINTS = 1001

#: A regenerated Table 1 cell passes when it is within this many units of the paper's last
#: printed digit. Not half a unit: the paper's solver was accurate to ~1e-6, so a correct value
#: can sit up to ~0.7 of a last digit away from a printed one.
MAX_LAST_DIGIT_UNITS = 1.0

# -- transversality at t0 (eqs. 28-34) -----------------------------------------------------------

#: v(0) counts as parallel to grad_p E when the sine of their angle is below this: costates of
#: an extremal integrated at rtol = 1e-12 carry errors ~1e-10 relative.
PARALLEL_TOL = 1e-8

#: Limit of impulsive initial controls: continuation in the target level K in this many steps
#: (each a Powell hybrid root solve to IMPULSIVE_XTOL relative, accepted when every residual is
#: at or below IMPULSIVE_RESIDUAL_TOL, a decade above the shooting's RESIDUAL_TOL since the
#: scipy backend's forward differences are used).
IMPULSIVE_STEPS = 8
IMPULSIVE_XTOL = 1e-13
IMPULSIVE_RESIDUAL_TOL = 1e-9

# -- direct method (Radau collocation + IPOPT) ----------------------------------------------------

#: Collocation degree (Radau IIA, 3 nodes per interval: order 5 on smooth arcs).
DIRECT_DEGREE = 3
#: Intervals of the first, uniform mesh: enough for IPOPT to find the basin from the generic
#: guess on every default case (coarser meshes can converge to spurious stationary points).
DIRECT_INITIAL_INTERVALS = 40
#: Mesh refinement stops when t_f changes by at most this between levels [s]: the 1e-6 s
#: precision of the paper's Table 1 with a margin of ten.
DIRECT_TF_TOL = 1e-7
#: Intervals with an estimated local error above this fraction of the largest one are bisected.
DIRECT_SPLIT_FRACTION = 0.25
#: Intervals with an estimated local error below this are never bisected (state units).
DIRECT_DEFECT_TOL = 1e-9
#: Refinement gives up after this many levels or this many intervals.
DIRECT_MAX_LEVELS = 24
DIRECT_MAX_INTERVALS = 2000
#: Homotopy on the first mesh: solve with the penalty ``eps t_f int |u / u_ref|^2 dt`` for these
#: eps in turn, each warm-starting the next, the last zero (the true problem). From the generic
#: guess the penalised problem's basin is wide; without it, or with steps coarser than a
#: decade, IPOPT ends in poor local minima on some cases (seen at E0 = 30 J).
DIRECT_PENALTY_HOMOTOPY = (1.0, 1e-1, 1e-2, 1e-3, 1e-4, 0.0)
#: A refined level whose t_f rises by more than the last change (and this many DIRECT_TF_TOL)
#: has jumped to another local minimum of the NLP: refinement stops at the level before it.
DIRECT_JUMP_FACTOR = 10
#: IPOPT convergence tolerance (scaled NLP error): far below DIRECT_TF_TOL so that the NLP
#: error does not blur the mesh convergence; and its iteration cap.
DIRECT_NLP_TOL = 1e-10
DIRECT_NLP_MAX_ITER = 3000
#: Bounds of t_f in the NLP [s]: from 1 ms to (just below) the depletion time m0/k, where the
#: mass of the points would vanish.
DIRECT_TF_MIN = 1e-3
DIRECT_TF_DEPLETION_FRACTION = 0.999
#: Direct and indirect t_f agree when they differ by at most this [s]: the mesh-convergence
#: tolerance DIRECT_TF_TOL with a margin for the discretisation error.
DIRECT_AGREE_TOL = 1e-6

# -- realization by centrodes (rolling the real disk on its centrodes) ---------------------------

#: Relative and absolute tolerance of the rolled integration (DOP853). The states are of order
#: one (sigma ~ 0.3-0.9 s, u ~ 2-4 m/s, the work w ~ 10-100 J); at 1e-12 the rolled time is
#: accurate to ~1e-12 s, far inside the 1e-8 s the realization must meet.
REALIZATION_RTOL = 1e-12
REALIZATION_ATOL = 1e-12

#: Complex step of the second derivative ``y'' = Im f(y + i h y') / h``: its truncation error
#: is ~(h |y'|)^2 relative, nil at 1e-20, and there is no subtraction, so no round-off is lost.
REALIZATION_COMPLEX_STEP = 1e-20

#: Grid (points on the curves' span) on which the 2 pi branch of phi is continued from its
#: start: it needs phi to change by less than pi between neighbours (the extremals turn by
#: pi/2 in all), and costs one vectorised evaluation of the curves.
REALIZATION_BRANCH_POINTS = 2001

#: Samples of the rolled motion, uniform in t (the per-case table), and of the curves, uniform
#: in sigma (validation of the rebuilt pose and of no slip). Local minima of F_N and of the
#: base speed between samples are refined by Brent's method to REALIZATION_SHARP_XTOL [s].
REALIZATION_TABLE_POINTS = 2001
REALIZATION_VALIDATION_POINTS = 4001
REALIZATION_SHARP_XTOL = 1e-12

#: A sampled local minimum is refined only if it lies below both neighbours by this fraction
#: of the largest sample: far above round-off (~1e-15), far below any real dip (a sharp F_N
#: dip of the extremals drops by >1e-3 of the scale at the nearest sample).
REALIZATION_MINIMUM_PROMINENCE = 1e-9

#: A body still rolling at this many times the span of the curves (in time) has neither
#: arrived, stalled nor detached within any plausible time: reported as a failure. For a
#: variable mass the horizon is also cut at the depletion time m0 / k.
REALIZATION_HORIZON_FACTOR = 50.0

#: Root of F_N = 0 (detachment) located to this [s]; scipy's brentq default xtol 2e-12 is
#: close to the integration accuracy already.
REALIZATION_ROOT_XTOL = 1e-13

#: Normal reaction [N] within which F_N "touches" zero rather than changes sign. At the critical
#: energy min F_N = 0 by definition, but it is indeterminate there to ~1e-6 N: the minimum
#: moves by dF_N/dE0 ~ 100-500 N/J (measured on both models) times the energy accuracy of a
#: solved extremal (~1e-8 J), and two solves at the same E0 differ by ~7e-7 N. A body detaches
#: only where F_N < -REALIZATION_CONTACT_TOL; it then leaves at the zero of F_N just before.
REALIZATION_CONTACT_TOL = 1e-5

#: The extremal counts as realized by its centrodes when the disk rolled on them arrives within
#: this of t_f [s] and the pose rebuilt from the two curves alone is within REALIZATION_POSE_TOL
#: of the extremal's configuration [m and rad]: the rolled integration is accurate to ~1e-12 s,
#: the extremal's dense output to ~1e-10, so 1e-8 leaves two orders of margin (issue 12).
REALIZATION_TIME_TOL = 1e-8
REALIZATION_POSE_TOL = 1e-8
