"""The one plotting style of the paper's figures, and deterministic saving.

Every figure is drawn inside :func:`style` (a local ``plt.rc_context``, backend Agg, fixed
sizes fit for a paper column) and written by :func:`save` as PDF and PNG whose bytes depend on
the data only: no creation date or software stamp in the metadata, fixed DPI.
Each energy case keeps its colour in every figure (:func:`case_colors`, by config order).
"""

from __future__ import annotations

import contextlib

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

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
    "figure.dpi": 100,
    "savefig.dpi": PNG_DPI,
    "pdf.fonttype": 42,
    "svg.hashsalt": "brachistochrone",
}

#: Metadata that would otherwise stamp the time or the software version into the files.
PDF_METADATA = {"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None}
PNG_METADATA = {"Software": None}


@contextlib.contextmanager
def style():
    """Context in which figures are drawn with the shared style."""
    with plt.rc_context(RC):
        yield


def new_figure(height: float, nrows: int = 1, ncols: int = 1, width: float = COLUMN_WIDTH, **kw):
    """``(fig, axes)`` of fixed size ``width x height`` [in], constrained layout."""
    return plt.subplots(
        nrows, ncols, figsize=(width, height), layout="constrained", squeeze=False, **kw
    )


def case_colors(n: int) -> list:
    """``n`` colours from viridis in case order (its pale end excluded, to stay readable)."""
    cmap = matplotlib.colormaps["viridis"]
    return [cmap(x) for x in np.linspace(0.0, 0.85, n)] if n > 1 else [cmap(0.0)]


def energy_label(summary: dict) -> str:
    """Legend label of a case: ``E0 = 90 J``; the computed critical one is marked."""
    label = f"$E_0$ = {summary['E0']:.6g} J"
    return label + " (critical)" if summary["case"] == "critical" else label


def save(fig, pdf, png) -> None:
    """Write ``fig`` as PDF and PNG with reproducible bytes, then close it."""
    fig.savefig(pdf, format="pdf", metadata=PDF_METADATA)
    fig.savefig(png, format="png", dpi=PNG_DPI, metadata=PNG_METADATA)
    plt.close(fig)
