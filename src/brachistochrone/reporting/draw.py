"""The paper's Figures 2-6, the sweep figure, the realization figure and the comparison of the
printed model with the consistent one, drawn from stored tables.

Each function takes the summaries (``summary.json``) and tables (column name -> array) that
the rules wrote, as read by the pipeline, and draws exactly their columns, so every plotted
number can be read back from ``results/``. Each case keeps one colour in every figure
(:func:`.plotting.case_styles`); every line style and marker is explained in a legend outside
the panels. One function per figure, each read top to bottom with the figure beside it; they
share this module's constants, which is why it is longer than the house's ~300 lines.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
from matplotlib.lines import Line2D

from ..core.cases import COMPUTED, CRITICAL
from . import plotting
from .plotting import (
    DASHED,
    DOTTED,
    KEY_GREY,
    MARK,
    MODEL_NAMES,
    MODEL_TITLES,
    SOLID,
    ZERO_GREY,
    ZERO_Z,
    grouped_legend_below,
    legend_below,
    style_key,
)

#: Margin of the zoom of Figure 3 around its sharp feature [s].
ZOOM_MARGIN = 0.005

#: Margin around the drawing of Figure 6, fraction of its extent.
FRAME_MARGIN = 0.03

#: Width [in] Figure 6 loses to the y label and ticks, and its height above and below the
#: panels (titles, x label, legend): the panels get the aspect of the drawing, so the figure
#: height follows from its width and no panel space is left blank beside an equal-aspect panel.
FIG6_SIDE, FIG6_TITLE, FIG6_BOTTOM = 0.52, 0.2, 0.72


def _case_keys(records, styles, label=plotting.energy_label) -> list:
    """Legend entries of the cases: a line of each case's colour labelled by its energy."""
    return [Line2D([], [], label=label(r), **s) for r, s in zip(records, styles, strict=True)]


def fig2_controls(summaries, reactions, pdf, png) -> None:
    """Figure 2: optimal controls u1 (solid) and u2 (dashed) vs t, one colour per E0."""
    styles = plotting.case_styles(summaries)
    with plotting.style():
        fig, axes = plotting.new_figure(3.1)
        ax = axes[0, 0]
        for d, s in zip(reactions, styles, strict=True):
            ax.plot(d["t"], d["u1"], linestyle=SOLID, **s)
            ax.plot(d["t"], d["u2"], linestyle=DASHED, **s)
        ax.set_xlabel("$t$ [s]")
        ax.set_ylabel("control force [N]")
        keys = [style_key("$u_1$", SOLID), style_key("$u_2$", DASHED)]
        legend_below(fig, _case_keys(summaries, styles) + keys)
        plotting.save(fig, pdf, png)


def _zoom_window(low: dict) -> tuple:
    """Times [s] spanning a case's sharp feature: from the near-cusp of its fixed centrode
    (least base speed) to its minimum of ``F_N``, +-:data:`ZOOM_MARGIN`."""
    ends = (low["t_base_speed_min"], low["t_F_N_min"])
    return min(ends) - ZOOM_MARGIN, max(ends) + ZOOM_MARGIN


def fig3_reactions(summaries, reactions, pdf, png) -> None:
    """Figure 3: reactions F_T and F_N of the fixed centrode vs t (eq. 44), and a zoom.

    The zoom spans the sharp feature (:func:`_zoom_window`) of the case nearest to detaching,
    the least ``|min_t F_N|`` (the critical case where there is one; not a case above the
    critical energy, whose reaction pulls), and shows the cases whose sharp feature lies inside
    it.
    """
    styles = plotting.case_styles(summaries)
    low = min(summaries, key=lambda r: abs(r["F_N_min"]))
    window = _zoom_window(low)
    with plotting.style():
        fig, axes = plotting.new_figure(5.6, nrows=3, height_ratios=(1.0, 1.0, 0.8))
        top, middle, zoom = axes[:, 0]
        for rec, d, s in zip(summaries, reactions, styles, strict=True):
            top.plot(d["t"], d["F_T"], **s)
            middle.plot(d["t"], d["F_N"], **s)
            middle.plot(rec["t_F_N_min"], rec["F_N_min"], "o", markersize=MARK, **s)
            if window[0] <= min(_zoom_window(rec)) and max(_zoom_window(rec)) <= window[1]:
                zoom.plot(1e3 * d["t"], d["F_N"], **s)
                zoom.plot(1e3 * rec["t_F_N_min"], rec["F_N_min"], "o", markersize=MARK, **s)
        top.sharex(middle)
        top.tick_params(labelbottom=False)
        top.set_ylabel("$F_T$ [N]")
        middle.set_ylabel("$F_N$ [N]")
        middle.set_xlabel("$t$ [s]")
        zoom.set_ylabel("$F_N$ [N]")
        zoom.set_xlabel("$t$ [ms]")
        zoom.set_xlim(1e3 * window[0], 1e3 * window[1])
        zoom.set_title(f"zoom near the minimum of $F_N$ at {plotting.energy_label(low)}")
        for ax in (middle, zoom):
            ax.axhline(0.0, color=ZERO_GREY, linewidth=0.6, zorder=ZERO_Z)
        keys = [style_key("minimum of $F_N$", "none", "o")]
        legend_below(fig, _case_keys(summaries, styles) + keys)
        plotting.save(fig, pdf, png)


def fig4_friction(summaries, reactions, pdf, png) -> None:
    """Figure 4: friction coefficient |F_T|/F_N needed for rolling without slipping (log)."""
    styles = plotting.case_styles(summaries)
    floor = min(rec["grid"]["mu_floor"] for rec in summaries)
    with plotting.style():
        fig, axes = plotting.new_figure(3.1)
        ax = axes[0, 0]
        pulled = set()  # cases whose F_N <= 0 throughout: no |F_T|/F_N to draw
        for rec, d, s in zip(summaries, reactions, styles, strict=True):
            mu = np.where(np.isfinite(d["mu"]), d["mu"], np.nan)
            if np.isnan(mu).all():
                pulled.add(rec["case"])
                continue
            ax.plot(d["t"], mu, **s)
            if rec["mu_unbounded"]:
                ax.annotate(
                    r"$F_N \to 0$: $|F_T|/F_N \to \infty$",
                    xy=(rec["t_F_N_min"], np.nanmax(mu)),
                    xytext=(12, -4),
                    textcoords="offset points",
                    fontsize=6,
                    color="0.2",
                )
        ax.set_yscale("log")
        ax.set_ylim(bottom=floor)
        ax.set_xlabel("$t$ [s]")
        ax.set_ylabel(r"$|F_T|\,/\,F_N$ [-]")

        def label(rec):
            text = plotting.energy_label(rec)
            return text + r" ($F_N \leq 0$ throughout)" if rec["case"] in pulled else text

        legend_below(fig, _case_keys(summaries, styles, label))
        plotting.save(fig, pdf, png)


def fig5_kelley(summaries, kelley, pdf, png) -> None:
    """Figure 5: eigenvalues of the Kelley matrix K (eq. 39) vs t; positive means it holds.

    Two panels, the smallest eigenvalue above the largest, so that no two curves of one
    colour cross.
    """
    styles = plotting.case_styles(summaries)
    unit = r"[N$^{-2}$ s$^{-2}$]"
    with plotting.style():
        fig, axes = plotting.new_figure(4.4, nrows=2, sharex=True)
        panels = (("eig_min", r"$\lambda_{\min}(K)$"), ("eig_max", r"$\lambda_{\max}(K)$"))
        for ax, (name, label) in zip(axes[:, 0], panels, strict=True):
            for d, s in zip(kelley, styles, strict=True):
                ax.plot(d["t"], d[name], **s)
            ax.set_yscale("log")
            ax.set_ylabel(f"{label} {unit}")
        axes[-1, 0].set_xlabel("$t$ [s]")
        legend_below(fig, _case_keys(summaries, styles))
        plotting.save(fig, pdf, png)


def _extent(values) -> tuple:
    """``(low, high)`` of the finite values, widened by :data:`FRAME_MARGIN` on each side."""
    flat = np.concatenate([np.ravel(v) for v in values])
    low, high = float(np.nanmin(flat)), float(np.nanmax(flat))
    pad = FRAME_MARGIN * (high - low)
    return low - pad, high + pad


#: The colours of the body's points in Figure 6, in the description's order (the paper's A
#: blue, B red), then again.
POINT_COLOURS = ("tab:blue", "tab:red", "tab:olive", "tab:cyan", "tab:brown", "tab:pink")


def _drawing(d, names, radius: float):
    """``(xs, ys)``: every coordinate Figure 6 draws of one case (the disks by their boxes)."""
    xs = [d[f"x_{name}"] for name in ("C", *names, "b", "r0", "rf")]
    ys = [d[f"y_{name}"] for name in ("C", *names, "b", "r0", "rf")]
    for j in (0, -1):
        xs.append(d["x_C"][j] + radius * np.array([-1.0, 1.0]))
        ys.append(d["y_C"][j] + radius * np.array([-1.0, 1.0]))
    return xs, ys


def fig6_centrodes(summaries, centrodes, body_points, pdf, png) -> None:
    """Figure 6: paths of C and of the body's points (``body_points``: ``(name, xi, eta)``,
    the paper's A and B), the fixed centrode and the moving one at t = 0 and t_f; the disk
    drawn at t = 0 and t_f is the circle about C through the farthest point (the paper's
    rim).

    One panel per case, stacked, on one x range and one scale (equal aspect); each panel is as
    tall as its own drawing, and the figure height follows, so no panel space is left blank.
    """
    ring = np.linspace(0.0, 2 * np.pi, 361)
    names = [name for name, _xi, _eta in body_points]
    radius = max(math.hypot(xi, eta) for _name, xi, eta in body_points)
    colours = itertools.cycle(POINT_COLOURS)
    points = (("C", "k"), *((name, next(colours)) for name in names))
    curves = (
        ("b", {"color": "tab:green", "linewidth": 1.6}, "fixed centrode"),
        ("r0", {"color": "tab:purple", "linestyle": DASHED}, "moving, $t=0$"),
        ("rf", {"color": "tab:orange", "linestyle": DOTTED}, "moving, $t=t_f$"),
    )
    drawings = [_drawing(d, names, radius) for d in centrodes]
    xlim = _extent([x for xs, _ys in drawings for x in xs])
    ylims = [_extent(ys) for _xs, ys in drawings]
    spans = [high - low for low, high in ylims]
    scale = (plotting.COLUMN_WIDTH - FIG6_SIDE) / (xlim[1] - xlim[0])  # [in / m]
    height = scale * sum(spans) + FIG6_TITLE * len(spans) + FIG6_BOTTOM
    with plotting.style():
        fig, axes = plotting.new_figure(
            height, nrows=len(summaries), sharex=True, height_ratios=spans
        )
        for ax, rec, d, ylim in zip(axes[:, 0], summaries, centrodes, ylims, strict=True):
            for j in (0, -1):
                ax.plot(
                    d["x_C"][j] + radius * np.cos(ring),
                    d["y_C"][j] + radius * np.sin(ring),
                    color="0.75",
                    linewidth=0.5,
                )
            for name, color in points:
                ax.plot(d[f"x_{name}"], d[f"y_{name}"], color=color)
            for name, kw, _label in curves:
                ax.plot(d[f"x_{name}"], d[f"y_{name}"], **kw)
            for name, color in points:
                ax.plot(d[f"x_{name}"][0], d[f"y_{name}"][0], "o", color=color, markersize=MARK)
            ax.set_xlim(*xlim)
            ax.set_ylim(*ylim)
            ax.set_aspect("equal")
            ax.set_title(plotting.energy_label(rec))
            ax.set_ylabel("$y$ [m]")
        axes[-1, 0].set_xlabel("$x$ [m]")
        handles = [Line2D([], [], color=color, label=name) for name, color in points]
        handles += [Line2D([], [], label=label, **kw) for _name, kw, label in curves]
        handles += [
            style_key("start", "none", "o"),
            Line2D(
                [], [], color="0.75", linestyle="none", marker="o", markersize=7,
                markerfacecolor="none", markeredgewidth=0.6, label="disk at $t = 0$, $t_f$",
            ),
        ]  # fmt: skip
        legend_below(fig, handles, ncols=4)
        plotting.save(fig, pdf, png)


def sweep_energy(data: dict, cases: list, pdf, png) -> None:
    """Four panels against E0 (t_f; final velocities; min F_N; max friction coefficient), with
    the solved cases (Table 1 rows, their ``solution.json`` records ``cases``) marked by dots
    of their colour in the other figures."""
    styles = plotting.case_styles(cases)
    finals = (("p1f", "$p^1_f$ [m/s]", SOLID), ("p2f", "$p^2_f$ [m/s]", DASHED))
    finals += (("p3f", "$p^3_f$ [rad/s]", DOTTED),)
    with plotting.style():
        fig, axes = plotting.new_figure(5.0, nrows=4, sharex=True)
        ax_t, ax_p, ax_n, ax_mu = axes[:, 0]
        ax_t.plot(data["E0"], data["tf"], color="k")
        ax_t.set_ylabel("$t_f$ [s]")
        for name, _label, ls in finals:
            ax_p.plot(data["E0"], data[name], color="k", linestyle=ls)
        ax_p.set_ylabel("final velocity")
        ax_n.plot(data["E0"], data["min_F_N"], color="k")
        ax_n.axhline(0.0, color=ZERO_GREY, linewidth=0.6, zorder=ZERO_Z)
        ax_n.set_ylabel(r"$\min_t F_N$ [N]")
        for c, s in zip(cases, styles, strict=True):
            dot = {"marker": "o", "linestyle": "none", "markersize": 3} | s
            ax_t.plot(c["E0"], c["tf"], **dot)
            for i in range(len(finals)):
                ax_p.plot(c["E0"], c["p_final"][i], **dot)
            ax_n.plot(c["E0"], c["F_N_min"], **dot)
        finite = np.isfinite(data["max_friction"])
        ax_mu.semilogy(data["E0"][finite], data["max_friction"][finite], color="k")
        ax_mu.set_ylabel(r"$\max_t |F_T|/F_N$")
        ax_mu.set_xlabel("$E_0$ [J]")
        lines = [style_key(label, ls, color="k") for _name, label, ls in finals]
        dots = [
            Line2D([], [], marker="o", linestyle="none", markersize=3, label=label, **s)
            for label, s in zip((plotting.energy_label(c) for c in cases), styles, strict=True)
        ]
        grouped_legend_below(fig, ((lines, 1), (dots, 2)))
        plotting.save(fig, pdf, png)


#: Eq. (44)'s F_N under the rolled one: a wide pale band of the case's colour, so that the
#: pair of one case is told apart where it crosses (a dashed partner is lost there).
BAND = {"linewidth": 3.2, "alpha": 0.3, "solid_capstyle": "butt"}


def _models_case_label(case: str, by_model: dict) -> str:
    """``E0 = 90 J``; the critical case names each model's own critical energy, one a line."""
    first = next(iter(by_model.values()))
    if case not in COMPUTED:
        return plotting.energy_label(first)
    energies = ",\n".join(f"{MODEL_NAMES.get(m, m)} {s['E0']:.1f} J" for m, s in by_model.items())
    return f"critical: {energies}"


def realization(summaries: dict, tables: dict, pdf, png) -> None:
    """The realization by centrodes: the rolled time law and normal reaction of every case.

    Panels, one colour per case: ``sigma(t) - t``, how far the body rolled on the case's
    centrodes is ahead of the extremal's own time law ``sigma = t`` (printed model solid,
    consistent dashed; dots at the arrival ``sigma = t_f``, crosses where ``F_N`` first
    reaches zero); then, per model, the rolled ``F_N`` (line) against eq. (44)'s on the
    extremal at the same contact (band) over the rolling parameter ``sigma``.

    Parameters
    ----------
    summaries : dict
        Model name -> list of per-case summaries (dicts with ``case``, ``E0``, ``tf``,
        ``t_rolled`` (nan if the body did not arrive), ``detaches``, ``t_detach``,
        ``sigma_detach``), the same cases in the same order for every model.
    tables : dict
        Model name -> list of the matching tables (column name -> array, with ``t``,
        ``sigma``, ``F_N``, ``F_N_extremal``).
    pdf, png : path-like
        Output files.
    """
    models = list(summaries)
    cases = [s["case"] for s in summaries[models[0]]]
    for model in models:
        if [s["case"] for s in summaries[model]] != cases:
            raise ValueError(f"model {model!r}: cases differ from those of {models[0]!r}")
    styles = plotting.case_styles(summaries[models[0]])
    cross = {"marker": "x", "markersize": 3.5, "markeredgewidth": 0.8, "linestyle": "none"}
    dot = {"marker": "o", "markersize": MARK, "linestyle": "none"}
    with plotting.style():
        fig, axes = plotting.new_figure(6.6, nrows=1 + len(models))
        law = axes[0, 0]
        for model, ls in zip(models, (SOLID, DASHED), strict=False):
            for s, d, st in zip(summaries[model], tables[model], styles, strict=True):
                law.plot(d["t"], d["sigma"] - d["t"], linestyle=ls, **st)
                if not math.isnan(s["t_rolled"]):
                    law.plot(s["t_rolled"], s["tf"] - s["t_rolled"], **(dot | st))
                if s["detaches"]:
                    law.plot(s["t_detach"], s["sigma_detach"] - s["t_detach"], **(cross | st))
        law.axhline(0.0, color=ZERO_GREY, linewidth=0.6, zorder=ZERO_Z)
        law.set_xlabel("$t$ [s]")
        law.set_ylabel(r"$\sigma(t) - t$ [s]")
        law.set_title(r"rolled time law against the extremal's $\sigma = t$")
        for ax, model in zip(axes[1:, 0], models, strict=True):
            for s, d, st in zip(summaries[model], tables[model], styles, strict=True):
                ax.plot(d["sigma"], d["F_N_extremal"], **(st | BAND | {"zorder": 1.5}))
                ax.plot(d["sigma"], d["F_N"], **st)
                if s["detaches"]:
                    ax.plot(s["sigma_detach"], 0.0, **(cross | st))
            ax.axhline(0.0, color=ZERO_GREY, linewidth=0.6, zorder=ZERO_Z)
            ax.set_ylabel("$F_N$ [N]")
            ax.set_title(f"normal reaction, {MODEL_TITLES.get(model, model)}")
        axes[-1, 0].set_xlabel(r"rolling parameter $\sigma$ (extremal's time at the contact) [s]")
        by_case = [{m: summaries[m][i] for m in models} for i in range(len(cases))]
        case_keys = [
            Line2D([], [], label=_models_case_label(case, by_model), **st)
            for case, by_model, st in zip(cases, by_case, styles, strict=True)
        ]
        keys = [
            style_key(f"top: {MODEL_NAMES.get(m, m)}", ls)
            for m, ls in zip(models, (SOLID, DASHED), strict=False)
        ]
        keys += [
            style_key("arrival", "none", "o"),
            style_key(r"first $F_N = 0$", **cross, color=KEY_GREY),
            style_key("below: rolled $F_N$"),
            style_key("below: eq. (44) on the extremal", **BAND),
        ]
        grouped_legend_below(fig, ((case_keys, 1), (keys, 1)))
        plotting.save(fig, pdf, png)


#: Columns of a sweep table that :func:`printed_vs_corrected` draws.
SWEEP_DRAWN = ("E0", "tf", "min_F_N")
#: Keys of a case record that :func:`printed_vs_corrected` draws.
CASE_DRAWN = ("E0", "tf", "F_N_min")
#: A case counts as above its model's critical energy when its E0 exceeds E0c by more than
#: this, relative: the computed critical case sits at E0c itself (the same float, or one
#: round-trip through a decimal file away), and must not be flagged.
ABOVE_CRITICAL_REL = 1e-9
#: The critical energy: an open diamond on the zero line, a thin grey line through the panels.
CRITICAL_MARK = {"marker": "D", "markersize": 4.0, "markerfacecolor": "white", "color": "k"}
CRITICAL_LINE = {"color": "0.55", "linewidth": 0.6, "zorder": ZERO_Z}


def _checked_comparison(sweeps: dict, criticals: dict, cases: dict) -> list:
    """The models of :func:`printed_vs_corrected` in figure order, once their data are checked;
    a ``ValueError`` names the model, the key and what is wrong."""
    models = plotting.model_order(sweeps)
    if not models:
        raise ValueError("printed_vs_corrected: no model in sweeps")
    for name, given in (("criticals", criticals), ("cases", cases)):
        if set(given) != set(models):
            raise ValueError(
                f"printed_vs_corrected: {name} has the models {sorted(given)}, "
                f"the sweeps {sorted(models)}; they must be the same"
            )
    for model in models:
        table = sweeps[model]
        for column in SWEEP_DRAWN:
            if column not in table:
                raise ValueError(
                    f"sweep of model {model!r}: column {column!r} missing (has {', '.join(table)})"
                )
        lengths = {column: len(np.ravel(table[column])) for column in SWEEP_DRAWN}
        if len(set(lengths.values())) != 1:
            raise ValueError(f"sweep of model {model!r}: columns of unequal length {lengths}")
        if not np.any(np.isfinite(np.asarray(table["tf"], dtype=float))):
            raise ValueError(f"sweep of model {model!r}: no finite t_f to draw")
        E0c = criticals[model]
        if not (isinstance(E0c, (int, float)) and math.isfinite(E0c) and E0c > 0):
            raise ValueError(
                f"critical energy of model {model!r}: {E0c!r}; expected a positive number [J]"
            )
        for i, rec in enumerate(cases[model]):
            for key in CASE_DRAWN:
                if not isinstance(rec.get(key), (int, float)):
                    raise ValueError(
                        f"case {i} of model {model!r}: {key} is {rec.get(key)!r}; expected a number"
                    )
    return models


def _case_record(rec: dict) -> dict:
    """A case record with its key: ``case`` as given, else its energy (``90``)."""
    return rec if "case" in rec else rec | {"case": f"{rec['E0']:g}"}


def _row(rec: dict) -> str:
    """The row of Table 1 a case stands for: its key, ``critical`` for either model's own
    computed critical case (``critical``, ``own_critical``)."""
    return CRITICAL if rec["case"] in COMPUTED else rec["case"]


def printed_vs_corrected(sweeps: dict, criticals: dict, cases: dict, pdf, png) -> None:
    """The paper's model as printed against the consistent one, over the energy.

    Two panels against E0: the final time t_f and the least normal reaction min_t F_N of each
    model's sweep (printed eq. (18) solid, consistent dashed, black), each model's critical
    energy E0c (where min_t F_N = 0: an open diamond on the zero line, a thin grey line through
    both panels) and each model's solved cases (the rows of its Table 1) as dots of the case's
    colour in the other figures, hollow where the case lies above that model's own critical
    energy (a one-sided track would have to pull there).

    Parameters
    ----------
    sweeps : dict
        Model name -> sweep table (column name -> array), with at least ``E0``, ``tf`` and
        ``min_F_N`` (the columns of ``results/sweep_energy.csv``).
    criticals : dict
        Model name -> its critical energy E0c [J].
    cases : dict
        Model name -> list of its case records, the rows of its own Table 1
        (``solution.json``: ``E0``, ``tf``, ``F_N_min``, and ``case``, the key of the row, if
        given; ``critical`` or ``own_critical`` for the model's own critical case, which both
        models share in one legend entry).
    pdf, png : path-like
        Output files.

    Raises
    ------
    ValueError
        If the three dicts name different models, or a column, key or number is missing.
    """
    models = _checked_comparison(sweeps, criticals, cases)
    records = {m: [_case_record(rec) for rec in cases[m]] for m in models}
    keys = list(dict.fromkeys(_row(rec) for m in models for rec in records[m]))
    colour = dict(zip(keys, plotting.case_styles([{"case": k} for k in keys]), strict=True))
    lines = {m: (SOLID, DASHED, DOTTED)[i % 3] for i, m in enumerate(models)}
    with plotting.style():
        fig, axes = plotting.new_figure(4.6, nrows=2, sharex=True)
        ax_t, ax_n = axes[:, 0]
        for model in models:
            table = sweeps[model]
            order = np.argsort(np.asarray(table["E0"], dtype=float), kind="stable")
            E0 = np.asarray(table["E0"], dtype=float)[order]
            ax_t.plot(E0, np.asarray(table["tf"], dtype=float)[order], color="k",
                      linestyle=lines[model])  # fmt: skip
            ax_n.plot(E0, np.asarray(table["min_F_N"], dtype=float)[order], color="k",
                      linestyle=lines[model])  # fmt: skip
            E0c = criticals[model]
            for ax in (ax_t, ax_n):
                ax.axvline(E0c, linestyle=lines[model], **CRITICAL_LINE)
            ax_n.plot(E0c, 0.0, linestyle="none", zorder=3, **CRITICAL_MARK)
            for rec in records[model]:
                above = rec["E0"] > E0c * (1.0 + ABOVE_CRITICAL_REL)
                dot = {"marker": "o", "linestyle": "none", "markersize": 3} | colour[_row(rec)]
                if above:
                    dot |= {"markerfacecolor": "white", "markeredgewidth": 0.8}
                ax_t.plot(rec["E0"], rec["tf"], **dot)
                ax_n.plot(rec["E0"], rec["F_N_min"], **dot)
        ax_n.axhline(0.0, color=ZERO_GREY, linewidth=0.6, zorder=ZERO_Z)
        ax_t.set_ylabel("$t_f$ [s]")
        ax_n.set_ylabel(r"$\mathrm{min}_t\,F_N$ [N]")
        ax_n.set_xlabel("$E_0$ [J]")
        model_keys = [
            style_key(f"{MODEL_TITLES.get(m, m)}: $E_{{0c}}$ = {criticals[m]:.2f} J",
                      lines[m], color="k")
            for m in models
        ]  # fmt: skip
        model_keys += [
            style_key(r"critical energy ($\mathrm{min}_t\,F_N = 0$)", "none", **CRITICAL_MARK),
            style_key("case above its model's $E_{0c}$", "none", "o", markersize=3,
                      markerfacecolor="white", markeredgewidth=0.8),
        ]  # fmt: skip
        by_case = {k: {m: r for m in models for r in records[m] if _row(r) == k} for k in keys}
        case_keys = [
            Line2D([], [], marker="o", linestyle="none", markersize=3,
                   label=_models_case_label(k, by_case[k]), **colour[k])
            for k in keys
        ]  # fmt: skip
        grouped_legend_below(fig, ((model_keys, 1), (case_keys, 1)))
        plotting.save(fig, pdf, png)
