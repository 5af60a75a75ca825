"""Compare every number of two runs' artifacts: a change against the main it starts from.

Usage, from the repository root, after the same ``snakemake -j2`` in two checkouts::

    .venv/bin/python benchmarks/compare_runs.py BASELINE_CHECKOUT [THIS_CHECKOUT] [--limit N]

It walks ``results/`` and ``paper_figures/`` of both, and compares each CSV, JSON and
Markdown file that both hold: CSV cell by cell, JSON key by key, Markdown number by number (in
the order they appear). A number agrees when it does to :data:`RTOL` relative, or, where both
values are near zero (below :data:`NEAR_ZERO`, such as F_N at the critical energy), to
:data:`ATOL_NEAR_ZERO` absolute. Text must be equal, so that a map point that fails in one run
and not in the other (its status) is a difference. Timings, hashes, commits, dates and paths
are left aside (:data:`SKIPPED_KEYS`, :data:`SKIPPED_FILES`). Keys one run's JSON has and the
other's not are listed apart: they are added fields, not moved numbers.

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


def as_number(text: str) -> float | None:
    try:
        return float(text)
    except ValueError:
        return None


def agrees(a: float, b: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if a == b:
        return True
    if max(abs(a), abs(b)) < NEAR_ZERO:
        return abs(a - b) <= ATOL_NEAR_ZERO
    return abs(a - b) <= RTOL * max(abs(a), abs(b))


def rel(a: float, b: float) -> float:
    if a == b or math.isnan(a) or math.isnan(b) or max(abs(a), abs(b)) < NEAR_ZERO:
        return 0.0
    return abs(a - b) / max(abs(a), abs(b))


class Diff:
    def __init__(self) -> None:
        self.problems: list[str] = []
        self.added: list[str] = []
        self.worst = 0.0
        self.count = 0

    def value(self, where: str, a, b) -> None:
        x, y = as_number(str(a)), as_number(str(b))
        if x is not None and y is not None and not isinstance(a, bool):
            self.count += 1
            self.worst = max(self.worst, rel(x, y))
            if not agrees(x, y):
                self.problems.append(f"{where}: {a} vs {b}")
        elif str(a) != str(b):
            self.problems.append(f"{where}: {a!r} vs {b!r}")


def compare_csv(a: Path, b: Path, diff: Diff) -> None:
    rows_a = list(csv.reader(a.open()))
    rows_b = list(csv.reader(b.open()))
    if len(rows_a) != len(rows_b):
        diff.problems.append(f"{len(rows_a)} rows vs {len(rows_b)}")
        return
    header = rows_a[0] if rows_a else []
    for i, (ra, rb) in enumerate(zip(rows_a, rows_b, strict=True)):
        if len(ra) != len(rb):
            diff.problems.append(f"row {i}: {len(ra)} cells vs {len(rb)}")
            continue
        for j, (x, y) in enumerate(zip(ra, rb, strict=True)):
            name = header[j] if j < len(header) else str(j)
            if SKIPPED_KEYS.search(name):
                continue
            diff.value(f"row {i} {name}", x, y)


def compare_json(a, b, diff: Diff, where: str = "") -> None:
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            if SKIPPED_KEYS.search(key):
                continue
            if key not in a or key not in b:
                diff.added.append(f"{where}/{key} only in {'this' if key in b else 'base'}")
                continue
            compare_json(a[key], b[key], diff, f"{where}/{key}")
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            diff.problems.append(f"{where}: {len(a)} items vs {len(b)}")
            return
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            compare_json(x, y, diff, f"{where}[{i}]")
    elif a is None or b is None or isinstance(a, (dict, list)) or isinstance(b, (dict, list)):
        if a != b:
            diff.problems.append(f"{where}: {a!r} vs {b!r}")
    else:
        diff.value(where, a, b)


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
    args = cli.parse_args(argv)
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
        print(
            f"{name}: bytes moved; {diff.count} numbers, worst relative {diff.worst:.1e}: {verdict}"
        )
        for line in diff.added:
            print(f"    added: {line}")
        for line in diff.problems[: args.limit]:
            print(f"    {line}")
        bad += bool(diff.problems)
    print(f"{identical} files byte-identical; {bad} with numbers or text that disagree")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
