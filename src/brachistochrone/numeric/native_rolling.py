"""The compiled rolling system (``rolling.c``): a described body rolled on an extremal's
centrodes, integrated by the C DOP853 of :mod:`.native` (see
:mod:`brachistochrone.realization.extremal_rolling` for its use and its mechanics). Its
library is built from the model's C text followed by the body's (``C_BODY`` of
:mod:`.rolling_body`); ``par`` of :meth:`NativeRolling.rates` and of the integration is the
model's parameters followed by the body's."""

from __future__ import annotations

import numpy as np

from .native import LONG, POINTER, NativeIntegrator


class NativeRolling(NativeIntegrator):
    """The rolling system (``rolling.c``): a described body on an extremal's centrodes.

    Its state is ``(y, u, w)``: the extremal's reduced state at the contact (whose ``q4`` is
    the rolling parameter ``sigma``), the kinetic speed and the work of the thrust and the mass
    change (see :mod:`brachistochrone.realization.extremal_rolling`).
    """

    #: Jet components: b, b', b'', r, r', r'' as (x, y) pairs.
    NJET = 12

    def __init__(self, model: str, body: str):
        super().__init__(model + "\n" + body, "rolling")
        self._jets = self._lib.rolling_jets
        self._rates = self._lib.rolling_rates
        self._jets.argtypes = [LONG, POINTER, POINTER, POINTER]
        self._rates.argtypes = [LONG, POINTER, POINTER, POINTER, POINTER]
        self._jets.restype = self._rates.restype = None
        #: Dimension of the extremal's reduced state.
        self.nmodel = self.nstate - 2

    def jets(self, y, par) -> np.ndarray:
        """Centrodes' jets ``(12, n)`` at extremal states ``y`` of shape ``(9, n)``."""
        y = np.ascontiguousarray(y, dtype=float)
        if y.ndim != 2 or y.shape[0] != self.nmodel:
            raise ValueError(f"y: shape {y.shape}, expected ({self.nmodel}, n)")
        out = np.empty((self.NJET, y.shape[1]))
        par = np.ascontiguousarray(par, dtype=float)
        self._jets(y.shape[1], y.ctypes.data, par.ctypes.data, out.ctypes.data)
        return out

    def rates(self, t, X, par) -> np.ndarray:
        """The rolling system's ``dX/dt`` at times ``t`` (n) and states ``X`` (nstate, n)."""
        t = np.ascontiguousarray(t, dtype=float)
        X = np.ascontiguousarray(X, dtype=float)
        if X.shape != (self.nstate, t.size):
            raise ValueError(f"X: shape {X.shape}, expected ({self.nstate}, {t.size})")
        out = np.empty_like(X)
        par = np.ascontiguousarray(par, dtype=float)
        self._rates(t.size, t.ctypes.data, X.ctypes.data, par.ctypes.data, out.ctypes.data)
        return out
