"""Rules of ``workflow/rules/crosschecks.smk``: both models side by side, transversality at t0, the
energy sweep, its figure and the figure of the printed model against the corrected one."""

from __future__ import annotations

import time

from ..core import catalog


def variants(*, solutions, variant_solutions, variants) -> None:
    """t_f and final velocities of every model per case: ``solutions`` of the configured
    model's tree and ``variant_solutions`` of each other tree in turn, each in config order."""
    from ..audit.variants import compare
    from ..core.params import MODELS

    read = catalog.SOLUTION.read
    n = len(solutions)
    if n == 0 or len(variant_solutions) % n:
        raise ValueError(
            f"variants: {len(variant_solutions)} solutions of the other models for {n} cases; "
            "allowed: the same cases in each model's tree"
        )
    others = [variant_solutions[i : i + n] for i in range(0, len(variant_solutions), n)]
    trees = [solutions, *others]
    groups = [[read(tree[i]) for tree in trees] for i in range(n)]
    rows = compare(groups)
    catalog.VARIANTS.write_rows(variants, rows)
    reference, *others = MODELS
    for other in others:
        rel = [row[f"tf_{catalog.rel_diff_suffix(MODELS, other)}"] for row in rows]
        print(
            f"{len(rows)} cases under {len(MODELS)} models: t_f {other} vs {reference} changes "
            f"by {min(rel):+.2%} to {max(rel):+.2%}"
        )


def transversality(*, codes, solutions, trajectories, transversality, system=None) -> None:
    """Eqs. (28)-(34) at t0 for every case of every model, rows in the given order.

    ``solutions[i]`` and ``trajectories[i]`` are one case; its model (from the record) picks
    the generated code among ``codes``; ``system`` is the description of a system of the
    user's (none for the paper's disk).
    """
    from ..audit.transversality import check_initial
    from ..core.state import REDUCED
    from ..core.system import problem_of
    from ..numeric.compiled import load_model

    compiled = {}
    for path in codes:
        model = load_model(path)
        compiled[model.name] = model
    rows = []
    for sol_path, traj_path in zip(solutions, trajectories, strict=True):
        record = catalog.SOLUTION.read(sol_path)
        params = problem_of(record, system)
        trajectory = catalog.TRAJECTORY.read(traj_path)
        y0 = [trajectory[name][0] for name in REDUCED]
        if trajectory["t"][0] != 0.0:
            raise ValueError(f"{traj_path}: the first row is not t = 0")
        row = {"model": params.model, "case": record["case"], "E0": record["E0"]}
        row.update(check_initial(y0, compiled[params.model], params))
        rows.append(row)
        print(
            f"model {params.model}, case {record['case']}: v(0) makes {row['angle_deg']:.3g} "
            f"degrees with grad_p E (claim 34: {row['verdict']})"
        )
    catalog.TRANSVERSALITY.write_rows(transversality, rows)


def sweep(
    *, code, model, grid, solver, critical, sweep, physical=None, boundary=None, system=None,
    values=None,
) -> None:  # fmt: skip
    """Sweep ``grid["points"]`` energies from ``grid["low"]`` to the critical energy, every
    shot with the run's ``solver`` setting; the problem is the paper's or the ``system``'s
    (:func:`~brachistochrone.core.system.job_problem`)."""
    from ..core.solver_setting import SolverSetting
    from ..core.system import job_problem
    from ..numeric.compiled import load_model
    from ..solving.sweep import energy_grid, sweep_energies

    params = job_problem(model, physical, boundary, system, values)
    E_high = catalog.CRITICAL_ENERGY.read(critical)["E0c"]
    start = time.perf_counter()

    def progress(done, total, row):
        elapsed = time.perf_counter() - start
        eta = elapsed / done * (total - done)
        print(
            f"[{done}/{total}] E0 = {row['E0']:.6g} J: t_f = {row['tf']:.9g} s, "
            f"min F_N = {row['min_F_N']:.6g} N, {row['nit']} Newton iterations "
            f"({elapsed:.1f} s, about {eta:.0f} s to go)",
            flush=True,
        )

    energies = energy_grid(grid["low"], E_high, grid["points"])
    setting = SolverSetting.from_config(solver)
    print(
        f"{len(energies)} energies from {grid['low']:g} J to E0c = {E_high!r} J, downwards; "
        f"rtol {setting.rtol:g}, atol {setting.atol:g}, backend {setting.backend}"
    )
    rows = sweep_energies(energies, params, load_model(code), solver=setting, progress=progress)
    catalog.SWEEP.write_rows(sweep, [[r[c] for c in catalog.SWEEP.columns] for r in rows])


def sweep_figure(*, table, solutions, pdf, png) -> None:
    """The sweep against E0, with the solved cases (Table 1 rows) marked."""
    from ..reporting.draw import sweep_energy

    solved = [catalog.SOLUTION.read(p) for p in solutions]
    sweep_energy(catalog.SWEEP.read(table), solved, pdf, png)


def printed_vs_corrected(*, sweeps, criticals, solutions, pdf, png) -> None:
    """Both models' sweeps, critical energies and own Table 1 cases in one figure.

    ``sweeps[i]`` and ``criticals[i]`` are one model tree's; each record names its model
    (``params.model``), which groups the solutions.
    """
    from ..reporting.draw import printed_vs_corrected as draw

    tables, energies, cases = {}, {}, {}
    for table, critical in zip(sweeps, criticals, strict=True):
        record = catalog.CRITICAL_ENERGY.read(critical)
        model = record["params"]["model"]
        tables[model], energies[model], cases[model] = catalog.SWEEP.read(table), record["E0c"], []
    for solution in solutions:
        record = catalog.SOLUTION.read(solution)
        cases[record["params"]["model"]].append(record)
    draw(tables, energies, cases, pdf, png)
    print(
        "critical energy: "
        + ", ".join(f"{model} {energy!r} J" for model, energy in energies.items())
    )
