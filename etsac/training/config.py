"""The root configuration of a training run: the typed schema, its resolvers and its validation.

``TrainConfig`` is the schema Hydra composes ``conf/config.yaml`` against: ``scenario`` is a
``ScenarioConfig`` (etsac/sim/config/scenario.py), ``agent`` a ``SACConfig`` (etsac/agent/config.py), and the
remaining fields describe the run (seed, steps, evaluation, logging, checkpoints). Importing this
module registers the schema in Hydra's ConfigStore; the OmegaConf resolvers the YAML files use are
``etsac.configuration``'s (re-exported here):

- ``${by_dim:${scenario.dim},v2,v3}``: ``v2`` in a 2D scenario, ``v3`` in a 3D one (Table 2 gives
  B, b_s and H0 per dimension), so ``scenario=static3d`` alone switches them while an explicit
  override such as ``agent.batch_size=32`` still wins;
- ``${by_motion:${scenario.layout.num_moving},v_static,v_moving}``: ``v_static`` when the layouts
  have no moving obstacle, ``v_moving`` when they have one or more (``preset=safe`` uses it for the
  two settings it adds on dynamic scenarios only);
- ``${if_set:value,then,otherwise}``: used for the run directory of ``resume=<run dir>``.

Every check raises ``ConfigError`` with one sentence that names the field and the fix.
"""

from __future__ import annotations

import dataclasses
import typing
from dataclasses import dataclass, field
from enum import Enum
from typing import Any

from hydra.core.config_store import ConfigStore
from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from etsac.agent.config import SACConfig
from etsac.configuration import ConfigError, one_sentence  # importing it registers the YAML files' resolvers
from etsac.configuration import by_dim as by_dim
from etsac.configuration import by_motion as by_motion
from etsac.configuration import if_set as if_set
from etsac.finite import non_finite
from etsac.sim.config.scenario import ScenarioConfig

# What ranks best.pt in the selection evaluations (``select_metric``): the share of episodes that
# reach the target, or that reach it without a step inside an unsafe area (the paper's "safe").
SELECT_METRICS = ("success", "safe_success")


@dataclass
class TrainConfig:
    """One training run (schema of ``conf/config.yaml``). Units: steps are vehicle-steps (C).

    ``total_steps`` is C_max of Algorithm 1 (the paper does not give it: an open point).
    ``num_envs`` vehicles are stepped together; each vector step adds ``num_envs`` to C.
    ``eval_every``, ``log_every`` and ``checkpoint_every`` are in units of C.
    """

    scenario: ScenarioConfig = field(default_factory=ScenarioConfig)
    agent: SACConfig = field(default_factory=SACConfig)
    preset: str = "paper"  # the name of the preset the run was composed with (for the record)
    task: str = "paper"  # the name of the task variant (conf/task/): paper or corridor (for the record)
    seed: int = 0
    seeds: list[int] | None = None  # a study: one independent learner per seed, in one process (etsac.training.study)
    device: str = "cpu"  # "cpu", "cuda" or "cuda:<index>": env, buffer and agent all live there
    num_envs: int = 1  # N vehicles stepped together (Algorithm 1 has N = 1)
    total_steps: int = 150_000  # C_max, in vehicle-steps
    max_minutes: float = 0.0  # wall-clock budget of the run (across resumes), minutes; 0: none
    eval_every: int = 1_000  # steps between evaluations (paper: 1,000 in 2D, 3,000 in 3D)
    eval_episodes: int = 10  # episodes per evaluation (paper: 10), run as one batch
    eval_seed_offset: int = 10_000_000  # evaluation layouts use the seed stream seed + this
    select_episodes: int = 200  # episodes that choose best.pt at every checkpoint; 0: best periodic return
    select_metric: str = "success"  # what ranks best.pt on them: "success" or "safe_success" (ties: mean return)
    log_every: int = 1_000  # steps between train/loss/sac/env/perf logs and the NaN check
    checkpoint_every: int = 10_000  # steps between checkpoints/latest.pt writes
    save_buffer: bool = False  # also put the replay buffer into latest.pt (exact resume)
    resume: str | None = (
        None  # a run directory to continue from its checkpoints/latest.pt; "auto": this job's own, if it holds a run
    )
    init_from: str | None = None  # a checkpoint, run directory or study (seed by seed): its networks start this run
    torch_threads: int = 1  # torch intra-op threads of this job
    compile_env: bool = (
        True  # the simulator's step through torch.compile (same maths, tested equal; pays from N = 1 on)
    )
    tensorboard: bool = True  # write TensorBoard events under tb/
    figure_every: int = 10  # a trajectory figure every k-th evaluation (0: never)
    progress: bool = True  # print progress (an updating line on a terminal, else plain lines)
    progress_interval_s: float = 30.0  # seconds between plain progress lines off a terminal

    def validate(self) -> TrainConfig:
        """Range checks of the run fields, then of ``scenario`` and ``agent``; returns ``self``."""

        def need(ok: bool, message: str) -> None:
            if not ok:
                raise ConfigError(message)

        try:
            self.scenario.validate()
            self.agent.validate()
        except ValueError as err:
            raise ConfigError(str(err)) from None
        run_fields = dataclasses.replace(self, scenario=None, agent=None)  # the run's own settings (the others: above)
        bad = non_finite(run_fields)  # NaN and +-inf are refused in every float setting
        need(bad is None, f"{bad[0]} must be a finite number, got {bad[1]}." if bad else "")
        need(self.seed >= 0, f"seed must be a non-negative integer, got {self.seed}.")
        if self.seeds is not None:
            seeds = list(self.seeds)
            need(
                len(seeds) >= 1, "seeds must list at least one seed, e.g. seeds=[0,1,2] (or drop it for a single run)."
            )
            need(all(s >= 0 for s in seeds), f"seeds must be non-negative integers, got {seeds}.")
            repeated = sorted({s for s in seeds if seeds.count(s) > 1})
            need(
                not repeated,
                f"seeds lists {', '.join(map(str, repeated))} more than once; each learner needs a seed "
                f"of its own, e.g. seeds=[0,1,2].",
            )
        device = self.device
        need(
            device == "cpu" or device == "cuda" or (device.startswith("cuda:") and device[5:].isdigit()),
            f"device must be 'cpu', 'cuda' or 'cuda:<index>', got '{device}'.",
        )
        for name in (
            "num_envs",
            "total_steps",
            "eval_every",
            "eval_episodes",
            "log_every",
            "checkpoint_every",
            "torch_threads",
        ):
            value = getattr(self, name)
            need(value >= 1, f"{name} must be a positive integer, got {value}.")
        need(
            not self.agent.cuda_graph or device.startswith("cuda"),
            f"agent.cuda_graph=true needs device=cuda (got device={device}); set device=cuda or "
            f"agent.cuda_graph=false.",
        )
        need(
            not (self.resume and self.init_from),
            "resume and init_from cannot be combined: resume continues a run "
            "as it was, init_from starts a new run from another run's networks; drop one of them.",
        )
        need(
            self.max_minutes >= 0,
            f"max_minutes must be 0 (no budget) or a positive number of minutes, got {self.max_minutes}.",
        )
        need(
            self.select_episodes >= 0,
            f"select_episodes must be 0 (choose best.pt on the periodic evaluation's "
            f"return) or a positive number of episodes, got {self.select_episodes}.",
        )
        need(
            self.select_metric in SELECT_METRICS,
            f"select_metric must be one of {', '.join(SELECT_METRICS)} "
            f"(the share of selection episodes that reach the target, or reach it without entering an unsafe "
            f"area), got '{self.select_metric}'.",
        )
        need(
            self.select_episodes > 0 or self.select_metric == "success",
            f"select_metric={self.select_metric} ranks "
            f"the selection evaluations, which select_episodes=0 turns off; set select_episodes to a positive number.",
        )
        need(self.eval_seed_offset >= 0, f"eval_seed_offset must be non-negative, got {self.eval_seed_offset}.")
        need(self.figure_every >= 0, f"figure_every must be 0 (never) or positive, got {self.figure_every}.")
        need(self.progress_interval_s > 0, f"progress_interval_s must be positive, got {self.progress_interval_s}.")
        starts = learning_threshold(self.agent)
        need(
            bool(self.resume) or self.total_steps >= starts,
            (  # a resume is checked against the run's own config
                f"total_steps={self.total_steps} ends before the first update: learning starts once the replay buffer "
                f"holds {starts} transitions ("
                + (
                    f"agent.learning_starts={self.agent.learning_starts}"
                    if self.agent.learning_starts
                    else f"agent.buffer_capacity={self.agent.buffer_capacity}, the paper's |D| == B"
                )
                + f"); raise total_steps to at least {starts}, or let a short run learn sooner with "
                f"agent.learning_starts=<n> (e.g. agent.learning_starts={max(1, min(1000, self.total_steps // 2))})."
            ),
        )
        need(
            self.num_envs <= self.agent.buffer_capacity,
            f"num_envs ({self.num_envs}) must not exceed agent.buffer_capacity ({self.agent.buffer_capacity}).",
        )
        return self


def learning_threshold(agent) -> int:
    """|D| at which learning starts (Algorithm 1, line 27): B when ``agent.learning_starts`` = 0
    (the paper's |D| == B), else ``learning_starts``; ``agent`` is a ``SACConfig`` or anything with
    its ``learning_starts`` and ``buffer_capacity``. The one place this rule is written."""
    return agent.learning_starts or agent.buffer_capacity


# Fields a resumed run may change (they do not alter what is learnt); anything else is refused.
RESUMABLE_FIELDS = (
    "total_steps",
    "max_minutes",
    "checkpoint_every",
    "select_episodes",
    "select_metric",
    "save_buffer",
    "torch_threads",
    "compile_env",
    "device",
    "tensorboard",
    "figure_every",
    "progress",
    "progress_interval_s",
)

ConfigStore.instance().store(name="train_schema", node=TrainConfig)


def train_config(cfg: DictConfig | dict) -> TrainConfig:
    """Resolve and type-check a composed config and validate its ranges.

    Raises ``ConfigError`` with one sentence (a bad value, an unknown key, a failed resolver).
    """
    if isinstance(cfg, dict):
        cfg = OmegaConf.create(cfg)
    _reject_unknown_keys(OmegaConf.to_container(cfg, resolve=False), TrainConfig, "")
    try:
        schema = OmegaConf.structured(TrainConfig)
        merged = OmegaConf.merge(schema, cfg)
        OmegaConf.resolve(merged)
        typed = OmegaConf.to_object(merged)
    except ConfigError:
        raise
    except OmegaConfBaseException as err:
        raise ConfigError(one_sentence(err)) from None
    return typed.validate()


def _reject_unknown_keys(values: dict, schema: type, prefix: str) -> None:
    """Hydra's ``+key=value`` can add a key the schema lacks; refuse it instead of ignoring it."""
    hints = typing.get_type_hints(schema)
    for key, value in values.items():
        name = f"{prefix}{key}"
        if key not in hints:
            raise ConfigError(
                f"{name} is not a configuration field; check its spelling "
                f"(the fields of {prefix.rstrip('.') or 'the root config'} are: {', '.join(hints)})."
            )
        if dataclasses.is_dataclass(hints[key]) and isinstance(value, dict):
            _reject_unknown_keys(value, hints[key], f"{name}.")


def config_to_dict(cfg: TrainConfig) -> dict:
    """The resolved config as plain Python values (enums by their string value, tuples as lists)."""

    def plain(value: Any) -> Any:
        if dataclasses.is_dataclass(value):
            return {f.name: plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
        if isinstance(value, Enum):
            return value.value
        if isinstance(value, (list, tuple)):
            return [plain(v) for v in value]
        return value

    return plain(cfg)


def config_from_dict(values: dict) -> TrainConfig:
    """Rebuild a validated ``TrainConfig`` from ``config_to_dict`` output (e.g. from a checkpoint)."""
    return train_config(OmegaConf.create(values))


def config_yaml(cfg: TrainConfig) -> str:
    """The resolved config as YAML text."""
    return OmegaConf.to_yaml(OmegaConf.create(config_to_dict(cfg)))
