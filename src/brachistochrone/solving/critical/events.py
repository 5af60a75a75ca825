"""The events of a critical-energy curve (:mod:`.curve`): their test functions at a
node, their location along the arc, and the switch of the minimum's case after them.

Each test function is positive on the side of the arc where its event has not happened (the
turn's has either sign), so an event lies between two nodes where it changes sign; it is
located by the secant in the arclength from the first node, with the Illinois modification
(the value kept at an end twice in a row is halved, so that the bracket shrinks from both
sides), each trial point a corrector solve of the curve. The events, and what they test:

``turn``
    the tangent's ``lambda`` component (scaled);
``jump``
    the lowest minimum of N other than the followed one, over ``N_ref``: sampled on the grid
    of :func:`~brachistochrone.postprocess.extrema.min_normal_numerator`, an interior one
    refined by Newton on ``N_t = 0`` along the dense output;
``end``, ``start``
    for an interior minimum ``(t_f - t*)/t_f`` and ``t*/t_f`` (``t*`` followed beyond the ends
    on the extended flow); for a minimum at an end, ``N_t`` there over ``N_t_ref``, signed to
    be positive while N rises away from that end.

The functions take the curve's :class:`~.critical_curve.CurveContinuation` and its
:class:`~.critical_curve.CurveNode` s (``curve.system``, ``curve.correct``, ``curve.node``).
"""

from __future__ import annotations

import math

import numpy as np

from ...postprocess.extrema import NUMERATOR_GRID
from .numerator import numerator_columns, numerator_derivatives
from .point import END, INTERIOR, START, CriticalPoint, critical_point

#: An event is located when its test function is at most EVENT_TOL (scaled: the tangent's
#: component, t*/t_f, N/N_ref, N_t/N_t_ref) or its bracket in arclength has shrunk to
#: EVENT_STEP_TOL of the step, within EVENT_MAX_ITER secant steps.
EVENT_TOL = 1e-10
EVENT_STEP_TOL = 1e-9
EVENT_MAX_ITER = 40

#: Newton iterations on N_t = 0 that refine another minimum of N from its sample.
MINIMUM_NEWTON_ITER = 4


def other_minimum(curve, point: CriticalPoint, lam: float):
    """``(N/N_ref, case, t)`` of the lowest minimum of N other than the followed one
    (interior ones refined by Newton on N_t = 0), or None if there is none."""
    system = curve.system(lam)
    result = system.shooter.trajectory(point.result, 2)
    t = np.linspace(0.0, result.tf, NUMERATOR_GRID)
    values = numerator_columns(curve.compiled, system.params, result.sol(t))
    mins = [
        i
        for i in range(t.size)
        if (i == 0 or values[i] < values[i - 1]) and (i == t.size - 1 or values[i] <= values[i + 1])
    ]
    if point.case == INTERIOR:
        own = min(mins, key=lambda i: abs(t[i] - point.t_star))
    else:
        own = 0 if point.case == START else t.size - 1
    others = [i for i in mins if i != own]
    if not others:
        return None
    best = None
    for i in others:
        case = START if i == 0 else END if i == t.size - 1 else INTERIOR
        s, value = float(t[i]), float(values[i])
        if case == INTERIOR:
            for _ in range(MINIMUM_NEWTON_ITER):
                N, _g, N_t, _gt, N_tt = numerator_derivatives(
                    curve.compiled, system.params, result.sol(np.array([s]))[:, 0]
                )
                if not N_tt > 0:
                    break
                s = min(max(s - N_t / N_tt, 0.0), result.tf)
            y = result.sol(np.array([s]))
            value = float(numerator_columns(curve.compiled, system.params, y)[0])
        if best is None or value < best[0]:
            best = (value, case, s)
    return best[0] / system.N_ref, best[1], best[2]


def end_slope(curve, point: CriticalPoint, lam: float) -> float:
    """``N_t/N_t_ref`` at the end where the minimum is, signed so that it is positive
    while that end is a minimum (N rises away from it)."""
    system = curve.system(lam)
    z = point.X[:4]
    t = 0.0 if point.case == START else float(z[3])
    y, _S = system.state(z, t)
    N_t = numerator_derivatives(curve.compiled, system.params, y)[2] / system.N_t_ref
    return N_t if point.case == START else -N_t


def event_tests(curve, node) -> dict:
    """The test functions of the events at ``node`` (module docstring): each positive on the
    side of ``node`` where the event has not happened (the turn's: either sign)."""
    point = node.point
    tests = {"turn": float(node.tangent[6] * curve.weights[6])}
    if point.case == INTERIOR:
        tests["end"] = (point.X[3] - point.t_star) / point.X[3]
        tests["start"] = point.t_star / point.X[3]
    else:
        tests[point.case] = end_slope(curve, point, node.lam)
    other = other_minimum(curve, point, node.lam)
    tests["jump"] = other[0] if other is not None else math.inf
    return tests


def next_event(curve, node, new, ds: float):
    """``(kind, detail, node at the event)`` of the first event between ``node`` and ``new``
    (located, and the case switched where the minimum moved), or None."""
    before, after = node.tests, new.tests
    changed = [k for k in before if k != "turn" and k in after and before[k] > 0 >= after[k]]
    if before["turn"] * after["turn"] < 0:
        changed.append("turn")
    if not changed:
        return None
    kind = changed[0]
    found = _locate(curve, node, ds, kind) or new
    name, lam, point = curve.name, found.lam, found.point
    where = f"{name} = {lam:.9g}, E0c = {point.E0c:.9g} J"
    if kind == "turn":
        root = "upper" if found.point.slope < 0 else "lower"
        detail = (
            f"the curve turns back in {name} at {where}: the upper and the lower critical "
            f"energy meet (dh/dE0 = {point.slope:.2g}; here the {root} one)"
        )
        found.tests["turn"] = new.tests["turn"]  # the turn is behind: its side is new's
        return kind, detail, found
    if kind == "jump":
        _value, case, t = other_minimum(curve, point, lam)
        X = point.X.copy()
        X[5] = t
    else:
        case, X = (kind if point.case == INTERIOR else INTERIOR), point.X
    switched = critical_point(curve.system(lam), X, case)
    if not switched.success:
        return kind, f"the minimum of F_N moves ({kind}) at {where}; {switched.message}", found
    if kind == "jump":
        move = (
            f"jumps from t* = {point.t_star:.6g} s ({point.case}) to t* = "
            f"{switched.t_star:.6g} s ({switched.case})"
        )
    elif case == INTERIOR:
        move = f"moves inside from the {kind} of the motion (t* = {switched.t_star:.6g} s)"
    else:
        move = f"reaches the {kind} of the motion (t* = {switched.t_star:.6g} s) and stays there"
    detail = f"the minimum of F_N {move} at {where}"
    return kind, detail, curve.node(switched, lam, found.tangent)


def _locate(curve, node, ds: float, kind: str):
    """The node where test ``kind`` vanishes between arclength 0 (``node``) and ``ds``, by
    the Illinois method (secant steps, the retained end's value halved when the same end is
    kept twice); None if a corrector fails."""
    a, b = 0.0, ds
    ga, gb = node.tests[kind], None
    new = curve.correct(node, ds, node.point.case)
    if new is None:
        return None
    gb, found, side = new.tests[kind], new, 0
    for _ in range(EVENT_MAX_ITER):
        s = b - gb * (b - a) / (gb - ga) if gb != ga else (a + b) / 2
        if not a < s < b:
            s = (a + b) / 2
        trial = curve.correct(node, s, node.point.case)
        if trial is None:
            return found
        found, g = trial, trial.tests[kind]
        if abs(g) <= EVENT_TOL or b - a <= EVENT_STEP_TOL * ds:
            return found
        if (g > 0) == (ga > 0):
            a, ga = s, g
            gb = gb / 2 if side == -1 else gb
            side = -1
        else:
            b, gb = s, g
            ga = ga / 2 if side == 1 else ga
            side = 1
    return found
