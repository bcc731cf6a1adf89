"""The training loop of ET-SAC: Algorithm 1 of the paper, for a single run or a study.

``train(run)`` runs Algorithm 1 on a collector — ``SingleRun`` (one learner) or ``Study`` (S
learners) — until C reaches ``total_steps``: one vector step per iteration (``run.collect_and_learn``:
lines 11-35), the periodic evaluation of Sec. 4, the log intervals, the checkpoints with their
selection of best.pt, and a clean stop on SIGINT / SIGTERM / SIGUSR2. What each learner writes is
its ``LearnerRecord``'s; the counters are one ``Counters`` object that the collector, its records
and this loop share.

A collector offers: ``cfg``, ``run_dir``, ``device``, ``counters``, ``records`` (one per learner),
``buffer``, ``learning`` (whether learning has started, kept by ``learning_started()`` and by each
``collect_and_learn()``), ``evaluate(episodes, record_obstacles)`` (a (summary, episodes) per
learner), ``parameters(k)``, ``parts(k, with_buffer)``, ``save_checkpoint()`` and
``checkpoint_path()``. Per vector step the loop adds no work of its own beyond comparing C with
the next scheduled steps.
"""

from __future__ import annotations

import logging
import signal
import threading
from collections.abc import Sequence

from etsac.training.config import learning_threshold
from etsac.training.progress import Progress

log = logging.getLogger(__name__)


class Interrupted(Exception):
    """SIGINT or SIGTERM arrived; a checkpoint was written. ``signum`` is the signal number."""

    def __init__(self, signum: int):
        super().__init__(f"stopped by {signal.Signals(signum).name}")
        self.signum = signum


def train(run) -> dict[str, float]:
    """Run Algorithm 1 until C reaches ``total_steps``; returns the last evaluation's summary (a
    study's: the mean over its learners).

    With ``select_episodes`` > 0 the summary also holds ``selection_success_rate`` and
    ``selection_return_mean``: the final policy on the ``select_episodes`` selection episodes.

    Raises ``TrainingDiverged`` on NaN/inf (the last good checkpoint is kept) and
    ``Interrupted`` after SIGINT/SIGTERM (a checkpoint has been written).
    """
    cfg, counters = run.cfg, run.counters
    threshold = learning_threshold(cfg.agent)  # |D| at which learning starts
    learning_from = counters.step + max(0, threshold - len(run.buffer))  # one transition per vehicle-step
    budget_s = 60.0 * cfg.max_minutes - counters.wall_time() if cfg.max_minutes else None
    progress = Progress(
        cfg.total_steps,
        start=counters.step,
        interval_s=cfg.progress_interval_s,
        learning_from=learning_from,
        budget_s=budget_s,
        budget_label=f"max_minutes={cfg.max_minutes:g}",
    )
    if run.records[0].last_eval:
        progress.last_eval = (counters.last_eval_step or 0, summary_of(run.records)["return_mean"])
    learners = len(run.records)
    log.info(
        "training %s%s (%s preset) in %s: C = %d -> %d, %d vehicle(s)%s, device %s",
        f"a study of {learners} learners (seeds {', '.join(map(str, cfg.seeds))}) on " if cfg.seeds else "",
        cfg.scenario.name,
        cfg.preset,
        run.run_dir,
        counters.step,
        cfg.total_steps,
        cfg.num_envs,
        " per learner" if cfg.seeds else "",
        run.device,
    )
    if not cfg.save_buffer:
        log.info(
            "checkpoints keep the networks, not the replay buffer (save_buffer=false): a run resumed after "
            "a stop refills D before it learns again; save_buffer=true makes the resume exact"
        )
    if cfg.scenario.disturbance.active:
        log.info("disturbances on (training and every evaluation): %s", cfg.scenario.disturbance.describe())
    if not run.learning_started():
        log.info("learning starts once D holds %d transitions, at C = %d", threshold, learning_from)
    stop = _StopOnSignal()
    final = "stopped"
    try:
        with stop, progress.clear_before_logging():
            _loop(run, progress, stop)
        final = "done"
    finally:  # also after a divergence or a signal: end the progress line, flush the events
        if cfg.progress:
            if stop.signum is not None:
                final = f"stopped by {signal.Signals(stop.signum).name}"
            progress.close(final)
        for record in run.records:
            record.close()
    summary = summary_of(run.records)
    log.info(
        "finished at C = %d: eval return %.4f, success rate %.2f; checkpoints in %s",
        counters.step,
        summary["return_mean"],
        summary["success_rate"],
        run.checkpoint_path().parent,
    )
    selections = [record.last_selection for record in run.records]
    if selections[0]:
        selection = _mean(selections)
        summary["selection_success_rate"] = selection["success_rate"]
        summary["selection_return_mean"] = selection["return_mean"]
    return summary


def _loop(run, progress: Progress, stop: _StopOnSignal) -> None:
    cfg, counters = run.cfg, run.counters
    if counters.step >= counters.next_eval:
        evaluate(run, progress)  # the evaluation at C = 0 (Figs. 6, 9, 10, 13 start there)
    # Algorithm 1, line 7: for C in {0, ..., C_max} (C advances by N per vector step).
    while counters.step < cfg.total_steps:
        if stop.signum is not None:
            _stop(run, stop)
        learning = run.learning
        run.collect_and_learn()  # Algorithm 1, lines 11-35, one vector step
        if not learning and run.learning:
            log.info(
                "learning started at C = %d (|D| = %d): %d gradient update(s) per vector step from here",
                counters.step,
                len(run.buffer),
                cfg.agent.updates_per_step,
            )
        if counters.step >= counters.next_log:
            log_interval(run)  # interval means, then the NaN/inf check
        if counters.step >= counters.next_eval:
            evaluate(run, progress)  # Sec. 4: 10 deterministic episodes every eval_every steps
        if counters.step >= counters.next_checkpoint:
            select_best(run)  # best.pt: the selection evaluation at every checkpoint
            save_checkpoint(run)  # after the evaluation of the same step: a resume skips it
        if cfg.progress:
            progress.update(counters.step, learning=run.learning)
        if cfg.max_minutes and counters.wall_time() >= 60.0 * cfg.max_minutes:
            log.info(
                "the wall-clock budget max_minutes=%g is spent at C = %d; stopping", cfg.max_minutes, counters.step
            )
            break
    # Algorithm 1, line 37: end for. The final policy is always evaluated and saved.
    counters.finished = True  # C_max reached or the budget spent: the final checkpoint says so
    if counters.last_eval_step != counters.step:
        evaluate(run, progress)
    if run.records[0].last_selection.get("step") != counters.step:
        select_best(run)
    save_checkpoint(run)  # before the partial interval is logged: a resume continues it
    if run.records[0].stats.vehicle_steps:
        log_interval(run)
    for record in run.records:
        record.log_hparams()


def _stop(run, stop: _StopOnSignal) -> None:
    """Checkpoint, say how to continue, hand the signal on, raise ``Interrupted``."""
    save_checkpoint(run)
    for record in run.records:
        record.log_hparams()
    buffer = "with the replay buffer" if run.cfg.save_buffer else "without the replay buffer (save_buffer=false)"
    log.warning(
        "stopped by %s at C = %d: checkpoint %s written %s; continue with: python -m etsac.train resume=%s",
        signal.Signals(stop.signum).name,
        run.counters.step,
        run.checkpoint_path(),
        buffer,
        run.run_dir,
    )
    stop.chain(stop.signum)  # e.g. submitit's requeue, now that the checkpoint is written
    raise Interrupted(stop.signum)


def evaluate(run, progress: Progress | None = None) -> dict[str, float]:
    """Sec. 4: E deterministic episodes per learner (``etsac.training.periodic_eval``), each logged
    in its record (and best.pt under ``select_episodes=0``)."""
    cfg, counters = run.cfg, run.counters
    figure_due = bool(cfg.figure_every) and counters.evaluations % cfg.figure_every == 0
    results = run.evaluate(cfg.eval_episodes, record_obstacles=figure_due)
    counters.evaluated()
    learning = run.learning_started()
    for k, (record, (summary, episodes)) in enumerate(zip(run.records, results)):
        if record.record_evaluation(summary, episodes, figure_due, learning):
            record.save_best(run.parts(k), run.parameters(k))
    summary = summary_of(run.records)
    if progress is not None and cfg.progress:
        progress.update(counters.step, eval_return=summary["return_mean"])
    return summary


def select_best(run) -> None:
    """Choose best.pt on ``select_episodes`` deterministic episodes (not on the 10 of Sec. 4).

    The episodes are the first ``select_episodes`` of the in-training evaluation seed (the 10
    periodic layouts among them, none of ``etsac.evaluate``'s held-out ones). The policy with the
    highest rate of ``select_metric`` wins (reaching the target, or reaching it without a step in an
    unsafe area), ties broken by the mean return. Nothing here draws from the training
    generators, so training is the same with any ``select_episodes`` and ``select_metric``.
    """
    if run.cfg.select_episodes == 0:
        return  # best.pt follows the periodic evaluation (evaluate)
    for k, (record, (summary, _)) in enumerate(zip(run.records, run.evaluate(run.cfg.select_episodes))):
        if record.record_selection(summary):
            record.save_best(run.parts(k), run.parameters(k))


def log_interval(run) -> None:
    """Every learner's interval means to TensorBoard and train.csv, then its NaN/inf check."""
    learning = run.learning_started()
    for k, record in enumerate(run.records):
        record.log_interval(len(run.buffer), learning, run.parameters(k))
    run.counters.logged()


def save_checkpoint(run) -> None:
    """latest.pt of every learner (and a study's study.pt), then the next checkpoint's step."""
    run.save_checkpoint()
    run.counters.checkpointed()


def summary_of(records: Sequence) -> dict[str, float]:
    """The last evaluation's summary: the learner's, or a study's mean over its learners."""
    return dict(records[0].last_eval) if len(records) == 1 else _mean([r.last_eval for r in records])


def _mean(summaries: Sequence[dict]) -> dict[str, float]:
    """The mean over learners of each numeric entry their summaries share (what a sweeper sees)."""
    if len(summaries) == 1:
        return dict(summaries[0])
    keys = [key for key in summaries[0] if all(isinstance(s.get(key), (int, float)) for s in summaries)]
    return {key: sum(float(s[key]) for s in summaries) / len(summaries) for key in keys}


class _StopOnSignal:
    """While active, SIGINT, SIGTERM and SIGUSR2 set ``signum`` (the loop then checkpoints and
    stops between two steps); a second SIGINT interrupts at once. Only in the main thread. SIGUSR2
    is what submitit (Hydra's submitit launcher) has Slurm send a job before its time limit: once
    the checkpoint is written, ``chain`` hands the signal to the handler that was there before
    (submitit's, which requeues the job; the requeued job continues with ``resume=auto``)."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGUSR2)

    def __init__(self):
        self.signum: int | None = None
        self.previous: dict[int, object] = {}

    def chain(self, signum: int) -> None:
        """Call the handler that was installed for ``signum`` before this one, if it is a function."""
        previous = self.previous.get(signum)
        if signum != signal.SIGINT and callable(previous):
            previous(signum, None)

    def _handle(self, signum, frame) -> None:
        if self.signum is not None and signum == signal.SIGINT:
            raise KeyboardInterrupt
        self.signum = signum
        log.warning(
            "%s received: writing a checkpoint and stopping (press Ctrl-C again to abort at once)",
            signal.Signals(signum).name,
        )

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            for signum in self.SIGNALS:
                self.previous[signum] = signal.signal(signum, self._handle)
        return self

    def __exit__(self, *exc) -> None:
        for signum, handler in self.previous.items():
            signal.signal(signum, handler)
        self.previous.clear()
