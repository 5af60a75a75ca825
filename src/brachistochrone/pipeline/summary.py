"""The few lines a run ends with: its warnings, where its reports are, and Table 1's verdict.

Printed by the workflow's ``onsuccess`` and ``onerror`` handlers from the artifacts on disk
(whatever exists and reads: a run of part of the targets says what it has). The verdict comes
last, so that it is the last thing on the terminal.
"""

from __future__ import annotations

import math
from collections import Counter
from pathlib import Path

from ..core import catalog
from ..core.layouts import ArtifactError
from ..core.verdicts import FAILS, HOLDS, NO_PRINTED_ROW, count


def _read(entry, path: Path):
    """The artifact at ``path`` read by its catalog entry, or ``None`` if absent or damaged
    (the next run repairs it; the summary says what it can)."""
    try:
        return entry.read(path)
    except ArtifactError:
        return None


def _above_critical(plan, tree: str) -> list[str]:
    """One line if cases of this run in this model's tree are above that model's critical
    energy; a case solved only for Figure 6 is named as such."""
    above = []
    paper = set(plan.realized(tree))
    for case in plan.solved(tree):
        record = _read(catalog.SOLUTION, Path(tree) / "cases" / f"E0={case}" / "solution.json")
        if record and record.get("above_critical"):
            above.append((record["E0"], case not in paper))
    if not above:
        return []
    above.sort()
    critical = _read(catalog.CRITICAL_ENERGY, Path(tree) / "critical_energy.json")
    own = f"its own critical energy {critical['E0c']:.7g} J" if critical else "its critical energy"
    energies = ", ".join(
        f"{E0:.6g} J" + (" (solved for Figure 6)" if figure_only else "")
        for E0, figure_only in above
    )
    return [
        f"warning: model {plan.trees[tree]} ({tree}/): E0 = {energies} above {own}: the normal "
        "reaction of the fixed centrode would have to pull, so these motions need toothed "
        "centrodes"
    ]


def _run_logs(plan, tree: str) -> list[Path]:
    """The job logs of this run in a model tree: a case's log only for a case of the run (a
    folder keeps the logs of energies an earlier run configured)."""
    cases = set(plan.solved(tree))
    logs = []
    for log in sorted(Path(tree).glob("logs/*.log")):
        _, found, case = log.stem.rpartition("E0=")
        if not found or case in cases:
            logs.append(log)
    return logs


def _backend(plan) -> list[str]:
    """One warning if the shooting of this run fell back to scipy (no working C compiler)."""
    marker = "no working C compiler"
    for tree in plan.trees:
        for log in _run_logs(plan, tree):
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
        return [f"Table 1: {path} does not read as a comparison (`make verify` says why)"]
    if not cells:
        return [f"Table 1: not evaluated: {NO_PRINTED_ROW} ({path})"]
    counts = count(c["verdict"] for c in cells)
    verdict = "reproduced" if counts[FAILS] == 0 else "NOT reproduced"
    return [
        f"Table 1 {verdict}: {counts[HOLDS]} cells hold, {counts[FAILS]} fail (within one unit "
        f"of the paper's last printed digit; {path})"
    ]


#: What a run without the direct method lacks, and how to get it (casadi stays an extra: it
#: adds half the replicate venv's size and the target takes ~7 min, ten times a run).
WITHOUT_DIRECT = (
    "not in this run: the direct method's findings (ERRATUM entry 4, direct against indirect "
    "t_f; the multistart verdicts of REPLICATION.md) need its target: make direct (installs "
    "casadi, then about 7 min on 2 cores)"
)


#: The same for a run of a system of the user's, which has no ERRATUM nor REPLICATION.md.
WITHOUT_DIRECT_SYSTEM = (
    "not in this run: the direct method against the indirect extremals and its multistart's "
    "verdicts need its target: snakemake -j2 direct with this run's --config (make direct "
    "installs casadi)"
)


def _direct(results: Path, system: str | None) -> list[str]:
    """One line naming the findings that need ``make direct``, if this run has not made them,
    else one line counting the multistart's verdicts by outcome."""
    made = [
        Path(entry.pattern.format(results=results)).is_file()
        for entry in (catalog.DIRECT_COMPARISON, catalog.DIRECT_MULTISTART_VERDICTS)
    ]
    if not all(made):
        return [WITHOUT_DIRECT if system is None else WITHOUT_DIRECT_SYSTEM]
    path = Path(catalog.DIRECT_MULTISTART_VERDICTS.pattern.format(results=results))
    rows = _read(catalog.DIRECT_MULTISTART_VERDICTS, path)
    if rows is None:
        return [f"multistart: {path} does not read as its verdicts (`make verify` says why)"]
    outcomes = Counter(row["outcome"] for row in rows)
    said = ", ".join(f"{n} {outcome}" for outcome, n in sorted(outcomes.items()))
    return [f"multistart of the direct method, {len(rows)} cases: {said} ({path})"]


def run_summary(run: str, plan, failed: bool = False, system: str | None = None) -> str:
    """The closing lines of a run: warnings by model, reports, and Table 1's verdict last.

    ``plan`` is the run's :class:`~brachistochrone.core.run_plan.RunPlan`: the summary reads
    only its cases and its jobs' logs, never a case folder an earlier run left. ``system``
    names a system of the user's (``None``: the paper's), with which nothing of the printed
    paper is compared.
    """
    results, figures = Path(plan.results), Path(plan.figures)
    lines = [f"Summary of run {run!r} ({'failed' if failed else 'finished'}):"]
    lines += _backend(plan)
    for tree in plan.trees:
        lines += _above_critical(plan, tree)
    lines += _realization(results)
    lines += _direct(results, system)
    report = figures / "REPLICATION.md"
    if report.is_file():
        lines.append(f"replication report, every finding with its number: {report}")
    lines.append("Snakemake report with every figure and table: snakemake --report report.html")
    if system is not None:
        lines.append(
            f"Table 1 against the printed paper: not evaluated (system {system} is not the "
            "paper's disk; its own table: " + plan.path(catalog.TABLE1, figtree=plan.figures) + ")"
        )
        return "\n".join(lines)
    table = _table1(results)
    lines += table or ["Table 1: no comparison with the paper in this run"]
    return "\n".join(lines)
