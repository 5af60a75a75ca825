"""Energy cases: the stable string key that names each case in paths and tables."""

from __future__ import annotations

#: The case of the computed critical energy (min_t F_N = 0), Table 1's row 7: that of the
#: configured model, in the trees of both models (the audit compares them at equal energies).
CRITICAL = "critical"
#: The critical energy of a tree's own model: row 7 of the other model's Table 1 (the corrected
#: paper); in the configured model's tree it is the energy of ``critical``.
OWN_CRITICAL = "own_critical"
#: The cases solved at a computed critical energy rather than at a number.
COMPUTED = (CRITICAL, OWN_CRITICAL)


def case_key(energy) -> str:
    """Stable name of an energy case: ``10 -> "10"``, ``203.5 -> "203.5"``, ``"critical"``."""
    if energy in COMPUTED:
        return energy
    value = float(energy)
    return str(int(value)) if value.is_integer() else repr(value)


def cases(config: dict) -> list[str]:
    """Case keys of ``config["energies"]`` in config order."""
    return [case_key(e) for e in config["energies"]]


def own_cases(cases) -> list[str]:
    """The cases of a model's own paper: ``cases`` with row 7 at the model's own critical
    energy (``critical`` becomes ``own_critical``)."""
    return [OWN_CRITICAL if c == CRITICAL else c for c in cases]
