r"""The critical energy along one parameter: a curve continued on the augmented system, with
its turns and the jumps of the minimum located.

Along a parameter ``lambda`` (a field of :class:`~brachistochrone.core.params.Params`, or a
parameter of a described system, :func:`~brachistochrone.core.system.parameter_names`) the
roots of the augmented system ``F(X; lambda) = 0`` of :mod:`.point`, ``X = (p(t_f),
t_f, E0, t*)``, form a curve in ``(X, lambda)``. It is followed by *pseudo-arclength
continuation* (Keller; the predictor-corrector of AUTO and BifurcationKit): with ``Y = (X,
lambda)`` scaled by ``W`` (each unknown over its size at the start, ``lambda`` over the length
of the range), the unit tangent ``tau`` spans the null space of ``[F_X  F_lambda]``; the
predictor is ``Y + ds tau``, the corrector Newton's iteration on

.. math:: F(X; \lambda) = 0, \qquad \tau^T W^2 (Y - Y_{k}) = ds,

whose Jacobian ``[[F_X, F_lambda], [tau^T W^2]]`` stays regular where the curve turns in
``lambda`` (``F_X`` singular). ``F_X`` is the augmented system's own (:mod:`.point`),
``F_lambda`` central differences of ``F`` in ``lambda`` (:data:`CURVE_FD_STEP`), refreshed at
every point; the root of each corrector is the exact root of ``F``, so the curve's E0c are
the grid's (:mod:`brachistochrone.solving.maps`) at the same parameter, to the solves'
round-off. ``ds`` grows after easy steps and is halved after failed ones (:data:`CURVE_GROWTH`,
:data:`CURVE_MIN_STEP`).

Events, each located by the secant (the Illinois variant of regula falsi) on a test function
along the arc between the two points where it changes sign, every trial point a corrector
solve, as continuation tools locate theirs (:mod:`.events`):

``turn``
    The tangent's ``lambda`` component changes sign: the curve turns back in ``lambda``
    (a fold of E0c(lambda), where ``dh/dE0 = 0``: the upper and the lower critical energy
    meet; beyond it the curve continues on the lower one, ``root = "lower"``: the energy above
    which the disk rolls, below the window).
``jump``
    Another local minimum of N becomes lower than the followed one: its value, refined by
    Newton on ``N_t = 0`` along the dense output, changes sign. There both minima vanish at
    the same energy; the curve goes on with the other one (its time and case).
``end`` / ``start``
    The interior minimum leaves through an end of the motion (``t*`` followed beyond it on
    the extended flow, :class:`~.critical_point.AugmentedSystem`): from there the minimum is
    at that end (case ``end`` or ``start``). Or the reverse: at the end, ``N_t`` changes sign
    and a minimum moves inside.

The curve ends where ``lambda`` leaves the range (the last point solved at the range's end
exactly), after :data:`CURVE_MAX_POINTS`, or where the corrector fails below the smallest
step (the reason: the augmented system's, or where the extremals end).

One concept, the continuation with its step control and the case changes at its events (the
events' location is :mod:`.events`), hence its ~360 lines.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ...core import tolerances as tol
from ...core.params import ParameterError, Params
from ...core.solver_setting import DEFAULT_SOLVER, SolverSetting
from ...core.system import System, parameter_names, variant_of, with_parameters
from ...numeric.compiled import CompiledModel
from ..maps import POINT_ERRORS, SEARCH
from ..shooting import ShootingMap
from .energy import CRITICAL_E_MIN
from .events import event_tests, next_event
from .point import (
    END,
    POINT_XTOL,
    START,
    AugmentedSystem,
    CriticalPoint,
    cold_critical_point,
    critical_point,
)

#: Steps in the scaled arclength (module docstring): the first (and the first after an
#: event, a tenth of it), the largest (a fiftieth and a twentieth of a range along which the
#: unknowns change as much as lambda), the smallest before the curve is given up, and the
#: growth after a corrector of at most CURVE_EASY_ITER iterations (halved after a failed one).
CURVE_FIRST_STEP = 0.02
CURVE_MAX_STEP = 0.05
CURVE_MIN_STEP = 1e-6
CURVE_GROWTH = 1.5
CURVE_EASY_ITER = 5

#: Corrector iterations at most. Its lambda column is the node's (a chord), so it converges
#: linearly at a rate ~ds: 4-6 iterations on the curves of the tests, hence the growth of the
#: step after at most CURVE_EASY_ITER = 5.
CURVE_CORRECTOR_ITER = 8

#: Central differences of F in lambda: step CURVE_FD_STEP times the range's length, the
#: cube root of the shots' noise (1e-12 relative, hence ~1e-8 relative errors in F_lambda),
#: ample for a predictor and a corrector's Jacobian (the root itself is F's).
CURVE_FD_STEP = 1e-5

#: Points of a curve at most.
CURVE_MAX_POINTS = 2000

#: Keys of a curve's rows after the model and the parameter (its name): the root (E0c [J], t*
#: and t_f [s]), the case of the minimum, dh/dE0 [N m/s per J] and whether the root is the
#: upper critical energy (dh/dE0 < 0) or a lower one, and the event at that point ("" for
#: none) with its description.
CURVE_COLUMNS = ("E0c", "t_star", "tf", "case", "slope", "root", "event", "detail")


@dataclass
class CriticalCurve:
    """Result of :func:`critical_curve`: ``rows`` in the order of the arclength (keys
    ``model``, the parameter's name, then :data:`CURVE_COLUMNS`), ``events`` the rows with an
    event, ``success`` whether the curve reached the end of the range, ``message`` how it
    ended, ``nit`` the corrector iterations."""

    rows: list
    success: bool
    message: str
    nit: int = 0
    events: list = field(default_factory=list)


@dataclass
class CurveNode:
    """A solved point of the curve: the augmented root, its lambda, ``dF/dlambda`` there, its
    unit tangent and the values of the events' test functions."""

    point: CriticalPoint
    lam: float
    column: np.ndarray
    tangent: np.ndarray
    tests: dict = field(default_factory=dict)

    @property
    def Y(self) -> np.ndarray:
        return np.append(self.point.X, self.lam)


class CurveContinuation:
    """The continuation of one curve (module docstring): the augmented system at each
    ``lambda``, ``dF/dlambda``, the nodes with their tangents, and the corrector."""

    def __init__(self, base, compiled, name, start, stop, solver):
        self.base, self.compiled, self.name, self.solver = base, compiled, name, solver
        self.start, self.stop = start, stop
        self.span = abs(stop - start)
        self.systems = {}
        self.nit = 0
        self.scale = self.weights = None

    def scaled_by(self, X) -> None:
        """The scales of ``W`` from the first root ``X``: ``|p|``, ``t_f``, E0c, ``t_f`` (for
        ``t*``) and the range's length."""
        p = float(np.max(np.abs(X[:3])))
        self.scale = np.array([p, p, p, X[3], X[4], X[3], self.span])
        self.weights = 1.0 / self.scale

    def system(self, lam: float) -> AugmentedSystem:
        if lam not in self.systems:
            if len(self.systems) > 8:
                self.systems.clear()
            params = with_parameters(self.base, {self.name: lam})
            shooter = ShootingMap.of(params, self.compiled, self.solver)
            self.systems[lam] = AugmentedSystem(shooter, extend=True)
        return self.systems[lam]

    def lam_column(self, X, lam: float, case: str) -> np.ndarray:
        """``dF/dlambda`` at ``(X, lambda)`` by central differences; one-sided, of second
        order, where ``lambda - h`` or ``lambda + h`` is not an allowed value (``k = 0``)."""
        h = CURVE_FD_STEP * self.span

        def F(at: float) -> np.ndarray:
            return self.system(at).evaluate(X, case)[0]

        try:
            minus = F(lam - h)
        except ParameterError:
            return (-3 * F(lam) + 4 * F(lam + h) - F(lam + 2 * h)) / (2 * h)
        try:
            plus = F(lam + h)
        except ParameterError:
            return (3 * F(lam) - 4 * minus + F(lam - 2 * h)) / (2 * h)
        return (plus - minus) / (2 * h)

    def node(self, point: CriticalPoint, lam: float, previous=None) -> CurveNode:
        """The node of a root: ``dF/dlambda``, the unit tangent (in the W norm) oriented along
        ``previous`` (or, at the first point, towards ``stop``), the events' tests."""
        column = self.lam_column(point.X, lam, point.case)
        A = np.column_stack([point.jacobian, column])
        _u, _s, vt = np.linalg.svd(A * self.scale)
        t = vt[-1] * self.scale  # the null vector of A W^-1, back in the unscaled unknowns
        if previous is None:
            sign = math.copysign(1.0, t[6] * (self.stop - self.start))
        else:
            sign = math.copysign(1.0, (t * self.weights**2) @ previous)
        node = CurveNode(point, lam, column, sign * t)
        node.tests = event_tests(self, node)
        return node

    def correct(self, node: CurveNode, ds: float, case: str) -> CurveNode | None:
        """The corrector from ``node`` at arclength ``ds`` in ``case``: the node it converges
        to, or None."""
        tau, W2 = node.tangent, self.weights**2
        Y, small = node.Y + ds * tau, False
        for it in range(CURVE_CORRECTOR_ITER + 1):
            lam = float(Y[6])
            system = self.system(lam)
            try:
                F, J = system.evaluate(Y[:6], case)
            except POINT_ERRORS:
                return None
            if it > 0 and small:
                if np.max(np.abs(F[:4])) > tol.RESIDUAL_TOL:
                    return None
                return self.node(system.root(Y[:6], case, F, J, it), lam, tau)
            G = np.append(F, tau * W2 @ (Y - node.Y) - ds)
            JG = np.zeros((7, 7))
            JG[:6, :6], JG[:6, 6], JG[6] = J, node.column, tau * W2
            try:
                dY = np.linalg.solve(JG, -G)
            except np.linalg.LinAlgError:
                return None
            small = bool(np.all(np.abs(dY) <= POINT_XTOL * self.scale))
            Y = Y + dY
            if case == START:
                Y[5] = 0.0
            elif case == END:
                Y[5] = Y[3]
            self.nit += 1
        return None


def critical_curve(
    base: Params | System,
    compiled: CompiledModel,
    name: str,
    start: float,
    stop: float,
    *,
    max_points: int = CURVE_MAX_POINTS,
    search_start: float = SEARCH["search_start"],
    growth: float = SEARCH["growth"],
    solver: SolverSetting = DEFAULT_SOLVER,
) -> CriticalCurve:
    """The critical energy along ``name`` from ``start`` to ``stop`` by pseudo-arclength
    continuation of the augmented system, with its events (module docstring).

    Parameters
    ----------
    base : Params or System
        The other parameters and the model (that of ``compiled``): the paper's disk, or a
        described system.
    compiled : CompiledModel
        Generated code of ``base.model``.
    name : str
        The parameter continued (a field of Params, or a parameter of the system).
    start, stop : float
        Its range; the curve starts at ``start`` from a cold start
        (:func:`~.critical_point.cold_critical_point` from ``search_start``, ``growth``).
    max_points : int
        Points at most.
    solver : SolverSetting
        The tolerances and backend of every shot; following ``t*`` beyond the ends of the
        motion needs the native backend.

    Returns
    -------
    CriticalCurve
        The rows, the events, ``success`` and ``message``; a start that cannot be solved is
        ``success = False`` with its reason and no rows.

    Raises
    ------
    ValueError
        If ``name`` is not a parameter, ``start == stop`` or ``max_points < 2``; a value of
        the parameter that the problem does not allow is a :class:`ParameterError` (a
        ``ValueError``) naming it.
    """
    if not (isinstance(max_points, int) and max_points >= 2):
        raise ValueError(f"max_points = {max_points!r} is not allowed; allowed: an integer >= 2")
    names = parameter_names(base)
    if name not in names:
        raise ValueError(
            f"curve parameter {name!r} is not allowed; allowed: one of {', '.join(names)}"
        )
    start, stop = float(start), float(stop)
    if not (math.isfinite(start) and math.isfinite(stop) and start != stop):
        raise ValueError(
            f"curve range [{start!r}, {stop!r}] is not allowed; allowed: two different finite "
            "numbers"
        )
    for value in (start, stop):  # a value the problem does not allow is named before any solve
        with_parameters(base, {name: value})
    curve = CurveContinuation(base, compiled, name, start, stop, solver)
    try:
        first = cold_critical_point(curve.system(start), search_start, growth)
    except POINT_ERRORS as exc:
        return CriticalCurve([], False, f"no critical energy at {name} = {start:g}: {exc}")
    if not first.success:
        return CriticalCurve(
            [], False, f"no critical energy at {name} = {start:g}: {first.message}"
        )
    curve.scaled_by(first.X)
    node = curve.node(first, start)
    rows = [_row(curve, node, "", "")]
    ds, message, success = CURVE_FIRST_STEP, "", False
    low, high = min(start, stop), max(start, stop)
    while len(rows) < max_points:
        new = curve.correct(node, ds, node.point.case)
        if new is None:
            ds /= 2
            if ds < CURVE_MIN_STEP:
                message = (
                    f"the corrector fails from {name} = {node.lam:.9g} (E0c = "
                    f"{node.point.E0c:.9g} J) at every step down to {CURVE_MIN_STEP:g}"
                )
                break
            continue
        if not low <= new.lam <= high:  # the last point at the end of the range, exactly
            end = stop if (new.lam - start) * (stop - start) > 0 else start
            X = _towards(node, new, end)
            final = critical_point(curve.system(end), X, new.point.case)
            if final.success:
                rows.append(_row(curve, CurveNode(final, end, new.column, new.tangent), "", ""))
            success = end == stop and final.success
            message = f"reached {name} = {end:g}" if final.success else final.message
            if end != stop and final.success:
                message += " (the curve turned back out of the range)"
            break
        if new.point.E0c < CRITICAL_E_MIN:
            message = (
                f"E0c falls below {CRITICAL_E_MIN:g} J, the lowest energy searched, at {name} = "
                f"{new.lam:.9g}"
            )
            break
        event = next_event(curve, node, new, ds)
        if event is not None:
            kind, detail, new = event
            rows.append(_row(curve, new, kind, detail))
            node, ds = new, CURVE_FIRST_STEP / 10
            continue
        rows.append(_row(curve, new, "", ""))
        node = new
        if new.point.nit <= CURVE_EASY_ITER:
            ds = min(ds * CURVE_GROWTH, CURVE_MAX_STEP)
    else:
        message = f"stopped after {max_points} points at {name} = {node.lam:.9g}"
    events = [r for r in rows if r["event"]]
    return CriticalCurve(rows, success, message, curve.nit, events)


def _towards(node: CurveNode, new: CurveNode, end: float) -> np.ndarray:
    """The unknowns at ``lambda = end`` interpolated between ``node`` and ``new``."""
    share = (end - node.lam) / (new.lam - node.lam)
    return node.point.X + share * (new.point.X - node.point.X)


def _row(curve: CurveContinuation, node: CurveNode, event: str, detail: str) -> dict:
    point = node.point
    return {
        "model": variant_of(curve.base),
        curve.name: node.lam,
        "E0c": point.E0c,
        "t_star": point.t_star,
        "tf": float(point.X[3]),
        "case": point.case,
        "slope": point.slope,
        "root": "upper" if point.slope < 0 else "lower",
        "event": event,
        "detail": detail,
    }
