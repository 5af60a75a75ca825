r"""Maps over a grid of one or two parameters: the critical energy, or t_f at chosen energies,
solved by continuation along the grid in chunks.

The grid (:mod:`brachistochrone.core.map_grid`)
    One or two parameters of the problem with their values (the fields of Params, or a
    described system's parameters by their names,
    :func:`~brachistochrone.core.system.parameter_names`), visited in serpentine order so that
    consecutive points are neighbours, cut into chunks that depend on the grid and the chunk
    size alone.
The continuation inside a chunk (:func:`map_points`)
    Each point is predicted from the points solved before it in the same call: the previous
    point, extrapolated linearly along the axis that changed through the point of the same
    line beyond it that was solved last (within the chunk; on the serpentine, its neighbour
    on that line), else the previous point as it is. The critical energy is the root of the
    augmented system (:mod:`.critical.point`) from that predictor: the extremal, E0c and the
    time t* of the zero of F_N together. A value of t_f at an energy E0 is the shooting's
    Newton from the predicted unknowns at that energy. Where the
    previous point failed, or Newton does not converge from the predictor, or converges to a
    root that is not the upper critical energy (``dh/dE0 >= 0``: a lower one, where rolling
    starts), the point is solved from a cold start: :func:`~.critical.find_critical_energy`
    from the last critical energy of the chunk (the configuration's ``search_start`` before
    the first), then the augmented system from its root; t_f by
    :func:`~.extremal.solve_tpbvp`.
Failures
    A point whose energy breaks a necessary physical condition, whose extremals end, where
    the disk detaches at every energy, or where a solve fails, is a row with ``success``
    False, NaN values and the one-line ``reason`` of :mod:`brachistochrone.core.feasibility`,
    :mod:`.diagnosis` or the solver; the chunk goes on (the next point starts cold).

Rows are dicts in the order of the points, with the keys :func:`row_keys` names: a map of
``E0c`` has ``model``, the varied parameters, ``E0c``, ``t_star``, ``success``, ``reason``; a
map of ``tf`` one row per point and energy with ``model``, the parameters, ``E0``, ``tf``,
``E0c`` (so that a figure can show where a one-sided track detaches: ``E0 > E0c``),
``success`` (of t_f) and ``reason`` (why t_f failed; else, where only E0c failed, why it did,
a line that begins with "critical"; else empty). The same arguments give the same rows, float
for float: a chunk's rows depend on its own points only.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence

from ..core.defaults import DEFAULTS
from ..core.map_grid import AXES, check_axes, grid_chunk
from ..core.params import Params
from ..core.solver_setting import DEFAULT_SOLVER, SolverSetting
from ..core.system import System, parameter_names, variant_of, with_parameters
from ..numeric.compiled import CompiledModel
from .critical.point import AugmentedSystem, cold_critical_point, critical_point
from .extremal import refusal, solve_tpbvp
from .result import SolveError
from .shooting import ShootingMap

#: What a map can show: the critical energy, or t_f at chosen energies.
QUANTITIES = ("E0c", "tf")

#: A linear extrapolation along an axis is made only where the new step is at most this many
#: times the previous one (on a uniform grid it is 1; at a row's turn, the step back to a
#: point two rows down may be longer): beyond, the previous point alone is the predictor.
MAX_EXTRAPOLATION = 2.0

#: Newton iterations of a warm t_f solve from the predictor: 2-4 on the default map; a
#: predictor that needs more is left for the cold start.
TF_NEWTON_ITER = 10

#: The cold start's search for the critical energy: the configuration's section.
SEARCH = DEFAULTS["critical"]

#: Errors of a solve that make a point's row a failure (a bug in the code is none of them).
POINT_ERRORS = (SolveError, ArithmeticError, ValueError)


def row_keys(
    axes: Mapping[str, Sequence[float]], quantity: str, allowed: Sequence[str] = AXES
) -> tuple[str, ...]:
    """The keys of a row of a map of ``quantity`` over ``axes``, parameters among
    ``allowed`` (module docstring)."""
    names = tuple(check_axes(axes, allowed))
    if quantity == "E0c":
        return ("model", *names, "E0c", "t_star", "success", "reason")
    if quantity == "tf":
        return ("model", *names, "E0", "tf", "E0c", "success", "reason")
    raise ValueError(f"quantity = {quantity!r} is not allowed; allowed: one of E0c, tf")


def map_points(
    base: Params | System,
    compiled: CompiledModel,
    points: Sequence[Mapping[str, float]],
    quantity: str = "E0c",
    energies: Sequence[float] = (),
    *,
    search_start: float = SEARCH["search_start"],
    growth: float = SEARCH["growth"],
    solver: SolverSetting = DEFAULT_SOLVER,
    progress: Callable | None = None,
) -> list[dict]:
    """The rows of a map at ``points``, by continuation from each point to the next.

    Parameters
    ----------
    base : Params or System
        The parameters not varied, and the model (that of ``compiled``): the paper's disk,
        or a described system (:mod:`brachistochrone.core.system`).
    compiled : CompiledModel
        Generated code of ``base.model``.
    points : sequence of dict
        ``{name: value}`` of the varied parameters (:func:`parameter_names` of ``base``), in
        the order of the continuation (:func:`grid_chunk`).
    quantity : {"E0c", "tf"}
        The critical energy, or t_f at each of ``energies`` (with the point's E0c).
    energies : sequence of float
        Initial energies [J] of a map of t_f, each > 0.
    search_start, growth : float
        The ``critical`` section of the configuration, for the cold starts
        (:func:`~.critical.find_critical_energy`).
    solver : SolverSetting
        The tolerances and backend of every shot (:mod:`.shooting`).
    progress : callable, optional
        ``progress(done, total, rows)`` after each point, with that point's rows.

    Returns
    -------
    list of dict
        One row per point (E0c), or per point and energy (tf); keys :func:`row_keys`.

    Raises
    ------
    ValueError
        For a quantity, energy or point that is not allowed (one line naming it); a point
        that cannot be solved is a row, never an exception.
    """
    names = tuple(points[0]) if points else ()
    keys = row_keys({n: [0.0] for n in names}, quantity, parameter_names(base)) if points else ()
    energies = _energies(quantity, energies)
    walk = _Continuation(base, compiled, search_start, growth, solver)
    rows = []
    for done, point in enumerate(points, start=1):
        if tuple(point) != names:
            raise ValueError(f"map point {dict(point)!r}: expected the parameters {names}")
        coords = tuple(float(point[n]) for n in names)
        params = with_parameters(base, dict(zip(names, coords, strict=True)))
        common = {"model": variant_of(base), **dict(zip(names, coords, strict=True))}
        E0c, t_star, reason = walk.critical(coords, params)
        if quantity == "E0c":
            new = [{**common, "E0c": E0c, "t_star": t_star, "success": not reason}]
            new[0]["reason"] = reason
        else:
            new = []
            for E0 in energies:
                tf, why = walk.final_time(coords, params, E0)
                row = {**common, "E0": E0, "tf": tf, "E0c": E0c, "success": math.isfinite(tf)}
                new.append({**row, "reason": why or reason})
        walk.advance(coords)
        rows.extend({k: row[k] for k in keys} for row in new)
        if progress is not None:
            progress(done, len(points), new)
    return rows


def map_chunk(
    base: Params | System,
    compiled: CompiledModel,
    axes: Mapping[str, Sequence[float]],
    chunk_size: int,
    index: int,
    quantity: str = "E0c",
    energies: Sequence[float] = (),
    **options,
) -> list[dict]:
    """The rows of chunk ``index`` of the grid ``axes`` cut into chunks of at most
    ``chunk_size`` points: :func:`map_points` on :func:`grid_chunk` (``options``: its
    keywords ``search_start``, ``growth``, ``solver``, ``progress``)."""
    points = grid_chunk(axes, chunk_size, index, parameter_names(base))
    return map_points(base, compiled, points, quantity, energies, **options)


def _energies(quantity: str, energies) -> tuple[float, ...]:
    if quantity not in QUANTITIES:
        raise ValueError(f"quantity = {quantity!r} is not allowed; allowed: one of E0c, tf")
    values = tuple(float(e) for e in energies)
    if quantity == "tf" and not values:
        raise ValueError(
            "energies = [] is not allowed; allowed: at least one energy for a map of tf"
        )
    for e in values:
        if not (math.isfinite(e) and e > 0):
            raise ValueError(f"energies: {e!r} is not allowed; allowed: numbers > 0 [J]")
    return values


class _Continuation:
    """The points solved so far in one call of :func:`map_points`, and the solves from them.

    ``roots`` holds ``(X, case)`` of each solved critical point, ``shots`` the unknowns ``z``
    of each solved extremal at an energy, keyed by ``(coordinates, *energy)``; ``lines`` the
    values visited on each line of the grid, keyed by ``(axis, the other coordinates)``.
    """

    def __init__(self, base, compiled, search_start, growth, solver):
        self.compiled, self.solver = compiled, solver
        self.search_start, self.growth = search_start, growth
        self.previous = None
        self.roots, self.shots, self.lines = {}, {}, {}
        self.last_E0c = None

    def advance(self, coords: tuple) -> None:
        """``coords`` is done: the next point is predicted from it."""
        for i in range(len(coords)):
            self.lines.setdefault((i, coords[:i] + coords[i + 1 :]), []).append(coords[i])
        self.previous = coords

    def _predict(self, here: tuple, table: dict, extra: tuple = ()):
        """The predictor at ``here`` from ``table`` (module docstring): ``(entry, None)``, the
        previous point's, or ``(entry, (far entry, ratio))`` to extrapolate linearly as
        ``entry + ratio (entry - far entry)``; None where the previous point has none."""
        last = self.previous
        entry = table.get((last, *extra)) if last is not None else None
        if entry is None:
            return None
        changed = [i for i, (a, b) in enumerate(zip(here, last, strict=True)) if a != b]
        if len(changed) != 1:
            return entry, None
        (i,) = changed
        others = last[:i] + last[i + 1 :]
        for v in reversed(self.lines.get((i, others), ())):  # the latest visit first
            key = (others[:i] + (v,) + others[i:], *extra)
            if (v - last[i]) * (here[i] - last[i]) < 0 and key in table:
                ratio = (here[i] - last[i]) / (last[i] - v)
                return entry, ((table[key], ratio) if ratio <= MAX_EXTRAPOLATION else None)
        return entry, None

    def critical(self, coords: tuple, params: Params) -> tuple[float, float, str]:
        """``(E0c, t*, "")`` at ``coords``, or ``(nan, nan, reason)``."""
        system = AugmentedSystem(ShootingMap.of(params, self.compiled, self.solver))
        guess = self._predict(coords, self.roots)
        point = None
        if guess is not None:
            (X, case), far = guess
            if far is not None:
                X = X + far[1] * (X - far[0][0])
            try:
                point = critical_point(system, X, case)
            except POINT_ERRORS:
                point = None
            if point is not None and not (point.success and point.slope < 0):
                point = None
        if point is None:
            start = self.last_E0c if self.last_E0c is not None else self.search_start
            try:
                point = cold_critical_point(system, start, self.growth)
            except POINT_ERRORS as exc:
                return math.nan, math.nan, _one_line(exc)
            if not point.success:
                return math.nan, math.nan, point.message
        self.roots[(coords,)] = (point.X, point.case)
        self.last_E0c = point.E0c
        return point.E0c, point.t_star, ""

    def final_time(self, coords: tuple, params: Params, E0: float) -> tuple[float, str]:
        """``(t_f, "")`` of the extremal at ``coords`` and ``E0``, or ``(nan, reason)``."""
        refused = refusal(E0, params)
        if refused is not None:
            return math.nan, refused.message
        result = None
        guess = self._predict(coords, self.shots, (E0,))
        if guess is not None:
            z, far = guess
            if far is not None:
                z = z + far[1] * (z - far[0])
            shooter = ShootingMap.of(params, self.compiled, self.solver)
            result = shooter.newton(z, E0, maxiter=TF_NEWTON_ITER)
        if result is None or not result.success:
            result = solve_tpbvp(E0, params, self.compiled, solver=self.solver)
            if not result.success:
                return math.nan, _one_line(result.message)
        self.shots[(coords, E0)] = result.z
        return result.tf, ""


def _one_line(error) -> str:
    text = str(error).strip()
    return text.splitlines()[0] if text else type(error).__name__
