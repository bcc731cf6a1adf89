"""Evaluation: roll a policy out on seeded episodes, measure each episode, summarise, report.

- ``rollout``: every vehicle of a batch through exactly its first episode (``run_episodes``), and
  the evaluation seed convention (``EVAL_SEED_OFFSET``);
- ``episodes``: the record of a rollout (``Episodes``);
- ``metrics``: per-episode metrics and their summary (the one table of outcome rates, ``RATE_OUTCOMES``);
- ``report``: summary.json, summary.csv, episodes.csv and the printed table;
- ``sources``: where a policy comes from on the command line (run, checkpoint, baseline);
- ``aggregate``: a sweep's runs across seeds (``python -m etsac.evaluate sweep=``);
- ``policy_evaluation``, ``grid_evaluation``, ``sweep_evaluation``: the three evaluations the command
  runs (one policy, a robustness grid, a sweep), each a function callable from Python;
- ``metadata``: the provenance of summary.json and robustness.json; ``output_folder``: the default ``out``.

The command ``python -m etsac.evaluate`` dispatches to them (docs/evaluation.md); the training app's evaluations
use the same rollout and metrics (``etsac.training.periodic_eval``).
"""
