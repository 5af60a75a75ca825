"""Brent's bounded minimisation (postprocess.brent) gives scipy's results to the last bit."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from brachistochrone.postprocess.brent import minimize_bounded

#: Functions of one variable with interior, end-point and flat minima, smooth and not.
ZOO = {
    "parabola": (lambda x: (x - 0.3) ** 2, (0.0, 1.0)),
    "quartic": (lambda x: (x - 1.7) ** 4 + 0.1 * x, (0.0, 3.0)),
    "cosine": (lambda x: math.cos(3 * x), (0.0, 2.0)),
    "kink": (lambda x: abs(x - 0.123456789), (-1.0, 1.0)),
    "end point": (lambda x: x, (2.0, 5.0)),
    "flat": (lambda x: 1.0, (0.0, 1.0)),
    "narrow well": (lambda x: -1.0 / (1e-8 + (x - 0.17632) ** 2), (0.17, 0.18)),
    "numpy scalar": (lambda x: np.float64(np.sin(x) * np.exp(-x)), (-1.0, 2.0)),
}


@pytest.mark.parametrize("name", ZOO)
@pytest.mark.parametrize("xatol", [1e-5, 1e-12])
def test_same_bits_as_scipy(name, xatol):
    f, bounds = ZOO[name]
    ours = minimize_bounded(f, bounds, xatol=xatol)
    theirs = minimize_scalar(f, bounds=bounds, method="bounded", options={"xatol": xatol})
    assert ours.x == theirs.x and ours.fun == theirs.fun
    assert ours.nfev == theirs.nfev and ours.status == theirs.status


def test_known_minimum():
    out = minimize_bounded(lambda x: (x - 0.3) ** 2, (0.0, 1.0), xatol=1e-12)
    assert out.success and out.x == pytest.approx(0.3, abs=1e-10)


def test_evaluation_limit_and_bad_bounds():
    out = minimize_bounded(math.cos, (0.0, 6.0), xatol=1e-15, maxiter=3)
    assert out.status == 1 and out.nfev == 3 and not out.success
    with pytest.raises(ValueError, match="lower bound exceeds"):
        minimize_bounded(math.cos, (1.0, 0.0))
    with pytest.raises(ValueError, match="finite"):
        minimize_bounded(math.cos, (0.0, math.inf))
