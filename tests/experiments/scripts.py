"""Run a script of experiments/ in this test process, as ``python <script> <args>`` would run it.

A subprocess costs a fresh interpreter and torch's import (3-5 s each on two busy cores): the
default tier runs the scripts here, as ``__main__`` through runpy, with the script's own folder first
on ``sys.path`` (its sibling imports) and ``sys.argv`` set, its output captured, and its exit status
read from ``SystemExit`` as the interpreter would. One script (experiments/bench/env_steps.py, in
tests/experiments/test_bench_smoke.py) keeps a smoke run in a fresh interpreter in the default tier;
several of the slow tier's smoke runs start one too.
"""

from __future__ import annotations

import io
import runpy
import subprocess
import sys
import traceback
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import torch


def run_script(script: Path, *args: str) -> subprocess.CompletedProcess:
    """``script`` run with ``args`` in-process; returns its exit status and text output as
    ``subprocess.run(..., capture_output=True, text=True)`` would."""
    out, err = io.StringIO(), io.StringIO()
    saved_argv, saved_path, threads = sys.argv, list(sys.path), torch.get_num_threads()
    sys.argv, status = [str(script), *args], 0
    sys.path.insert(0, str(script.parent))
    try:
        with redirect_stdout(out), redirect_stderr(err):
            try:
                runpy.run_path(str(script), run_name="__main__")
            except SystemExit as exit_:  # the interpreter's rules: None is 0, a message is 1
                status = exit_.code if isinstance(exit_.code, int) else int(exit_.code is not None)
                if exit_.code is not None and not isinstance(exit_.code, int):
                    print(exit_.code, file=sys.stderr)
            except Exception:
                traceback.print_exc()
                status = 1
    finally:
        sys.argv, sys.path[:] = saved_argv, saved_path
        torch.set_num_threads(threads)
    return subprocess.CompletedProcess([str(script), *args], status, out.getvalue(), err.getvalue())
