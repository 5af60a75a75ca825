"""Brent's zero finder and the refined sampled minima (postprocess.brent), against scipy."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from brachistochrone.postprocess.brent import ZERO_RTOL, find_zero, refined_minima

#: Seed of the zoo of random cubics (fixed: the test is deterministic).
SEED = 20261216


def zoo():
    """Functions with a sign change on their interval: classics and random cubics."""
    yield (lambda x: x**3 - 2 * x - 5), (2.0, 3.0)
    yield (lambda x: math.cos(x) - x), (0.0, 1.0)
    yield (lambda x: math.exp(x) - 3.0), (0.0, 2.0)
    yield (lambda x: math.tan(x) - 1.0), (0.0, 1.2)
    yield (lambda x: x - 1e-13), (0.0, 1.0)
    rng = np.random.default_rng(SEED)
    for _ in range(300):
        roots = rng.uniform(-2.0, 2.0, 3)
        f = lambda x, r=roots: float((x - r[0]) * (x - r[1]) * (x - r[2]) * math.exp(0.3 * x))  # noqa: E731
        if f(-2.5) * f(2.5) < 0:
            yield f, (-2.5, 2.5)


@pytest.mark.parametrize("xtol", [2e-12, 1e-13])
def test_find_zero_agrees_with_scipys_brentq(xtol):
    """The zeros of scipy.optimize.brentq within the tolerance both promise, ``xtol + rtol
    |x|``, on the whole zoo (mostly to the last bit: the same method)."""
    count = same = 0
    for f, (a, b) in zoo():
        ours, theirs = find_zero(f, a, b, xtol=xtol), brentq(f, a, b, xtol=xtol)
        assert abs(ours - theirs) <= xtol + ZERO_RTOL * abs(theirs), (ours, theirs)
        count += 1
        same += ours == theirs
    assert count > 100 and same >= 0.9 * count


def test_find_zero_meets_its_tolerance_and_says_why_not():
    root = find_zero(lambda x: x**2 - 2.0, 0.0, 2.0, xtol=1e-14)
    assert abs(root - math.sqrt(2.0)) <= 1e-14 + 4 * 2.2e-16 * root
    assert find_zero(lambda x: x, 0.0, 1.0) == 0.0  # a zero at an end is returned as it is
    with pytest.raises(ValueError, match="must differ in sign"):
        find_zero(lambda x: x**2 + 1.0, -1.0, 1.0)
    with pytest.raises(RuntimeError, match="no zero"):
        find_zero(lambda x: (x - 0.3) ** 3, 0.0, 1.0, xtol=1e-300, rtol=0.0, maxiter=3)


def test_refined_minima_find_a_dip_between_samples():
    """A dip of width 1e-4 between samples 1e-2 apart is found and refined; round-off ripples
    of a constant are not minima."""
    x = np.linspace(0.0, 1.0, 101)

    def f(s):
        return 1.0 - 0.5 * math.exp(-(((s - 0.4237) / 1e-3) ** 2))

    minima = refined_minima(f, x, [f(s) for s in x], xatol=1e-12, prominence=1e-9)
    assert len(minima) == 1
    where, value = minima[0]
    assert abs(where - 0.4237) <= 1e-8 and abs(value - 0.5) <= 1e-12
    flat = 1.0 + 1e-16 * np.sin(np.arange(x.size))
    assert refined_minima(f, x, flat, xatol=1e-12, prominence=1e-9) == []
