# The text of `python -m etsac.train --help` (selected in conf/config.yaml's defaults).
# $APP_CONFIG_GROUPS is filled in by Hydra with the config groups of conf/ and their choices.
app_name: etsac.train
header: |-
  etsac.train: train event-triggered soft actor-critic (ET-SAC) for collision avoidance of an AUV
  with a limited sonar range, in 2D and 3D, among static and moving obstacles. Defaults: the
  paper's method (preset=paper: Algorithm 1 and Table 2) on static2d. Each run writes its
  checkpoints, CSVs, TensorBoard events and train.log into its Hydra run directory under outputs/.
footer: |-
  Documentation: README.md and docs/ (docs/configuration.md: every setting and preset;
  docs/results.md: what each preset reaches; docs/logging.md: what a run writes).
  Hydra's own options: python -m etsac.train --hydra-help
template: |-
  ${hydra.help.header}

  Usage: python -m etsac.train [group=choice] [key=value] ...   (-m: a sweep over comma lists)

  == Config groups (choose with group=choice) ==
  $APP_CONFIG_GROUPS

  == Settings often changed ==
  seed=0  seeds=[0,1,2] (a study: one learner per seed in one process)  device=cpu|cuda
  total_steps=...  max_minutes=0 (a wall-clock budget; 0: none)  num_envs=1  resume=<run dir>
  init_from=<checkpoint or run dir>  scenario.<field>=...  agent.<field>=...

  == Examples ==
  python -m etsac.train scenario=dynamic2d                       # the paper's method
  python -m etsac.train scenario=static2d preset=fast max_minutes=1   # a smoke run of a minute
  python -m etsac.train scenario=static2d preset=safe            # not the paper's: the 2D safety recipe
  python -m etsac.train scenario=dynamic2d "seeds=[0,1,2]"       # a study of three seeds
  python -m etsac.train -m scenario=static2d,dynamic2d seed=0,1,2   # a sweep: one run per job
  python -m etsac.train scenario=dynamic3d disturbance=current   # beyond the paper
  python -m etsac.train resume=outputs/<date>/<time>-<microseconds>   # continue a run
  python -m etsac.train scenario=static2d --cfg job              # print the composed config
  python -m etsac.evaluate run=outputs/<date>/<time>-<microseconds> which=latest episodes=1000

  ${hydra.help.footer}
