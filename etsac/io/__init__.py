"""The key=value command lines of ``python -m etsac.evaluate`` and ``python -m etsac.plot`` (``arguments``)."""
