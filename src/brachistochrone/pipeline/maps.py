"""Rules of ``workflow/rules/maps.smk``: a map's chunks, its table and its figure."""

from __future__ import annotations

import time

from ..core import catalog
from ..core.map_grid import grid_chunk, map_axes


def map_chunk(*, code, map, model, chunk, spec, physical, boundary, search, chunk_points,
              backend, rows) -> None:  # fmt: skip
    """Chunk ``chunk`` of map ``map`` (configuration ``spec``) for ``model``: its grid points
    solved by continuation from each to the next, one row per point (and energy)."""
    from ..core.params import from_sections
    from ..numeric.compiled import load_model
    from ..solving.maps import map_points

    axes = map_axes(spec)
    points = grid_chunk(axes, chunk_points, int(chunk))
    base = from_sections(model, physical, boundary)
    start = time.perf_counter()
    failed = 0

    def progress(done, total, new):
        nonlocal failed
        failed += sum(not row["success"] for row in new)
        if done % 50 == 0 or done == total:
            elapsed = time.perf_counter() - start
            print(f"[{done}/{total}] points, {failed} failed ({elapsed:.1f} s)", flush=True)

    first, last = points[0], points[-1]
    print(f"map {map}, model {model}, chunk {chunk}: {len(points)} points from {first} to {last}")
    found = map_points(
        base, load_model(code), points, spec["quantity"], spec["energies"],
        search_start=search["search_start"], growth=search["growth"], backend=backend,
        progress=progress,
    )  # fmt: skip
    tail = catalog.MAP_QUANTITIES[spec["quantity"]]
    columns = catalog.MAP_LAYOUT.columns(list(axes), tail)
    catalog.MAP_CHUNK.layout.write_rows(rows, [{c: r[c] for c in columns} for r in found], columns)
    elapsed = time.perf_counter() - start
    print(f"{len(points)} points in {elapsed:.2f} s: {len(points) / elapsed:.0f} points per second")


def map_table(*, chunks, spec, table) -> None:
    """The rows of every chunk of a map (model by model, as the configuration lists them),
    sorted by the varied parameters: the last axis slowest, the first fastest, each rising."""
    axes = list(map_axes(spec))
    models = {m: i for i, m in enumerate(spec["models"])}
    rows = [row for path in chunks for row in catalog.MAP_CHUNK.read(path)]
    energy = ["E0"] if spec["quantity"] == "tf" else []
    rows.sort(key=lambda r: (models[r["model"]], *(r[a] for a in reversed(axes + energy))))
    columns = catalog.MAP_LAYOUT.columns(axes, catalog.MAP_QUANTITIES[spec["quantity"]])
    catalog.MAP_TABLE.layout.write_rows(table, rows, columns)
    failed = sum(not r["success"] for r in rows)
    print(f"{len(rows)} rows from {len(chunks)} chunks, {failed} failed points")


def map_figure(*, table, spec, physical, pdf, png) -> None:
    """The map drawn, with the configured parameters' point (the paper's, in its run)."""
    from ..reporting.map_figures import parameter_map

    axes = list(map_axes(spec))
    rows = catalog.MAP_TABLE.read(table)
    point = {a: physical[a] for a in axes}
    y = axes[1] if len(axes) > 1 else None
    parameter_map(list(rows), axes[0], y, point, pdf, png, quantity=spec["quantity"])
