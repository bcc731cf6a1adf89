# Root config of `python -m etsac.train` (schema: etsac/training/config.py TrainConfig).
# Per-dimension values follow the scenario: ${by_dim:${scenario.dim},<2D>,<3D>}.
# Every field is documented in docs/configuration.md.
defaults:
  - train_schema
  - _self_
  - scenario: static2d
  - task: paper
  - disturbance: none   # beyond the paper: current, forces, actuator faults (conf/disturbance/)
  - agent: sac
  - preset: paper
  - override hydra/help: etsac   # the text of --help: conf/hydra/help/etsac.yaml

seed: 0
device: cpu
num_envs: 1
total_steps: ${by_dim:${scenario.dim},150000,300000}  # C_max: not in the paper (open point)
max_minutes: 0  # wall-clock budget in minutes (0: none); the run stops at C_max or when it is spent
eval_every: ${by_dim:${scenario.dim},1000,3000}  # Sec. 4: "10 evaluations every 1000 / 3000 time steps"
eval_episodes: 10
eval_seed_offset: 10000000
select_episodes: 200  # episodes of the evaluation that chooses best.pt at every checkpoint (0: the best periodic return)
select_metric: success  # what ranks best.pt on them: success, or safe_success (reached without entering an unsafe area)
log_every: 1000
checkpoint_every: 10000
save_buffer: false
resume: null
init_from: null  # a checkpoint, run directory or study (seed by seed) whose networks and temperature start this new run (fine-tuning)
torch_threads: 1
compile_env: true  # torch.compile the simulator step (same maths, tested equal; compiles once, 5-70 s, pays from N = 1 on)
tensorboard: true
figure_every: 10
progress: true
progress_interval_s: 30.0

# A new run writes into outputs/<date>/<time>-<microseconds>/ (a sweep into multirun/...), so two
# launches never share a directory; a directory that already holds a run is refused. `resume=<run dir>`
# continues in that directory (its Hydra files then go to .hydra_resume/<date_time>/ so the original
# .hydra/ is kept).
hydra:
  run:
    dir: ${if_set:${resume},${resume},outputs/${now:%Y-%m-%d}/${now:%H-%M-%S-%f}}
  sweep:
    dir: multirun/${now:%Y-%m-%d}/${now:%H-%M-%S-%f}
  callbacks:
    sweep_summary:  # at the end of a multirun: where its runs are, and the command that aggregates them
      _target_: etsac.train.SweepSummary
    made_folders:  # notes which folders a run makes, so that a refused run removes them
      _target_: etsac.training.made_folders.MadeFolders
  output_subdir: ${if_set:${resume},.hydra_resume/${now:%Y-%m-%d_%H-%M-%S},.hydra}
