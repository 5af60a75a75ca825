"""The numbers of the reports, read off the artifacts through the catalog.

The first of the report's three parts (numbers, :mod:`.formatting`, :mod:`.rendering`): every
number ``REPLICATION.md`` and the README's findings state, computed from the input artifacts
into one JSON-ready dict (written next to the report as ``results/replication_numbers.json``)
at full precision. Each artifact is read by its catalog entry, which checks its layout whole (a
damaged input raises :class:`~brachistochrone.core.layouts.ArtifactError`); a number that the
inputs cannot give (no row of a model, no finite value where one is needed, a figure or a
caption missing) raises :class:`MissingNumber`, naming the file and what is missing.

Each section has its function (:func:`table1`, :func:`variants`, ...), public so that the
README's findings (:mod:`.readme`) take the same numbers from the same artifacts.

One section function per part of the report, all reading through the catalog with the same
checks; hence longer than the house's ~300 lines.
"""

from __future__ import annotations

import math
from pathlib import Path

from ..core import catalog, meanings, verdicts
from ..core import tolerances as tol
from ..core.cases import CRITICAL
from ..core.defaults import DEFAULTS
from ..core.layouts import ArtifactError
from ..core.params import MODELS
from ..core.trends import TRENDS, monotone_ranges

#: Inputs of the replication report, by key: the catalog entry of each.
INPUTS = {
    "table1_vs_paper": catalog.TABLE1_VS_PAPER,
    "critical": catalog.CRITICAL_ENERGY,
    "critical_variant": catalog.CRITICAL_ENERGY,
    "variants": catalog.VARIANTS,
    "transversality": catalog.TRANSVERSALITY,
    "direct": catalog.DIRECT_COMPARISON,
    "multistart": catalog.DIRECT_MULTISTART_VERDICTS,
    "claims": catalog.CLAIMS,
    "sweep": catalog.SWEEP,
    "realization": catalog.REALIZATION,
    "parameter_fit": catalog.PARAMETER_FIT,
    "parameter_directions": catalog.PARAMETER_DIRECTIONS,
}
#: Inputs the report can do without: the direct method, its multistart and the bounded-control
#: solves (an optional extra, target ``direct``); its section then says that it was not
#: evaluated and how to run it (the bounded ones are the erratum's, entry 4).
OPTIONAL = ("direct", "multistart", "bounded")
#: The other value of g the fit is asked about [m/s^2]: 9.81, the rounding of standard gravity
#: (9.80665, eq. 40) that tables are often computed with; the printed digits decide between them.
G_ROUNDED = 9.81
#: An inseparable direction involves the two masses alone where every other parameter's
#: coefficient (of a unit vector) is below this (round-off of the decomposition: ~1e-12).
MASSES_ONLY = 1e-6
#: Quantities of the sweep whose monotone ranges the report states: column -> printed name.
SWEEP_TRENDS = {
    "tf": "t_f",
    "p1f": "p1(t_f)",
    "p2f": "p2(t_f)",
    "p3f": "p3(t_f)",
    "min_F_N": "min_t F_N",
}
#: Descriptive outcome of a direct solve whose t_f is below the indirect one.
SHORTER = "direct shorter"


class MissingNumber(ArtifactError):
    """A number the report needs cannot be had from its inputs; names the file and what."""

    def __init__(self, path, problem: str):
        super().__init__(path, problem, remedy="")


def span(values) -> dict:
    """``{"min": ..., "max": ...}`` of a non-empty sequence of numbers."""
    values = [float(v) for v in values]
    return {"min": min(values), "max": max(values)}


def require_finite(value, where: str) -> None:
    """No NaN or infinity among the numbers (JSON has none, and the report prints none)."""
    if isinstance(value, dict):
        for key, item in value.items():
            if item is not None:
                require_finite(item, f"{where}.{key}")
    elif isinstance(value, list):
        for i, item in enumerate(value):
            require_finite(item, f"{where}[{i}]")
    elif isinstance(value, float) and not math.isfinite(value):
        raise MissingNumber("report numbers", f"{where} is {value!r}")


def _finite_or_none(value: float):
    """A time that never comes (nan: the disk does not arrive) is ``None`` in the numbers."""
    return None if math.isnan(value) else value


# -- the sections ----------------------------------------------------------------------------------


def table1(rows) -> dict:
    """Table 1 against the printed one (the rows of ``table1_vs_paper.csv``).

    Without rows (no configured energy is a printed row) the comparison is not evaluated:
    ``evaluated`` is false, ``worst`` is ``None`` and ``not_evaluated`` says why.
    """
    cells = [
        {k: r[k] for k in ("case", "cell", "paper", "regenerated", "last_digit_units", "verdict")}
        for r in rows
    ]
    found = {
        "source": rows.path,
        "cells": cells,
        "count": len(cells),
        "verdicts": verdicts.count(c["verdict"] for c in cells),
        "evaluated": bool(cells),
        "not_evaluated": None if cells else verdicts.NO_PRINTED_ROW,
        "worst": None,
    }
    if cells:
        worst = max(cells, key=lambda c: abs(c["last_digit_units"]))
        found["worst"] = {k: worst[k] for k in ("case", "cell", "last_digit_units")}
    return found


def figures(paths, captions) -> list:
    """The report's figures, each with the bold title of its caption file."""
    if len(paths) != len(captions):
        raise MissingNumber("report", "one caption per figure is needed")
    rows = []
    for fig, cap in zip(paths, captions, strict=True):
        if not Path(fig).is_file() or Path(fig).stat().st_size == 0:
            raise MissingNumber(fig, "figure missing or empty")
        rows.append({"path": str(fig), "caption": _caption(cap)})
    return rows


def _caption(path) -> str:
    """First sentence (the bold title) of a report caption file."""
    if not Path(path).is_file():
        raise MissingNumber(path, "caption file missing")
    text = Path(path).read_text().strip()
    if not text:
        raise MissingNumber(path, "empty caption")
    return text.split("**")[1] if text.startswith("**") else text.split(". ")[0]


def variants(rows, critical: dict, critical_variant: dict, sources: dict) -> dict:
    """The paper's models side by side (:data:`~brachistochrone.core.params.MODELS`, read from
    ``paper.yaml``), and the critical energies of the compared run's model (``critical``: the
    default, as printed) and of the paper's derived equations (``critical_variant``:
    consistent), keyed by their names."""
    derived = meanings.derived()
    diff = f"tf_{catalog.rel_diff_suffix(MODELS, derived)}"
    cases = [
        {**{k: r[k] for k in ("case", "E0", *(f"tf_{m}" for m in MODELS))}, "tf_rel_diff": r[diff]}
        for r in rows
    ]
    records = {
        "critical": (DEFAULTS["model"], critical),
        "critical_variant": (derived, critical_variant),
    }
    return {
        "source": rows.path,
        "R": critical["params"]["R"],
        "rows": cases,
        # the consistent model's t_f is shorter by this fraction of the printed one's
        "tf_shorter": span([-r["tf_rel_diff"] for r in cases]),
        "E0c": {m: r["E0c"] for m, r in records.values()},
        "E0c_source": {m: str(sources[k]) for k, (m, _r) in records.items()},
    }


def transversality(rows) -> dict:
    """Transversality (34) at t0, per model."""
    models = []
    for model in MODELS:
        mine = rows.where(model=model)
        models.append(
            {
                "model": model,
                "cases": len(mine),
                "verdicts": verdicts.count(r["verdict"] for r in mine),
                "angle_deg": span(r["angle_deg"] for r in mine),
                "tf_rate_tangential": span(r["tf_rate_tangential"] for r in mine),
                "claim34_ratio_1": span(r["claim34_ratio_1"] for r in mine),
            }
        )
    return {"source": rows.path, "models": models}


def _direct_row(r) -> dict:
    keys = ("model", "case", "tf_direct", "tf_indirect", "tf_diff", "tf_rel_diff", "verdict")
    keys += ("outcome", "levels", "intervals", "mesh_verdict")
    return {k: r[k] for k in keys}


def direct(rows) -> dict:
    """The direct method against the indirect extremals, per case and per model."""
    cases, shorter = [_direct_row(r) for r in rows], []
    for r in rows:
        if r["outcome"] == SHORTER:
            limit = r["tf_impulsive_limit"]
            if math.isnan(limit):
                raise MissingNumber(rows.path, f"{r['model']} {r['case']}: no impulsive limit")
            keys = ("spin_share_initial", "energy_after_first_interval", "control_work")
            shorter.append(
                {
                    "model": r["model"],
                    "case": r["case"],
                    **{k: r[k] for k in (*keys, "first_interval")},
                    "tf_impulsive_limit": limit,
                    "tf_above_limit": r["tf_direct"] - limit,
                }
            )
    by_model = []
    for model in MODELS:
        mine = [r for r in cases if r["model"] == model]
        if not mine:
            continue
        short = [r for r in mine if r["outcome"] == SHORTER]
        work = [s["control_work"] for s in shorter if s["model"] == model]
        by_model.append(
            {
                "model": model,
                "cases": len(mine),
                "verdicts": verdicts.count(r["verdict"] for r in mine),
                "mesh_verdicts": verdicts.count(r["mesh_verdict"] for r in mine),
                "outcomes": {
                    o: sum(r["outcome"] == o for r in mine)
                    for o in dict.fromkeys(r["outcome"] for r in mine)
                },
                "max_abs_tf_diff": max(abs(r["tf_diff"]) for r in mine),
                "shorter": len(short),
                # by how much the direct t_f is below the indirect one, where it is
                "shorter_by": span(-r["tf_diff"] for r in short) if short else None,
                "shorter_by_rel": span(-r["tf_rel_diff"] for r in short) if short else None,
                "control_work": span(work) if short else None,
            }
        )
    return {
        "source": rows.path,
        "mesh_tables": str(Path(rows.path).parent / "direct" / "<model>" / "E0=<case>_mesh.csv"),
        "rows": cases,
        "shorter": shorter,
        "models": by_model,
        "max_tf_above_limit": max((s["tf_above_limit"] for s in shorter), default=None),
    }


def bounded(rows) -> dict:
    """The printed model's bounded-control t_f per case and bound (``bounded_control.csv``):
    each against the case's Table 1 t_f and the impulsive limit, the share of the gap between
    them it closes, and whether every t_f lies between the two and falls as the bound grows."""
    found, between, falling = [], True, True
    for r in rows:
        gap = r["tf_table1"] - r["tf_impulsive_limit"]
        keys = ("case", "E0", "bound_N", "tf", "mesh", "mesh_error", "status", "tf_table1")
        found.append(
            {
                **{k: r[k] for k in keys},
                "tf_impulsive_limit": r["tf_impulsive_limit"],
                "gap_closed": (r["tf_table1"] - r["tf"]) / gap,
            }
        )
        between &= r["tf_impulsive_limit"] <= r["tf"] <= r["tf_table1"]
    for case in dict.fromkeys(r["case"] for r in found):
        mine = sorted((r for r in found if r["case"] == case), key=lambda r: r["bound_N"])
        falling &= all(a["tf"] > b["tf"] for a, b in zip(mine, mine[1:], strict=False))
    return {
        "source": rows.path,
        "rows": found,
        "between": between,
        "falling": falling,
        "max_mesh_error": max(r["mesh_error"] for r in found),
        "critical": next((r["E0"] for r in found if r["case"] == CRITICAL), None),
    }


def claims(rows) -> dict:
    """The paper's textual claims with their verdicts."""
    found = [{k: r[k] for k in ("claim", "verdict", "where", "evidence")} for r in rows]
    return {
        "source": rows.path,
        "rows": found,
        "count": len(found),
        "verdicts": verdicts.count(r["verdict"] for r in found),
    }


def sweep(columns: dict, path) -> dict:
    """The sweep's trends (monotone ranges of t_f, p(t_f), min_t F_N) and its friction."""
    E0 = [float(e) for e in columns["E0"]]
    if len(E0) < 2:
        raise MissingNumber(path, "fewer than two energies")
    trends = []
    for key, name in SWEEP_TRENDS.items():
        ranges = [
            {"low": lo, "high": hi, "trend": TRENDS[sign]}
            for lo, hi, sign in monotone_ranges(E0, columns[key])
        ]
        trends.append({"quantity": name, "ranges": ranges})
    mu = [float(m) for m in columns["max_friction"]]
    finite = [m for m in mu if math.isfinite(m)]
    if not finite:
        raise MissingNumber(path, "no finite max_friction")
    return {
        "source": str(path),
        "points": len(E0),
        "E0_low": E0[0],
        "E0_high": E0[-1],
        "trends": trends,
        "reaction_falls": [r for r in trends[-1]["ranges"] if r["trend"] == "falls"],
        "max_friction": span(finite),
        "unbounded_points": sum(not math.isfinite(m) for m in mu),
    }


def realization(rows) -> dict:
    """Per model: how the disk rolled on the centrodes follows the extremal (issue 12)."""
    models = []
    for model in dict.fromkeys(r["model"] for r in rows):
        mine = rows.where(model=model)
        arrived = [r["rolled_minus_tf"] for r in mine if not math.isnan(r["rolled_minus_tf"])]
        if not arrived:
            raise MissingNumber(rows.path, f"model {model}: the disk arrives in no case")
        pose = [max(r["max_position_error_m"], r["max_angle_error_rad"]) for r in mine]
        worst = max(abs(g) for g in arrived)
        realized = len(arrived) == len(mine) and worst <= tol.REALIZATION_TIME_TOL
        realized = realized and max(pose) <= tol.REALIZATION_POSE_TOL
        models.append(
            {
                "model": model,
                "cases": len(mine),
                "arrived": len(arrived),
                "rolled_minus_tf": span(arrived),
                "max_abs_rolled_minus_tf": worst,
                "max_pose_error": max(pose),
                "verdict": verdicts.verdict(realized),
                "detached": [{"case": r["case"], "E0": r["E0"]} for r in mine if r["detaches"]],
                "rows": [
                    {
                        "case": r["case"],
                        "E0": r["E0"],
                        "tf": r["tf"],
                        "t_rolled": _finite_or_none(r["t_rolled"]),
                        "rolled_minus_tf": _finite_or_none(r["rolled_minus_tf"]),
                        "min_F_N_rolled": r["min_F_N_rolled"],
                        "detaches": r["detaches"],
                    }
                    for r in mine
                ],
            }
        )
    return {"source": rows.path, "models": models, "time_tol": tol.REALIZATION_TIME_TOL}


def parameter_fit(rows, directions) -> dict:
    """What the printed digits pin down: each parameter's estimate and standard error, the
    combinations they cannot separate, and the value of g they were computed with."""
    params = {
        r["param"]: {k: r[k] for k in ("paper", "estimate", "std", "identifiable")} for r in rows
    }
    for name, p in params.items():
        p["name"] = name
        if not p["identifiable"]:  # no finite standard error on its own (JSON: null)
            p["std"] = None
        p["within"] = abs(p["estimate"] - p["paper"]) / p["std"] if p["identifiable"] else None
    g = params["g"]
    flat = [d for d in directions if not d["separable"]]
    separable = [d for d in directions if d["separable"]]
    return {
        "source": rows.path,
        "directions_source": directions.path,
        "rows": list(params.values()),
        "g": g,
        "g_rounded": G_ROUNDED,
        "g_rounded_stds": abs(G_ROUNDED - g["estimate"]) / g["std"],
        "inseparable": [
            {
                "combination": d["combination"],
                "singular_value": d["singular_value"],
                # M against m0 alone: the direction along which M + 2 m0 stays what it is
                "masses_only": all(abs(d[p]) < MASSES_ONLY for p in ("k", "v_r", "R", "g", "a")),
            }
            for d in flat
        ],
        "largest_singular_value": directions[0]["singular_value"],
        "weakest_separable": {
            "combination": separable[-1]["combination"],
            "singular_value": separable[-1]["singular_value"],
        },
    }


def units(critical: dict, cells, columns: dict) -> dict:
    """Row 7's energy against the computed critical energy, and what the difference moves
    (only ``k`` where the configuration has no critical case)."""
    E0c, k = critical["E0c"], critical["params"]["k"]
    if not [c for c in cells if c["case"] == "critical"]:
        return {"k": k}  # no critical case configured: row 7 is not evaluated
    slope = float((columns["tf"][-1] - columns["tf"][-2]) / (columns["E0"][-1] - columns["E0"][-2]))
    row7 = cells.where(case="critical")
    printed = cells.one(case="critical", cell="E0")["paper"]
    try:
        difference = float(printed) - E0c
    except ValueError:
        raise MissingNumber(cells.path, f"printed E0 of row 7 is {printed!r}") from None
    return {
        "k": k,
        "row7_printed_E0": printed,
        "E0c": E0c,
        "row7_worst_units": max(abs(r["last_digit_units"]) for r in row7),
        "dtf_dE0": slope,
        "E0_difference": difference,
        "tf_shift": abs(slope * difference),
    }


def multistart(rows) -> dict:
    """The multistart's verdicts, per model and case, with their counts per model."""
    keys = ("model", "case", "starts", "failed", "outcome", "verdict")
    by_model = []
    for model in MODELS:
        mine = [r for r in rows if r["model"] == model]
        if mine:
            by_model.append(
                {
                    "model": model,
                    "cases": len(mine),
                    "starts": sum(r["starts"] for r in mine),
                    "failed": sum(r["failed"] for r in mine),
                    "outcomes": {
                        o: sum(r["outcome"] == o for r in mine)
                        for o in dict.fromkeys(r["outcome"] for r in mine)
                    },
                }
            )
    return {
        "source": rows.path,
        "table": str(Path(rows.path).with_name("multistart.csv")),
        "rows": [{k: r[k] for k in keys} for r in rows],
        "models": by_model,
    }


def collect(inputs: dict, figure_paths: list, captions: list) -> dict:
    """Every number (and every text cell) ``REPLICATION.md`` states, JSON-ready.

    Parameters
    ----------
    inputs : dict
        Paths by the keys of :data:`INPUTS` (those of :data:`OPTIONAL` may be missing).
    figure_paths, captions : list
        The figure PNGs and their caption files, in the same order.

    Returns
    -------
    dict
        One entry per section of the report (``table1``, ``figures``, ``variants``,
        ``transversality``, ``direct`` (``None`` where not evaluated), ``claims``, ``sweep``,
        ``realization``, ``units``),
        plus ``sources`` (the input paths) and ``verdict_words``. Floats are finite and at
        full precision.

    Raises
    ------
    ArtifactError
        An input does not read by its layout (:class:`MissingNumber`: a number it cannot give).
    """
    missing = [k for k in INPUTS if k not in inputs and k not in OPTIONAL]
    if missing:
        raise MissingNumber("report inputs", f"missing: {', '.join(missing)}")
    given = [key for key in INPUTS if key in inputs]
    read = {key: INPUTS[key].read(inputs[key]) for key in given}
    numbers = {
        "sources": {key: str(inputs[key]) for key in given},
        "verdict_words": list(verdicts.VERDICTS),
        "table1": table1(read["table1_vs_paper"]),
        "figures": figures(figure_paths, captions),
        "variants": variants(read["variants"], read["critical"], read["critical_variant"], inputs),
        "transversality": transversality(read["transversality"]),
        "direct": direct(read["direct"]) if "direct" in read else None,
        "multistart": multistart(read["multistart"]) if "multistart" in read else None,
        "claims": claims(read["claims"]),
        "sweep": sweep(read["sweep"], inputs["sweep"]),
        "realization": realization(read["realization"]),
        "units": units(read["critical"], read["table1_vs_paper"], read["sweep"]),
        "parameter_fit": parameter_fit(read["parameter_fit"], read["parameter_directions"]),
    }
    require_finite(numbers, "numbers")
    return numbers
