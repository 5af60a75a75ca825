"""How :func:`plotting.save` writes a figure (issue 18): laid out once for both files, the PNG
the opaque Agg buffer at the fixed resolution, the PDF with one Type 42 subset per font
(no subset for glyphs beyond the first 256 codes, none for a ligature), the same bytes for the
same figure, and the style local to the drawing."""

from __future__ import annotations

import io
import re
import zlib

import matplotlib
import numpy as np
from fontTools import subset
from fontTools.ttLib import TTFont
from matplotlib.layout_engine import ConstrainedLayoutEngine
from PIL import Image

from brachistochrone.reporting import plotting

#: PIL reads the resolution back from the PNG's pHYs chunk in dots per metre, rounded: 300 dpi
#: is 11811 dots/m, read as 299.9994 dpi.
DPI_READ_TOL = 1e-3


def sample_figure():
    """A small figure with what costs a font subset: upright and italic (mathtext) text, a
    minus sign (U+2212, beyond the first 256 codes), the ligature candidate "fi", a legend."""
    fig, axes = plotting.new_figure(2.0)
    ax = axes[0, 0]
    t = np.linspace(0.0, 1.0, 201)
    ax.plot(t, np.sin(2 * np.pi * t), label="$u_1$ (fixed)")
    ax.set_xlabel("$t$ [s]")
    ax.set_ylabel("final force [N]")
    plotting.legend_below(fig, ax.get_lines())
    return fig


def draw(tmp_path, name: str):
    with plotting.style():
        plotting.save(sample_figure(), tmp_path / f"{name}.pdf", tmp_path / f"{name}.png")
    return (tmp_path / f"{name}.pdf").read_bytes(), tmp_path / f"{name}.png"


def test_one_layout_one_subset_per_font_an_opaque_png(tmp_path, monkeypatch):
    layouts = []
    execute = ConstrainedLayoutEngine.execute

    def counted(self, fig):
        layouts.append(fig)
        return execute(self, fig)

    monkeypatch.setattr(ConstrainedLayoutEngine, "execute", counted)
    pdf, png = draw(tmp_path, "a")
    assert len(layouts) == 1
    fonts = re.findall(rb"/BaseFont /([A-Z]{6}\+[\w-]+)", pdf)
    families = sorted({f.split(b"+")[1] for f in fonts})
    assert families == [b"DejaVuSans", b"DejaVuSans-Oblique"]
    assert pdf.count(b"/FontFile2") == 2  # one embedded subset each
    assert b"CreationDate" not in pdf and b"Producer" not in pdf
    with Image.open(png) as image:
        assert image.mode == "RGB"
        assert image.size == (round(plotting.COLUMN_WIDTH * plotting.PNG_DPI), 2 * plotting.PNG_DPI)
        assert abs(image.info["dpi"][0] - plotting.PNG_DPI) < DPI_READ_TOL
        assert "Software" not in image.info


def embedded_fonts(pdf: bytes) -> list:
    """The TrueType fonts embedded in a PDF of matplotlib's (its FontFile2 streams)."""
    fonts = []
    for m in re.finditer(
        rb"<< /Length1 \d+ /Length (\d+) /Filter /FlateDecode >>\s*stream\r?\n", pdf
    ):
        data = pdf[m.end() : m.end() + int(m.group(1))]
        fonts.append(TTFont(io.BytesIO(zlib.decompress(data))))
    return fonts


def test_embedded_fonts_hold_no_table_a_pdf_viewer_ignores(tmp_path):
    defaults = list(subset.Options._drop_tables_default)
    pdf, _png = draw(tmp_path, "a")
    fonts = embedded_fonts(pdf)
    assert len(fonts) == 2
    for font in fonts:
        assert not set(plotting.PDF_UNUSED_FONT_TABLES) & set(font.keys())
        assert {"glyf", "loca", "hmtx", "cmap", "head"} <= set(font.keys())
    assert subset.Options._drop_tables_default == defaults  # fontTools' defaults restored


def test_same_figure_same_bytes_and_the_style_stays_local(tmp_path):
    before = dict(matplotlib.rcParams)
    pdf_a, png_a = draw(tmp_path, "a")
    pdf_b, png_b = draw(tmp_path, "b")
    assert pdf_a == pdf_b and png_a.read_bytes() == png_b.read_bytes()
    assert dict(matplotlib.rcParams) == before
    assert plotting.RC["font.size"] != before["font.size"]  # the style did differ
