"""The training app behind ``python -m etsac.train``: Algorithm 1 and its parts.

- ``loop``: ``train(run)``, Algorithm 1's loop (docs/algorithm.md), and the stop on a signal;
- ``single_run``: ``SingleRun``, one learner's environment, agent and replay buffer (lines 1-4, 11-35);
- ``study``: ``Study``, S learners in one process, each the single run of its seed;
- ``record``: ``LearnerRecord``, one learner's logs, evaluation and selection records, checkpoints;
- ``counters``: ``Counters``, C, the schedule and the wall time, shared by the loop and the records;
- ``start``: starting, resuming and ``init_from``, for ``etsac.train`` and ``run_training`` alike;
- ``fits``: whether a run's buffers and simulator fit in its device's free memory (refused up front if not);
- ``made_folders``: the folders a run makes before it may be refused, removed when it is;
- ``diverged``: the NaN/inf guard;
- ``config``: ``TrainConfig``, the typed schema of ``conf/config.yaml``, its resolvers and checks;
- ``periodic_eval``: the in-training evaluation of Sec. 4 (the rollout and metrics of ``etsac.evaluate``);
- ``interval_stats``: running sums of one log interval, on the device;
- ``logger``: eval.csv, train.csv and TensorBoard;
- ``progress``: the progress line.

The checkpoint format, its atomic write and its one reader are ``etsac.checkpoint``; the run
directory's file names ``etsac.run_directory``; both below this package and ``etsac.policy``.
Nothing is imported here.
"""
