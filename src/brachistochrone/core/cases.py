"""Energy cases: the stable string key that names each case in paths and tables."""

from __future__ import annotations

#: The case of the computed critical energy (min_t F_N = 0), Table 1's row 7.
CRITICAL = "critical"


def case_key(energy) -> str:
    """Stable name of an energy case: ``10 -> "10"``, ``203.5 -> "203.5"``, ``"critical"``."""
    if energy == CRITICAL:
        return CRITICAL
    value = float(energy)
    return str(int(value)) if value.is_integer() else repr(value)


def cases(config: dict) -> list[str]:
    """Case keys of ``config["energies"]`` in config order."""
    return [case_key(e) for e in config["energies"]]
