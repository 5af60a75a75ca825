"""The erratum of the paper: every departure of its printed text that the replication finds.

``paper_figures/ERRATUM.md`` lists, one entry each, the printed statement, the corrected one,
the number that decides it and the artifact that number is read from. The numbers come from
the artifacts through the catalog (the section functions of :mod:`.numbers`, the same as the
replication report's), the prose from the template ``templates/ERRATUM.md.j2``, rendered
strictly (:mod:`.rendering`): an entry without its number is not written.

The departures: the R^2 missing in eq. (18); the unit of k; transversality (34) at t0; the
printed model's missing minimum (the direct method, where it was run, and the first-order
rate at which the printed extremals' t_f could still drop; the minimum under bounded controls
against Table 1's t_f and the impulsive limit, where it was solved); realization by centrodes; the
claims about F_N and the friction coefficient; the energy of row 7; and what the fit of the
parameters to the printed Table 1 finds (:func:`.numbers.parameter_fit`).
"""

from __future__ import annotations

import math

from ..core import catalog
from ..core.cases import OWN_CRITICAL
from . import numbers as report

#: The template of the erratum, in the templates folder of :mod:`.rendering` (a source of the
#: erratum rule: see :mod:`brachistochrone.pipeline.deps`).
PACKAGE_DATA = ("templates/ERRATUM.md.j2",)
TEMPLATE = "ERRATUM.md.j2"

#: Inputs of the erratum, by key: the catalog entry of each (``critical_variant`` and
#: ``corrected_table1`` are the other model's; ``direct`` and ``bounded`` are optional, see
#: :data:`~.numbers.OPTIONAL`).
INPUTS = {
    "table1_vs_paper": catalog.TABLE1_VS_PAPER,
    "critical": catalog.CRITICAL_ENERGY,
    "critical_variant": catalog.CRITICAL_ENERGY,
    "variants": catalog.VARIANTS,
    "transversality": catalog.TRANSVERSALITY,
    "claims": catalog.CLAIMS,
    "sweep": catalog.SWEEP,
    "realization": catalog.REALIZATION,
    "corrected_table1": catalog.TABLE1,
    "parameter_fit": catalog.PARAMETER_FIT,
    "parameter_directions": catalog.PARAMETER_DIRECTIONS,
    "direct": catalog.DIRECT_COMPARISON,
    "bounded": catalog.DIRECT_BOUNDED,
}
#: The claims of the text about the normal reaction and the friction coefficient (their
#: first words in ``claims.csv``).
REACTION_CLAIMS = ("the normal reaction", "the friction coefficient", "min F_N")


def collect(inputs: dict) -> dict:
    """Every number the erratum states, JSON-ready, from the artifacts ``inputs`` (paths by
    the keys of :data:`INPUTS`; ``direct`` and ``bounded`` may be missing)."""
    missing = [k for k in INPUTS if k not in inputs and k not in report.OPTIONAL]
    if missing:
        raise report.MissingNumber("erratum inputs", f"missing: {', '.join(missing)}")
    read = {key: INPUTS[key].read(path) for key, path in inputs.items() if key in INPUTS}
    sources = {key: str(path) for key, path in inputs.items() if key in INPUTS}
    cells = read["table1_vs_paper"]
    found = {
        "sources": sources,
        "table1": report.table1(cells),
        "variants": report.variants(
            read["variants"], read["critical"], read["critical_variant"], sources
        ),
        "transversality": report.transversality(read["transversality"]),
        "direct": report.direct(read["direct"]) if "direct" in read else None,
        "bounded": report.bounded(read["bounded"]) if "bounded" in read else None,
        "realization": report.realization(read["realization"]),
        "sweep": report.sweep(read["sweep"], sources["sweep"]),
        "units": report.units(read["critical"], cells, read["sweep"]),
        "reaction_claims": _reaction_claims(read["claims"]),
        "corrected_row7": _corrected_row7(read["corrected_table1"], read["critical_variant"]),
        "parameter_fit": report.parameter_fit(read["parameter_fit"], read["parameter_directions"]),
    }
    report.require_finite(found, "erratum")
    return found


def _reaction_claims(rows) -> dict:
    """The text's claims about F_N and the friction coefficient that the replication finds
    false, with where they hold."""
    mine = [r for r in rows if r["claim"].startswith(REACTION_CLAIMS)]
    failing = [{k: r[k] for k in ("claim", "where")} for r in mine if r["verdict"] == "fails"]
    if not mine:
        raise report.MissingNumber(rows.path, "no claim about the normal reaction")
    return {"source": rows.path, "checked": len(mine), "failing": failing}


def _corrected_row7(table: dict, critical: dict) -> dict:
    """Row 7 of the other model's Table 1, at that model's own critical energy (``None`` where
    the configuration has no critical case)."""
    E0c = critical["E0c"]
    rows = [i for i, e in enumerate(table["E0"]) if math.isclose(e, E0c, rel_tol=0, abs_tol=0)]
    if not rows:
        return None  # no critical case configured: row 7 not evaluated
    i = rows[0]
    above = [float(e) for e in table["E0"] if e > E0c]
    return {
        "case": OWN_CRITICAL,
        "E0": float(table["E0"][i]),
        "tf": float(table["tf"][i]),
        "above": above,
    }
