"""The replication report ``REPLICATION.md``: numbers read from the pipeline's results, prose
from a template.

Two steps, kept apart (prose apart from numbers):

1. :func:`collect_numbers` reads the input artifacts (:data:`INPUTS`, the figures and their
   captions) and computes every number the report states into one JSON-ready dict, written
   next to the report as ``results/replication_numbers.json``. A number that is missing
   (absent file, column, row or key, an empty cell, NaN where a value is required, a verdict
   cell that is not a verdict word) raises :class:`MissingNumber` naming the file and the key.
2. :func:`render` fills the Jinja2 template ``templates/REPLICATION.md.j2`` (all the prose)
   from those numbers. Numbers are stored at full precision and formatted in the template by
   the filters of :data:`FILTERS`, so the precision of a printed number sits next to the
   sentence printing it and the numbers file stays usable as data. Undefined names fail
   (``StrictUndefined``), and every ``{{ value }}`` passes :func:`_finalize`, which refuses
   ``None``, empty text and any float not formatted by a filter: no sentence is written with
   an empty, missing or unformatted value.

:func:`write_report` does both and writes the two files only when both steps succeed. The
output depends on the inputs only (no clock, no machine): the same results give the same bytes.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np

from ..core import tolerances as tol
from ..core import verdicts

#: The template holding the report's prose, next to this module (a source of the report rule:
#: see :mod:`brachistochrone.pipeline.deps`).
PACKAGE_DATA = ("templates/REPLICATION.md.j2",)
TEMPLATE = Path(__file__).parent / PACKAGE_DATA[0]

#: Inputs of :func:`write_report`, by key: what each artifact is.
INPUTS = {
    "table1_vs_paper": "regenerated Table 1 against the printed one, cell by cell",
    "critical": "critical energy of the paper's model",
    "critical_variant": "critical energy of the consistent model",
    "variants": "t_f and final velocities under both models",
    "transversality": "transversality at t0 for every case of both models",
    "direct": "direct method against the indirect extremals",
    "claims": "the paper's textual claims checked",
    "sweep": "the energy sweep",
    "realization": "the disk rolled on its own centrodes, every case of both models",
}

#: The two models, in the order the report lists them.
MODEL_ORDER = ("as_printed", "consistent")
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


class MissingNumber(ValueError):
    """A number the report needs is not in its input; the message names file and key."""


# -- reading the inputs, checked -------------------------------------------------------------


class Table:
    """Rows of a CSV artifact with checked access."""

    def __init__(self, path):
        self.path = str(path)
        if not Path(path).is_file():
            raise MissingNumber(f"{self.path}: file missing")
        with Path(path).open(newline="") as fh:
            self.rows = list(csv.DictReader(fh))
        if not self.rows:
            raise MissingNumber(f"{self.path}: no rows")

    def where(self, **match) -> list[dict]:
        rows = [r for r in self.rows if all(r.get(k) == v for k, v in match.items())]
        if not rows:
            raise MissingNumber(f"{self.path}: no row with {match}")
        return rows

    def one(self, **match) -> dict:
        return self.where(**match)[0]

    def text(self, row: dict, key: str) -> str:
        value = row.get(key)
        if value is None or value.strip() == "":
            raise MissingNumber(f"{self.path}: column {key!r} missing or empty in row {row}")
        return value

    def number(self, row: dict, key: str, allow_nan: bool = False) -> float:
        text = self.text(row, key)
        try:
            value = float(text)
        except ValueError:
            raise MissingNumber(f"{self.path}: column {key!r} is {text!r}, not a number") from None
        if math.isnan(value) and not allow_nan:
            raise MissingNumber(f"{self.path}: column {key!r} is NaN in row {row}")
        return value

    def integer(self, row: dict, key: str) -> int:
        value = self.number(row, key)
        if value != int(value):
            raise MissingNumber(f"{self.path}: column {key!r} is {value!r}, not a count")
        return int(value)

    def verdict(self, row: dict, key: str = "verdict") -> str:
        word = self.text(row, key)
        try:
            return verdicts.check(word, f"{self.path}: column {key!r}")
        except ValueError as exc:
            raise MissingNumber(str(exc)) from None

    def column(self, key: str) -> list[float]:
        return [self.number(r, key) for r in self.rows]


def _json(path) -> dict:
    if not Path(path).is_file():
        raise MissingNumber(f"{path}: file missing")
    return json.loads(Path(path).read_text())


def _get(data: dict, key: str, path) -> float:
    if key not in data or data[key] is None:
        raise MissingNumber(f"{path}: key {key!r} missing")
    value = data[key]
    if isinstance(value, float) and math.isnan(value):
        raise MissingNumber(f"{path}: key {key!r} is NaN")
    return value


def _caption(path) -> str:
    """First sentence (the bold title) of a report caption file."""
    if not Path(path).is_file():
        raise MissingNumber(f"{path}: caption file missing")
    text = Path(path).read_text().strip()
    if not text:
        raise MissingNumber(f"{path}: empty caption")
    return text.split("**")[1] if text.startswith("**") else text.split(". ")[0]


def _span(values) -> dict:
    """``{"min": ..., "max": ...}`` of a non-empty sequence of floats."""
    return {"min": float(min(values)), "max": float(max(values))}


# -- the numbers -----------------------------------------------------------------------------


def collect_numbers(inputs: dict, figures: list, captions: list) -> dict:
    """Every number (and every text cell) the report states, JSON-ready, from the artifacts.

    Parameters
    ----------
    inputs : dict
        Paths by the keys of :data:`INPUTS`.
    figures, captions : list
        The figure PNGs and their caption files, in the same order.

    Returns
    -------
    dict
        One entry per section of the report (``table1``, ``figures``, ``variants``,
        ``transversality``, ``direct``, ``claims``, ``sweep``, ``units``), plus ``sources``
        (the input paths) and ``verdict_words``. Floats are finite and at full precision.

    Raises
    ------
    MissingNumber
        Naming the file and the key of the first number that is missing.
    """
    missing = [k for k in INPUTS if k not in inputs]
    if missing:
        raise MissingNumber(f"report inputs missing: {', '.join(missing)}")
    if len(figures) != len(captions):
        raise MissingNumber("report: one caption per figure is needed")
    table1 = Table(inputs["table1_vs_paper"])
    sweep = Table(inputs["sweep"])
    numbers = {
        "sources": {key: str(inputs[key]) for key in INPUTS},
        "verdict_words": list(verdicts.VERDICTS),
        "table1": _table1(table1),
        "figures": _figures(figures, captions),
        "variants": _variants(inputs),
        "transversality": _transversality(Table(inputs["transversality"])),
        "direct": _direct(Table(inputs["direct"])),
        "claims": _claims(Table(inputs["claims"])),
        "sweep": _sweep(sweep),
        "realization": _realization(Table(inputs["realization"])),
        "units": _units(inputs, table1, sweep),
    }
    _require_finite(numbers, "numbers")
    return numbers


def _realization(t: Table) -> dict:
    """Per model: how the disk rolled on the centrodes follows the extremal (issue 12)."""
    models = []
    for model in dict.fromkeys(t.text(r, "model") for r in t.rows):
        rows = t.where(model=model)
        gaps = [t.number(r, "rolled_minus_tf", allow_nan=True) for r in rows]
        arrived = [g for g in gaps if not math.isnan(g)]
        if not arrived:
            raise MissingNumber(f"{t.path}: model {model}: the disk arrives in no case")
        pose = [
            max(t.number(r, "max_position_error_m"), t.number(r, "max_angle_error_rad"))
            for r in rows
        ]
        worst = max(abs(g) for g in arrived)
        realized = len(arrived) == len(rows) and worst <= tol.REALIZATION_TIME_TOL
        realized = realized and max(pose) <= tol.REALIZATION_POSE_TOL
        detached = [r for r in rows if t.text(r, "detaches") == "True"]
        models.append(
            {
                "model": model,
                "cases": len(rows),
                "arrived": len(arrived),
                "rolled_minus_tf": _span(arrived),
                "max_abs_rolled_minus_tf": worst,
                "max_pose_error": max(pose),
                "verdict": verdicts.verdict(realized),
                "detached": [
                    {"case": t.text(r, "case"), "E0": t.number(r, "E0")} for r in detached
                ],
                "rows": [
                    {
                        "case": t.text(r, "case"),
                        "E0": t.number(r, "E0"),
                        "tf": t.number(r, "tf"),
                        "t_rolled": _finite_or_none(t.number(r, "t_rolled", allow_nan=True)),
                        "rolled_minus_tf": _finite_or_none(
                            t.number(r, "rolled_minus_tf", allow_nan=True)
                        ),
                        "min_F_N_rolled": t.number(r, "min_F_N_rolled"),
                        "detaches": t.text(r, "detaches") == "True",
                    }
                    for r in rows
                ],
            }
        )
    return {"source": t.path, "models": models, "time_tol": tol.REALIZATION_TIME_TOL}


def _finite_or_none(value: float):
    """A time that never comes (nan: the disk does not arrive) is ``None`` in the numbers."""
    return None if math.isnan(value) else value


def _table1(t: Table) -> dict:
    cells = [
        {
            "case": t.text(r, "case"),
            "cell": t.text(r, "cell"),
            "paper": t.text(r, "paper"),
            "regenerated": t.number(r, "regenerated"),
            "last_digit_units": t.number(r, "last_digit_units"),
            "verdict": t.verdict(r),
        }
        for r in t.rows
    ]
    worst = max(cells, key=lambda c: abs(c["last_digit_units"]))
    return {
        "source": t.path,
        "cells": cells,
        "count": len(cells),
        "verdicts": verdicts.count(c["verdict"] for c in cells),
        "worst": {k: worst[k] for k in ("case", "cell", "last_digit_units")},
    }


def _figures(figures, captions) -> list:
    rows = []
    for fig, cap in zip(figures, captions, strict=True):
        if not Path(fig).is_file() or Path(fig).stat().st_size == 0:
            raise MissingNumber(f"{fig}: figure missing or empty")
        rows.append({"path": str(fig), "caption": _caption(cap)})
    return rows


def _variants(inputs) -> dict:
    v = Table(inputs["variants"])
    crit = _json(inputs["critical"])
    crit_v = _json(inputs["critical_variant"])
    rows = [
        {
            "case": v.text(r, "case"),
            "E0": v.number(r, "E0"),
            "tf_as_printed": v.number(r, "tf_as_printed"),
            "tf_consistent": v.number(r, "tf_consistent"),
            "tf_rel_diff": v.number(r, "tf_rel_diff"),
        }
        for r in v.rows
    ]
    params = _get(crit, "params", inputs["critical"])
    return {
        "source": v.path,
        "R": _get(params, "R", inputs["critical"]),
        "rows": rows,
        # the consistent model's t_f is shorter by this fraction of the printed one's
        "tf_shorter": _span([-r["tf_rel_diff"] for r in rows]),
        "E0c": {
            "as_printed": _get(crit, "E0c", inputs["critical"]),
            "consistent": _get(crit_v, "E0c", inputs["critical_variant"]),
        },
        "E0c_source": {
            "as_printed": str(inputs["critical"]),
            "consistent": str(inputs["critical_variant"]),
        },
    }


def _transversality(t: Table) -> dict:
    models = []
    for model in MODEL_ORDER:
        rows = t.where(model=model)
        words = [t.verdict(r) for r in rows]
        models.append(
            {
                "model": model,
                "cases": len(rows),
                "verdicts": verdicts.count(words),
                "angle_deg": _span([t.number(r, "angle_deg") for r in rows]),
                "tf_rate_tangential": _span([t.number(r, "tf_rate_tangential") for r in rows]),
                "claim34_ratio_1": _span([t.number(r, "claim34_ratio_1") for r in rows]),
            }
        )
    return {"source": t.path, "models": models}


def _direct(d: Table) -> dict:
    rows, shorter = [], []
    for r in d.rows:
        row = {
            "model": d.text(r, "model"),
            "case": d.text(r, "case"),
            "tf_direct": d.number(r, "tf_direct"),
            "tf_indirect": d.number(r, "tf_indirect"),
            "tf_diff": d.number(r, "tf_diff"),
            "tf_rel_diff": d.number(r, "tf_rel_diff"),
            "verdict": d.verdict(r),
            "outcome": d.text(r, "outcome"),
            "levels": d.integer(r, "levels"),
            "intervals": d.integer(r, "intervals"),
            "mesh_verdict": d.verdict(r, "mesh_verdict"),
        }
        rows.append(row)
        if row["outcome"] == SHORTER:
            limit = d.number(r, "tf_impulsive_limit")
            shorter.append(
                {
                    "model": row["model"],
                    "case": row["case"],
                    "spin_share_initial": d.number(r, "spin_share_initial"),
                    "energy_after_first_interval": d.number(r, "energy_after_first_interval"),
                    "control_work": d.number(r, "control_work"),
                    "first_interval": d.number(r, "first_interval"),
                    "tf_impulsive_limit": limit,
                    "tf_above_limit": row["tf_direct"] - limit,
                }
            )
    by_model = []
    for model in MODEL_ORDER:
        mine = [r for r in rows if r["model"] == model]
        if not mine:
            continue
        short = [r for r in mine if r["outcome"] == SHORTER]
        by_model.append(
            {
                "model": model,
                "cases": len(mine),
                "verdicts": verdicts.count(r["verdict"] for r in mine),
                "mesh_verdicts": verdicts.count(r["mesh_verdict"] for r in mine),
                "outcomes": {o: sum(r["outcome"] == o for r in mine) for o in _outcomes(mine)},
                "max_abs_tf_diff": max(abs(r["tf_diff"]) for r in mine),
                "shorter": len(short),
                # by how much the direct t_f is below the indirect one, where it is
                "shorter_by": _span([-r["tf_diff"] for r in short]) if short else None,
                "shorter_by_rel": _span([-r["tf_rel_diff"] for r in short]) if short else None,
                "control_work": (
                    _span([s["control_work"] for s in shorter if s["model"] == model])
                    if short
                    else None
                ),
            }
        )
    return {
        "source": d.path,
        "mesh_tables": str(Path(d.path).parent / "direct" / "<model>" / "E0=<case>_mesh.csv"),
        "rows": rows,
        "shorter": shorter,
        "models": by_model,
        "max_tf_above_limit": max((s["tf_above_limit"] for s in shorter), default=None),
    }


def _outcomes(rows) -> list[str]:
    """The outcomes present, in order of first appearance."""
    return list(dict.fromkeys(r["outcome"] for r in rows))


def _claims(c: Table) -> dict:
    rows = [
        {
            "claim": c.text(r, "claim"),
            "verdict": c.verdict(r),
            "where": r.get("where") or "",
            "evidence": c.text(r, "evidence"),
        }
        for r in c.rows
    ]
    return {
        "source": c.path,
        "rows": rows,
        "count": len(rows),
        "verdicts": verdicts.count(r["verdict"] for r in rows),
    }


def monotone_ranges(E0, values) -> list[tuple]:
    """Maximal E0 ranges ``(E_start, E_end, sign)`` on which ``values`` rises (+1) or falls (-1)."""
    E0, values = np.asarray(E0, float), np.asarray(values, float)
    signs = np.sign(np.diff(values))
    ranges, start = [], 0
    for i in range(1, signs.size + 1):
        if i == signs.size or signs[i] != signs[start]:
            ranges.append((float(E0[start]), float(E0[i]), int(signs[start])))
            start = i
    return ranges


TRENDS = {1: "rises", -1: "falls", 0: "is flat"}


def _sweep(s: Table) -> dict:
    E0 = s.column("E0")
    if len(E0) < 2:
        raise MissingNumber(f"{s.path}: fewer than two energies")
    trends = []
    for key, name in SWEEP_TRENDS.items():
        ranges = [
            {"low": lo, "high": hi, "trend": TRENDS[sign]}
            for lo, hi, sign in monotone_ranges(E0, s.column(key))
        ]
        trends.append({"quantity": name, "ranges": ranges})
    mu = [s.number(r, "max_friction", allow_nan=True) for r in s.rows]
    finite = [m for m in mu if math.isfinite(m)]
    if not finite:
        raise MissingNumber(f"{s.path}: no finite max_friction")
    falls = [r for r in trends[-1]["ranges"] if r["trend"] == "falls"]
    return {
        "source": s.path,
        "points": len(E0),
        "E0_low": E0[0],
        "E0_high": E0[-1],
        "trends": trends,
        "reaction_falls": falls,
        "max_friction": _span(finite),
        "unbounded_points": sum(not math.isfinite(m) for m in mu),
    }


def _units(inputs, t: Table, s: Table) -> dict:
    crit = _json(inputs["critical"])
    E0c = _get(crit, "E0c", inputs["critical"])
    k = _get(_get(crit, "params", inputs["critical"]), "k", inputs["critical"])
    last, before = s.rows[-1], s.rows[-2]
    slope = (s.number(last, "tf") - s.number(before, "tf")) / (
        s.number(last, "E0") - s.number(before, "E0")
    )
    row7 = t.where(case="critical")
    printed = t.text(t.one(case="critical", cell="E0"), "paper")
    try:
        difference = float(printed) - E0c
    except ValueError:
        raise MissingNumber(f"{t.path}: printed E0 of row 7 is {printed!r}") from None
    return {
        "k": k,
        "row7_printed_E0": printed,
        "E0c": E0c,
        "row7_worst_units": max(abs(t.number(r, "last_digit_units")) for r in row7),
        "dtf_dE0": slope,
        "E0_difference": difference,
        "tf_shift": abs(slope * difference),
    }


def _require_finite(value, where: str) -> None:
    """No NaN or infinity among the numbers (JSON has none, and the report prints none)."""
    if isinstance(value, dict):
        for key, item in value.items():
            if item is not None:
                _require_finite(item, f"{where}.{key}")
    elif isinstance(value, list):
        for i, item in enumerate(value):
            _require_finite(item, f"{where}[{i}]")
    elif isinstance(value, float) and not math.isfinite(value):
        raise MissingNumber(f"report numbers: {where} is {value!r}")


# -- the prose -------------------------------------------------------------------------------


def _number(value, name: str) -> float:
    """The float a formatting filter prints; anything else is a template error."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"report template: filter {name!r} got {value!r}, not a number")
    if not math.isfinite(value):
        raise ValueError(f"report template: filter {name!r} got {value!r}")
    return float(value)


def fixed(value, digits: int) -> str:
    """``digits`` decimals: ``fixed(0.8721, 6) -> "0.872100"``."""
    return f"{_number(value, 'fixed'):.{digits}f}"


def signed(value, digits: int) -> str:
    """``digits`` decimals with a sign: ``signed(0.427, 3) -> "+0.427"``."""
    return f"{_number(value, 'signed'):+.{digits}f}"


def sig(value, digits: int) -> str:
    """``digits`` significant digits (``g``): ``sig(203.3218828, 4) -> "203.3"``."""
    return f"{_number(value, 'sig'):.{digits}g}"


def sci(value, digits: int, sign: bool = True) -> str:
    """Scientific notation, signed unless ``sign=False``: ``sci(2.33e-8, 2) -> "+2.33e-08"``."""
    number = _number(value, "sci")
    return f"{number:+.{digits}e}" if sign else f"{number:.{digits}e}"


def pct(value, digits: int, sign: bool = False) -> str:
    """A fraction as per cent: ``pct(-0.2317, 2, sign=True) -> "-23.17 %"``."""
    percent = 100 * _number(value, "pct")
    return f"{percent:+.{digits}f} %" if sign else f"{percent:.{digits}f} %"


def cell(value) -> str:
    """Text for a Markdown table cell: ``|`` escaped (claims quote ``|F_T|/F_N``)."""
    if not isinstance(value, str):
        raise ValueError(f"report template: filter 'cell' got {value!r}, not text")
    return value.replace("|", r"\|")


#: The formatting filters the template uses, by name.
FILTERS = {"fixed": fixed, "signed": signed, "sig": sig, "sci": sci, "pct": pct, "cell": cell}


def _finalize(value):
    """Every ``{{ value }}``: text that is not empty or a count; a float must have been
    formatted by a filter (its precision is a decision of the template, not of ``str``)."""
    if value is None or isinstance(value, (bool, float, dict, list)):
        raise ValueError(f"report template: {value!r} printed as is (format numbers with a filter)")
    if isinstance(value, str) and not value.strip():
        raise ValueError("report template: an empty value")
    return value


def environment():
    """The Jinja2 environment of the report: strict, no escaping (Markdown), filters."""
    import jinja2

    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATE.parent)),
        undefined=jinja2.StrictUndefined,
        autoescape=False,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
        finalize=_finalize,
    )
    env.filters.update(FILTERS)
    return env


#: Starts of the Markdown lines that begin a block (a heading, a table row, a list item).
BLOCK_STARTS = ("#", "|", "- ")


def unwrap(text: str) -> str:
    """Join the wrapped lines of each paragraph and list item into one line.

    The template wraps its prose at 100 columns to be read and reviewed; where a value's width
    varies, the wrapped output would be ragged. Markdown renders both the same, so each
    paragraph and each list item becomes one line: a line continues the one before unless
    either is blank, or it (without its indent) starts a block (:data:`BLOCK_STARTS`), or the
    one before is a heading or a table row.
    """
    out: list[str] = []
    for line in text.split("\n"):
        body = line.lstrip()
        previous = out[-1].lstrip() if out else ""
        continues = (
            body
            and previous
            and not body.startswith(BLOCK_STARTS)
            and not previous.startswith(("#", "|"))
        )
        if continues:
            out[-1] = f"{out[-1]} {body}"
        else:
            out.append(line)
    return "\n".join(out)


def render(numbers: dict) -> str:
    """The report's Markdown from :func:`collect_numbers`' dict (see :func:`unwrap`)."""
    return unwrap(environment().get_template(TEMPLATE.name).render(**numbers))


def write_report(inputs: dict, figures: list, captions: list, out, numbers_out=None) -> dict:
    """Write ``REPLICATION.md`` (``out``) from ``inputs`` (keys of :data:`INPUTS`) and the
    figure PNGs with their caption files (same order); and, if ``numbers_out`` is given, the
    numbers it states as JSON. Nothing is written unless both are complete. Returns the
    numbers."""
    numbers = collect_numbers(inputs, figures, captions)
    text = render(numbers)
    if numbers_out is not None:
        Path(numbers_out).write_text(
            json.dumps(numbers, indent=2, sort_keys=True, allow_nan=False) + "\n"
        )
    Path(out).write_text(text)
    return numbers
