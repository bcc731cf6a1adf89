"""The training loop's counters and schedule, shared by a run's collector, the loop and every
learner's record (one object, held by reference: nothing is copied between them).

C (``step``) counts vehicle-steps: with N vehicles one vector step (one ``env.step``) adds N, so C
is the number of transitions each learner collected; with the paper's N = 1 the two coincide.
Evaluations, log intervals and checkpoints are scheduled in units of C.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field


def next_multiple(value: int, every: int) -> int:
    """The smallest multiple of ``every`` strictly above ``value``."""
    return (value // every + 1) * every


@dataclass
class Counters:
    """Where a run is: C, vector steps, updates, the next scheduled steps, and its wall time.

    ``elapsed_before`` is the wall time (s) of the earlier processes of a resumed run; ``wall_time``
    adds this process's. ``finished`` is set when the loop ends (not by a stop) and recorded in the
    checkpoints.
    """

    eval_every: int
    log_every: int
    checkpoint_every: int
    step: int = 0  # C, vehicle-steps
    env_steps: int = 0  # calls of env.step (vector steps)
    updates: int = 0
    next_eval: int = 0  # evaluate at C = 0, then every eval_every
    next_log: int = 0
    next_checkpoint: int = 0
    evaluations: int = 0
    last_eval_step: int | None = None
    last_checkpoint_step: int | None = None
    finished: bool = False
    elapsed_before: float = 0.0
    clock_start: float = field(default_factory=time.monotonic)

    @classmethod
    def new(cls, cfg) -> Counters:
        """Algorithm 1, line 5: C <- 0 (``cfg``: the run's ``TrainConfig``)."""
        every = (cfg.eval_every, cfg.log_every, cfg.checkpoint_every)
        return cls(*every, next_log=cfg.log_every, next_checkpoint=cfg.checkpoint_every)

    @classmethod
    def restored(cls, saved: dict, cfg) -> Counters:
        """The counters of a checkpoint (its ``counters`` and ``workspace`` entries), continued
        under ``cfg`` (a resume may change ``checkpoint_every``)."""
        counters, work = saved["counters"], saved["workspace"]
        step = counters["step"]
        return cls(
            cfg.eval_every,
            cfg.log_every,
            cfg.checkpoint_every,
            step=step,
            env_steps=counters["env_steps"],
            updates=counters["updates"],
            next_eval=work["next_eval"],
            next_log=work["next_log"],
            next_checkpoint=next_multiple(step, cfg.checkpoint_every),
            evaluations=work["evaluations"],
            last_eval_step=work["last_eval_step"],
            last_checkpoint_step=step,
            elapsed_before=work["elapsed"],
        )

    def same_place(self) -> tuple[int, int, int]:
        """(C, vector steps, updates): what every learner of a study shares."""
        return self.step, self.env_steps, self.updates

    def wall_time(self) -> float:
        """Seconds of training wall time of this run, across resumes."""
        return self.elapsed_before + time.monotonic() - self.clock_start

    def evaluated(self) -> None:
        """A periodic evaluation was made at C: count it and schedule the next."""
        self.evaluations += 1
        self.last_eval_step = self.step
        self.next_eval = next_multiple(self.step, self.eval_every)

    def logged(self) -> None:
        """A log interval was closed at C: schedule the next."""
        self.next_log = next_multiple(self.step, self.log_every)

    def checkpointed(self) -> None:
        """latest.pt was written at C: schedule the next."""
        self.last_checkpoint_step = self.step
        self.next_checkpoint = next_multiple(self.step, self.checkpoint_every)

    def state(self) -> dict:
        """The shared entries of a checkpoint's ``workspace`` (the format of ``etsac.checkpoint``)."""
        return {
            "next_eval": self.next_eval,
            "next_log": self.next_log,
            "next_checkpoint": next_multiple(self.step, self.checkpoint_every),
            "evaluations": self.evaluations,
            "last_eval_step": self.last_eval_step,
            "elapsed": self.wall_time(),
            "finished": self.finished,
        }
