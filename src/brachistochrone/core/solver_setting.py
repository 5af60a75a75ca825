"""The solver setting of a run: the integration tolerances and the backend of every shot.

A run integrates the reduced ODEs in many places: the solve of each case, the critical energy,
the sweep, the maps and their curves, the sensitivities, the parameter fit, and the
re-integration of a stored solution (:func:`brachistochrone.solving.extremal.reconstruct`) by
the analysis, the realization and ``make verify``. :class:`SolverSetting` is the one object
that carries the configuration's ``solver.rtol``, ``solver.atol`` and ``solver.backend`` to
each of them: built once from the configuration (:meth:`SolverSetting.from_config`), handed to
every rule that solves, and down to each shooting map
(:meth:`brachistochrone.solving.shooting.ShootingMap.of`).

Every record made from a solve stores it (:meth:`SolverSetting.as_record`: the keys of
:data:`RECORD_KEYS`, with ``backend_used``, what ``"auto"`` resolved to), and whatever
re-integrates a stored solution takes its setting from that record
(:meth:`SolverSetting.from_record`), so that a run at other tolerances is re-integrated, and
verified, at its own.

Numbers only, no numpy (the ``core`` layer).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from .defaults import DEFAULTS

#: Backends of the shooting (``brachistochrone.solving.shooting``), the default first:
#: ``native`` (DOP853 in C), ``scipy`` (solve_ivp, the reference), ``auto`` (native where its
#: library is cached or a C compiler works, else scipy).
BACKENDS = ("auto", "native", "scipy")
#: What a backend is when it runs: ``auto`` resolves to one of these.
RESOLVED_BACKENDS = ("native", "scipy")
#: The keys of the setting in a record (a solve's, a re-integration's, a run's provenance).
RECORD_KEYS = ("rtol", "atol", "backend", "backend_used")
#: Their layout types (:data:`brachistochrone.core.layouts.TYPES`), for the catalog's records.
RECORD_LAYOUT = dict(rtol="number", atol="number", backend="text", backend_used="text")
#: The keys :meth:`SolverSetting.from_config` reads from the ``solver`` section (its other key,
#: ``trajectory_points``, is the sampling of the stored trajectory, not of the integration).
CONFIG_KEYS = ("rtol", "atol", "backend")


class SolverSettingError(ValueError):
    """A solver setting that is not allowed, or a record without one; the message names the
    key, the value and what is allowed."""


def _tolerance(key: str, value) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise SolverSettingError(
            f"solver.{key} = {value!r} is not allowed; allowed: a number > 0 "
            "(a tolerance of the DOP853 integration)"
        )
    if not (math.isfinite(value) and value > 0):
        raise SolverSettingError(
            f"solver.{key} = {value!r} is not allowed; allowed: a finite number > 0 "
            "(a tolerance of the DOP853 integration)"
        )
    return float(value)


def _backend(key: str, value, allowed=BACKENDS) -> str:
    if value not in allowed:
        raise SolverSettingError(
            f"{key} = {value!r} is not allowed; allowed: one of {', '.join(allowed)} "
            "(auto: native if a C compiler works or its library is cached, else scipy)"
        )
    return value


@dataclass(frozen=True)
class SolverSetting:
    """The integration tolerances and the backend of every shot of a run.

    ``rtol``, ``atol``: the relative and absolute tolerances of DOP853 (> 0); ``backend``: one
    of :data:`BACKENDS`. The defaults are the configuration's (:mod:`.defaults`).
    """

    rtol: float = DEFAULTS["solver"]["rtol"]
    atol: float = DEFAULTS["solver"]["atol"]
    backend: str = DEFAULTS["solver"]["backend"]

    def __post_init__(self):
        # Stored as given (1e-12 stays the float 1e-12): a record written from it has the
        # bytes of one written from the configuration's numbers.
        _tolerance("rtol", self.rtol)
        _tolerance("atol", self.atol)
        _backend("solver.backend", self.backend)

    @classmethod
    def from_config(cls, solver: Mapping) -> SolverSetting:
        """The setting of the configuration's ``solver`` section (its keys ``rtol``, ``atol``,
        ``backend``; ``trajectory_points`` is not the integration's and is left out).

        Raises :class:`SolverSettingError` naming a missing key or a value not allowed.
        """
        missing = [key for key in CONFIG_KEYS if key not in solver]
        if missing:
            raise SolverSettingError(
                f"solver: the key(s) {', '.join(missing)} are missing; required: "
                f"{', '.join(CONFIG_KEYS)}"
            )
        return cls(rtol=solver["rtol"], atol=solver["atol"], backend=solver["backend"])

    def as_config(self) -> dict:
        """``{"rtol", "atol", "backend"}``: the setting as the configuration writes it (plain
        data, for a rule's params)."""
        return {"rtol": self.rtol, "atol": self.atol, "backend": self.backend}

    def as_record(self, backend_used: str) -> dict:
        """The keys of :data:`RECORD_KEYS` for a record made with this setting:
        ``backend_used`` is the backend the shots ran on (what ``"auto"`` resolved to)."""
        used = _backend("backend_used", backend_used, RESOLVED_BACKENDS)
        if self.backend != "auto" and used != self.backend:
            raise SolverSettingError(
                f"backend_used = {used!r} is not allowed with solver.backend = "
                f"{self.backend!r}; allowed: {self.backend!r}"
            )
        return {**self.as_config(), "backend_used": used}

    @classmethod
    def from_record(cls, record: Mapping, where: str = "record") -> SolverSetting:
        """The setting a record was made with (its keys of :data:`RECORD_KEYS`).

        Raises :class:`SolverSettingError` if the record has none (made before the setting was
        recorded: its tolerances are unknown, so it cannot be re-integrated as itself; make it
        again), naming ``where`` and the missing keys.
        """
        missing = [key for key in CONFIG_KEYS if key not in record]
        if missing:
            raise SolverSettingError(
                f"{where}: has no solver setting (key(s) {', '.join(missing)} missing; "
                f"required: {', '.join(RECORD_KEYS)}): it was written before the setting was "
                "recorded, so its tolerances are unknown; make it again (snakemake --forcerun "
                "solve)"
            )
        return cls(rtol=record["rtol"], atol=record["atol"], backend=record["backend"])

    def halved(self) -> SolverSetting:
        """The same backend at half the tolerances (the tolerance-halving check)."""
        return SolverSetting(self.rtol / 2, self.atol / 2, self.backend)


#: The default setting: the paper's configuration.
DEFAULT_SOLVER = SolverSetting()
