"""Task of rule ``critical_energy``."""

from __future__ import annotations

from .. import tolerances as tol
from ..compiled import load_model
from ..critical import critical_energy
from ..results_io import write_json
from ..settings import make_params


def critical_task(code, model, physical, boundary, search, json_out) -> None:
    """Compute the critical energy and write its JSON."""
    params = make_params(model, physical, boundary)
    c = critical_energy(
        params, load_model(code), E_start=search["search_start"], growth=search["growth"]
    )
    write_json(
        {
            "E0c": c.E0c,
            "t_star": c.t_star,
            "F_N_min": c.F_N_min,
            "bracket": list(c.bracket),
            "evaluations": c.evaluations,
            "tf": c.solution.tf,
            "p_final": list(c.solution.p_final),
            "xtol": tol.CRITICAL_ENERGY_XTOL,
            "params": params.as_dict(),
        },
        json_out,
    )
