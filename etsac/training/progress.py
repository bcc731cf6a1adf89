"""Progress of a training run, without a progress-bar dependency.

On a terminal: one line, redrawn in place at most every ``redraw_s`` seconds, e.g.
``filling the buffer 12,000/50,000 | step 12,000/150,000 (8.0%) | 310 env-steps/s | ETA > 7m25s
(learning, slower, is timed once it starts)`` and later
``learning | step 80,000/150,000 (53.3%) | 52 env-steps/s | eval -1.23 @ 79,000 | ETA 22m26s``.
Off a terminal (a log file, a cluster job): the same text as a plain line every ``interval_s``
seconds, so logs stay readable. ``env-steps/s`` counts vehicle-steps (the step counter C) per
second of this process in the current phase: before learning starts only the environment and the
actor run, afterwards every step also pays for the gradient updates (several times slower in the
paper preset), so the ETA of the learning phase extrapolates the learning phase's own rate, and
while the buffer fills only the filling is timed and the ETA is a lower bound.

Log records and the terminal line share stdout: ``Progress.clear_before_logging()`` installs a
logging filter that wipes the line before each record is printed (the next update redraws it).
"""

from __future__ import annotations

import logging
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TextIO


def format_duration(seconds: float) -> str:
    """``3725`` -> ``"1h02m"``, ``445`` -> ``"7m25s"``, ``9`` -> ``"9s"``."""
    seconds = max(0, int(round(seconds)))
    hours, rest = divmod(seconds, 3600)
    minutes, secs = divmod(rest, 60)
    if hours:
        return f"{hours}h{minutes:02d}m"
    if minutes:
        return f"{minutes}m{secs:02d}s"
    return f"{secs}s"


class Progress:
    """Reports ``step`` out of ``total``; call ``update`` as often as you like (it is cheap).

    Args:
        total: the last step (C_max). start: the step this process starts at (non-zero on resume).
        stream: where to write (stdout). terminal: force terminal or plain mode (default: ask the
            stream). interval_s: seconds between plain lines. redraw_s: seconds between redraws
            on a terminal. clock: a monotonic clock in seconds (injectable for tests).
        learning_from: the step C at which learning starts. budget_s: seconds of wall-clock budget
            left when this process starts (``max_minutes`` less the run's earlier wall time), ``None``
            for none; budget_label names it in the line (``max_minutes=1``).
    """

    def __init__(
        self,
        total: int,
        start: int = 0,
        stream: TextIO | None = None,
        terminal: bool | None = None,
        interval_s: float = 30.0,
        redraw_s: float = 0.2,
        clock: Callable[[], float] = time.monotonic,
        learning_from: int | None = None,
        budget_s: float | None = None,
        budget_label: str = "max_minutes",
    ):
        self.total = total
        self.budget_s, self.budget_label = budget_s, budget_label
        self.learning_from = learning_from  # the step C at which learning is expected to start
        self.learning: bool | None = None if learning_from is None else start >= learning_from
        self._phase_start: tuple[float, int] | None = None  # (clock, step) when the phase began
        self.start_step = start
        self.stream = stream if stream is not None else sys.stdout
        is_tty = getattr(self.stream, "isatty", None)
        self.terminal = terminal if terminal is not None else bool(is_tty and is_tty())
        self.period = redraw_s if self.terminal else interval_s
        self.clock = clock
        self.started = clock()
        self.last_print = self.started
        self.step = start
        self.last_eval: tuple[int, float] | None = None
        self._drawn = 0  # length of the line now on the terminal
        self._printed_step: int | None = None

    def line(self, final: str | None = None) -> str:
        """The progress text for the current step (module docstring); ``final`` (e.g. "done",
        "stopped by SIGINT") ends the line instead of the rate and the ETA."""
        since_clock, since_step = self._phase_start or (self.started, self.start_step)
        elapsed = self.clock() - since_clock
        done = self.step - since_step
        rate = done / elapsed if elapsed > 0 else 0.0
        share = 100.0 * self.step / self.total if self.total else 100.0
        parts = [f"step {self.step:,}/{self.total:,} ({share:.1f}%)"]
        if final is None:
            parts.append(f"{rate:,.0f} env-steps/s" if done > 0 else "timing the rate")
        filling = self.learning is False and self.learning_from is not None and self.learning_from < self.total
        if self.learning is not None:
            started = "learning" if done > 0 or self._phase_start is None else f"learning started at {since_step:,}"
            parts.insert(0, started if self.learning else f"filling the buffer {self.step:,}/{self.learning_from:,}")
        if self.last_eval is not None:
            parts.append(f"eval {self.last_eval[1]:.3f} @ {self.last_eval[0]:,}")
        budget_left = None if self.budget_s is None else max(0.0, self.budget_s - (self.clock() - self.started))
        by_steps = (self.total - self.step) / rate if rate > 0 else None
        if final is not None:
            parts.append(final)
        elif budget_left is not None and by_steps is not None and budget_left <= by_steps:  # the budget ends first
            parts.append(f"ETA {format_duration(budget_left)} ({self.budget_label})")
        elif by_steps is None:
            parts.append("ETA after the first steps")
        elif filling:  # every remaining step at the filling speed: a lower bound
            parts.append(f"ETA > {format_duration(by_steps)} (learning, slower, is timed once it starts)")
        else:
            parts.append(f"ETA {format_duration(by_steps)}")
        return " | ".join(parts)

    def update(
        self,
        step: int,
        eval_return: float | None = None,
        force: bool = False,
        learning: bool | None = None,
        final: str | None = None,
    ) -> None:
        """Record ``step`` (and, after an evaluation, its mean return); print when due.

        ``learning``: whether learning has started (with ``learning_from`` set); the first call with
        True starts the learning phase's clock, and the line says so at once.
        On a terminal a new evaluation redraws the line at once; off a terminal only the clock
        (or ``force``) decides, so plain lines come every ``interval_s`` seconds.
        """
        self.step = step
        if learning and self.learning is False:
            self.learning = True
            self._phase_start = (self.clock(), step)
            force = True
        if eval_return is not None:
            self.last_eval = (step, eval_return)
            force = force or self.terminal
        now = self.clock()
        if not force and now - self.last_print < self.period:
            return
        self.last_print = now
        self._printed_step = step
        text = self.line(final)
        if self.terminal:
            self.stream.write("\r" + text + " " * max(0, self._drawn - len(text)))
            self._drawn = len(text)
        else:
            self.stream.write(text + "\n")
        self.stream.flush()

    def clear(self) -> None:
        """Wipe the terminal line (no-op off a terminal)."""
        if self.terminal and self._drawn:
            self.stream.write("\r" + " " * self._drawn + "\r")
            self.stream.flush()
            self._drawn = 0

    def close(self, final: str = "done") -> None:
        """Print the final state with ``final`` in place of the rate and ETA, and end the terminal line."""
        if self.terminal or self._printed_step != self.step or final != "done":
            self.update(self.step, force=True, final=final)
        if self.terminal:
            self.stream.write("\n")
            self.stream.flush()
            self._drawn = 0

    @contextmanager
    def clear_before_logging(self, logger: logging.Logger | None = None) -> Iterator[None]:
        """While active, wipe the terminal line before any handler of ``logger`` (root) prints."""
        logger = logger if logger is not None else logging.getLogger()
        progress = self

        class _Clear(logging.Filter):
            def filter(self, record: logging.LogRecord) -> bool:
                progress.clear()
                return True

        handlers = [
            h
            for h in logger.handlers
            if isinstance(h, logging.StreamHandler) and not isinstance(h, logging.FileHandler)
        ]
        wiper = _Clear()
        for handler in handlers:
            handler.addFilter(wiper)
        try:
            yield
        finally:
            for handler in handlers:
                handler.removeFilter(wiper)
