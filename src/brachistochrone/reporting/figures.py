"""The paper's Figures 2-6 and the sweep figure, drawn from the stored per-case tables.

Each function takes the summaries (``summary.json``) and tables (column name -> array) that
rule ``analysis`` wrote, as read by the pipeline, and draws exactly their columns, so every
plotted number can be read back from ``results/``.
"""

from __future__ import annotations

import numpy as np

from . import plotting

#: Line styles of the two members of a pair of curves (u1/u2, eig_min/eig_max).
SOLID, DASHED = "-", (0, (4, 2))

#: Margin of the zoom of Figure 3 around its sharp feature [s].
ZOOM_MARGIN = 0.005


def _cases(records, tables):
    return records, tables, plotting.case_colors(len(records))


def _legend_below(fig, ax, styles=(), ncols: int = 3) -> None:
    """One legend under the axes: the cases (colours, from the labelled lines of ``ax``) and
    the line styles ``styles = ((linestyle, text), ...)`` drawn in grey (``"none"``: a dot)."""
    handles, _labels = ax.get_legend_handles_labels()
    for ls, text in styles:
        marker = "o" if ls == "none" else ""
        (line,) = ax.plot([], [], color="0.3", linestyle=ls, marker=marker, markersize=2.5)
        line.set_label(text)
        handles.append(line)
    fig.legend(handles=handles, loc="outside lower center", ncols=ncols)


def fig2_controls(summaries, reactions, pdf, png) -> None:
    """Figure 2: optimal controls u1 (solid) and u2 (dashed) vs t, one colour per E0."""
    records, data, colors = _cases(summaries, reactions)
    with plotting.style():
        fig, axes = plotting.new_figure(3.1)
        ax = axes[0, 0]
        for rec, d, c in zip(records, data, colors, strict=True):
            ax.plot(d["t"], d["u1"], color=c, linestyle=SOLID, label=plotting.energy_label(rec))
            ax.plot(d["t"], d["u2"], color=c, linestyle=DASHED)
        ax.set_xlabel("$t$ [s]")
        ax.set_ylabel("control force [N]")
        _legend_below(fig, ax, ((SOLID, "$u_1$"), (DASHED, "$u_2$")))
        plotting.save(fig, pdf, png)


def fig3_reactions(summaries, reactions, pdf, png) -> None:
    """Figure 3: reactions F_T and F_N of the fixed centrode vs t (eq. 44), and a zoom.

    The zoom spans the sharp feature of the case with the lowest normal reaction: from the
    near-cusp of its fixed centrode (least base speed) to its minimum of ``F_N``, +-5 ms.
    """
    records, data, colors = _cases(summaries, reactions)
    low = min(records, key=lambda r: r["F_N_min"])
    window = (
        min(low["t_base_speed_min"], low["t_F_N_min"]) - ZOOM_MARGIN,
        max(low["t_base_speed_min"], low["t_F_N_min"]) + ZOOM_MARGIN,
    )
    with plotting.style():
        fig, axes = plotting.new_figure(5.6, nrows=3, height_ratios=(1.0, 1.0, 0.8))
        top, middle, zoom = axes[:, 0]
        for rec, d, c in zip(records, data, colors, strict=True):
            top.plot(d["t"], d["F_T"], color=c, label=plotting.energy_label(rec))
            middle.plot(d["t"], d["F_N"], color=c)
            middle.plot(rec["t_F_N_min"], rec["F_N_min"], "o", color=c, markersize=2.5)
            zoom.plot(1e3 * d["t"], d["F_N"], color=c)
            if window[0] <= rec["t_F_N_min"] <= window[1]:
                zoom.plot(1e3 * rec["t_F_N_min"], rec["F_N_min"], "o", color=c, markersize=2.5)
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
            ax.axhline(0.0, color="0.2", linewidth=0.6)
        _legend_below(fig, top, (("none", "dots: min $F_N$"),))
        plotting.save(fig, pdf, png)


def fig4_friction(summaries, reactions, pdf, png) -> None:
    """Figure 4: friction coefficient |F_T|/F_N needed for rolling without slipping (log)."""
    records, data, colors = _cases(summaries, reactions)
    floor = min(rec["grid"]["mu_floor"] for rec in records)
    with plotting.style():
        fig, axes = plotting.new_figure(3.1)
        ax = axes[0, 0]
        for rec, d, c in zip(records, data, colors, strict=True):
            mu = np.where(np.isfinite(d["mu"]), d["mu"], np.nan)
            ax.plot(d["t"], mu, color=c, label=plotting.energy_label(rec))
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
        _legend_below(fig, ax)
        plotting.save(fig, pdf, png)


def fig5_kelley(summaries, kelley, pdf, png) -> None:
    """Figure 5: eigenvalues of the Kelley matrix K (eq. 39) vs t; positive means it holds."""
    records, data, colors = _cases(summaries, kelley)
    with plotting.style():
        fig, axes = plotting.new_figure(3.1)
        ax = axes[0, 0]
        for rec, d, c in zip(records, data, colors, strict=True):
            ax.plot(
                d["t"], d["eig_min"], color=c, linestyle=SOLID, label=plotting.energy_label(rec)
            )
            ax.plot(d["t"], d["eig_max"], color=c, linestyle=DASHED)
        ax.set_yscale("log")
        ax.set_xlabel("$t$ [s]")
        ax.set_ylabel(r"eigenvalues of $K$ [N$^{-2}$ s$^{-2}$]")
        _legend_below(fig, ax, ((SOLID, r"$\lambda_{\min}(K)$"), (DASHED, r"$\lambda_{\max}(K)$")))
        plotting.save(fig, pdf, png)


def fig6_centrodes(summaries, centrodes, R: float, pdf, png) -> None:
    """Figure 6: paths of A, B, C, the fixed centrode and the moving one at t = 0 and t_f."""
    records, data = summaries, centrodes
    ring = np.linspace(0.0, 2 * np.pi, 361)
    with plotting.style():
        fig, axes = plotting.new_figure(
            2.6 * len(records) + 0.5, nrows=len(records), sharex=True, sharey=True
        )
        for ax, rec, d in zip(axes[:, 0], records, data, strict=True):
            for j in (0, -1):
                ax.plot(
                    d["x_C"][j] + R * np.cos(ring),
                    d["y_C"][j] + R * np.sin(ring),
                    color="0.75",
                    linewidth=0.5,
                )
            ax.plot(d["x_C"], d["y_C"], color="k", label="C")
            ax.plot(d["x_A"], d["y_A"], color="tab:blue", label="A")
            ax.plot(d["x_B"], d["y_B"], color="tab:red", label="B")
            ax.plot(d["x_b"], d["y_b"], color="tab:green", linewidth=1.6, label="fixed centrode")
            ax.plot(
                d["x_r0"], d["y_r0"], color="tab:purple", linestyle=DASHED, label="moving, $t=0$"
            )
            ax.plot(
                d["x_rf"],
                d["y_rf"],
                color="tab:orange",
                linestyle=(0, (1, 1.2)),
                label="moving, $t=t_f$",
            )
            for name, color in (("C", "k"), ("A", "tab:blue"), ("B", "tab:red")):
                ax.plot(d[f"x_{name}"][0], d[f"y_{name}"][0], "o", color=color, markersize=2.5)
            ax.set_aspect("equal")
            ax.set_title(plotting.energy_label(rec))
            ax.set_ylabel("$y$ [m]")
        axes[-1, 0].set_xlabel("$x$ [m]")
        _legend_below(fig, axes[0, 0])
        plotting.save(fig, pdf, png)


def sweep_energy(data: dict, cases: list, pdf, png) -> None:
    """Four panels against E0 (t_f; final velocities; min F_N; max friction coefficient), with
    the solved cases (Table 1 rows, their ``solution.json`` records ``cases``) marked."""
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
