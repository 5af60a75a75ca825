"""The one plotting style of the paper's figures, and deterministic saving.

Every figure is drawn inside :func:`style` (a local ``matplotlib.rc_context``) on a figure of
fixed size fit for a paper column made by :func:`new_figure` (the Agg canvas, no pyplot, no
``show()``), and written by :func:`save` as PNG and PDF whose bytes depend on the data only: no
creation date or software stamp in the metadata, fixed DPI.
Each energy case keeps its colour in every figure (:func:`case_styles`, by config order).

Saving is the costly part of a figure job, and :func:`save` takes matplotlib's fast path:

* the constrained layout is computed once, with the renderer of the PNG (the figure lives at
  the PNG's resolution, so its text metrics are cached for the drawing), and then frozen:
  ``savefig`` would otherwise lay the figure out again for each file, and before each draw of
  a PDF with a throwaway renderer whose text metrics and mathtext are computed anew;
* the PNG is the Agg canvas's own buffer, written as RGB (the figure is opaque: its alpha
  channel carries nothing) at a moderate zlib level;
* the PDF embeds each TrueType font once, as one Type 42 subset (see :data:`RC`), without the
  tables a PDF viewer never reads (:func:`lean_font_subsets`), and no text asks for a
  ligature, which would be a glyph of a subset of its own.
"""

from __future__ import annotations

import contextlib
import math
import re

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.text import Text
from PIL import Image

from ..core.cases import COMPUTED
from ..core.meanings import model_names

#: Width of one column of a two-column paper [in].
COLUMN_WIDTH = 3.4
#: Resolution of the PNG versions [dpi].
PNG_DPI = 300

RC = {
    "font.family": "DejaVu Sans",
    "font.size": 7.0,
    "axes.labelsize": 7.0,
    "axes.titlesize": 7.0,
    "legend.fontsize": 6.0,
    "xtick.labelsize": 6.5,
    "ytick.labelsize": 6.5,
    "lines.linewidth": 1.0,
    "axes.linewidth": 0.6,
    "xtick.major.width": 0.6,
    "ytick.major.width": 0.6,
    "axes.grid": True,
    "grid.linewidth": 0.3,
    "grid.alpha": 0.5,
    "legend.frameon": False,
    "legend.handlelength": 2.2,
    "savefig.dpi": PNG_DPI,
    # TrueType fonts embedded as such (Type 42), subset to the glyphs used. The PDF backend
    # groups the glyphs into subsets of the size of ps.fonttype's kind (256 for Type 3): at 42,
    # one subset of each font holds them all, and each subset costs a pass of fontTools over
    # the whole font file (~0.06 s).
    "pdf.fonttype": 42,
    "ps.fonttype": 42,
    "svg.hashsalt": "brachistochrone",
}

#: Metadata that would otherwise stamp the time or the software version into the files.
PDF_METADATA = {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None}

#: zlib level of the PNG: 3 takes half the time of the default 6 for files ~7 % larger (still
#: smaller than the RGBA files matplotlib writes at 6).
PNG_COMPRESSION = 3

#: Font features of every text (libraqm's syntax): no ligatures, so that no "fi" needs a glyph
#: that stands for two characters, which the PDF backend puts into a font subset of its own.
NO_LIGATURES = ("-liga",)

#: OpenType tables of no use in a font embedded in a PDF, which a viewer never shapes: it
#: draws each glyph where the page says. GSUB, GPOS and GDEF hold substitutions, positioning
#: and glyph classes (raqm applied them when matplotlib laid the text out), MATH the layout of
#: formulas (mathtext's business, done). fontTools' subsetting decompiles each of them and
#: closes it over the glyphs used, most of its time (~0.05 s a font); without them the subset
#: holds the glyphs the pages use, with the same outlines and metrics, and every page stream
#: keeps its bytes.
PDF_UNUSED_FONT_TABLES = ("GSUB", "GPOS", "GDEF", "MATH")


#: Line styles of the two members of a pair of curves (u1/u2; printed/consistent model).
SOLID, DASHED, DOTTED = "-", (0, (4, 2)), (0, (1, 1.2))

#: Grey of the legend entries that explain a style rather than a case.
KEY_GREY = "0.3"

#: Grey of the zero lines: lighter than the black of the critical case, which touches them.
ZERO_GREY = "0.6"
#: ... drawn under the curves (above the grid), so that a curve on zero stays visible.
ZERO_Z = 1.6

#: Size of the dots and crosses that mark points of a curve [pt].
MARK = 2.5

#: Short names of the paper's models in the legend, and the titles of their panels: the
#: figures' words (and mathtext) for them, by name; any other model is shown by its name
#: (``MODEL_TITLES.get(m, m)``). Which models a run has is its system's, never these keys.
MODEL_NAMES = {"as_printed": "printed", "consistent": "consistent"}
MODEL_TITLES = {"as_printed": "printed eq. (18)", "consistent": "consistent (inertia $W R^2$)"}


def model_order(models) -> list:
    """``models`` in the order of every figure: that of their names, each once
    (:func:`~brachistochrone.core.meanings.model_names`, a system's models' order; the
    paper's as_printed first)."""
    return list(model_names(models))


@contextlib.contextmanager
def style():
    """Context in which figures are drawn with the shared style."""
    with matplotlib.rc_context(RC):
        yield


def new_figure(height: float, nrows: int = 1, ncols: int = 1, width: float = COLUMN_WIDTH, **kw):
    """``(fig, axes)`` of fixed size ``width x height`` [in], constrained layout, on an Agg
    canvas at the PNG's resolution (:func:`save` lays it out with that canvas's renderer)."""
    fig = Figure(figsize=(width, height), dpi=PNG_DPI, layout="constrained")
    FigureCanvasAgg(fig)
    return fig, fig.subplots(nrows, ncols, squeeze=False, **kw)


#: Colours of the cases in config order: the colour-blind-safe qualitative palette of Okabe and
#: Ito (B. Wong, "Points of view: Color blindness", Nature Methods 8, 441, 2011), its yellow
#: left out (too pale for thin lines on white) and its black kept for the critical case. The
#: order puts a strong change of hue between neighbouring cases, whose curves lie side by side
#: (a sequential map such as viridis gives seven neighbouring shades that cannot be told apart
#: where the curves meet, as 201 J and the critical case do).
CASE_PALETTE = ("#0072B2", "#E69F00", "#009E73", "#CC79A7", "#56B4E9", "#D55E00")

#: The computed critical case: black, thinner, drawn above the other cases. Its curves lie on
#: those of the energy just below it (201 J in Table 1) for most of the motion; drawn thin on
#: top, the critical line runs inside the other one, and both stay visible.
CRITICAL_STYLE = {"color": "#000000", "linewidth": 0.55, "zorder": 2.5}

#: Sequential map of the cases when there are more than :data:`CASE_PALETTE` holds (a
#: parameter study): ordered shades, its pale end excluded to stay readable.
MANY_CASES_CMAP, MANY_CASES_TOP = "viridis", 0.85


def case_styles(records) -> list:
    """Keyword arguments of ``plot`` (``color``, ``zorder``) of each case, in the given order.

    ``records`` are dicts with the case key ``case`` (summaries, solution records); a
    computed critical case (``critical`` or ``own_critical``, :data:`..core.cases.COMPUTED`:
    row 7 of either model's Table 1) gets :data:`CRITICAL_STYLE`, the others
    :data:`CASE_PALETTE` in order, or shades of :data:`MANY_CASES_CMAP` if there are more of
    them than it holds.
    """
    keys = [rec["case"] for rec in records]
    n = sum(key not in COMPUTED for key in keys)
    if n <= len(CASE_PALETTE):
        colors = list(CASE_PALETTE[:n])
    else:
        cmap = matplotlib.colormaps[MANY_CASES_CMAP]
        colors = [cmap(x) for x in np.linspace(0.0, MANY_CASES_TOP, n)]
    styles = []
    for key in keys:
        styles.append(dict(CRITICAL_STYLE) if key in COMPUTED else {"color": colors.pop(0)})
    return styles


def energy_label(summary: dict) -> str:
    """Legend label of a case: ``E0 = 90 J``; the computed critical one is marked."""
    label = f"$E_0$ = {summary['E0']:.6g} J"
    return label + " (critical)" if summary["case"] in COMPUTED else label


#: The paper's symbols as the pipeline's messages write them (plain text, for logs and CSV
#: cells), and as a figure sets them.
SYMBOLS = {
    "min_t F_N": r"$\mathrm{min}_t\,F_N$",
    "min F_N": r"$\mathrm{min}\,F_N$",
    "E0c": r"$E_{0c}$",
    "E0": r"$E_0$",
    "F_N": r"$F_N$",
    "t_f": r"$t_f$",
}
_SYMBOL = re.compile(r"(?<![\w$])(?:" + "|".join(map(re.escape, SYMBOLS)) + r")(?![\w$])")


def as_math(text: str) -> str:
    """A message's plain symbols (``E0c``, ``min_t F_N``) set as the figure's mathtext."""
    return _SYMBOL.sub(lambda m: SYMBOLS[m.group(0)], text)


def style_key(text: str, linestyle="-", marker: str = "", **kw) -> Line2D:
    """A legend entry explaining a style: a grey line and/or marker labelled ``text``."""
    style = {"color": KEY_GREY, "linestyle": linestyle, "marker": marker, "markersize": MARK}
    return Line2D([], [], label=text, **(style | kw))


def legend_below(fig, handles, ncols: int = 3) -> None:
    """One legend under the panels, outside them."""
    fig.legend(handles=handles, loc="outside lower center", ncols=ncols)


def grouped_legend_below(fig, groups) -> None:
    """One legend under the panels in which each group ``(handles, columns)`` fills whole
    columns of its own (the styles apart from the cases), padded with blank entries."""
    rows = max(math.ceil(len(handles) / columns) for handles, columns in groups)
    padded = []
    for handles, columns in groups:
        blanks = rows * columns - len(handles)
        padded += list(handles) + [Line2D([], [], linestyle="none", label=" ")] * blanks
    ncols = sum(columns for _handles, columns in groups)
    fig.legend(handles=padded, loc="outside lower center", ncols=ncols)


@contextlib.contextmanager
def lean_font_subsets():
    """Context in which the PDF backend's font subsets leave out :data:`PDF_UNUSED_FONT_TABLES`.

    matplotlib builds the subsetter's options itself; the tables it drops come from the
    default list of fontTools' ``Options`` (the pinned fontTools 4.69), extended here for the
    time of the context only.
    """
    from fontTools import subset

    defaults = subset.Options._drop_tables_default
    subset.Options._drop_tables_default = [*defaults, *PDF_UNUSED_FONT_TABLES]
    try:
        yield
    finally:
        subset.Options._drop_tables_default = defaults


def save(fig, pdf, png) -> None:
    """Write ``fig`` as PNG and PDF with reproducible bytes, laid out once for both.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        A figure of :func:`new_figure`, drawn inside :func:`style`.
    pdf, png : path-like
        Output files.
    """
    for text in fig.findobj(Text):
        text.set_fontfeatures(NO_LIGATURES)
    engine = fig.get_layout_engine()
    if engine is not None:
        engine.execute(fig)
        fig.set_layout_engine(None)
    canvas = fig.canvas
    canvas.draw()
    width, height = canvas.get_width_height()
    rgba = Image.frombuffer("RGBA", (width, height), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
    rgba.convert("RGB").save(
        png, format="png", dpi=(PNG_DPI, PNG_DPI), compress_level=PNG_COMPRESSION
    )
    with lean_font_subsets():
        fig.savefig(pdf, format="pdf", metadata=PDF_METADATA)
