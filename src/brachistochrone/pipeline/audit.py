"""Rules of ``workflow/rules/audit.smk``: both models side by side, transversality at t0, the
energy sweep and its figure."""

from __future__ import annotations

from ..core.artifacts import read_columns, read_json, read_trajectory, write_table


def variants(*, solutions, variant_solutions, variants) -> None:
    """t_f and final velocities of both model variants per case (both lists in config order)."""
    from ..audit.variants import COLUMNS, compare

    pairs = [
        (read_json(a), read_json(b)) for a, b in zip(solutions, variant_solutions, strict=True)
    ]
    write_table(variants, COLUMNS, compare(pairs))


def transversality(*, codes, solutions, trajectories, transversality) -> None:
    """Eqs. (28)-(34) at t0 for every case of both models, rows in the given order.

    ``solutions[i]`` and ``trajectories[i]`` are one case; its model (from the record) picks
    the generated code among ``codes``.
    """
    from ..audit.transversality import COLUMNS, check_initial
    from ..core.params import Params
    from ..core.state import REDUCED
    from ..numeric.compiled import load_model

    compiled = {}
    for path in codes:
        model = load_model(path)
        compiled[model.name] = model
    rows = []
    for sol_path, traj_path in zip(solutions, trajectories, strict=True):
        record = read_json(sol_path)
        params = Params(**record["params"])
        trajectory = read_trajectory(traj_path)
        y0 = [trajectory[name][0] for name in REDUCED]
        if trajectory["t"][0] != 0.0:
            raise ValueError(f"{traj_path}: the first row is not t = 0")
        row = {"model": params.model, "case": record["case"], "E0": record["E0"]}
        row.update(check_initial(y0, compiled[params.model], params))
        rows.append([row[c] for c in COLUMNS])
    write_table(transversality, COLUMNS, rows)


def sweep(*, code, model, physical, boundary, grid, backend, critical, sweep) -> None:
    """Sweep ``grid["points"]`` energies from ``grid["low"]`` to the critical energy."""
    from ..core.params import from_sections
    from ..numeric.compiled import load_model
    from ..solving.sweep import COLUMNS, energy_grid
    from ..solving.sweep import sweep as follow

    params = from_sections(model, physical, boundary)
    E_high = read_json(critical)["E0c"]
    energies = energy_grid(grid["low"], E_high, grid["points"])
    rows = follow(energies, params, load_model(code), backend=backend)
    write_table(sweep, COLUMNS, [[r[c] for c in COLUMNS] for r in rows])


def sweep_figure(*, table, solutions, pdf, png) -> None:
    """The sweep against E0, with the solved cases (Table 1 rows) marked."""
    from ..reporting.figures import sweep_energy

    sweep_energy(read_columns(table), [read_json(p) for p in solutions], pdf, png)
