"""The figure of a curve of the critical energy along one parameter (``results/maps/curves/``).

Two panels against the parameter: the critical energy E0c (each model its line style, the
part past a turn, on the lower critical energy, dotted), and where in the motion the normal
reaction vanishes, t*/t_f (0 at the start, 1 at the arrival: a jump of the minimum to another
time is a break of this line). The curve's events are marked on both (turn, jump, the minimum
reaching an end of the motion or leaving it), the run's value of the parameter is a dotted
vertical line where it lies on the curve's range, and a model whose curve could not reach its
end says why in the legend.
"""

from __future__ import annotations

import numpy as np
from matplotlib.lines import Line2D

from . import plotting
from .map_figures import param_label
from .plotting import DASHED, DOTTED, KEY_GREY, MODEL_TITLES, SOLID, model_order, style_key

#: The marker of each event of a curve, and its words in the legend.
EVENTS = {
    "turn": ("o", "turn: the upper and lower $E_{0c}$ meet"),
    "jump": ("s", "jump: another minimum of $F_N$ is lowest"),
    "end": ("v", "the minimum reaches the arrival"),
    "start": ("^", "the minimum reaches the start"),
}
#: The last row of each model: how its curve ended (not a point of the curve).
ENDINGS = ("stop", "failed")
#: Size [in] of the two panels and the legend: two paper columns wide, for the legend's words.
HEIGHT, WIDTH = 4.2, 2 * plotting.COLUMN_WIDTH


def critical_curve_figure(rows, name: str, value: float, pdf, png, units=None) -> None:
    """Draw a curve of E0c along ``name`` from its rows (``catalog.MAP_CURVE``), the run's
    ``value`` of the parameter marked; ``units`` (``{name: unit}``, a system's description's;
    by default the paper's) label its axis (:func:`.map_figures.param_label`).

    Raises
    ------
    ValueError
        If the rows hold no point of any model, or lack the parameter's column.
    """
    if any(name not in r for r in rows):
        raise ValueError(f"curve rows: the column {name!r} is missing")
    models = model_order(r["model"] for r in rows)
    lines = {m: (SOLID, DASHED, DOTTED)[i % 3] for i, m in enumerate(models)}
    points = {m: [r for r in rows if r["model"] == m and r["event"] not in ENDINGS] for m in models}
    if not any(points.values()):
        raise ValueError("curve rows: no point of any model")
    with plotting.style():
        fig, axes = plotting.new_figure(HEIGHT, nrows=2, sharex=True, width=WIDTH)
        top, bottom = axes[:, 0]
        seen = set()
        for model in models:
            mine = points[model]
            if not mine:
                continue
            x = np.array([r[name] for r in mine])
            E0c = np.array([r["E0c"] for r in mine])
            # t*/t_f, broken before a jump (the minimum moves to another time there)
            where = np.array([r["t_star"] / r["tf"] for r in mine])
            jumps = [i for i, r in enumerate(mine) if r["event"] == "jump" and i > 0]
            x_where = np.insert(x, jumps, np.nan)
            where = np.insert(where, jumps, np.nan)
            upper = np.array([r["root"] == "upper" for r in mine])
            top.plot(x, np.where(upper, E0c, np.nan), linestyle=lines[model], color="k")
            if not upper.all():
                top.plot(x, np.where(upper, np.nan, E0c), linestyle=DOTTED, color="k")
            bottom.plot(x_where, where, linestyle=lines[model], color="k")
            for r in mine:
                if r["event"] in EVENTS:
                    seen.add(r["event"])
                    mark = dict(marker=EVENTS[r["event"]][0], markersize=5, color="k",
                                markerfacecolor="white", linestyle="none", zorder=4)  # fmt: skip
                    top.plot(r[name], r["E0c"], **mark)
                    bottom.plot(r[name], r["t_star"] / r["tf"], **mark)
        span = [r[name] for m in models for r in points[m]]
        inside = min(span) <= value <= max(span)
        if inside:  # (a value outside the curve's range would only stretch the axis)
            for ax in (top, bottom):
                ax.axvline(value, color=KEY_GREY, linewidth=0.6, linestyle=DOTTED)
        top.set_ylabel("critical energy $E_{0c}$ [J]")
        bottom.set_ylabel("$t^*/t_f$ where $F_N = 0$")
        bottom.set_ylim(-0.05, 1.05)
        bottom.set_xlabel(param_label(name, units))
        top.tick_params(labelbottom=False)
        keys = [style_key(MODEL_TITLES.get(m, m), lines[m], color="k") for m in models]
        if any(r["root"] == "lower" for m in models for r in points[m]):
            keys.append(style_key("past the turn: the lower $E_{0c}$", DOTTED, color="k"))
        keys += [
            Line2D([], [], marker=EVENTS[e][0], markersize=5, color="k", markerfacecolor="white",
                   linestyle="none", label=EVENTS[e][1])
            for e in EVENTS if e in seen
        ]  # fmt: skip
        if inside:
            keys.append(style_key(f"the run's value, {name} = {value:g}", DOTTED))
        for r in rows:
            if r["event"] == "failed":
                title = MODEL_TITLES.get(r["model"], r["model"])
                keys.append(style_key(f"{title} ends: {plotting.as_math(r['detail'])}", "none"))
        plotting.legend_below(fig, keys, ncols=2)
        plotting.save(fig, pdf, png)
