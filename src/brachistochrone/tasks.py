"""Pipeline tasks: each reads its declared inputs, makes one artifact and writes it.

One function per workflow rule; the scripts in ``workflow/scripts`` only pass their
``snakemake`` object's inputs, params and outputs here.
"""

from __future__ import annotations

from pathlib import Path

from . import table
from .compiled import load_model
from .critical import critical_energy
from .derivation import derive
from .derivation_doc import markdown
from .codegen import generate_source
from .results_io import read_json, write_json, write_solution, write_table
from .settings import CRITICAL, make_params
from .shooting import SolveError, solve, tolerance_halving
from . import tolerances as tol


def derive_task(model: str, code_out, doc_out) -> None:
    """Derive the reduced TPBVP of ``model``; write generated code and its document."""
    d = derive(model)
    Path(code_out).write_text(generate_source(d))
    Path(doc_out).write_text(markdown(d))


def critical_task(code, model, physical, boundary, search, json_out) -> None:
    """Compute the critical energy and write its JSON."""
    params = make_params(model, physical, boundary)
    c = critical_energy(params, load_model(code), E_start=search["search_start"],
                        growth=search["growth"])
    write_json({
        "E0c": c.E0c, "t_star": c.t_star, "F_N_min": c.F_N_min, "bracket": list(c.bracket),
        "evaluations": c.evaluations, "tf": c.solution.tf, "p_final": list(c.solution.p_final),
        "xtol": tol.CRITICAL_ENERGY_XTOL, "params": params.as_dict(),
    }, json_out)


def solve_task(case, code, model, physical, boundary, solver, critical_json, json_out,
               csv_out) -> None:
    """Solve one energy case from a cold start; write trajectory and sidecar, or raise."""
    params = make_params(model, physical, boundary)
    compiled = load_model(code)
    E0 = read_json(critical_json)["E0c"] if case == CRITICAL else float(case)
    result = solve(E0, params, compiled=compiled, n_points=solver["trajectory_points"],
                   rtol=solver["rtol"], atol=solver["atol"])
    if not result.success:
        raise SolveError(f"case E0={case}: shooting failed: {result.message} "
                         f"(residuals {result.residuals}, {result.nit} iterations)")
    halving = tolerance_halving(result, params, compiled)
    if not halving["success"] or halving["tf_delta"] > tol.TF_HALVING_TOL:
        raise SolveError(f"case E0={case}: t_f not stable under halved tolerances: {halving}")
    write_solution(result, params, case, json_out, csv_out, tolerance_halving=halving,
                   rtol=solver["rtol"], atol=solver["atol"])


def table1_task(solutions, csv_out, md_out, tex_out) -> None:
    """Table 1 from the solved cases, in the given (config) order."""
    rows = [table.row_from_record(read_json(p)) for p in solutions]
    write_table(csv_out, table.COLUMNS, [[r[c] for c in table.COLUMNS] for r in rows])
    Path(md_out).write_text(table.format_markdown(rows))
    Path(tex_out).write_text(table.format_latex(rows))


def compare_task(solutions, paper_csv, csv_out, log) -> None:
    """Diff regenerated Table 1 against the printed one; raise if any cell is off."""
    rows = [table.row_from_record(read_json(p)) for p in solutions]
    cells = table.compare(rows, table.read_paper_table(paper_csv))
    write_table(csv_out, ("case", "cell", "paper", "regenerated", "last_digit_units", "verdict"),
                [[c.case, c.column, c.printed, c.regenerated, f"{c.units:+.3f}",
                  "PASSED" if c.passed else "FAILED"] for c in cells])
    lines = []
    for case in dict.fromkeys(c.case for c in cells):
        mine = [c for c in cells if c.case == case]
        verdict = "PASSED" if all(c.passed for c in mine) else "FAILED"
        worst = max(mine, key=lambda c: abs(c.units))
        detail = "  ".join(f"{c.column}={c.regenerated:.7g}({c.units:+.2f})" for c in mine)
        lines.append(f"E0={case}: {verdict}  {detail}  worst {worst.column} {worst.units:+.2f}")
    n_pass = sum(c.passed for c in cells)
    lines.append(f"{n_pass} passed, {len(cells) - n_pass} failed")
    text = "\n".join(lines) + "\n"
    Path(log).write_text(text)
    print(text, end="")
    if n_pass != len(cells):
        raise SystemExit(f"Table 1 differs from the paper by more than "
                         f"{table.MAX_LAST_DIGIT_UNITS:g} last-digit unit in "
                         f"{len(cells) - n_pass} cell(s); see {csv_out}")
