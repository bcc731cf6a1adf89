"""The loop's shared counters and schedule (etsac.training.counters), and the one learning-start rule."""

from __future__ import annotations

from types import SimpleNamespace

from etsac.training.config import learning_threshold
from etsac.training.counters import Counters, next_multiple

from .conftest import tiny_config


def test_next_multiple_is_strictly_above():
    assert [next_multiple(v, 100) for v in (0, 99, 100, 101, 264)] == [100, 100, 200, 200, 300]


def test_a_new_run_evaluates_at_zero_and_schedules_in_vehicle_steps():
    counters = Counters.new(tiny_config("eval_every=100", "log_every=50", "checkpoint_every=300"))
    assert (counters.step, counters.next_eval, counters.next_log, counters.next_checkpoint) == (0, 0, 50, 300)
    counters.evaluated()
    assert (counters.evaluations, counters.last_eval_step, counters.next_eval) == (1, 0, 100)
    counters.step = 264  # C past several multiples (N vehicles per vector step)
    counters.evaluated()
    counters.logged()
    counters.checkpointed()
    assert (counters.next_eval, counters.next_log, counters.next_checkpoint) == (300, 300, 300)
    assert counters.last_checkpoint_step == 264 and counters.evaluations == 2


def test_the_counters_survive_a_checkpoint_and_take_the_new_checkpoint_period():
    cfg = tiny_config("eval_every=100", "log_every=50", "checkpoint_every=300")
    counters = Counters.new(cfg)
    counters.step, counters.env_steps, counters.updates = 350, 175, 40
    counters.evaluated()
    counters.elapsed_before = 12.0
    saved = {
        "counters": {"step": 350, "env_steps": 175, "updates": 40},
        "workspace": counters.state(),
    }
    assert saved["workspace"]["next_checkpoint"] == 600 and saved["workspace"]["elapsed"] >= 12.0
    restored = Counters.restored(saved, tiny_config("eval_every=100", "log_every=50", "checkpoint_every=1000"))
    assert restored.same_place() == (350, 175, 40)
    assert (restored.next_eval, restored.next_log, restored.next_checkpoint) == (400, 50, 1000)
    assert restored.last_checkpoint_step == 350 and restored.evaluations == 1 and not restored.finished
    assert restored.wall_time() >= 12.0


def test_learning_starts_when_the_buffer_is_full_unless_told_otherwise():
    assert learning_threshold(SimpleNamespace(learning_starts=0, buffer_capacity=256)) == 256  # |D| == B
    assert learning_threshold(SimpleNamespace(learning_starts=100, buffer_capacity=256)) == 100
    assert learning_threshold(tiny_config().agent) == 256
