"""Rules of ``workflow/rules/parameters.smk``: the sensitivities of every case, and the fit of the
parameters to the printed Table 1."""

from __future__ import annotations

from ..core import catalog


def sensitivities(*, codes, solutions, units, sensitivities, system=None) -> None:
    """``sensitivities.csv``: d(t_f, p(t_f))/d theta of each solution (rows in their order, one
    per parameter), each from the generated code of its model among ``codes``, with the solver
    setting each was solved with (from its record). A solution of a described system (its
    record names it; ``system`` its description) has the system's own parameters by name,
    one of the paper's disk the paper's (M, m0, k, v_r, R, g, a, E0). ``units`` are
    ``[name, unit]`` of every parameter the run's rows may name (the report's caption shows
    them); a row of another is an error of the wiring."""
    from ..core.solver_setting import SolverSetting
    from ..core.system import problem_of
    from ..numeric.compiled import load_model
    from ..solving.extremal import reconstruct
    from ..solving.sensitivity import solution_sensitivities

    unit = dict(units)
    compiled = {}
    for path in codes:
        model = load_model(path)
        compiled[model.name] = model
    rows = []
    for path in solutions:
        record = catalog.SOLUTION.read(path)
        problem = problem_of(record, system)
        model = compiled[problem.model]
        setting = SolverSetting.from_record(record, str(path))
        result = reconstruct(record, model, problem)
        found = solution_sensitivities(result, problem, model, setting)
        if not found.success:
            raise RuntimeError(f"{path}: no sensitivities: {found.message}")
        unknown = [name for name in found.params if name not in unit]
        if unknown:
            raise ValueError(
                f"{path}: the parameter {unknown[0]!r} has no unit among the rule's units "
                f"({', '.join(unit)}); allowed: the parameters of the run's system"
            )
        for param in found.params:
            rows.append(
                {"model": problem.model, "case": record["case"], "E0": record["E0"],
                 "param": param, **found.of(param)}
            )  # fmt: skip
        first = found.params[0]
        print(
            f"model {problem.model}, case {record['case']}: dt_f/dE0 = "
            f"{found.of('E0')['d_tf']:.4g} s/J, dt_f/d{first} = {found.of(first)['d_tf']:.4g} "
            f"s per {unit[first]} (condition of dr/dz {found.condition:.3g})"
        )
    catalog.SENSITIVITIES.write_rows(sensitivities, rows)


def parameter_fit(*, code, paper, model, physical, boundary, solver, fit, directions) -> None:
    """Fit the parameters to the printed Table 1 (``paper``) from the configured ones, every
    shot with the run's ``solver`` setting; write the estimates (``fit``) and the singular
    directions of the fit (``directions``)."""
    from ..audit import parameter_fit as fitting
    from ..core.params import from_sections
    from ..core.solver_setting import SolverSetting
    from ..numeric.compiled import load_model
    from ..solving.extremal import solve_tpbvp

    start = from_sections(model, physical, boundary)
    compiled = load_model(code)
    table = fitting.PrintedTable.from_rows(catalog.PAPER_TABLE1.read(paper))
    setting = SolverSetting.from_config(solver)
    guesses = [
        solve_tpbvp(E0, start, compiled, n_points=2, solver=setting) for E0 in table.energies
    ]
    failed = [g for g in guesses if not g.success]
    if failed:
        raise RuntimeError(f"the printed rows did not solve: {failed[0].message}")
    found = fitting.fit(table, start, compiled, guesses, setting)
    if not found.success:
        raise RuntimeError(f"parameter fit: {found.message}")
    configured, estimate = (fitting.parameter_values(p) for p in (start, found.estimate))
    rows = [
        [p, configured[p], estimate[p], found.std[p], found.identifiable[p]] for p in found.names
    ]
    for combo in found.combinations:  # the description's total mass and thrusts
        value, std = found.combined[combo.name]
        rows.append([combo.name, combo.value(configured), value, std, True])
    catalog.PARAMETER_FIT.write_rows(fit, rows)
    separable = found.separable()
    catalog.PARAMETER_DIRECTIONS.write_rows(
        directions,
        [
            [rank, s, bool(ok), fitting.combination(v, found.names), *v]
            for rank, (s, ok, v) in enumerate(
                zip(found.singular_values, separable, found.directions, strict=True), start=1
            )
        ],
    )
    print(f"{found.message}; chi^2 = {found.chi2:.4g} over {table.values.size} printed cells")
    for row in rows:
        print(f"  {row[0]}: {row[2]!r} +- {row[3]:.3g} (configured {row[1]!r})")
