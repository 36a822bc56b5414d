"""The shared figure style (journal-like) and saving PNG + PDF.

matplotlib is imported on the first figure drawn, not when this module is.
"""
from __future__ import annotations

import contextlib
from pathlib import Path


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt

STYLE = {
    "font.size": 8,
    "font.family": "DejaVu Sans",
    "axes.labelsize": 8,
    "axes.titlesize": 8,
    "axes.linewidth": 0.7,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "xtick.labelsize": 7,
    "ytick.labelsize": 7,
    "xtick.direction": "out",
    "ytick.direction": "out",
    "legend.fontsize": 7,
    "legend.frameon": False,
    "lines.linewidth": 1.2,
    "lines.markersize": 4,
    "figure.dpi": 100,
    "savefig.dpi": 200,
    "savefig.bbox": "tight",
    "pdf.fonttype": 42,
    "svg.hashsalt": "beerepro",
}

# single column and double column widths of a typical journal page (inches)
SINGLE = 3.5
DOUBLE = 7.0


@contextlib.contextmanager
def style():
    with _plt().rc_context(STYLE):
        yield


def new(nrows: int = 1, ncols: int = 1, *, width: float = SINGLE, height: float | None = None, **kw):
    with style():
        fig, axes = _plt().subplots(nrows, ncols, figsize=(width, height or width * 0.75 * nrows / ncols),
                                 constrained_layout=True, **kw)
    return fig, axes


def panel_label(ax, letter: str) -> None:
    """The paper's bold panel letter at the top-left outside corner."""
    import matplotlib.transforms as mtransforms

    # a fixed offset in points from the axes' top-left corner, clear of the tick labels
    trans = mtransforms.offset_copy(ax.transAxes, fig=ax.figure, x=-28, y=6, units="points")
    ax.text(0.0, 1.0, letter, transform=trans, fontsize=10, fontweight="bold", ha="left", va="bottom")


#: the files each figure is saved as: the PNG (what the reports show) and a PDF copy (vector, for print)
FORMATS = ("png", "pdf")


def formats_of(figures) -> tuple[str, ...]:
    """The formats a request for figures asks for: True every one of :data:`FORMATS`, False or None none, or
    the formats named (the PNG always among them: the reports show it), in :data:`FORMATS` order."""
    if figures is True:
        return FORMATS
    if not figures:
        return ()
    asked = {str(f).lower().lstrip(".") for f in figures}
    unknown = asked - set(FORMATS)
    if unknown:
        raise ValueError(f"unknown figure format(s) {', '.join(sorted(unknown))}; known: {', '.join(FORMATS)}")
    return tuple(f for f in FORMATS if f in asked | {"png"})


def save(fig, directory: Path, name: str, formats: tuple[str, ...] = FORMATS) -> list[Path]:
    """Save ``fig`` as ``directory/name.png`` and, when ``formats`` holds it, ``name.pdf``; return the files.
    The PDF is about half the cost of drawing a figure, so a quick iteration may leave it out."""
    directory.mkdir(parents=True, exist_ok=True)
    out = []
    with style():
        png = directory / f"{name}.png"
        fig.savefig(png, metadata={"Software": None})
        out.append(png)
        if "pdf" in formats:
            # keep the layout the PNG was drawn with: constrained layout run again at the PDF's 72 dpi collapses
            # figures with legends expanded above their axes (a warning, and a PDF laid out unlike the PNG)
            fig.set_layout_engine("none")
            pdf = directory / f"{name}.pdf"
            fig.savefig(pdf, metadata={"CreationDate": None, "ModDate": None, "Producer": None, "Creator": None})
            out.append(pdf)
    _plt().close(fig)
    return out
