"""What crosses the boundary of a process: atomic file writes and the key=value command lines.

``atomic``: every file a user keeps is written through ``atomic_write``. ``arguments``: the small
Hydra-style parser of ``python -m etsac.evaluate`` and ``python -m etsac.plot``.
"""

from etsac.io.atomic import atomic_savefig, atomic_torch_save, atomic_write, atomic_write_text

__all__ = ["atomic_savefig", "atomic_torch_save", "atomic_write", "atomic_write_text"]
