"""Compare every number of two runs' artifacts: a change against the main it starts from.

Usage, from the repository root, after the same ``snakemake -j2`` in two checkouts::

    .venv/bin/python benchmarks/compare_runs.py BASELINE_CHECKOUT [THIS_CHECKOUT] [--limit N]

It walks ``results/`` and ``paper_figures/`` of both, and compares each CSV, JSON and
Markdown file that both hold: CSV cell by cell, JSON key by key, Markdown number by number (in
the order they appear). A number agrees when it does to :data:`RTOL` relative to its scale,
or, where both values are near zero (below :data:`NEAR_ZERO`, such as F_N at the critical
energy), to :data:`ATOL_NEAR_ZERO` absolute. Its scale is the largest magnitude of its CSV
column in either file (a value computed from larger ones carries their rounding: y_B = 1e-4 m
on a path of 0.5 m), or of the forces of its JSON record for a force. Two kinds of number are
known to less by nature, whatever the code, and are compared to what they are known to:

* the location of an extremum or event (``t_*``, ``sigma*``: the time of min F_N, of max
  friction, ...), to :data:`LOCATION_RTOL`: a minimum of a function whose values carry a
  relative rounding eps is located only to about sqrt(eps) of its time scale;
* a friction coefficient (``mu*``), ``|F_T| / F_N``, which goes to infinity where F_N touches
  zero: it agrees to RTOL of max(1, mu), or by its reciprocal ``F_N / |F_T|`` to RTOL;
* a CSV row at a located time (its ``t`` moved within LOCATION_RTOL): the values at a time
  that moved are not compared, and the rows are counted.

Words must be equal (numbers inside text are compared as numbers), so that a map point that
fails in one run and not in the other (its status) is a difference. ``--strict`` compares
every number to :data:`RTOL` of its own magnitude, nothing counted apart. Timings, hashes,
commits, dates and paths are left aside (:data:`SKIPPED_KEYS`, :data:`SKIPPED_FILES`). Keys
one run's JSON has and the other's not are listed apart: they are added fields, not moved
numbers.

It prints, per file, whether its bytes are identical, the largest relative difference of its
numbers, and every disagreement; it exits 1 if any number or text disagrees.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import re
import sys
from pathlib import Path

#: Relative agreement asked of every number (issue 25: the default run keeps its numbers).
RTOL = 1e-11
#: Locations of extrema and events: sqrt of the double precision (1e-8) with a margin of 100.
LOCATION_RTOL = 1e-6
LOCATION = re.compile(r"^(t_|sigma)")
FRICTION = re.compile(r"^mu")
#: Below this magnitude in both runs a value is zero up to the solver's tolerances ...
NEAR_ZERO = 1e-4
#: ... and agrees to this absolute difference (1e-6 N for F_N at the critical energy).
ATOL_NEAR_ZERO = 1e-6
#: JSON keys whose values are timings, hashes, versions or places, not results.
SKIPPED_KEYS = re.compile(
    r"(time|seconds|elapsed|duration|sha256|hash|digest|git|commit|date|host|python|"
    r"version|path|cache|load|bytes|size|mtime)",
    re.IGNORECASE,
)
#: Files whose every value is a timing or a hash.
SKIPPED_FILES = re.compile(r"(benchmarks\.csv|manifest|provenance|integrity|\.records?/)")
NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")
ROOTS = ("results", "paper_figures")
STRICT = False


def as_number(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def agrees(a: float, b: float, rtol: float = RTOL, scale: float = 0.0) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if a == b:
        return True
    if max(abs(a), abs(b)) < NEAR_ZERO and scale < NEAR_ZERO:
        return abs(a - b) <= ATOL_NEAR_ZERO
    return abs(a - b) <= rtol * max(abs(a), abs(b), scale)


def rel(a: float, b: float, scale: float = 0.0) -> float:
    if a == b or math.isnan(a) or math.isnan(b) or max(abs(a), abs(b), scale) < NEAR_ZERO:
        return 0.0
    return abs(a - b) / max(abs(a), abs(b), scale)


def reciprocal(x: float) -> float:
    return 0.0 if math.isinf(x) else (math.inf if x == 0 else 1.0 / x)


class Diff:
    def __init__(self) -> None:
        self.problems: list[str] = []
        self.added: list[str] = []
        self.worst = 0.0
        self.count = 0
        self.kinds: dict[str, float] = {}
        self.located = 0

    def value(self, where: str, a, b, name: str = "", scale: float = 0.0) -> None:
        x, y = as_number(str(a)), as_number(str(b))
        if x is not None and y is not None and not isinstance(a, bool):
            self.count += 1
            rtol, kind = RTOL, "plain"
            if not STRICT and FRICTION.match(name):
                kind = "friction"
                # |mu| to RTOL of max(1, mu), or its reciprocal F_N/|F_T| to RTOL absolute
                both = (rel(x, y, 1.0), abs(reciprocal(x) - reciprocal(y)))
                r = min((v for v in both if not math.isnan(v)), default=math.inf)
                self.kinds[kind] = max(self.kinds.get(kind, 0.0), r)
                self.worst = max(self.worst, r)
                if r > RTOL:
                    self.problems.append(f"{where}: {a} vs {b}")
                return
            if not STRICT and LOCATION.match(name):
                rtol, kind, scale = LOCATION_RTOL, "location", 0.0
            elif STRICT:
                scale = 0.0
            r = rel(x, y, scale)
            self.worst = max(self.worst, r)
            self.kinds[kind] = max(self.kinds.get(kind, 0.0), r)
            if not agrees(x, y, rtol, scale):
                self.problems.append(f"{where}: {a} vs {b}")
        elif str(a) != str(b):
            self.text(where, str(a), str(b))

    def text(self, where: str, a: str, b: str) -> None:
        """Text cells: the words equal, the numbers in them compared as numbers."""
        na, nb = NUMBER.findall(a), NUMBER.findall(b)
        if len(na) != len(nb) or NUMBER.sub("#", a) != NUMBER.sub("#", b):
            self.problems.append(f"{where}: {a!r} vs {b!r}")
            return
        for i, (x, y) in enumerate(zip(na, nb, strict=True)):
            self.value(f"{where} number {i}", x, y)


def column_scales(*tables) -> dict[int, float]:
    """The largest finite magnitude of each column over the data rows of ``tables``."""
    scales: dict[int, float] = {}
    for rows in tables:
        for row in rows[1:]:
            for j, cell in enumerate(row):
                x = as_number(cell)
                if x is not None and math.isfinite(x):
                    scales[j] = max(scales.get(j, 0.0), abs(x))
    return scales


def located(header, ra, rb) -> bool:
    """Whether a row is one at a located time (the minimum of F_N, of the base speed, ...,
    inserted in a grid): its time column moved within :data:`LOCATION_RTOL`, beyond
    :data:`RTOL`. Its other cells are values at a time that moved, not comparable to RTOL."""
    if STRICT or "t" not in header:
        return False
    j = header.index("t")
    x, y = as_number(ra[j]), as_number(rb[j])
    if x is None or y is None or x == y:
        return False
    return not agrees(x, y) and agrees(x, y, LOCATION_RTOL)


def compare_csv(a: Path, b: Path, diff: Diff) -> None:
    rows_a = list(csv.reader(a.open()))
    rows_b = list(csv.reader(b.open()))
    if len(rows_a) != len(rows_b):
        diff.problems.append(f"{len(rows_a)} rows vs {len(rows_b)}")
        return
    header = rows_a[0] if rows_a else []
    scales = column_scales(rows_a, rows_b)
    for i, (ra, rb) in enumerate(zip(rows_a, rows_b, strict=True)):
        if len(ra) != len(rb):
            diff.problems.append(f"row {i}: {len(ra)} cells vs {len(rb)}")
            continue
        if i and located(header, ra, rb):
            diff.located += 1
            continue
        for j, (x, y) in enumerate(zip(ra, rb, strict=True)):
            name = header[j] if j < len(header) else str(j)
            if SKIPPED_KEYS.search(name):
                continue
            diff.value(f"row {i} {name}", x, y, name, scales.get(j, 0.0))


def force_scale(*records) -> float:
    """The largest magnitude among the forces (``F_*``) of JSON records."""
    values = [
        abs(v)
        for r in records
        for k, v in r.items()
        if k.startswith("F_")
        and isinstance(v, (int, float))
        and not isinstance(v, bool)
        and math.isfinite(v)
    ]
    return max(values, default=0.0)


def compare_json(a, b, diff: Diff, where: str = "") -> None:
    if isinstance(a, dict) and isinstance(b, dict):
        forces = force_scale(a, b)
        for key in sorted(set(a) | set(b)):
            if SKIPPED_KEYS.search(key):
                continue
            if key not in a or key not in b:
                diff.added.append(f"{where}/{key} only in {'this' if key in b else 'base'}")
                continue
            if isinstance(a[key], (dict, list)):
                compare_json(a[key], b[key], diff, f"{where}/{key}")
            else:
                scale = forces if key.startswith("F_") else 0.0
                compare_leaf(a[key], b[key], diff, f"{where}/{key}", key, scale)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            diff.problems.append(f"{where}: {len(a)} items vs {len(b)}")
            return
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            compare_json(x, y, diff, f"{where}[{i}]")
    else:
        compare_leaf(a, b, diff, where)


def compare_leaf(a, b, diff: Diff, where: str, name: str = "", scale: float = 0.0) -> None:
    if a is None or b is None or isinstance(a, (dict, list)) or isinstance(b, (dict, list)):
        if a != b:
            diff.problems.append(f"{where}: {a!r} vs {b!r}")
    else:
        diff.value(where, a, b, name, scale)


def compare_md(a: Path, b: Path, diff: Diff) -> None:
    ta, tb = a.read_text(), b.read_text()
    na, nb = NUMBER.findall(ta), NUMBER.findall(tb)
    if len(na) != len(nb):
        diff.problems.append(f"{len(na)} numbers vs {len(nb)}")
        return
    for i, (x, y) in enumerate(zip(na, nb, strict=True)):
        diff.value(f"number {i}", x, y)
    if NUMBER.sub("#", ta) != NUMBER.sub("#", tb):
        diff.problems.append("the text around the numbers differs")


def files(root: Path) -> dict[str, Path]:
    found = {}
    for top in ROOTS:
        for path in sorted((root / top).rglob("*")):
            if path.is_file() and path.suffix in {".csv", ".json", ".md"}:
                name = str(path.relative_to(root))
                if not SKIPPED_FILES.search(name):
                    found[name] = path
    return found


def main(argv: list[str]) -> int:
    cli = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    cli.add_argument("base", type=Path, help="the checkout of the main this change starts from")
    cli.add_argument("this", type=Path, nargs="?", default=Path("."), help="default: here")
    cli.add_argument("--limit", type=int, default=20, help="disagreements shown per file")
    cli.add_argument("--strict", action="store_true", help="every number to RTOL of itself")
    args = cli.parse_args(argv)
    global STRICT
    STRICT = args.strict
    base, this = args.base, args.this
    fa, fb = files(base), files(this)
    bad = 0
    for name in sorted(set(fa) - set(fb)):
        print(f"only in base: {name}")
    for name in sorted(set(fb) - set(fa)):
        print(f"only in this: {name}")
    identical = 0
    for name in sorted(set(fa) & set(fb)):
        a, b = fa[name], fb[name]
        if a.read_bytes() == b.read_bytes():
            identical += 1
            continue
        diff = Diff()
        if a.suffix == ".csv":
            compare_csv(a, b, diff)
        elif a.suffix == ".json":
            compare_json(json.loads(a.read_text()), json.loads(b.read_text()), diff)
        else:
            compare_md(a, b, diff)
        verdict = "DIFFERS" if diff.problems else "agrees"
        kinds = ", ".join(f"{kind} {worst:.1e}" for kind, worst in sorted(diff.kinds.items()))
        rows = f", {diff.located} rows at a located time" if diff.located else ""
        print(f"{name}: bytes moved; {diff.count} numbers{rows}; worst ({kinds}): {verdict}")
        for line in diff.added:
            print(f"    added: {line}")
        for line in diff.problems[: args.limit]:
            print(f"    {line}")
        bad += bool(diff.problems)
    print(f"{identical} files byte-identical; {bad} with numbers or text that disagree")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
