"""The figure of a parameter map: the critical energy, or t_f at chosen energies, over a grid of
one or two design parameters, one panel per model.

A map's rows are those of ``results/maps/<map>.csv``: ``model,<x>,<y>,E0c,success,reason``
(a map of t_f adds ``E0`` and ``tf``). Over two parameters each panel is a heat map of the
quantity with labelled contours, the run's point (the paper's, k = 0.4 kg/s, R = 0.5 m for the
default map) marked by a star, and the grid points that failed (no extremal, infeasible physics:
the row's ``reason``) in grey, counted in the panel's title. On a map of t_f, the points whose
energy is above their own critical energy, where a one-sided track detaches (min_t F_N < 0), are
hatched, bounded by the contour E0c = E0. Over one parameter the panels hold curves instead:
failed points as crosses on the axis, the detached part of a t_f curve dotted.

Heat maps, contours, failed points and the detaching region of the two quantities share their
styles and checks of the rows; hence longer than the house's ~300 lines.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping

import matplotlib
import numpy as np
from matplotlib.colors import ListedColormap, Normalize
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import MaxNLocator

from ..core import meanings
from . import plotting
from .plotting import DASHED, DOTTED, KEY_GREY, MODEL_TITLES, SOLID, model_order, style_key

#: The quantities a map can show: the key of the row, its axis label.
QUANTITIES = {"E0c": "critical energy $E_{0c}$ [J]", "tf": "$t_f$ [s]"}
#: Axis labels of what is not a parameter of the paper's description.
OTHER_LABELS = {"E0": "$E_0$ [J]"}
#: Names of a parameter that mathtext writes as a Greek letter.
GREEK = ("pi", "lambda", "mu", "xi", "eta", "phi")


def param_label(name: str, units: Mapping[str, str] | None = None) -> str:
    """The axis label of a parameter: its symbol (:func:`symbol`) with its unit, as ``$M$
    [kg]`` or ``$q_1(t_f)/a$`` (a pure number has no unit); ``$E_0$ [J]``; any other name as
    it is. The units are ``units`` (``{name: unit}``, a system's description's), by default
    the paper's, from config/systems/paper.yaml (:mod:`brachistochrone.core.meanings`)."""
    if name in OTHER_LABELS:
        return OTHER_LABELS[name]
    if units is None:
        units = {n: entry["unit"] for n, entry in meanings.parameters().items()}
    if name not in units:
        return name
    unit = units[name]
    if unit == meanings.DIMENSIONLESS:
        return symbol(name)
    powers = re.sub(r"\^(\w+)", r"$^\1$", unit)  # m/s^2: m/s$^2$
    return f"{symbol(name)} [{powers}]"


def symbol(name: str) -> str:
    """A parameter's name in mathtext: a trailing number is a subscript (``m0``: ``$m_0$``),
    ``_final`` the value at ``t_f`` and ``_over_x`` a division by ``x``
    (``q3_final_over_pi``: ``$q_3(t_f)/\\pi$``)."""
    found = re.fullmatch(r"(.+?)(_final)?(?:_over_(\w+))?", name)
    base, final, over = found.groups()
    text = re.sub(r"^([A-Za-z]+)(\d+)$", r"\1_\2", base)
    text += "(t_f)" if final else ""
    text += f"/{_letter(over)}" if over else ""
    return f"${text}$"


def _letter(word: str) -> str:
    return f"\\{word}" if word in GREEK else word


#: Keys every row needs, and those a map of t_f needs besides.
ROW_KEYS = ("model", "E0c", "success", "reason")
TF_KEYS = ("E0", "tf")
#: Spellings of a flag in a row read from a CSV file.
FLAGS = {"true": True, "1": True, "false": False, "0": False}

#: Sequential, perceptually uniform and colour-blind safe; it holds no grey, so the grey of
#: the failed points stands apart from every value.
MAP_CMAP = "viridis"
#: Grey of the failed grid points.
FAILED_GREY = "0.7"
#: At most this many contour levels, at round values (MaxNLocator).
CONTOUR_BINS = 8
#: An axis is logarithmic when its grid spans this factor or more (and is positive): such a
#: grid is geometric, and its cells are then centred in log space.
LOG_SPAN = 100.0
#: Height [in] of a row of panels; the figure is two paper columns wide for two models.
ROW_HEIGHT, LEGEND_HEIGHT = 2.5, 0.5
#: The run's point (the paper's, in the paper's run): a white star edged in black, above the
#: map.
PAPER_MARK = {"marker": "*", "markersize": 8, "markerfacecolor": "white", "color": "k",
              "markeredgewidth": 0.7, "linestyle": "none", "zorder": 4}  # fmt: skip
#: A failed point of a one-parameter map: a cross on the x axis.
FAILED_MARK = {"marker": "x", "markersize": 4, "markeredgewidth": 0.8, "color": KEY_GREY,
               "linestyle": "none", "clip_on": False, "zorder": 4}  # fmt: skip
#: The region where a one-sided track detaches: hatched, bounded by a black contour.
DETACH_HATCH, DETACH_RC = "////", {"hatch.color": "0.15", "hatch.linewidth": 0.4}
#: Most frequent kinds of failure named in the legend, each with the range of its numbers.
REASONS_SHOWN = 2


def _number(row: dict, i: int, key: str) -> float:
    value = row.get(key)
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ValueError(f"map row {i}: {key} is {value!r}; expected a number") from None


def _flag(row: dict, i: int) -> bool:
    value = row["success"]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    flag = FLAGS.get(str(value).strip().lower())
    if flag is None:
        raise ValueError(f"map row {i}: success is {value!r}; expected true or false")
    return flag


def _checked_rows(rows, params: tuple, quantity: str) -> list:
    """The rows as ``(model, coordinates, E0, value, E0c, failed, reason)`` (E0 NaN on a map of
    E0c); a value is NaN where its point failed. A ``ValueError`` names the row, the key and
    what is wrong."""
    if quantity not in QUANTITIES:
        raise ValueError(f"quantity {quantity!r}; expected one of {', '.join(QUANTITIES)}")
    keys = ROW_KEYS + params + (TF_KEYS if quantity == "tf" else ())
    checked, seen = [], set()
    for i, row in enumerate(rows):
        missing = [k for k in keys if k not in row]
        if missing:
            raise ValueError(f"map row {i}: {', '.join(missing)} missing (has {', '.join(row)})")
        coords = tuple(_number(row, i, p) for p in params)
        if not all(math.isfinite(c) for c in coords):
            raise ValueError(f"map row {i}: a parameter is not finite: {coords}")
        E0 = _number(row, i, "E0") if quantity == "tf" else math.nan
        point = (str(row["model"]), coords) + ((E0,) if quantity == "tf" else ())
        if point in seen:
            raise ValueError(f"map row {i}: point {point} appears twice")
        seen.add(point)
        value, E0c = _number(row, i, quantity), _number(row, i, "E0c")
        failed = not _flag(row, i) or not math.isfinite(value)
        checked.append((*point[:2], E0, math.nan if failed else value, E0c, failed,
                        str(row["reason"])))  # fmt: skip
    if not checked:
        raise ValueError("parameter map: no rows")
    return checked


def _is_log(values) -> bool:
    values = np.asarray(values)
    return bool(values.min() > 0 and values.max() / values.min() >= LOG_SPAN)


def _edges(values, log: bool):
    """Cell edges of grid values: midway between neighbours (in log space on a log axis)."""
    v = np.log(values) if log else np.asarray(values, dtype=float)
    mid = (v[1:] + v[:-1]) / 2
    edges = np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])
    return np.exp(edges) if log else edges


#: A number in a failure's reason, except a lone 0 (``F_N = 0`` is part of the sentence).
_NUMBER = re.compile(r"(?<![A-Za-z_\d.])(?!0(?![\d.e]))[-+]?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?")


def _kind(reason: str) -> tuple[str, tuple[str, ...]]:
    """A failure's kind and its numbers: the reason up to its first parenthesis, without the
    prefix naming the step (``critical energy: ``), with each number but 0 as ``{}``, and those
    numbers as written, so that the same failure at many points counts once."""
    text = reason.split(" (")[0].removeprefix("critical energy: ")
    template = _NUMBER.sub("{}", text.replace("{", "{{").replace("}", "}}"))
    return template, tuple(_NUMBER.findall(text))


def _ranged(template: str, numbers: list[tuple[str, ...]]) -> str:
    """``template`` with each of its numbers as the range over the points of its kind:
    ``detaches at 3.1–7.9 J`` (one value where they agree)."""
    spans = []
    for values in zip(*numbers, strict=True):
        low, high = min(values, key=float), max(values, key=float)
        spans.append(low if float(low) == float(high) else f"{low}–{high}")
    return template.format(*spans)


def _failure_key(rows) -> Patch:
    """The legend entry of the failed points with the commonest kinds of reason, each with
    the range of its numbers over its points and its count."""
    kinds: dict[str, list] = {}
    for r in rows:
        if r[5]:
            template, numbers = _kind(r[6])
            kinds.setdefault(template, []).append(numbers)
    common = sorted(kinds.items(), key=lambda kv: (-len(kv[1]), kv[0]))[:REASONS_SHOWN]
    text = "; ".join(f"{_ranged(t, numbers)} ({len(numbers)})" for t, numbers in common)
    label = f"failed point: {plotting.as_math(text)}" if text else "failed point"
    return Patch(facecolor=FAILED_GREY, label=label)


def _title(model: str, rows, energy: float) -> str:
    title = MODEL_TITLES.get(model, model)
    if not math.isnan(energy):
        title += f", $E_0$ = {energy:.6g} J"
    failed = sum(r[5] for r in rows)
    return title + (f": {failed} of {len(rows)} points failed" if failed else "")


def _map_panel(ax, rows, xs, ys, log, norm, quantity: str):
    """One heat map with contours, failed cells grey, the detaching region hatched (t_f)."""
    grid = np.full((len(ys), len(xs)), np.nan)
    failed = np.zeros(grid.shape, dtype=bool)
    E0c = np.full(grid.shape, np.nan)
    ix = {v: i for i, v in enumerate(xs)}
    iy = {v: j for j, v in enumerate(ys)}
    for _model, (x, y), _E0, value, e0c, bad, _reason in rows:
        grid[iy[y], ix[x]], failed[iy[y], ix[x]], E0c[iy[y], ix[x]] = value, bad, e0c
    xe, ye = _edges(xs, log[0]), _edges(ys, log[1])
    mesh = ax.pcolormesh(xe, ye, np.ma.masked_invalid(grid), cmap=MAP_CMAP, norm=norm)
    if failed.any():
        grey = np.ma.masked_where(~failed, np.ones(grid.shape))
        ax.pcolormesh(xe, ye, grey, cmap=ListedColormap([FAILED_GREY]), vmin=0, vmax=1)
    finite = grid[np.isfinite(grid)]
    if min(grid.shape) >= 2 and finite.size and finite.min() < finite.max():
        levels = MaxNLocator(CONTOUR_BINS).tick_values(finite.min(), finite.max())
        levels = levels[(levels > finite.min()) & (levels < finite.max())]
        if levels.size:
            lines = ax.contour(xs, ys, np.ma.masked_invalid(grid), levels=levels,
                               colors="white", linewidths=0.5)  # fmt: skip
            ax.clabel(lines, fmt="%.4g", fontsize=5)
    energy = rows[0][2]
    if quantity == "tf" and min(grid.shape) >= 2:
        detach = np.where(np.isfinite(grid), E0c - energy, np.nan)
        if np.any(detach < 0) and np.any(detach > 0):
            ax.contour(xs, ys, np.ma.masked_invalid(detach), levels=[0.0], colors="k",
                       linewidths=0.8)  # fmt: skip
        if np.any(detach < 0):
            with matplotlib.rc_context(DETACH_RC):
                ax.contourf(xs, ys, np.ma.masked_invalid(detach),
                            levels=[np.nanmin(detach) - 1.0, 0.0], colors="none",
                            hatches=[DETACH_HATCH])  # fmt: skip
    for axis, is_log in zip((ax.set_xscale, ax.set_yscale), log, strict=True):
        axis("log" if is_log else "linear")
    ax.set_xlim(xe[0], xe[-1])
    ax.set_ylim(ye[0], ye[-1])
    ax.grid(False)
    return mesh


def _curve_panel(ax, rows, quantity: str, energies: list, styles: dict, line):
    """The quantity against the one varied parameter; failed points crossed on the x axis."""
    for energy in energies:
        mine = sorted((r for r in rows if r[2] == energy or math.isnan(energy)),
                      key=lambda r: r[1][0])  # fmt: skip
        xs = np.array([r[1][0] for r in mine])
        values = np.array([r[3] for r in mine])
        style = {"color": "k"} if quantity == "E0c" else styles[energy]
        if quantity == "tf":
            attached = np.array([not (r[4] < energy) for r in mine])
            ax.plot(xs, values, linestyle=DOTTED, **style)
            ax.plot(xs, np.where(attached, values, np.nan), linestyle=line, **style)
        else:
            ax.plot(xs, values, linestyle=line, **style)
        bad = xs[[r[5] for r in mine]]
        if bad.size:  # (an empty line off the clip box would still enter the layout)
            ax.plot(bad, np.zeros_like(bad), transform=ax.get_xaxis_transform(), **FAILED_MARK)
    if _is_log([r[1][0] for r in rows]):
        ax.set_xscale("log")


def _grid_values(rows, k: int) -> list:
    return sorted({r[1][k] for r in rows})


#: What the marked point is, in a key: in a run of the paper's system, and in a system's.
PAPER_POINT, RUN_POINT = "the paper's point", "the run's point"


def point_name(paper: bool) -> str:
    """What the marked point is, in a key (:data:`PAPER_POINT` or :data:`RUN_POINT`)."""
    return PAPER_POINT if paper else RUN_POINT


def parameter_map(rows, x: str, y, paper_point: dict, pdf, png, quantity: str = "E0c", *,
                  units: Mapping[str, str] | None = None,
                  point_name: str = PAPER_POINT) -> None:  # fmt: skip
    """Draw a parameter map: ``quantity`` (E0c, or t_f at the rows' energies) over ``x`` (and
    ``y``), one panel per model (and per energy, for t_f), the paper's point marked.

    Parameters
    ----------
    rows : list of dict
        The map's rows (keys ``model``, ``x``, ``y``, ``E0c``, ``success``, ``reason``; for
        t_f also ``E0`` and ``tf``), as numbers or as the strings of its CSV file. A point
        whose ``success`` is false or whose quantity is not finite counts as failed; a cell
        of the grid without a row stays blank.
    x, y : str
        The varied parameters (config keys, or the map's column names); ``y`` None, or a
        ``y`` that takes one value, or an ``x`` that takes one value, makes a map over one
        parameter: curves.
    paper_point : dict
        The paper's value of ``x`` and ``y`` (e.g. ``{"k": 0.4, "R": 0.5}``).
    pdf, png : path-like
        Output files.
    quantity : {"E0c", "tf"}
        What the map shows.
    units : mapping, optional
        ``{name: unit}`` of the parameters, for the axis labels (:func:`param_label`; by
        default the paper's).
    point_name : str
        What the marked point is, in the key (:func:`point_name`).

    Raises
    ------
    ValueError
        For a missing key, a value that is not a number or a flag, a point given twice, or
        a paper's point without ``x`` or ``y``.
    """
    names = (x,) if y is None else (x, y)
    if len(set(names)) != len(names):
        raise ValueError(f"parameter map: x and y are both {x!r}; give two parameters")
    for name in names:
        if not isinstance(paper_point.get(name), (int, float)):
            raise ValueError(
                f"paper_point: {name} is {paper_point.get(name)!r}; expected a number "
                f"(has {', '.join(paper_point) or 'nothing'})"
            )
    checked = _checked_rows(rows, names, quantity)
    varied = [k for k in range(len(names)) if len(_grid_values(checked, k)) > 1]
    if len(varied) < len(names):  # one parameter (or none) varies: curves over it
        k = varied[0] if varied else 0
        names = (names[k],)
        checked = [(m, (c[k],), *rest) for m, c, *rest in checked]
    models = model_order(r[0] for r in checked)
    energies = sorted({r[2] for r in checked}) if quantity == "tf" else [math.nan]
    point = tuple(float(paper_point[n]) for n in names)
    marked = _Mark(point, units, point_name)
    with plotting.style():
        if len(names) == 2:
            _draw_maps(checked, names, models, energies, marked, quantity, pdf, png)
        else:
            _draw_curves(checked, names[0], models, energies, marked, quantity, pdf, png)


class _Mark:
    """The marked point of a map, the axes' units and the words of its key."""

    def __init__(self, point: tuple, units, name: str):
        self.point, self.units, self.name = point, units, name

    def label(self, names) -> str:
        values = ", ".join(f"{n} = {v:g}" for n, v in zip(names, self.point, strict=True))
        return f"{self.name} ({values})"


def _draw_maps(checked, names, models, energies, marked, quantity, pdf, png) -> None:
    point = marked.point
    xs, ys = _grid_values(checked, 0), _grid_values(checked, 1)
    log = (_is_log(xs), _is_log(ys))
    width = plotting.COLUMN_WIDTH * (2 if len(models) > 1 else 1)
    fig, axes = plotting.new_figure(
        ROW_HEIGHT * len(energies) + LEGEND_HEIGHT, nrows=len(energies), ncols=len(models),
        width=width, sharex=True, sharey=True,
    )  # fmt: skip
    for row, energy in enumerate(energies):
        here = [r for r in checked if r[2] == energy or math.isnan(energy)]
        finite = [r[3] for r in here if not r[5]]
        norm = Normalize(min(finite), max(finite)) if finite else Normalize(0.0, 1.0)
        mesh = None
        for col, model in enumerate(models):
            ax = axes[row, col]
            mine = [r for r in here if r[0] == model]
            if mine:
                mesh = _map_panel(ax, mine, xs, ys, log, norm, quantity)
            ax.plot(*point, **PAPER_MARK)
            ax.set_title(_title(model, mine, energy))
        if finite and mesh is not None:
            fig.colorbar(mesh, ax=list(axes[row, :]), label=QUANTITIES[quantity])
    for ax in axes[-1, :]:
        ax.set_xlabel(param_label(names[0], marked.units))
    for ax in axes[:, 0]:
        ax.set_ylabel(param_label(names[1], marked.units))
    keys = [Line2D([], [], label=marked.label(names), **PAPER_MARK)]
    if any(r[5] for r in checked):
        keys.append(_failure_key(checked))
    if quantity == "tf":
        with matplotlib.rc_context(DETACH_RC):
            keys.append(Patch(facecolor="none", edgecolor="k", linewidth=0.8,
                              hatch=DETACH_HATCH, label="detaches: $E_0 > E_{0c}$"))  # fmt: skip
    failed = any(r[5] for r in checked)
    plotting.legend_below(fig, keys, ncols=len(keys) if len(models) > 1 and not failed else 1)
    with matplotlib.rc_context(DETACH_RC):
        plotting.save(fig, pdf, png)


def _draw_curves(checked, name, models, energies, marked, quantity, pdf, png) -> None:
    point = marked.point
    lines = {m: (SOLID, DASHED, DOTTED)[i % 3] for i, m in enumerate(models)}
    records = [{"case": f"{e:g}", "E0": e} for e in energies]
    styles = dict(zip(energies, plotting.case_styles(records), strict=True))
    panels = models if quantity == "tf" else [None]
    fig, axes = plotting.new_figure(
        ROW_HEIGHT + LEGEND_HEIGHT, ncols=len(panels), width=plotting.COLUMN_WIDTH * len(panels),
        sharey=True,
    )  # fmt: skip
    for ax, panel in zip(axes[0, :], panels, strict=True):
        for model in models if panel is None else [panel]:
            mine = [r for r in checked if r[0] == model]
            line = lines[model] if panel is None else SOLID
            _curve_panel(ax, mine, quantity, energies, styles, line)
        ax.axvline(point[0], color=KEY_GREY, linewidth=0.6, linestyle=DOTTED)
        ax.set_xlabel(param_label(name, marked.units))
        if panel is not None:
            ax.set_title(_title(panel, [r for r in checked if r[0] == panel], math.nan))
    axes[0, 0].set_ylabel(QUANTITIES[quantity])
    keys = [style_key(marked.label((name,)), DOTTED)]
    if quantity == "E0c":
        keys += [style_key(MODEL_TITLES.get(m, m), lines[m], color="k") for m in models]
    else:
        keys += [Line2D([], [], label=f"$E_0$ = {e:.6g} J", **styles[e]) for e in energies]
        keys.append(style_key("detaches: $E_0 > E_{0c}$", DOTTED))
    if any(r[5] for r in checked):
        reasons = _failure_key(checked).get_label().replace("failed point", "failed (on the axis)")
        keys.append(style_key(reasons, **FAILED_MARK))
    plotting.legend_below(fig, keys, ncols=1 if any(r[5] for r in checked) else 2)
    plotting.save(fig, pdf, png)
