"""Where a sequence rises and where it falls: the monotone ranges of a quantity against E0.

One function for the paper's claims (:mod:`brachistochrone.audit.claims`: "t_f falls as E0
rises") and the reports (the sweep's trends in ``REPLICATION.md`` and the README), so that a
range is computed one way. Standard library only.
"""

from __future__ import annotations

#: The sign of a step, in words.
TRENDS = {1: "rises", -1: "falls", 0: "is flat"}


def _sign(step: float) -> int:
    return (step > 0) - (step < 0)


def monotone_ranges(x, values) -> list[tuple[float, float, int]]:
    """Maximal ranges ``(x_start, x_end, sign)`` over which ``values`` moves one way.

    ``sign`` is +1 where ``values`` rises strictly from one point to the next, -1 where it
    falls, 0 where it stays; ``x`` (ascending, as long as ``values``, at least two points)
    gives the ends. Neighbouring ranges share their end point.
    """
    x, values = [float(v) for v in x], [float(v) for v in values]
    if len(x) != len(values) or len(x) < 2:
        raise ValueError(
            f"monotone ranges: need two or more points, got {len(x)} and {len(values)}"
        )
    signs = [_sign(b - a) for a, b in zip(values[:-1], values[1:], strict=True)]
    ranges, start = [], 0
    for i in range(1, len(signs) + 1):
        if i == len(signs) or signs[i] != signs[start]:
            ranges.append((x[start], x[i], signs[start]))
            start = i
    return ranges


def ranges_where(x, values, sign: int) -> list[tuple[float, float]]:
    """The maximal ranges ``(x_start, x_end)`` over which ``values`` moves by ``sign``."""
    return [(lo, hi) for lo, hi, s in monotone_ranges(x, values) if s == sign]
