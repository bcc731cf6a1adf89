"""Atomic file writes: a file is either its old version or its complete new one, never torn.

Every file etsac writes that a user keeps (checkpoints, evaluation results, figures, exported
policies, aggregates) goes through ``atomic_write``: the content is written to a temporary file in
the target's folder, flushed to disk (fsync), given the usual permissions of a new file (0666
minus the umask; ``mkstemp`` makes 0600), renamed over the target with ``os.replace``, and the
folder is fsync'ed so that the rename itself survives a crash. A crash or SIGKILL at any moment
leaves the previous file in place.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import torch


def atomic_write(path: str | Path, write: Callable[[str], Any]) -> Path:
    """Call ``write(temporary_path)`` to produce the file, then move it over ``path`` atomically.

    The temporary file keeps ``path``'s suffix, so writers that pick the format from the name
    (matplotlib's ``savefig``) work unchanged. Returns ``path``.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=path.suffix or ".tmp")
    os.close(handle)
    try:
        write(temporary)
        with open(temporary, "rb") as f:
            os.fsync(f.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)
    directory = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(directory)
    finally:
        os.close(directory)
    return path


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8, newlines as given) to ``path`` atomically."""
    return atomic_write(path, lambda temporary: Path(temporary).write_text(text, encoding="utf-8", newline=""))


def atomic_torch_save(obj: Any, path: str | Path) -> Path:
    """``torch.save(obj)`` to ``path`` atomically."""
    return atomic_write(path, lambda temporary: torch.save(obj, temporary))


def atomic_savefig(figure, path: str | Path, dpi: int | None = None) -> Path:
    """Save a matplotlib figure to ``path`` atomically (the format follows the suffix)."""
    return atomic_write(path, lambda temporary: figure.savefig(temporary, dpi=dpi))


def output_problem(path: str | Path, folder: bool = False) -> str | None:
    """Why nothing can be written at ``path`` (a file, or with ``folder`` a folder to write files into), as
    a clause; ``None`` when it can.

    Checked before any work, by trying: the first folder of ``path`` that exists (``path`` itself or
    an ancestor) must be a folder where a file can be created (a temporary file is made there and
    removed), and nothing on the way may be a file; a file target must not be a folder.
    """
    path = Path(path)
    if path.exists():
        if folder and not path.is_dir():
            return f"'{path}' is a file, not a folder"
        if not folder and path.is_dir():
            return f"'{path}' is a folder, not a file"
    existing = path if folder else path.parent
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        return f"'{existing}' is a file, not a folder"
    try:
        handle, probe = tempfile.mkstemp(dir=existing, prefix=".etsac-write-check.")
    except OSError as err:
        return f"no file can be created in '{existing}' ({err.strerror or type(err).__name__})"
    os.close(handle)
    os.remove(probe)
    return None
