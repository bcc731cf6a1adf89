"""Progress reporting with an injected clock: plain lines off a terminal, one redrawn line on it."""

from __future__ import annotations

import io
import logging

from etsac.training.progress import Progress, format_duration


class Clock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


def test_format_duration():
    assert format_duration(9) == "9s"
    assert format_duration(445) == "7m25s"
    assert format_duration(3725) == "1h02m"


def test_plain_mode_prints_one_line_per_interval():
    clock, stream = Clock(), io.StringIO()
    progress = Progress(1000, stream=stream, terminal=False, interval_s=30, clock=clock)
    for step in range(0, 500, 10):
        clock.now += 1.0  # 10 steps per second
        progress.update(step, eval_return=-1.5 if step == 200 else None)
    lines = stream.getvalue().splitlines()
    assert len(lines) == 1  # 50 s of updates at one line per 30 s
    # 290 steps in 30 s: 9.67 steps/s, 710 steps left
    assert lines[0] == "step 290/1,000 (29.0%) | 10 env-steps/s | eval -1.500 @ 200 | ETA 1m13s"
    progress.close()
    lines = stream.getvalue().splitlines()
    assert len(lines) == 2 and lines[1].startswith("step 490/1,000")
    assert "\r" not in stream.getvalue()


def test_terminal_mode_redraws_one_line_and_clears_it_for_log_records():
    clock, stream = Clock(), io.StringIO()
    progress = Progress(200, stream=stream, terminal=True, redraw_s=0.2, clock=clock)
    handler = logging.StreamHandler(stream)
    logger = logging.getLogger("etsac.test_progress")
    logger.propagate = False
    logger.addHandler(handler)
    try:
        with progress.clear_before_logging(logger):
            for step in range(1, 101):
                clock.now += 0.1
                progress.update(step)
            logger.warning("a log record")
            progress.update(101, force=True)
        progress.close()
    finally:
        logger.removeHandler(handler)
    text = stream.getvalue()
    assert "\n" not in text.split("a log record")[0]  # before the record: only \r redraws
    assert text.count("\r") > 20  # redrawn every ~0.2 s of the 10 s
    # the record starts on a wiped line, not after the progress text
    before_record = text.split("a log record")[0]
    assert before_record.endswith("\r")
    assert text.endswith("\n") and "step 101/200" in text


def test_the_phase_is_shown_and_the_eta_follows_the_learning_phase_speed():
    clock, stream = Clock(), io.StringIO()
    progress = Progress(1000, stream=stream, terminal=False, interval_s=10, clock=clock, learning_from=200)
    for step in range(10, 201, 10):  # filling: 100 steps per second
        clock.now += 0.1
        progress.update(step, learning=False)
    progress.update(200, force=True, learning=False)
    filling = stream.getvalue().splitlines()[-1]
    # 200 steps in 2 s = 100/s; 800 steps left at that speed is a lower bound of 8 s
    assert filling == (
        "filling the buffer 200/200 | step 200/1,000 (20.0%) | 100 env-steps/s | "
        "ETA > 8s (learning, slower, is timed once it starts)"
    )
    progress.update(200, learning=True)  # learning starts: a line at once, a new clock, no rate yet
    assert stream.getvalue().splitlines()[-1] == (
        "learning started at 200 | step 200/1,000 (20.0%) | timing the rate | ETA after the first steps"
    )
    for step in range(210, 501, 10):  # learning: 10 steps per second
        clock.now += 1.0
        progress.update(step, learning=True)
    learning = stream.getvalue().splitlines()[-1]
    # the learning phase's own rate (300 steps in 30 s; overall it would be 500 in 32 s), 500 left
    assert learning == "learning | step 500/1,000 (50.0%) | 10 env-steps/s | ETA 50s"
    progress.close("stopped by SIGINT")  # the last line: no ETA after a stop
    assert stream.getvalue().splitlines()[-1] == "learning | step 500/1,000 (50.0%) | stopped by SIGINT"


def test_a_run_that_resumes_after_learning_started_is_learning_at_once():
    stream = io.StringIO()
    progress = Progress(1000, start=500, stream=stream, terminal=False, learning_from=200, clock=Clock())
    progress.update(500, force=True, learning=True)
    assert stream.getvalue().startswith("learning | step 500/1,000")


def test_the_eta_is_the_earlier_of_the_steps_left_and_the_wall_clock_budget():
    clock, stream = Clock(), io.StringIO()
    # a one-minute budget of which 10 s were spent before this process (a resume): 50 s left
    progress = Progress(
        100_000, stream=stream, terminal=False, interval_s=1, clock=clock, budget_s=50.0, budget_label="max_minutes=1"
    )
    clock.now += 2.0
    progress.update(200)  # 100 steps/s: the steps would take 998 s, the budget ends in 48 s
    assert stream.getvalue().splitlines()[-1] == ("step 200/100,000 (0.2%) | 100 env-steps/s | ETA 48s (max_minutes=1)")
    clock.now += 2.0
    progress.update(99_900)  # now the steps end first (about 0 s left): the steps' ETA
    assert stream.getvalue().splitlines()[-1] == "step 99,900/100,000 (99.9%) | 24,975 env-steps/s | ETA 0s"
    filling = Progress(1000, stream=io.StringIO(), terminal=False, clock=clock, learning_from=500, budget_s=3.0)
    clock.now += 1.0
    filling.update(100, learning=False, force=True)  # the filling's lower bound (9 s) is later than the budget
    assert filling.stream.getvalue().splitlines()[-1].endswith("| ETA 2s (max_minutes)")
