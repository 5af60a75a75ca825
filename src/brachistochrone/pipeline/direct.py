"""Rules of ``workflow/rules/direct.smk``: the independent direct method for every case and
every model of the run's system (the paper's disk or a system of the user's), its
comparison with the indirect extremals, its multistart and the printed model's bounded
controls."""

from __future__ import annotations

import importlib.util
import math
import sys
import time

from ..core import catalog
from ..core.cases import CRITICAL
from ..core.description import PRINTED
from ..core.params import from_sections
from ..core.system import job_problem, problem_of

#: What a direct job says, and exits with, where casadi (the optional extra) is missing.
MISSING_CASADI = (
    "the direct method needs casadi, the optional extra 'direct': run `make direct`, "
    "or `pip install -r requirements/direct.txt` and then `snakemake -j2 direct`"
)


def need_casadi() -> None:
    """Exit with :data:`MISSING_CASADI` (one line, no traceback) if casadi is not installed."""
    if importlib.util.find_spec("casadi") is None:
        sys.exit(MISSING_CASADI)


def direct_solve(
    *, case, variant, record, mesh, critical=None, physical=None, boundary=None, system=None,
    values=None,
) -> None:  # fmt: skip
    """Solve one case by the direct method with mesh refinement; write its record and table.
    The problem is the paper's (``physical``, ``boundary``) or the ``system`` description's
    with ``values`` (:func:`~brachistochrone.core.system.job_problem`), as the variant
    ``variant``.

    Each refinement level is printed as it is solved, and the wall time at the end: the rule's
    log holds the run times, the artifacts do not (same configuration, same bytes)."""
    need_casadi()
    from ..audit import direct_method

    problem = job_problem(variant, physical, boundary, system, values)
    E0 = catalog.CRITICAL_ENERGY.read(critical)["E0c"] if case == CRITICAL else float(case)
    nlp = direct_method.problem_for(E0, problem)
    start = time.perf_counter()

    def progress(row):
        print(
            f"level {row['level']}: {row['intervals']} intervals, t_f = {row['tf']:.10g} s "
            f"(change {row['tf_change']:.3g} s), max local error {row['max_error']:.3g}, "
            f"IPOPT {row['status']} in {row['iterations']} iterations ({row['seconds']:.1f} s)",
            flush=True,
        )

    print(f"model {variant}, E0 = {E0!r} J: Radau collocation + IPOPT with mesh refinement")
    run = direct_method.refine(nlp, progress=progress)
    seconds = time.perf_counter() - start
    print(f"{problem.model} E0={case}: {run.message}; wall time {seconds:.1f} s")
    catalog.DIRECT_MESH.write_rows(mesh, run.levels)
    catalog.DIRECT_RECORD.write(record, direct_method.record(case, E0, problem, nlp, run))


def _compiled_by_name(codes) -> dict:
    """The generated code of each model tree of the run, loaded, by its model's name."""
    from ..numeric.compiled import load_model

    return {model.name: model for model in map(load_model, codes)}


def _extremals(paths, system) -> dict:
    """The indirect extremals' records (``paths``: the solves at the direct method's cases,
    in each model's tree) and their problems, by model and case; ``system`` is the run's
    description (none for the paper's disk)."""
    out = {}
    for path in paths:
        record = catalog.SOLUTION.read(path)
        problem = problem_of(record, system)
        out[problem.model, record["case"]] = record, problem
    return out


def direct_compare(
    *, records, extremals, transversality, codes, solver, comparison, system=None
) -> None:
    """Direct against indirect per case and model (rows in the order of ``records``), each
    against its case's indirect solve among ``extremals``; the limit of impulsive controls
    is shot with the run's ``solver`` setting."""
    need_casadi()
    from ..audit import direct_method
    from ..core.solver_setting import SolverSetting

    compiled = _compiled_by_name(codes)
    indirect = _extremals(extremals, system)
    initial = {(r["model"], r["case"]): r for r in catalog.TRANSVERSALITY.read(transversality)}
    setting = SolverSetting.from_config(solver)
    rows = []
    for path in records:
        d = catalog.DIRECT_RECORD.read(path)
        key = (d["model"], d["case"])
        extremal, problem = indirect[key]
        rows.append(
            direct_method.compare(d, extremal, initial[key], compiled[d["model"]], problem, setting)
        )
    catalog.DIRECT_COMPARISON.write_rows(comparison, rows)


def direct_multistart(
    *, case, variant, chunk, record, trajectory, multistart, table, system=None
) -> None:
    """Solve one chunk of the multistart of one model and case (:mod:`..audit.multistart`):
    the starts ``chunk * multistart["chunk"]`` onwards, on the mesh of the case's direct
    ``record``, measured against the indirect extremal's ``trajectory``; ``system`` is the
    run's description (none for the paper's disk).

    Each start is printed as it is solved, with its wall time, and the chunk's at the end."""
    need_casadi()
    from ..audit import direct_method
    from ..audit import multistart as ms

    d = catalog.DIRECT_RECORD.read(record)
    problem = problem_of(d, system)
    nlp = direct_method.problem_for(d["E0"], problem)
    guesses = ms.random_guesses(
        problem.q_final, ms.straight_line_tf(nlp), multistart["seed"], multistart["starts"]
    )
    size = multistart["chunk"]
    mine = guesses[int(chunk) * size : (int(chunk) + 1) * size]
    path = catalog.TRAJECTORY.read(trajectory)
    extremal = ms.Extremal(path["t"], [path[q] for q in ("q1", "q2", "q3")])
    print(
        f"model {variant}, E0 = {d['E0']!r} J: starts {mine[0].start} to {mine[-1].start} of "
        f"{len(guesses)} (seed {multistart['seed']}), mesh of {len(d['mesh']) - 1} intervals "
        f"and its bisection, at most {multistart['max_iter']} IPOPT iterations each"
    )

    def progress(row):
        print(
            f"start {row['start']}: t_f0 = {row['tf0']:.4g} s -> {row['status']}, "
            f"t_f = {row['tf']:.10g} s, mesh error {row['mesh_error']:.3g} s, distance "
            f"{row['distance_to_extremal']:.3g}, IPOPT {row['ipopt']} in {row['iterations']} "
            f"+ {row['iterations_fine']} iterations ({row['seconds']:.2f} s)",
            flush=True,
        )

    start = time.perf_counter()
    rows = ms.solve_starts(nlp, d["mesh"], mine, extremal, multistart["max_iter"], progress)
    seconds = time.perf_counter() - start
    print(f"{variant} E0={case} chunk {chunk}: {len(rows)} starts in {seconds:.1f} s")
    catalog.DIRECT_MULTISTART_CHUNK.write_rows(
        table, [{"model": d["model"], "case": case, **row} for row in rows]
    )


def direct_multistart_verdicts(
    *, chunks, extremals, codes, solver, multistart_table, verdicts, system=None
) -> None:
    """Gather the multistart's ``chunks`` into one table and decide each model's and case's
    verdict (:func:`..audit.multistart.verdict`) against its indirect solve among
    ``extremals``; where a start is lower, the limit of impulsive controls is shot with the
    run's ``solver`` (:func:`..audit.direct_method.impulsive_limit`; NaN for a described
    ``system``)."""
    need_casadi()
    from ..audit import multistart as ms
    from ..audit.direct_method import impulsive_limit
    from ..core.solver_setting import SolverSetting

    compiled = _compiled_by_name(codes)
    indirect = _extremals(extremals, system)
    setting = SolverSetting.from_config(solver)
    rows, groups = [], {}
    for path in chunks:
        for row in catalog.DIRECT_MULTISTART_CHUNK.read(path):
            rows.append(row)
            groups.setdefault((row["model"], row["case"]), []).append(row)
    catalog.DIRECT_MULTISTART.write_rows(multistart_table, rows)
    out = []
    for (model, case), mine in groups.items():
        extremal, problem = indirect[model, case]
        tf_ext, E0 = float(extremal["tf"]), float(extremal["E0"])
        limit = math.nan
        if any(ms.is_lower(r, tf_ext) for r in mine):
            limit = impulsive_limit(E0, problem, compiled[model], extremal, setting)
        result = ms.verdict(mine, tf_ext, limit)
        print(f"{model} E0={case}: {result['verdict']}")
        out.append({"model": model, "case": case, "E0": E0, **result})
    catalog.DIRECT_MULTISTART_VERDICTS.write_rows(verdicts, out)


def direct_bounded(*, case, physical, boundary, solution, code, bounded, solver, table) -> None:
    """The printed model's minimum time at one case under each bound of ``bounded["bounds"]``
    (:mod:`..audit.bounded_control`), with the case's extremal t_f (``solution``, the printed
    model's, as in its Table 1) and the limit of impulsive controls, shot from that extremal
    with the generated code ``code`` and the run's ``solver`` setting.

    Each level of each solve is printed as it is solved, with its wall time."""
    need_casadi()
    from ..audit import bounded_control as bc
    from ..audit.direct_method import impulsive_limit
    from ..core.solver_setting import SolverSetting
    from ..numeric.compiled import load_model

    model = PRINTED
    params = from_sections(model, physical, boundary)
    extremal = catalog.SOLUTION.read(solution)
    E0, tf_table1 = float(extremal["E0"]), float(extremal["tf"])
    start = time.perf_counter()
    setting = SolverSetting.from_config(solver)
    limit = impulsive_limit(E0, params, load_model(code), extremal, setting)
    print(f"{model} E0 = {E0!r} J: Table 1's t_f {tf_table1:.10g} s, impulsive limit "
          f"{limit:.10g} s ({time.perf_counter() - start:.1f} s)", flush=True)  # fmt: skip

    def progress(row):
        print(
            f"  {row['intervals']} intervals: t_f = {row['tf']:.10g} s (change "
            f"{row['tf_change']:.3g} s), IPOPT {row['status']} in {row['iterations']} "
            f"iterations ({row['seconds']:.1f} s)",
            flush=True,
        )

    rows = []
    for bound in bounded["bounds"]:
        print(f"|u| <= {bound:g} N: graded mesh, bisected", flush=True)
        start = time.perf_counter()
        run = bc.solve_bounded(E0, float(bound), params, progress)
        print(
            f"|u| <= {bound:g} N: t_f = {run.tf:.10g} s, mesh error {run.mesh_error:.3g} s "
            f"({run.status}); wall time {time.perf_counter() - start:.1f} s",
            flush=True,
        )
        rows.append(
            {
                "model": model,
                "case": case,
                "E0": E0,
                "bound_N": float(bound),
                "tf": run.tf,
                "mesh": run.intervals,
                "mesh_error": run.mesh_error,
                "status": run.status,
                "tf_table1": tf_table1,
                "tf_impulsive_limit": limit,
            }
        )
    catalog.DIRECT_BOUNDED_CASE.write_rows(table, rows)


def direct_bounded_table(*, cases, table) -> None:
    """Gather the bounded-control rows of every case (``cases``, in config order) into one."""
    rows = [row for path in cases for row in catalog.DIRECT_BOUNDED_CASE.read(path)]
    catalog.DIRECT_BOUNDED.write_rows(table, rows)
    print(f"{table}: {len(rows)} bounded-control solves")
