"""Rules of ``workflow/rules/figures.smk``: Figures 2-6 from the per-case tables."""

from __future__ import annotations

from ..core import catalog


def _read(summaries, tables, kind):
    """The cases' summaries and their tables of ``kind`` (a catalog entry)."""
    return [catalog.CASE_SUMMARY.read(p) for p in summaries], [kind.read(p) for p in tables]


def fig2_controls(*, summaries, tables, pdf, png) -> None:
    """Figure 2: the optimal controls u1 (solid), u2 (dashed)."""
    from ..reporting import draw

    draw.fig2_controls(*_read(summaries, tables, catalog.REACTIONS), pdf, png)


def fig3_reactions(*, summaries, tables, pdf, png) -> None:
    """Figure 3: the reactions F_T, F_N of the fixed centrode (eq. 44), with a zoom."""
    from ..reporting import draw

    draw.fig3_reactions(*_read(summaries, tables, catalog.REACTIONS), pdf, png)


def fig4_friction(*, summaries, tables, pdf, png) -> None:
    """Figure 4: the friction coefficient |F_T|/F_N rolling without slipping needs."""
    from ..reporting import draw

    draw.fig4_friction(*_read(summaries, tables, catalog.REACTIONS), pdf, png)


def fig5_kelley(*, summaries, tables, pdf, png) -> None:
    """Figure 5: the eigenvalues of the Kelley matrix (eq. 39)."""
    from ..reporting import draw

    draw.fig5_kelley(*_read(summaries, tables, catalog.KELLEY), pdf, png)


def fig6_centrodes(*, summaries, tables, points, pdf, png) -> None:
    """Figure 6: the centrodes and the paths of C and of the body's ``points`` (``[name, xi,
    eta]``: the paper's A and B)."""
    from ..reporting import draw

    draw.fig6_centrodes(*_read(summaries, tables, catalog.CENTRODES), points, pdf, png)
