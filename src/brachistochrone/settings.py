"""From the workflow's configuration to typed parameters, and the checks a schema cannot do."""

from __future__ import annotations

import math

from .params import Params

CRITICAL = "critical"


class ConfigError(ValueError):
    """A configuration value is not allowed; the message names key, value and what is allowed."""


def case_key(energy) -> str:
    """Stable name of an energy case: ``10 -> "10"``, ``203.5 -> "203.5"``, ``"critical"``."""
    if energy == CRITICAL:
        return CRITICAL
    value = float(energy)
    return str(int(value)) if value.is_integer() else repr(value)


def cases(config: dict) -> list[str]:
    """Case keys of ``config["energies"]`` in config order."""
    return [case_key(e) for e in config["energies"]]


def make_params(model: str, physical: dict, boundary: dict) -> Params:
    """:class:`Params` from the ``model``, ``params`` and ``boundary`` sections."""
    return Params(model=model, **physical, **boundary)


def check(config: dict) -> None:
    """Semantic checks beyond the schema; raise :class:`ConfigError` on the first violation."""
    keys = [case_key(e) for e in config["energies"]]
    for key in keys:
        if keys.count(key) > 1:
            raise ConfigError(f"energies: {key} appears twice; each energy may appear once")
    for energy in config["energies"]:
        if energy != CRITICAL and not math.isfinite(float(energy)):
            raise ConfigError(
                f"energies: {energy!r} is not finite; allowed: positive numbers [J] or 'critical'"
            )
