"""Task of rule ``transversality``: eqs. (28)-(34) at t0 for every case of both models."""

from __future__ import annotations

from ..codegen import REDUCED
from ..compiled import load_model
from ..params import Params
from ..results_io import read_json, read_trajectory, write_table
from ..transversality import COLUMNS, check_initial


def transversality_task(codes, solutions, trajectories, csv_out) -> None:
    """Rows in the given order; ``codes`` are the generated-code paths, one per model.

    ``solutions[i]`` and ``trajectories[i]`` are one case; its model (from the record) picks
    the generated code.
    """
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
    write_table(csv_out, COLUMNS, rows)
