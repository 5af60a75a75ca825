"""The grid of a map: one or two parameters with their values, the order in which they are
visited, and the chunks it is cut into.

``axes`` maps one or two parameters of the problem (the fields of
:class:`~brachistochrone.core.params.Params`, ``k``, ``R``, ..., or those of a system's
description, :func:`brachistochrone.core.system.parameter_names`) to their values, strictly
increasing (:func:`check_axes`; :func:`linear_axis` makes evenly spaced ones,
:func:`map_axes` those of a map's configuration). The points are visited in *serpentine*
order (:func:`grid_points`): the first axis fastest, every other row of it backwards, so that
consecutive points are neighbours on the grid and a continuation can go from each to the
next (:mod:`brachistochrone.solving.maps`). The order is cut into :func:`chunk_count` ``=
ceil(n / chunk_size)`` consecutive chunks whose sizes differ by at most one
(:func:`grid_chunk`): the split depends on the grid and ``chunk_size`` alone, so that the
workflow knows its jobs when it parses (no numpy here).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence

from ..core.params import Params

#: The fields of Params a map of the paper's disk may vary (the numbers; not the model).
AXES = tuple(f.name for f in dataclasses.fields(Params) if f.name != "model")

#: Significant digits of the values of :func:`linear_axis`: far more than any grid resolves
#: (a step of 1e-12 relative), few enough that a decimal value is exactly that decimal.
AXIS_DIGITS = 12


def check_axes(
    axes: Mapping[str, Sequence[float]], names: Sequence[str] = AXES
) -> dict[str, tuple[float, ...]]:
    """``axes`` as ``{name: tuple of floats}`` if it is one or two of ``names`` (default: the
    fields of Params) with strictly increasing finite values; else :class:`ValueError` naming
    the axis and what is allowed."""
    if not isinstance(axes, Mapping) or not 1 <= len(axes) <= 2:
        raise ValueError(f"map axes: {axes!r}; allowed: one or two parameters with their values")
    checked = {}
    for name, values in axes.items():
        if name not in names:
            raise ValueError(
                f"map axis {name!r} is not allowed; allowed: one of {', '.join(names)}"
            )
        try:
            floats = tuple(float(v) for v in values)
        except (TypeError, ValueError):
            raise ValueError(f"map axis {name}: {values!r}; allowed: a list of numbers") from None
        if not floats or not all(math.isfinite(v) for v in floats):
            raise ValueError(f"map axis {name}: {values!r}; allowed: finite numbers, at least one")
        if any(b <= a for a, b in zip(floats, floats[1:], strict=False)):
            raise ValueError(f"map axis {name}: {values!r}; allowed: strictly increasing values")
        checked[name] = floats
    return checked


def linear_axis(start: float, stop: float, num: int) -> tuple[float, ...]:
    """``num`` values from ``start`` to ``stop``, both included, evenly spaced and each
    rounded to :data:`AXIS_DIGITS` significant digits, so that a decimal value on the grid is
    that decimal (``linear_axis(0, 1, 21)[8] == 0.4``, where ``numpy.linspace`` may be off in
    the last bit)."""
    if not (isinstance(num, int) and not isinstance(num, bool) and num >= 1):
        raise ValueError(f"num = {num!r} is not allowed; allowed: an integer >= 1")
    if num == 1:
        return (float(start),)
    step = (stop - start) / (num - 1)
    return tuple(float(f"{start + i * step:.{AXIS_DIGITS}g}") for i in range(num))


def grid_points(axes: Mapping[str, Sequence[float]], names: Sequence[str] = AXES) -> list[dict]:
    """The grid's points ``{name: value}`` in serpentine order (module docstring); the axes
    are among ``names`` (:func:`check_axes`)."""
    axes = check_axes(axes, names)
    names = list(axes)
    if len(names) == 1:
        return [{names[0]: v} for v in axes[names[0]]]
    x, y = names
    points = []
    for j, yv in enumerate(axes[y]):
        row = axes[x] if j % 2 == 0 else axes[x][::-1]
        points.extend({x: xv, y: yv} for xv in row)
    return points


def chunk_count(
    axes: Mapping[str, Sequence[float]], chunk_size: int, names: Sequence[str] = AXES
) -> int:
    """How many chunks of at most ``chunk_size`` points the grid is cut into."""
    if not (isinstance(chunk_size, int) and not isinstance(chunk_size, bool) and chunk_size > 0):
        raise ValueError(f"chunk_size = {chunk_size!r} is not allowed; allowed: an integer > 0")
    return math.ceil(len(grid_points(axes, names)) / chunk_size)


def grid_chunk(
    axes: Mapping[str, Sequence[float]], chunk_size: int, index: int, names: Sequence[str] = AXES
) -> list[dict]:
    """The points of chunk ``index`` (0-based) of the grid (module docstring), its axes among
    ``names``."""
    count = chunk_count(axes, chunk_size, names)
    if not (isinstance(index, int) and 0 <= index < count):
        raise ValueError(f"chunk index = {index!r} is not allowed; allowed: 0 ... {count - 1}")
    points = grid_points(axes, names)
    n = len(points)
    return points[index * n // count : (index + 1) * n // count]


def map_axes(spec: Mapping) -> dict[str, tuple[float, ...]]:
    """The axes of a map's configuration (``spec["axes"]``, each ``{low, high, points}``) as
    ``{parameter: values}`` (:func:`linear_axis`)."""
    return {
        name: linear_axis(axis["low"], axis["high"], axis["points"])
        for name, axis in spec["axes"].items()
    }
