"""The dense output of one DOP853 integration, called like scipy's ``OdeSolution``.

The C integrator (``dop853.c``) appends one record per accepted step: ``t_old``, ``t``, the
state ``y_old`` at ``t_old`` and the seven coefficient vectors ``F`` of scipy's
``Dop853DenseOutput``. On the step from ``t_old`` to ``t`` with ``x = (s - t_old) / (t - t_old)``
the state is ``y_old + x (F0 + (1 - x) (F1 + x (F2 + (1 - x) (F3 + ...))))``. It is evaluated
for many times at once, every time with the coefficients of its own step, in the order of
operations of scipy's (so the values are those of ``solve_ivp``'s ``sol`` to round-off): by
the integrator's library (``<system>_dense`` of ``dop853.c``, a few microseconds per call)
where the records come from one, else by numpy (the same operations, the same bits;
``tests/test_native.py`` checks that).
"""

from __future__ import annotations

import numpy as np

#: Coefficient vectors per step of the DOP853 interpolant (scipy's INTERPOLATOR_POWER).
NPOWER = 7


def record_width(nstate: int) -> int:
    """Doubles per step record: ``t_old``, ``t``, ``y_old`` and the ``NPOWER`` vectors ``F``."""
    return 2 + nstate + NPOWER * nstate


class DenseSolution:
    """Piecewise DOP853 interpolant of one integration (records of any state dimension).

    ``evaluate(records_ptr, nrec, t_ptr, n, out_ptr)``, if given, is the compiled evaluation of
    the records (see the module docstring).
    """

    def __init__(self, records: np.ndarray, evaluate=None):
        records = np.asarray(records, dtype=float)
        nstate = (records.shape[1] - 2) // (1 + NPOWER)
        if records.ndim != 2 or records.shape[1] != record_width(nstate) or not len(records):
            raise ValueError(f"dense records: shape {records.shape} is not (steps, 2 + 8 n)")
        records = records[np.argsort(records[:, 0])]  # ascending in t (steps may run backward)
        #: Dimension of the state.
        self.nstate = nstate
        self.records, self._evaluate = np.ascontiguousarray(records), evaluate
        self.t_old = records[:, 0]
        self.h = records[:, 1] - records[:, 0]
        self.y_old = records[:, 2 : 2 + nstate]
        self.F = records[:, 2 + nstate :].reshape(-1, NPOWER, nstate)
        lo = np.minimum(records[:, 0], records[:, 1])
        self._edges = lo[1:]  # interior step boundaries, ascending

    def __call__(self, t) -> np.ndarray:
        """``y(t)``: shape ``(n,)`` for a scalar ``t``, ``(n, m)`` for ``m`` times.

        Step ``j`` holds the times from ``edges[j - 1]`` (included) to ``edges[j]`` (excluded);
        times outside the span are extrapolated with the first or the last step.
        """
        t = np.asarray(t, dtype=float)
        ts = np.ascontiguousarray(np.atleast_1d(t).ravel())
        if self._evaluate is not None:
            out = np.empty((self.nstate, ts.size))
            n = len(self.records)
            self._evaluate(self.records.ctypes.data, n, ts.ctypes.data, ts.size, out.ctypes.data)
            return out[:, 0] if t.ndim == 0 else out
        step = np.searchsorted(self._edges, ts, side="right")
        x = ((ts - self.t_old[step]) / self.h[step])[:, None]
        one_minus_x = 1.0 - x
        F = self.F[step]
        out = np.zeros((ts.size, self.nstate))
        for i in range(NPOWER - 1, -1, -1):
            out += F[:, i]
            out *= x if (NPOWER - 1 - i) % 2 == 0 else one_minus_x
        out += self.y_old[step]
        return out[0] if t.ndim == 0 else out.T
