"""The training app behind ``python -m etsac.train``: Algorithm 1 as a ``Workspace``, and its parts.

- ``config``: ``TrainConfig``, the typed schema of ``conf/config.yaml``, its resolvers and checks;
- ``workspace``: ``Workspace``, whose ``_loop`` is Algorithm 1 (docs/algorithm.md);
- ``periodic_eval``: the in-training evaluation of Sec. 4 (the rollout and metrics of ``etsac.evaluate``);
- ``interval_stats``: running sums of one log interval, on the device;
- ``logger``: eval.csv, train.csv and TensorBoard;
- ``progress``: the progress line.

The checkpoint format, its atomic write and its one reader are ``etsac.checkpoint``, below both
this package and ``etsac.policy``. Nothing is imported here.
"""
