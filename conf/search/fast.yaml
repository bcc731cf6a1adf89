# @package _global_
# An example search space for the `fast` preset, tuned by Optuna through Hydra's sweeper plugin
# (pip install -e ".[tune]"). Each trial is one training run; the objective is what
# `etsac.train.main` returns: the final policy's success rate on the 200 selection layouts
# (held out from training; etsac.evaluate's test layouts stay unseen). docs/configuration.md, "Search".
#   python -m etsac.train -m preset=fast scenario=static2d +search=fast
# Any field can be searched: add it under params, or override one, e.g. hydra.sweeper.n_trials=40.
defaults:
  - override /hydra/sweeper: optuna
  - override /hydra/sweeper/sampler: tpe

hydra:
  sweeper:
    direction: maximize
    study_name: etsac-fast
    n_trials: 20
    n_jobs: 2  # trials per batch, run by the launcher (hydra/launcher=joblib runs them side by side)
    sampler:
      seed: 0
    params:
      agent.actor_lr: tag(log, interval(0.0001, 0.003))
      agent.critic_lr: tag(log, interval(0.0001, 0.003))
      agent.tau: tag(log, interval(0.002, 0.05))
      agent.updates_per_step: choice(2, 4, 8)
      agent.init_alpha: tag(log, interval(0.01, 0.5))
