"""Rules of ``workflow/rules/realization.smk``: the paper's body rolled on its own centrodes,
per case and model, and the table of all of them."""

from __future__ import annotations

import math

from ..core import catalog


def realization(*, case, solution, code, body, table, summary, system=None) -> None:
    """Roll the real body of the description ``body`` (``config/systems/paper.yaml`` for both
    of the paper's models) on the centrodes of one solved case; write the rolled motion
    (``table``) and its scalars (``summary``, without wall-clock timings). The body's rolling
    terms are generated from the description (:mod:`..symbolic.rolling_code`, cached). The case
    is rebuilt with the solver setting it was solved with (from its record), and rolled with
    that backend; the summary records the setting. ``system``: the description of a system of
    the user's, whose record the case is (none for the paper's disk)."""
    from ..core.description import load
    from ..core.solver_setting import SolverSetting
    from ..core.system import problem_of
    from ..numeric.compiled import load_model
    from ..realization.realize import realize
    from ..solving.extremal import reconstruct
    from ..solving.shooting import solver_record
    from ..symbolic.rolling_code import compile_body

    record = catalog.SOLUTION.read(solution)
    if record["case"] != case:
        raise ValueError(f"{solution}: holds case {record['case']!r}, not {case!r}")
    compiled = load_model(code)
    params = problem_of(record, system)
    setting = SolverSetting.from_record(record, str(solution))
    result = reconstruct(record, compiled, params)
    rolled = realize(result, compiled, params, case, compile_body(load(body)), setting.backend)
    if not rolled.success:
        raise RuntimeError(f"case E0={case} ({params.model}): rolling failed: {rolled.message}")
    s = {**rolled.record(), **solver_record(setting, compiled)}
    catalog.ROLLED_MOTION.write(table, rolled.table)
    catalog.ROLLED_SUMMARY.write(summary, s)
    print(
        f"case E0={case}, model {params.model}: {rolled.message}\n"
        f"t_rolled - t_f = {s['rolled_minus_tf']!r} s; pose rebuilt from the centrodes within "
        f"{s['max_position_error_m']:.3g} m, {s['max_angle_error_rad']:.3g} rad\n"
        f"min F_N rolled = {s['min_F_N_rolled']!r} N at t = {s['t_min_F_N_rolled']!r} s; "
        f"{len(rolled.table['t'])} samples in {rolled.timings['total_s']:.2f} s"
    )


def realization_table(*, summaries, realization) -> None:
    """``realization.csv``: one row per model and case, in the order of ``summaries``."""
    rows = []
    for path in summaries:
        s = catalog.ROLLED_SUMMARY.read(path)
        rows.append([math.nan if s.get(c) is None else s[c] for c in catalog.REALIZATION.columns])
        gap = s.get("rolled_minus_tf")
        print(
            f"model {s['model']}, case {s['case']}: {s['outcome']}, t_rolled - t_f = "
            f"{'never arrives' if gap is None else f'{gap:+.3g} s'}"
        )
    catalog.REALIZATION.write_rows(realization, rows)


def realization_figure(*, summaries, tables, pdf, png) -> None:
    """The rolled time laws and normal reactions of every case of both models."""
    from ..reporting import draw

    by_model: dict = {}
    for summary_path, table_path in zip(summaries, tables, strict=True):
        s = catalog.ROLLED_SUMMARY.read(summary_path)
        s = {k: math.nan if v is None else v for k, v in s.items()}
        by_model.setdefault(s["model"], ([], []))
        by_model[s["model"]][0].append(s)
        by_model[s["model"]][1].append(catalog.ROLLED_MOTION.read(table_path))
    draw.realization(
        {m: v[0] for m, v in by_model.items()}, {m: v[1] for m, v in by_model.items()}, pdf, png
    )
