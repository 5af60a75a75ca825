"""The grid of a map: from its configuration to its points, in the order they are solved, and
its cut into chunks.

A map (configuration section ``maps``) varies one or two parameters of eq. (40), each over a
uniform axis ``{low, high, points}`` (:func:`axis_values`). Its points are visited in
*serpentine* order (:func:`grid_points`): the first axis fastest, every other row of it
backwards, so that consecutive points are neighbours on the grid and a continuation from each
point to the next never jumps. The order is cut into :func:`chunk_count` ``= ceil(n /
chunk_points)`` consecutive chunks whose sizes differ by at most one (:func:`grid_chunk`): the
split depends on the grid and ``chunk_points`` alone, so that the workflow knows its jobs when
it parses (standard library only).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

#: Significant digits an axis value is rounded to: low + i (high - low) / (points - 1) in
#: floating point is 0.30000000000000004 where the configuration means 0.3, and the paper's
#: point (k = 0.4, R = 0.5) must be a point of the grid as written. Twelve digits keep every
#: step of an axis of up to 10^4 points distinct and lose nothing a configuration writes.
AXIS_DIGITS = 12


def axis_values(low: float, high: float, points: int) -> tuple[float, ...]:
    """The ``points`` values of a uniform axis from ``low`` to ``high``, both included, each
    rounded to :data:`AXIS_DIGITS` significant digits."""
    if points == 1:
        return (float(low),)
    step = (high - low) / (points - 1)
    values = [low + i * step for i in range(points - 1)] + [high]
    return tuple(float(f"{v:.{AXIS_DIGITS}g}") for v in values)


def map_axes(spec: Mapping) -> dict[str, tuple[float, ...]]:
    """The axes of a map's configuration (``spec["axes"]``) as ``{parameter: values}``."""
    return {
        name: axis_values(axis["low"], axis["high"], axis["points"])
        for name, axis in spec["axes"].items()
    }


def check_axes(axes: Mapping[str, Sequence[float]]) -> dict[str, tuple[float, ...]]:
    """``axes`` as ``{name: tuple of floats}`` if it holds one or two parameters, each with
    strictly increasing finite values; else :class:`ValueError` naming the axis and what is
    allowed (which parameters may vary is the configuration's schema)."""
    if not isinstance(axes, Mapping) or not 1 <= len(axes) <= 2:
        raise ValueError(f"map axes: {axes!r}; allowed: one or two parameters with their values")
    checked = {}
    for name, values in axes.items():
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


def grid_points(axes: Mapping[str, Sequence[float]]) -> list[dict]:
    """The grid's points ``{name: value}`` in serpentine order (module docstring)."""
    axes = check_axes(axes)
    names = list(axes)
    if len(names) == 1:
        return [{names[0]: v} for v in axes[names[0]]]
    x, y = names
    points = []
    for j, yv in enumerate(axes[y]):
        row = axes[x] if j % 2 == 0 else axes[x][::-1]
        points.extend({x: xv, y: yv} for xv in row)
    return points


def chunk_count(axes: Mapping[str, Sequence[float]], chunk_points: int) -> int:
    """How many chunks of at most ``chunk_points`` points the grid is cut into."""
    if not (isinstance(chunk_points, int) and not isinstance(chunk_points, bool)):
        raise ValueError(f"chunk_points = {chunk_points!r} is not allowed; allowed: an integer > 0")
    if chunk_points < 1:
        raise ValueError(f"chunk_points = {chunk_points!r} is not allowed; allowed: an integer > 0")
    return math.ceil(len(grid_points(axes)) / chunk_points)


def grid_chunk(axes: Mapping[str, Sequence[float]], chunk_points: int, index: int) -> list[dict]:
    """The points of chunk ``index`` (0-based) of the grid, in the order of the continuation."""
    count = chunk_count(axes, chunk_points)
    if not (isinstance(index, int) and 0 <= index < count):
        raise ValueError(f"chunk index = {index!r} is not allowed; allowed: 0 ... {count - 1}")
    points = grid_points(axes)
    n = len(points)
    return points[index * n // count : (index + 1) * n // count]
