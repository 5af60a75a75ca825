"""The few lines a run ends with: its warnings, where its reports are, and Table 1's verdict.

Printed by the workflow's ``onsuccess`` and ``onerror`` handlers from the artifacts on disk
(whatever exists and reads: a run of part of the targets says what it has). The verdict comes
last, so that it is the last thing on the terminal.
"""

from __future__ import annotations

import math
from pathlib import Path

from ..core import catalog
from ..core.layouts import ArtifactError
from ..core.verdicts import FAILS, HOLDS, count


def _read(entry, path: Path):
    """The artifact at ``path`` read by its catalog entry, or ``None`` if absent or damaged
    (the next run repairs it; the summary says what it can)."""
    try:
        return entry.read(path)
    except ArtifactError:
        return None


def _above_critical(tree: Path, model: str) -> list[str]:
    """One line if cases of this model's tree are above that model's critical energy."""
    above = []
    for path in sorted(tree.glob("cases/E0=*/solution.json")):
        record = _read(catalog.SOLUTION, path)
        if record and record.get("above_critical"):
            above.append(record)
    if not above:
        return []
    above.sort(key=lambda r: r["E0"])
    critical = _read(catalog.CRITICAL_ENERGY, tree / "critical_energy.json")
    own = f"its own critical energy {critical['E0c']:.7g} J" if critical else "its critical energy"
    energies = ", ".join(f"{r['E0']:.6g} J" for r in above)
    return [
        f"warning: model {model} ({tree}/): E0 = {energies} above {own}: the normal reaction of "
        "the fixed centrode would have to pull, so these motions need toothed centrodes"
    ]


def _backend(trees: dict) -> list[str]:
    """One warning if the shooting of this run fell back to scipy (no working C compiler)."""
    marker = "no working C compiler"
    for tree in trees:
        for log in sorted(Path(tree).glob("logs/*.log")):
            try:
                text = log.read_text()
            except OSError:
                continue
            for line in text.splitlines():
                if marker in line and line.startswith("warning:"):
                    return [line + " (in every job that shoots; see its log)"]
    return []


def _realization(results: Path) -> list[str]:
    path = results / "realization.csv"
    rows = _read(catalog.REALIZATION, path) or []
    lines = []
    for model in dict.fromkeys(r["model"] for r in rows):
        mine = [r for r in rows if r["model"] == model]
        gaps = [r["rolled_minus_tf"] for r in mine if not math.isnan(r["rolled_minus_tf"])]
        detached = [r["case"] for r in mine if r["detaches"]]
        text = (
            f"realization by centrodes, model {model}: the rolled disk arrives "
            f"{min(gaps):+.3g} to {max(gaps):+.3g} s from t_f"
            if gaps
            else f"realization by centrodes, model {model}: the rolled disk never arrives"
        )
        if detached:
            text += f"; a one-sided track loses it at E0 = {', '.join(detached)}"
        lines.append(text + f" ({path})")
    return lines


def _table1(results: Path) -> list[str]:
    path = results / "table1_vs_paper.csv"
    if not path.is_file():
        return []
    cells = _read(catalog.TABLE1_VS_PAPER, path)
    if cells is None:
        return [f"Table 1: {path} does not read as a comparison (it is made anew by a rerun)"]
    counts = count(c["verdict"] for c in cells)
    verdict = "reproduced" if counts[FAILS] == 0 else "NOT reproduced"
    return [
        f"Table 1 {verdict}: {counts[HOLDS]} cells hold, {counts[FAILS]} fail (within one unit "
        f"of the paper's last printed digit; {path})"
    ]


def run_summary(run: str, results, figures, trees: dict, failed: bool = False) -> str:
    """The closing lines of a run: warnings by model, reports, and Table 1's verdict last.

    ``trees`` maps each model's results folder to the model's name.
    """
    results, figures = Path(results), Path(figures)
    lines = [f"Summary of run {run!r} ({'failed' if failed else 'finished'}):"]
    lines += _backend(trees)
    for tree, model in trees.items():
        lines += _above_critical(Path(tree), model)
    lines += _realization(results)
    report = figures / "REPLICATION.md"
    if report.is_file():
        lines.append(f"replication report, every finding with its number: {report}")
    lines.append("Snakemake report with every figure and table: snakemake --report report.html")
    table = _table1(results)
    lines += table or ["Table 1: no comparison with the paper in this run"]
    return "\n".join(lines)
