"""The erratum of the paper: every departure of its printed text that the replication finds.

``paper_figures/ERRATUM.md`` lists, one entry each, the printed statement, the corrected one,
the number that decides it and the artifact that number is read from. The numbers come from
the artifacts through the catalog (the section functions of :mod:`.numbers`, the same as the
replication report's), the prose from the template ``templates/ERRATUM.md.j2``, rendered
strictly (:mod:`.rendering`): an entry without its number is not written.

The departures: the R^2 missing in eq. (18); the unit of k; transversality (34) at t0; the
printed model's missing minimum (the direct method, where it was run, and the first-order
rate at which the printed extremals' t_f could still drop; the minimum under bounded controls
against Table 1's t_f and the impulsive limit, where it was solved); realization by centrodes;
the claims about F_N and the friction coefficient; the energy of row 7; what the fit of the
parameters to the printed Table 1 finds (:func:`.numbers.parameter_fit`); and what the
derivation shows (:func:`derivation`, from ``derivation_facts.json``): eq. (4) is the kinetic
energy of a thin ring, the ``a_ij dot`` of eqs. (7) and (17) is the partial derivative, and
eq. (37) holds only for the metric without ``R^2``.
"""

from __future__ import annotations

import math

from ..core import catalog
from ..core.cases import OWN_CRITICAL
from ..core.description import PRINTED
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
    "derivation_facts": catalog.DERIVATION_FACTS,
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
        "derivation": derivation(read["derivation_facts"], sources["derivation_facts"]),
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


def _plain(expression: str) -> str:
    """A formula of the record (sympy's text) as the erratum writes formulas: ``^`` for
    ``**``, ``*`` between factors kept out."""
    return expression.replace("**", "^").replace("*", " ")


def derivation(facts: dict, source: str) -> dict:
    """What the derivation shows about eqs. (4), (7), (17) and (37), from the record
    ``facts`` (``derivation_facts.json``) at ``source``: the formulas as the erratum writes
    them, the numbers as recorded."""
    models = [k.removeprefix("lambda3_final_") for k in facts if k.startswith("lambda3_final_")]
    derived = [m for m in models if m != PRINTED]
    if len(derived) != 1 or PRINTED not in models or set(facts["documents"]) != set(models):
        raise report.MissingNumber(source, f"lambda3_final of the models {models}")
    (model,) = derived
    at = {m: facts[f"lambda3_at_case_{m}"] for m in (PRINTED, model)}
    return {
        "source": source,
        "solution": facts["solution"],
        "trajectory": facts["trajectory"],
        "documents": [facts["documents"][m] for m in (PRINTED, model)],
        "document": facts["documents"][model],
        "model": model,
        "case": facts["case"],
        "E0": facts["E0"],
        "p_final": facts["p_final"],
        "R": facts["R"],
        "reduces_at_unit_R": facts["reduces_at_unit_R"],
        "lambda3_printed": _plain(facts[f"lambda3_final_{PRINTED}"]),
        "lambda3_derived": _plain(facts[f"lambda3_final_{model}"]),
        "lambda3_at_printed": at[PRINTED],
        "lambda3_at_derived": at[model],
        "lambda3_solution": facts["lambda3_solution"],
        "lambda3_ratio": at[PRINTED] / at[model],
        "inertia": _plain(facts["inertia"]),
        "body_mass": _plain(facts["body_mass"]),
        "inertia_ratio": facts["inertia_ratio"],
        "uniform_disk_ratio": facts["uniform_disk_ratio"],
        "a33": _plain(facts["a33"]),
        "a33_ratio": facts["a33_ratio"],
        "total_mass": _plain(facts["total_mass"]),
        "metric_dt": _plain(facts["metric_dt"]),
        "metric_dq_nonzero": facts["metric_dq_nonzero"],
        "metric_dq_count": facts["metric_dq_count"],
    }
