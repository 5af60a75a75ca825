"""Task of rule ``analysis``: per-case tables behind Figures 2-6 and their summary."""

from __future__ import annotations

from ..analysis import GridSettings, analyse
from ..compiled import load_model
from ..params import Params
from ..results_io import read_json, reconstruct, write_json, write_table


def _write_columns(path, columns: dict) -> None:
    names = tuple(columns)
    write_table(path, names, zip(*(columns[n] for n in names), strict=True))


def analysis_task(
    solution_json, code, grid: dict, reactions_csv, kelley_csv, centrodes_csv, summary_json
) -> None:
    """Rebuild the case from its stored solution, sample it finely, write tables and summary.

    Fails (raises) if Kelley's condition does not hold at every sample of the case.
    """
    record = read_json(solution_json)
    compiled = load_model(code)
    params = Params(**record["params"])
    result = reconstruct(record, compiled)
    case = record["case"]
    data = analyse(result, compiled, params, GridSettings(**grid), case)
    _write_columns(reactions_csv, data.reactions)
    _write_columns(kelley_csv, data.kelley)
    _write_columns(centrodes_csv, data.centrodes)
    write_json(data.summary, summary_json)
    s, k = data.summary, data.summary["kelley"]
    print(
        f"case E0={case}: {s['samples']} samples on [0, {s['tf']!r}] s\n"
        f"min F_N = {s['F_N_min']!r} N at t = {s['t_F_N_min']!r} s\n"
        f"max |F_T|/F_N = {s['mu_max']!r} at t = {s['t_mu_max']!r} s\n"
        f"Kelley: positive definite = {k['positive_definite']}, min eigenvalue "
        f"{k['eig_min']!r} at t = {k['t_eig_min']!r} s",
    )
