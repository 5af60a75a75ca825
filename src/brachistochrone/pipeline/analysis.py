"""Rules of ``workflow/rules/analysis.smk``: per-case tables behind Figures 2-6, the claims."""

from __future__ import annotations

from ..core import catalog


def analysis(
    *, case, solution, code, grid: dict, points, reactions, kelley, centrodes, summary,
    system=None,
) -> None:  # fmt: skip
    """Rebuild the case from its stored solution (one shot with the solver setting it was
    solved with, from its record), sample it finely, write tables and summary (with that
    setting). ``points`` are the body's points ``[name, xi, eta]`` of the run's system (the
    paper's A and B of ``paper.yaml``), whose paths the centrodes' table holds; ``system``
    the description of a system of the user's (none for the paper's disk).

    Fails (raises) if Kelley's condition does not hold at every sample of the case.
    """
    from ..core.solver_setting import SolverSetting
    from ..core.system import problem_of
    from ..core.verdicts import verdict
    from ..numeric.compiled import load_model
    from ..postprocess.case_analysis import GridSettings, analyse
    from ..solving.extremal import reconstruct
    from ..solving.shooting import solver_record

    record = catalog.SOLUTION.read(solution)
    if record["case"] != case:
        raise ValueError(f"{solution}: holds case {record['case']!r}, not {case!r}")
    compiled = load_model(code)
    params = problem_of(record, system)
    result = reconstruct(record, compiled, params)
    points = tuple(tuple(point) for point in points)
    data = analyse(result, compiled, params, GridSettings(**grid), case, points)
    setting = solver_record(SolverSetting.from_record(record, str(solution)), compiled)
    catalog.REACTIONS.write(reactions, data.reactions)
    catalog.KELLEY.write(kelley, data.kelley)
    catalog.CENTRODES.write(centrodes, data.centrodes)
    catalog.CASE_SUMMARY.write(summary, {**data.summary, **setting})
    s, k = data.summary, data.summary["kelley"]
    print(
        f"case E0={case}: {s['samples']} samples on [0, {s['tf']!r}] s\n"
        f"min F_N = {s['F_N_min']!r} N at t = {s['t_F_N_min']!r} s\n"
        f"max |F_T|/F_N = {s['mu_max']!r} at t = {s['t_mu_max']!r} s\n"
        f"Kelley's condition (K positive definite): {verdict(k['positive_definite'])}, "
        f"min eigenvalue {k['eig_min']!r} at t = {k['t_eig_min']!r} s",
    )


def claims(*, summaries, reactions, realizations, claims) -> None:
    """Write ``claims.csv`` (claim, paper, evidence, verdict, where), one row per statement."""
    from ..audit.claims import check_all

    records = [catalog.CASE_SUMMARY.read(p) for p in summaries]
    curves = [catalog.REACTIONS.read(p) for p in reactions]
    rolled = [catalog.ROLLED_SUMMARY.read(p) for p in realizations]
    found = check_all(records, curves, rolled)
    catalog.CLAIMS.write_rows(claims, [claim.row() for claim in found])
    verdicts = [c.verdict for c in found]
    print(
        f"{len(found)} statements of the paper checked on {len(records)} cases: "
        + ", ".join(f"{verdicts.count(v)} {v}" for v in dict.fromkeys(verdicts))
    )
    for claim in found:
        print(f"  {claim.verdict}: {claim.claim}")
