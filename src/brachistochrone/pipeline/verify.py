"""``make verify``: check the stored results without rebuilding anything.

For every run under ``results/`` (the paper's and each ``results/runs/<run>``):

* every artifact its manifest lists exists and has the listed SHA-256, and every artifact a
  job recorded is still what the job wrote (:mod:`brachistochrone.core.integrity`);
* every artifact its manifest lists reads by the layout of its kind
  (:mod:`brachistochrone.core.catalog`: columns, numbers, keys and their types);
* every stored solution (``solution.json`` with the generated code of its model tree) still
  meets its boundary conditions: one backward integration from the stored unknowns, with the
  solver setting the record holds (its ``rtol``, ``atol``, ``backend``), gives residuals at or
  below the shooting's tolerance.

Prints one line per problem, naming the file, and exits non-zero if there is any.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..core import catalog, integrity, verdicts
from ..core import tolerances as tol
from ..core.layouts import ArtifactError
from ..core.solver_setting import SolverSettingError


def run_roots(results: Path) -> list[Path]:
    """The results folders of the runs under ``results``: itself and ``runs/<run>``."""
    roots = [results] if results.is_dir() else []
    roots += sorted(p for p in (results / "runs").glob("*") if p.is_dir())
    return roots


def solutions(root: Path) -> list[tuple[Path, Path]]:
    """``(solution.json, reduced.py of its tree)`` of every stored case of a run."""
    found = []
    for path in sorted(root.glob("**/cases/E0=*/solution.json")):
        if "runs" in path.relative_to(root).parts:
            continue  # a nested run is verified on its own
        tree = path.parents[2]
        found.append((path, tree / "derivation" / "reduced.py"))
    return found


def unreadable(paths) -> list[str]:
    """The problems of the artifacts in ``paths`` that do not read by their kind's layout."""
    problems = []
    for path in paths:
        entry = catalog.entry_of(path)
        if entry is None or not Path(path).is_file():
            continue  # not a kind of the catalog, or missing (the integrity check says so)
        try:
            entry.read(path)
        except ArtifactError as exc:
            problems.append(str(exc))
    return problems


def not_evaluated(paths) -> list[str]:
    """One line for each listed comparison with the printed Table 1 that holds no cell (no
    configured energy is a printed row): valid, and not evaluated."""
    lines = []
    for path in paths:
        if catalog.entry_of(path) is catalog.TABLE1_VS_PAPER and Path(path).is_file():
            try:
                rows = catalog.TABLE1_VS_PAPER.read(path)
            except ArtifactError:
                continue  # unreadable: listed among the problems
            if not rows:
                lines.append(f"{path}: Table 1 not evaluated: {verdicts.NO_PRINTED_ROW}")
    return lines


def verify_solution(solution: Path, code: Path) -> str | None:
    """``None`` if the stored solution meets its boundary conditions, else the problem.

    It is rebuilt with the tolerances and backend it was solved with (its record's:
    :func:`brachistochrone.solving.extremal.reconstruct`), so a run at other tolerances is
    verified as itself; a record without them is a problem that says to make it again."""
    from ..numeric.compiled import load_model
    from ..solving.extremal import reconstruct
    from ..solving.result import SolveError

    try:
        record = catalog.SOLUTION.read(solution)
        compiled = load_model(code)
        result = reconstruct(record, compiled)
    except SolverSettingError as exc:
        return f"{solution}: {exc}"
    except (ArtifactError, OSError, SolveError, ValueError) as exc:
        return str(exc)
    if result.residual_norm > tol.RESIDUAL_TOL:
        return f"{solution}: boundary residual {result.residual_norm:.3g} > {tol.RESIDUAL_TOL:g}"
    return None


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="make verify",
        description="Check the stored results against their manifests and records, and that "
        "the stored solutions meet their boundary conditions; rebuild nothing.",
    )
    parser.add_argument("results", nargs="?", default="results", help="results folder")
    args = parser.parse_args(argv)
    problems, notes, checked, solved = [], [], 0, 0
    for root in run_roots(Path(args.results)):
        manifest = root / "MANIFEST.sha256"
        damaged = integrity.check(str(root), manifest if manifest.is_file() else None)
        problems += [str(d) for d in damaged]
        listed = manifest.read_text().splitlines() if manifest.is_file() else []
        checked += len(listed)
        problems += unreadable(line.partition("  ")[2] for line in listed)
        notes += not_evaluated(line.partition("  ")[2] for line in listed)
        for solution, code in solutions(root):
            problem = verify_solution(solution, code)
            solved += problem is None
            if problem:
                problems.append(problem)
    # A solution.json that does not read by its layout (one written before its solver setting
    # was recorded) is found by both checks, with the same line: say it once.
    problems = list(dict.fromkeys(problems))
    for line in problems:
        print(line, file=sys.stderr)
    if not checked and not solved:
        print(f"{args.results}/ holds no results to verify", file=sys.stderr)
        return 1
    for line in notes:
        print(line)
    verdict = "FAILED" if problems else "verified"
    print(
        f"{verdict}: {checked} listed artifacts, {solved} solutions meeting their boundary "
        f"conditions; {len(problems)} problem(s)"
    )
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
