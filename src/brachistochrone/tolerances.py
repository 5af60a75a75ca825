"""Every numerical tolerance of the package, in one place, each with its reason."""

#: Relative and absolute tolerance of the backward integration (DOP853). At 1e-12 the
#: integration error in t_f is ~1e-11, two orders below the 1e-9 stability the replication
#: promises, and the step count stays small (~35 steps per trajectory).
RTOL = 1e-12
ATOL = 1e-12

#: Shooting converges when every boundary residual (q1, q2 in units of a, q3 in rad, and the
#: energy residual relative to E0) is at or below this: far below the paper's printed 6 digits,
#: and attainable because the residual map is evaluated with a fixed integration.
RESIDUAL_TOL = 1e-10

#: Newton iteration cap: from a continuation predictor 2-4 iterations suffice; 40 covers a
#: cold start from the crude physical guess.
MAX_NEWTON_ITER = 40

#: Continuation in E0: a Newton solve from the secant predictor that has not converged after
#: this many iterations is abandoned and the step halved (converging ones take 3-8 on the
#: default and k = 0 ... 1 kg/s cases; a failing one used to spend 15 iterations with ~100
#: line-search shots before the step was halved). The step grows only after solves that took
#: at most CONTINUATION_EASY_ITER iterations, so it does not oscillate across the boundary
#: of the predictor's basin.
CONTINUATION_NEWTON_ITER = 10
CONTINUATION_EASY_ITER = 4

#: Relative forward-difference step of the shooting Jacobian: ~sqrt of the integration noise
#: (1e-12 relative), so truncation and noise errors are balanced at ~1e-6.
FD_STEP = 1e-6

#: The singular-surface formulas divide by p3 (eqs. 15, 17, 30, 31, 38); the integration stops
#: when |p3| falls below this [rad/s], far below any value on a solved extremal (>0.3 rad/s).
P3_GUARD = 1e-8

#: t_f must agree to this [s] when RTOL and ATOL are halved (the promise of the replication).
TF_HALVING_TOL = 1e-9

#: Critical energy: root of min_t F_N(E0) = 0 located to this [J], well below the paper's
#: printed 1e-3 J; and the minimum over t located to this [s].
CRITICAL_ENERGY_XTOL = 1e-9
T_STAR_XTOL = 1e-12

#: Step limit of one compiled backward integration: a converged extremal takes ~35 DOP853 steps
#: at RTOL; a Newton trial that needs 30 times more is far off the extremal (and would cost up
#: to seconds per shot), so it fails fast instead.
MAX_STEPS = 1_000
