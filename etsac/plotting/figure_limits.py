"""What a figure file can be: a format matplotlib writes, and a resolution whose raster fits in memory.

A figure is rendered as an RGBA raster of (width x dpi) x (height x dpi) pixels, 4 bytes each
(for a PNG; PDF and SVG render their rasterised parts the same way). ``max_dpi`` is the largest
resolution at which the largest figure etsac draws (``LARGEST_FIGURE_INCHES``) fits in the memory
available now and in Agg's limit of 2^23 pixels a side; ``dpi_problem`` refuses more, or less than 1.
"""

from __future__ import annotations

import math
from pathlib import Path

from etsac.memory import available_memory, gib

LARGEST_FIGURE_INCHES = (13.0, 8.5)  # the 3D trajectory's width, the training figure's height (in)
RGBA_BYTES = 4
AGG_SIDE_PIXELS = 2**23  # matplotlib's Agg renderer refuses an image this many pixels a side


def max_dpi(memory: int | None = None, inches: tuple[float, float] = LARGEST_FIGURE_INCHES) -> int:
    """The largest dpi at which a figure of ``inches`` (width, height) renders in ``memory`` bytes."""
    memory = available_memory() if memory is None else memory
    width, height = inches
    by_memory = math.sqrt(memory / (RGBA_BYTES * width * height))
    by_side = (AGG_SIDE_PIXELS - 1) / max(width, height)
    return max(1, int(min(by_memory, by_side)))


def dpi_problem(dpi: int, memory: int | None = None) -> str | None:
    """Why ``dpi`` cannot be drawn, as a sentence; ``None`` when it can."""
    if dpi < 1:
        return f"dpi must be at least 1, got {dpi}."
    most = max_dpi(memory)
    if dpi > most:
        width, height = LARGEST_FIGURE_INCHES
        need = RGBA_BYTES * width * height * dpi**2
        return (
            f"dpi={dpi} is more than fits: a {width:g} x {height:g} in figure would be a raster of "
            f"{gib(need)}; at most dpi={most} fits in the "
            f"{gib(memory if memory is not None else available_memory())} of memory available "
            "(150 is the default, 300-600 is print quality)."
        )
    return None


def format_problem(path: str | Path) -> str | None:
    """Why matplotlib cannot write a figure to ``path`` (its suffix names the format), as a sentence; or ``None``."""
    from matplotlib.figure import Figure

    formats = Figure().canvas.get_supported_filetypes()
    suffix = Path(path).suffix.lower().lstrip(".")
    if suffix not in formats:
        what = f"suffix '.{suffix}'" if suffix else "no suffix"
        return f"'{path}' has {what}; a figure is written as one of {', '.join('.' + f for f in sorted(formats))}."
    return None
