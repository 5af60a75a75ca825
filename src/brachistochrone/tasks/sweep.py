"""Tasks of rules ``sweep`` (the table) and ``sweep_figure`` (its plot)."""

from __future__ import annotations

import numpy as np

from ..compiled import load_model
from ..results_io import read_json, write_table
from ..settings import make_params
from ..sweep import COLUMNS, energy_grid, sweep


def sweep_task(code, model, physical, boundary, grid, critical_json, csv_out) -> None:
    """Sweep ``grid["points"]`` energies from ``grid["low"]`` to the critical energy."""
    params = make_params(model, physical, boundary)
    E_high = read_json(critical_json)["E0c"]
    rows = sweep(energy_grid(grid["low"], E_high, grid["points"]), params, load_model(code))
    write_table(csv_out, COLUMNS, [[r[c] for c in COLUMNS] for r in rows])


def sweep_figure_task(csv_path, solutions, pdf, png) -> None:
    """Four panels against E0 (t_f; final velocities; min F_N; max friction coefficient), with
    the solved cases (Table 1 rows) marked."""
    from .. import plotting

    data = np.genfromtxt(csv_path, delimiter=",", names=True)
    cases = [read_json(p) for p in solutions]
    with plotting.style():
        fig, axes = plotting.new_figure(4.6, nrows=4, sharex=True)
        ax_t, ax_p, ax_n, ax_mu = axes[:, 0]
        ax_t.plot(data["E0"], data["tf"], color="k")
        ax_t.plot([c["E0"] for c in cases], [c["tf"] for c in cases], "o", ms=3, color="C3")
        ax_t.set_ylabel("$t_f$ [s]")
        for i, (name, label) in enumerate(
            (("p1f", "$p^1_f$ [m/s]"), ("p2f", "$p^2_f$ [m/s]"), ("p3f", "$p^3_f$ [rad/s]"))
        ):
            ax_p.plot(data["E0"], data[name], color=f"C{i}", label=label)
            ax_p.plot(
                [c["E0"] for c in cases], [c["p_final"][i] for c in cases], "o", ms=3, color=f"C{i}"
            )
        ax_p.set_ylabel("final velocity")
        ax_p.legend(loc="upper left", ncols=3)
        ax_n.plot(data["E0"], data["min_F_N"], color="k")
        ax_n.axhline(0.0, color="0.5", lw=0.6)
        ax_n.set_ylabel(r"$\min_t F_N$ [N]")
        finite = np.isfinite(data["max_friction"])
        ax_mu.semilogy(data["E0"][finite], data["max_friction"][finite], color="k")
        ax_mu.set_ylabel(r"$\max_t |F_T|/F_N$")
        ax_mu.set_xlabel("$E_0$ [J]")
        plotting.save(fig, pdf, png)
