"""The figure of a parameter map (issue 20), on made-up maps: the same rows give the same bytes;
a map over two parameters is a heat map per model with the paper's point, its failed points
grey and counted, and (t_f) the detaching region hatched; over one parameter it is curves;
bad rows fail with a message naming the row and the key."""

from __future__ import annotations

import math

import numpy as np
import pytest
from matplotlib.collections import QuadMesh
from PIL import Image

from brachistochrone.reporting import map_figures, plotting

PAPER = {"k": 0.4, "R": 0.5}
KS = np.linspace(0.0, 0.8, 8)
RS = np.linspace(0.3, 0.7, 6)
#: Grid points that fail in the made-up maps: (model, k index, R index).
FAILED = {("as_printed", 7, 0), ("as_printed", 7, 1), ("consistent", 0, 5)}


def critical_energy(model: str, k: float, R: float) -> float:
    """A made-up smooth critical energy [J], 203.3 J (printed) and 132.8 J (consistent) at the
    paper's point, rising with k and R."""
    base = 203.3 if model == "as_printed" else 132.8
    return base * (1 + 0.6 * (k - 0.4)) * (R / 0.5) ** 1.5


def synthetic_rows(energies=()) -> list:
    """Rows of a k x R map of E0c, or of t_f at ``energies``, with the points of FAILED failed."""
    rows = []
    for model in ("as_printed", "consistent"):
        for E0 in energies or (math.nan,):
            for i, k in enumerate(KS):
                for j, R in enumerate(RS):
                    ok = (model, i, j) not in FAILED
                    row = {"model": model, "k": float(k), "R": float(R), "success": ok,
                           "E0c": critical_energy(model, k, R) if ok else math.nan,
                           "reason": "" if ok else "no extremal: Newton diverged"}  # fmt: skip
                    if energies:
                        row |= {"E0": E0, "tf": 0.6 * (90 / E0) ** 0.3 * R if ok else math.nan}
                    rows.append(row)
    return rows


@pytest.fixture
def drawn(monkeypatch):
    """The figures :func:`plotting.save` is given, kept instead of saved (the saving itself is
    the business of the tests that read the files)."""
    figures = []
    monkeypatch.setattr(plotting, "save", lambda fig, pdf, png: figures.append(fig))
    return figures


def draw_map(tmp_path, rows, x="k", y="R", paper=PAPER, **kw):
    map_figures.parameter_map(rows, x, y, paper, tmp_path / "m.pdf", tmp_path / "m.png", **kw)


@pytest.mark.slow
def test_same_rows_same_bytes(tmp_path):
    rows = synthetic_rows(energies=(90.0, 150.0))
    made = []
    for run in ("a", "b"):
        pdf, png = tmp_path / f"{run}.pdf", tmp_path / f"{run}.png"
        map_figures.parameter_map(rows, "k", "R", PAPER, pdf, png, quantity="tf")
        made.append((pdf.read_bytes(), png.read_bytes()))
    assert made[0][0][:5] == b"%PDF-" and made[0][1][:8] == b"\x89PNG\r\n\x1a\n"
    assert b"CreationDate" not in made[0][0]
    assert made[0] == made[1]


def test_two_parameters_give_a_heat_map_per_model(tmp_path, drawn):
    draw_map(tmp_path, synthetic_rows())
    (fig,) = drawn
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert [ax.get_title() for ax in panels] == [
        "printed eq. (18): 2 of 48 points failed",
        "consistent (inertia $W R^2$): 1 of 48 points failed",
    ]
    for ax, model in zip(panels, ("as_printed", "consistent"), strict=True):
        heat, *grey = [c for c in ax.collections if isinstance(c, QuadMesh)]
        values = heat.get_array().reshape(len(RS), len(KS))
        expected = [[critical_energy(model, k, R) for k in KS] for R in RS]
        failed = [(j, i) for m, i, j in FAILED if m == model]
        assert np.ma.count_masked(values) == len(failed)
        assert np.allclose(values.filled(np.nan)[~values.mask], np.array(expected)[~values.mask])
        assert np.ma.count(grey[0].get_array()) == len(failed)  # the failed cells, grey
        (star,) = [ln for ln in ax.lines if ln.get_marker() == "*"]
        assert (star.get_xdata()[0], star.get_ydata()[0]) == (PAPER["k"], PAPER["R"])
    assert any(ax.get_label() == "<colorbar>" for ax in fig.axes)


def hatched(ax) -> list:
    """The filled contour sets of ``ax`` hatched as the detaching region."""
    return [c for c in ax.collections if map_figures.DETACH_HATCH in getattr(c, "hatches", [])]


def test_tf_map_hatches_where_a_one_sided_track_detaches(tmp_path, drawn):
    """At 150 J both models detach somewhere on the grid (E0c < 150 J at small R); at 10 J no
    point does (E0c > 10 J everywhere)."""
    assert min(critical_energy(m, 0.0, RS[0]) for m in ("as_printed", "consistent")) < 150
    assert min(critical_energy(m, 0.0, RS[0]) for m in ("as_printed", "consistent")) > 10
    draw_map(tmp_path, synthetic_rows(energies=(10.0, 150.0)), quantity="tf")
    (fig,) = drawn
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert [len(hatched(ax)) > 0 for ax in panels] == [False, False, True, True]
    assert "$E_0$ = 150 J" in panels[2].get_title()


@pytest.mark.parametrize("y", ["R", None])
def test_one_parameter_gives_curves(tmp_path, drawn, y):
    rows = [r for r in synthetic_rows() if r["R"] == RS[0]]
    draw_map(tmp_path, rows, y=y, paper={"k": 0.4} if y is None else PAPER)
    (fig,) = drawn
    (ax,) = fig.axes
    assert not [c for c in ax.collections if isinstance(c, QuadMesh)]
    curves = [ln for ln in ax.lines if len(ln.get_xdata()) == len(KS)]
    assert len(curves) == 2 and all(np.array_equal(ln.get_xdata(), KS) for ln in curves)
    printed = [critical_energy("as_printed", k, RS[0]) for k in KS]
    printed[7] = math.nan  # failed at (k index 7, R index 0)
    assert np.allclose(curves[0].get_ydata(), printed, equal_nan=True)
    crosses = [ln for ln in ax.lines if ln.get_marker() == "x"]
    assert [list(ln.get_xdata()) for ln in crosses] == [[KS[7]]]


def test_rows_as_read_from_csv_text(tmp_path):
    """Numbers and flags as the strings of a CSV file; one model only; no point failed."""
    rows = [
        {k: str(v) for k, v in r.items()} for r in synthetic_rows() if r["model"] == "consistent"
    ]
    rows = [r | {"success": "True", "E0c": r["E0c"] if r["E0c"] != "nan" else "100"} for r in rows]
    draw_map(tmp_path, rows)
    with Image.open(tmp_path / "m.png") as png:  # one model: one column wide, opaque
        assert png.mode == "RGB" and png.size[0] == plotting.COLUMN_WIDTH * plotting.PNG_DPI
    assert (tmp_path / "m.pdf").read_bytes()[:5] == b"%PDF-"


def test_a_model_whose_points_all_failed_is_drawn_grey(tmp_path, drawn):
    rows = synthetic_rows()
    for r in rows:
        if r["model"] == "consistent":
            r.update(success=False, E0c=math.nan, reason="infeasible")
    draw_map(tmp_path, rows)
    titles = [ax.get_title() for ax in drawn[0].axes if ax.get_title()]
    assert titles[1] == "consistent (inertia $W R^2$): 48 of 48 points failed"


@pytest.mark.parametrize(
    ("spoil", "kw", "message"),
    [
        (lambda rows: rows[3].pop("reason"), {}, "map row 3: reason missing"),
        (lambda rows: rows[4].update(k="0.4 kg/s"), {}, "map row 4: k is '0.4 kg/s'"),
        (lambda rows: rows[5].update(success="maybe"), {}, "success is 'maybe'"),
        (lambda rows: rows[6].update(R=math.inf), {}, "map row 6: a parameter is not finite"),
        (lambda rows: rows.append(dict(rows[0])), {}, "appears twice"),
        (lambda rows: rows.clear(), {}, "no rows"),
        (lambda rows: None, {"quantity": "p1f"}, "quantity 'p1f'"),
        (lambda rows: None, {"quantity": "tf"}, "E0, tf missing"),
        (lambda rows: None, {"paper": {"k": 0.4}}, "paper_point: R is None"),
        (lambda rows: None, {"y": "k"}, "x and y are both 'k'"),
    ],
)
def test_bad_rows_fail_with_a_message(tmp_path, spoil, kw, message):
    rows = synthetic_rows()
    spoil(rows)
    with pytest.raises(ValueError, match=message):
        draw_map(tmp_path, rows, **kw)
    assert not (tmp_path / "m.png").exists()
