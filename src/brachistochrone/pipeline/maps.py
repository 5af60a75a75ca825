"""Rules of ``workflow/rules/maps.smk``: a map's chunks, its table and its figure; a curve of
the critical energy along one parameter and its figure."""

from __future__ import annotations

import math
import time

from ..core import catalog
from ..core.map_grid import grid_chunk, map_axes


def map_chunk(*, code, map, model, chunk, spec, search, chunk_points, solver, rows,
              physical=None, boundary=None, system=None, values=None) -> None:  # fmt: skip
    """Chunk ``chunk`` of map ``map`` (configuration ``spec``) for ``model``: its grid points
    solved by continuation from each to the next (every shot with the run's ``solver``
    setting), one row per point (and energy); a point that fails is a row with its reason, not
    a failed job. The problem is the paper's (``physical``, ``boundary``) or the ``system``
    description's with ``values`` (:func:`~brachistochrone.core.system.job_problem`), the
    axes its parameters by name."""
    from ..core.solver_setting import SolverSetting
    from ..core.system import job_problem, parameter_names
    from ..numeric.compiled import load_model
    from ..solving import maps

    problem = job_problem(model, physical, boundary, system, values)
    axes, index = map_axes(spec), int(chunk)
    points = grid_chunk(axes, chunk_points, index, parameter_names(problem))
    start, failed = time.perf_counter(), 0

    def progress(done, total, new):
        nonlocal failed
        failed += sum(not row["success"] for row in new)
        if done % 50 == 0 or done == total:
            elapsed = time.perf_counter() - start
            eta = elapsed / done * (total - done)
            print(f"[{done}/{total}] points, {failed} failed ({elapsed:.1f} s, about "
                  f"{eta:.0f} s to go)", flush=True)  # fmt: skip

    print(f"map {map}, model {model}, chunk {index}: {len(points)} points, from {points[0]} "
          f"to {points[-1]}")  # fmt: skip
    found = maps.map_chunk(
        problem, load_model(code), axes, chunk_points, index,
        spec["quantity"], spec["energies"], search_start=search["search_start"],
        growth=search["growth"], solver=SolverSetting.from_config(solver), progress=progress,
    )  # fmt: skip
    columns = catalog.MAP_LAYOUT.columns(list(axes), catalog.MAP_QUANTITIES[spec["quantity"]])
    catalog.MAP_CHUNK.layout.write_rows(rows, [{c: r[c] for c in columns} for r in found], columns)
    elapsed = time.perf_counter() - start
    print(f"{len(points)} points in {elapsed:.2f} s ({len(points) / elapsed:.0f} per second), "
          f"{failed} failed")  # fmt: skip


def map_table(*, map, chunks, spec, table) -> None:
    """The rows of every chunk of a map, model by model as the configuration lists them, each
    model's sorted by the varied parameters (the last axis slowest, each rising; on a map of
    t_f the energy slowest of all)."""
    axes = list(map_axes(spec))
    models = {m: i for i, m in enumerate(spec["models"])}
    rows = [row for path in chunks for row in catalog.MAP_CHUNK.read(path)]
    energy = ["E0"] if spec["quantity"] == "tf" else []
    rows.sort(key=lambda r: (models[r["model"]], *(r[a] for a in reversed(axes + energy))))
    columns = catalog.MAP_LAYOUT.columns(axes, catalog.MAP_QUANTITIES[spec["quantity"]])
    catalog.MAP_TABLE.layout.write_rows(table, rows, columns)
    failed = sum(not r["success"] for r in rows)
    print(f"map {map}: {len(rows)} rows from {len(chunks)} chunks, {failed} failed points")


def map_figure(*, map, table, spec, marked, units, paper, pdf, png) -> None:
    """Map ``map`` drawn, with the run's parameters ``marked`` (the paper's, in its run;
    ``paper`` whether the run's system is the paper's), each axis labelled with its unit
    among ``units`` (``{name: unit}``, the system's description's)."""
    from ..reporting.map_figures import parameter_map, point_name

    axes = list(map_axes(spec))
    rows = catalog.MAP_TABLE.read(table)
    y = axes[1] if len(axes) > 1 else None
    point = {a: marked[a] for a in axes}
    parameter_map(list(rows), axes[0], y, point, pdf, png, quantity=spec["quantity"],
                  units=units, point_name=point_name(paper))  # fmt: skip


def map_curve(*, curve, codes, spec, search, solver, table, physical=None, boundary=None,
              system=None, values=None) -> None:  # fmt: skip
    """Curve ``curve``: the critical energy along ``spec["parameter"]`` for each model of
    ``spec`` (``codes``: each model's generated code, in the order of ``spec["models"]``),
    continued on the augmented system (every shot with the run's ``solver`` setting); each
    model's last row says how its curve ended. The problem is the paper's or the system's, as
    :func:`map_chunk`'s."""
    from ..core.solver_setting import SolverSetting
    from ..core.system import job_problem
    from ..numeric.compiled import load_model
    from ..solving.critical.curve import critical_curve

    name = spec["parameter"]
    columns = catalog.CURVE_LAYOUT.columns([name], 0)
    rows = []
    for model, code in zip(spec["models"], codes, strict=True):
        start = time.perf_counter()
        found = critical_curve(
            job_problem(model, physical, boundary, system, values), load_model(code), name,
            spec["start"], spec["stop"], search_start=search["search_start"],
            growth=search["growth"],
            solver=SolverSetting.from_config(solver),
        )  # fmt: skip
        last = found.rows[-1][name] if found.rows else spec["start"]
        end = dict.fromkeys(columns, "")
        end.update(model=model, **{name: last}, E0c=math.nan, t_star=math.nan, tf=math.nan)
        end.update(slope=math.nan, event="stop" if found.success else "failed",
                   detail=found.message)  # fmt: skip
        rows += [{c: r[c] for c in columns} for r in found.rows] + [end]
        events = "; ".join(f"{e['event']} at {name} = {e[name]:.6g}" for e in found.events)
        elapsed = time.perf_counter() - start
        print(f"curve {curve}, model {model}: {len(found.rows)} points in {elapsed:.2f} s, "
              f"{found.message}; events: {events or 'none'}")  # fmt: skip
    catalog.MAP_CURVE.layout.write_rows(table, rows, columns)


def map_curve_figure(*, curve, table, spec, marked, units, pdf, png) -> None:
    """Curve ``curve`` drawn, with the run's value of its parameter (among ``marked``) marked
    and its unit among ``units`` (as :func:`map_figure`'s)."""
    from ..reporting.curve_figures import critical_curve_figure

    name = spec["parameter"]
    critical_curve_figure(list(catalog.MAP_CURVE.read(table)), name, marked[name], pdf, png,
                          units=units)  # fmt: skip
