"""How much memory is free now: the bound of every input that is refused as too large to be meant.

Imports nothing of etsac. The commands compare what an input would hold (a figure's raster, an
evaluation's per-episode records) with ``available_memory()`` before any work is done.
"""

from __future__ import annotations

import os

FALLBACK_BYTES = 8 * 2**30  # where the OS does not say (no sysconf): assume 8 GiB


def available_memory() -> int:
    """Bytes of memory free now (Linux: available physical pages; other POSIX: all physical memory)."""
    for pages in ("SC_AVPHYS_PAGES", "SC_PHYS_PAGES"):
        try:
            return os.sysconf(pages) * os.sysconf("SC_PAGE_SIZE")
        except (ValueError, OSError, AttributeError):
            continue
    return FALLBACK_BYTES


def gib(count: float) -> str:
    """Bytes as GiB for a message: ``14.1 GiB``."""
    return f"{count / 2**30:,.1f} GiB"
