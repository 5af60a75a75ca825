"""Maps by continuation along a grid (issue 20): the serpentine order and its chunks, the
continuation against cold starts at random grid points, a chunk's rows independent of the other
chunks (bit for bit, in another process), and the failed points' reasons."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from sandbox import ROOT

from brachistochrone import Params
from brachistochrone.core import map_grid as grid
from brachistochrone.solving import maps
from brachistochrone.solving.critical.energy import find_critical_energy
from brachistochrone.symbolic.compile import compile_model

#: The issue's agreement of a continuation map with cold starts, in E0c [J] and t_f [s]: both
#: are roots of the same equations to round-off (measured: <= 6e-13 J, <= 9e-12 s).
COLD_AGREEMENT = 1e-9

#: E0c of the grid (the augmented system: N at t* from an integration to t*) against the
#: independent h-Newton of find_critical_energy (N from the dense output): the dense output's
#: N is off by up to ~1.5e-8 N m/s at t*, ~2.5e-9 J at the slopes of 6-8 N m/s per J (the
#: paper's point of the consistent model; the grid's E0c moves by < 4e-10 J down to rtol 1e-14).
INDEPENDENT_AGREEMENT = 1e-8

#: A small grid across the paper's point (k = 0.4, R = 0.5), both models solve all of it.
AXES = {"k": [0.2, 0.3, 0.4, 0.5, 0.6], "R": [0.4, 0.45, 0.5, 0.55]}

#: Where the consistent model's disk detaches at every energy (R = 0.1, k >= 0.08 kg/s) and
#: where it rolls again (k = 0, 0.05): a row through the failed region.
FAILING = {"k": [0.0, 0.05, 0.1, 0.15, 0.2], "R": [0.1]}


@pytest.fixture(scope="module")
def consistent():
    return compile_model("consistent")


def test_serpentine_order_visits_neighbours():
    points = grid.grid_points(AXES)
    assert len(points) == 20 and len({tuple(p.values()) for p in points}) == 20
    index = {"k": AXES["k"].index, "R": AXES["R"].index}
    for a, b in zip(points, points[1:], strict=False):
        steps = sorted(abs(index[n](a[n]) - index[n](b[n])) for n in AXES)
        assert steps == [0, 1], (a, b)  # one grid step along one axis
    assert points[0] == {"k": 0.2, "R": 0.4} and points[5] == {"k": 0.6, "R": 0.45}


def test_linear_axes_hold_their_decimals():
    k, R = grid.linear_axis(0.0, 1.0, 21), grid.linear_axis(0.1, 1.05, 20)
    assert len(k) == 21 and k[0] == 0.0 and k[-1] == 1.0 and k[8] == 0.4
    assert len(R) == 20 and R[8] == 0.5 and R[-1] == 1.05
    assert len(grid.grid_points({"k": k, "R": R})) == 420
    assert grid.linear_axis(2.0, 3.0, 1) == (2.0,)
    with pytest.raises(ValueError, match="num = 0 is not allowed"):
        grid.linear_axis(0.0, 1.0, 0)


def test_chunks_cover_the_grid_once_in_order():
    points = grid.grid_points(AXES)
    for size in (1, 3, 7, 20, 50):
        count = grid.chunk_count(AXES, size)
        chunks = [grid.grid_chunk(AXES, size, i) for i in range(count)]
        assert [p for c in chunks for p in c] == points
        assert max(len(c) for c in chunks) <= size
        assert max(len(c) for c in chunks) - min(len(c) for c in chunks) <= 1
        assert chunks == [grid.grid_chunk(AXES, size, i) for i in range(count)]


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: grid.grid_points({"mass": [1.0]}), "map axis 'mass' is not allowed; allowed"),
        (lambda: grid.grid_points({"k": [0.1, 0.1]}), "strictly increasing"),
        (lambda: grid.grid_points({"k": [0.1, math.nan]}), "finite numbers"),
        (lambda: grid.grid_points({"k": [1], "R": [1], "M": [1]}), "one or two parameters"),
        (lambda: grid.chunk_count(AXES, 0), "chunk_size = 0 is not allowed"),
        (lambda: grid.grid_chunk(AXES, 5, 4), "chunk index = 4 is not allowed; allowed: 0 ... 3"),
        (lambda: maps.row_keys(AXES, "t_f"), "quantity = 't_f' is not allowed"),
    ],
)
def test_bad_grids_are_one_line(call, message):
    with pytest.raises(ValueError, match=message) as error:
        call()
    assert "\n" not in str(error.value)


def test_bad_points_raise_instead_of_failing(compiled):
    with pytest.raises(ValueError, match="params.k = -0.1 is not allowed"):
        maps.map_points(Params(), compiled, [{"k": -0.1}])
    with pytest.raises(ValueError, match="at least one energy"):
        maps.map_points(Params(), compiled, [{"k": 0.1}], "tf")


@pytest.fixture(scope="module")
def tf_maps(compiled, consistent):
    """The small grid's map of t_f at two energies (with E0c), both models, one chunk each."""
    out = {}
    for model, code in (("as_printed", compiled), ("consistent", consistent)):
        points = grid.grid_points(AXES)
        out[model] = (code, maps.map_points(Params(model=model), code, points, "tf", (90.0, 150.0)))
    return out


@pytest.mark.parametrize("model", ["as_printed", "consistent"])
def test_continuation_agrees_with_cold_starts(tf_maps, model):
    """Random grid points (fixed seed) solved alone, each a chunk of one point: a cold
    start, E0c and t_f equal the continuation's to COLD_AGREEMENT."""
    code, rows = tf_maps[model]
    assert len(rows) == 40 and all(r["success"] and r["reason"] == "" for r in rows)
    assert list(rows[0]) == list(maps.row_keys(AXES, "tf"))
    rng = np.random.default_rng(20)
    for i in rng.choice(len(rows), 4, replace=False):
        row = rows[i]
        point = {"k": row["k"], "R": row["R"]}
        alone = maps.map_points(Params(model=model), code, [point], "tf", (row["E0"],))
        (cold,) = alone
        assert cold["success"]
        assert abs(cold["E0c"] - row["E0c"]) <= COLD_AGREEMENT
        assert abs(cold["tf"] - row["tf"]) <= COLD_AGREEMENT


@pytest.mark.parametrize("model", ["as_printed", "consistent"])
def test_map_of_E0c_is_the_critical_energy(tf_maps, model):
    """The E0c map's rows are the tf map's E0c, and agree with the independent h-Newton of
    find_critical_energy (the command line's) at the paper's point."""
    code, rows = tf_maps[model]
    points = grid.grid_points(AXES)
    crit = maps.map_points(Params(model=model), code, points)
    assert list(crit[0]) == list(maps.row_keys(AXES, "E0c"))
    assert [r["E0c"] for r in crit] == [r["E0c"] for r in rows if r["E0"] == 90.0]
    paper = next(r for r in crit if r["k"] == 0.4 and r["R"] == 0.5)
    found = find_critical_energy(Params(model=model), code, 100.0, 1.05)
    assert abs(paper["E0c"] - found.E0c) <= INDEPENDENT_AGREEMENT
    assert 0 < paper["t_star"] < found.solution.tf
    # E0 above the point's own E0c, where a one-sided track detaches: none of the printed
    # model's (its E0c > 150 J on this grid); at the paper's point 150 J for the consistent
    # model (E0c = 132.8 J), not 90 J.
    above = {(r["k"], r["R"], r["E0"]) for r in rows if r["E0"] > r["E0c"]}
    if model == "as_printed":
        assert not above
    else:
        assert (0.4, 0.5, 150.0) in above and (0.4, 0.5, 90.0) not in above


CHUNK_SCRIPT = """
import json, sys
from brachistochrone import Params
from brachistochrone.core import map_grid as grid
from brachistochrone.solving import maps
from brachistochrone.symbolic.compile import compile_model
axes, size, index = json.loads(sys.argv[1])
rows = maps.map_points(Params(), compile_model("as_printed"), grid.grid_chunk(axes, size, index))
print(json.dumps([[repr(v) for v in row.values()] for row in rows]))
"""


def test_a_chunk_does_not_depend_on_the_others(compiled):
    """Chunk 1 of 3 alone in a fresh process gives the same rows, float for float (repr), as
    in this process after chunk 0."""
    size, count = 7, grid.chunk_count(AXES, 7)
    assert count == 3
    before = maps.map_chunk(Params(), compiled, AXES, size, 0)
    here = maps.map_chunk(Params(), compiled, AXES, size, 1)
    assert len(before) + len(here) <= 14
    proc = subprocess.run(
        [sys.executable, "-c", CHUNK_SCRIPT, json.dumps([AXES, size, 1])],
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT / "src")},
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout) == [[repr(v) for v in row.values()] for row in here]


def test_failures_are_rows_with_reasons_and_the_chunk_goes_on(consistent):
    """A row of the consistent model at R = 0.1 through k where the disk detaches at every
    energy: those points are rows with success False, NaN and the reason; the points after
    them are solved again (cold), and agree with a chunk of their own."""
    points = grid.grid_points(FAILING)
    base = Params(model="consistent")
    rows = maps.map_points(base, consistent, points)
    ok = [r["success"] for r in rows]
    assert ok == [True, True, False, False, False]
    for row in rows[2:]:
        assert math.isnan(row["E0c"]) and math.isnan(row["t_star"])
        assert row["reason"].startswith("critical energy: the disk detaches at every energy")
        assert "\n" not in row["reason"]
    again = maps.map_points(base, consistent, points[::-1])  # failures first, then solves
    assert [r["success"] for r in again] == ok[::-1]
    for a, b in zip(rows[:2], again[::-1][:2], strict=True):
        assert abs(a["E0c"] - b["E0c"]) <= COLD_AGREEMENT
    tf_rows = maps.map_points(base, consistent, points[2:3], "tf", (10.0,))
    assert tf_rows[0]["success"] and tf_rows[0]["reason"].startswith("critical energy:")
    assert math.isnan(tf_rows[0]["E0c"]) and math.isfinite(tf_rows[0]["tf"])


def test_an_energy_without_motion_is_a_failed_tf_row(compiled):
    """The points' mass runs out before any motion arrives (m0 = 0.1 kg, k = 5 kg/s at 10 J):
    the feasibility line is the reason, and the point's E0c is still computed."""
    rows = maps.map_points(Params(m0=0.1), compiled, [{"k": 5.0}], "tf", (10.0,))
    (row,) = rows
    assert not row["success"] and math.isnan(row["tf"])
    assert row["reason"].startswith("E0 = 10.0 is not allowed; allowed: a number >= ")
