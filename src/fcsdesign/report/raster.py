"""Figures as deterministic PNG images, drawn once for both the HTML and the PDF report.

The report layer sits above :mod:`fcsdesign.plotting` (DESIGN: ``cli > report > plotting``),
so it may touch matplotlib's rc settings for serialisation; it draws nothing itself.
Each figure is rasterised once by Agg at :data:`DPI` and the same PNG bytes go into the HTML
(a data URI) and into WeasyPrint's PDF: the figures are line plots, where vector output
brings nothing at screen or print size (a 7.5 in figure across an A4 column is 125 dpi), and
the WeasyPrint SVG engine took two thirds of each PDF's time. The PNG carries no date (the
``Software`` key is the only metadata), so the same data give the same bytes. Vector figures
remain available: ``python controllers/x.py --svg`` writes SVG files
(:func:`fcsdesign.plotting.style.save_figure`) and the matplotlib PDF engine prints each
figure as a vector page.
"""

from __future__ import annotations

import io

import matplotlib
from PIL import Image
from PIL.PngImagePlugin import PngInfo

from fcsdesign.plotting.style import RC

#: Raster resolution of the report figures [dots per inch]: a 7.5 in figure is 900 px wide.
DPI = 120
#: zlib level of the PNG data (1: the fastest; a figure's file is some 10 % larger than at
#: zlib's default 6, and encodes in two thirds of the time). The PDF takes the same data.
COMPRESS_LEVEL = 1
_RC = {**RC, "path.simplify": True, "path.simplify_threshold": 0.111}


def figure_png(fig) -> bytes:
    """``fig`` drawn by Agg as an RGB PNG at :data:`DPI` (zlib level :data:`COMPRESS_LEVEL`),
    with fixed metadata (no alpha channel: the figures are opaque, and WeasyPrint embeds an RGB
    image without a mask)."""
    raw = io.BytesIO()
    with matplotlib.rc_context(_RC):
        fig.savefig(raw, format="rgba", dpi=DPI)
    w = int(fig.get_size_inches()[0] * DPI)  # as Agg sizes its canvas
    h = len(raw.getbuffer()) // (4 * w)
    image = Image.frombuffer("RGBA", (w, h), raw.getbuffer(), "raw", "RGBA", 0, 1)
    info = PngInfo()
    info.add_text("Software", "fcsdesign")
    out = io.BytesIO()
    image.convert("RGB").save(out, format="png", pnginfo=info, compress_level=COMPRESS_LEVEL)
    return out.getvalue()


def close_figure(fig) -> None:
    """Release a figure's memory (figures are not in pyplot's registry; clear its artists)."""
    fig.clear()
