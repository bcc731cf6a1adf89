"""Tests of the simulator etsac.sim (a package so that helper imports and test names stay unique)."""
