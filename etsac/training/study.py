"""A study: S independent learners of Algorithm 1 in one process (``seeds=[s_1, ..., s_S]``).

Learner k is the single run of seed s_k: its own vehicles (``num_envs`` of them, on the streams
s_k + i), its own replay buffer of capacity B, networks, target networks, optimizer state,
temperature and random generator, learning from its own |D| == B with U updates per step. What the
study shares is the work: the S learners' vehicles are one batch of the simulator, their networks
are stacked along a leading learner dimension (``etsac.agent.StackedSAC``), so one call acts, and
one update updates, all S; their evaluations run as one batch. Learner k draws exactly what the
single run of seed s_k draws, in the same order (``tests/training/test_study.py``).

The loop is ``Workspace``'s (Algorithm 1, lines 7-37); this class supplies its steps for S
learners. Each learner's bookkeeping is a ``LearnerRecord``, a ``Workspace`` whose environment,
agent and buffer are views of learner k's part of the shared ones: it writes learner k's run
directory ``<study dir>/seed<s_k>/`` exactly as a single run writes its own (config.yaml with its
seed, eval.csv, train.csv, selection.csv, tb/, checkpoints/latest.pt and best.pt in the single-run
format), so ``load_policy``, ``resume=``, ``init_from=``, ``etsac.evaluate sweep=`` and
``etsac.plot curves`` take them as they take a multirun's jobs.

The study directory holds ``study.yaml`` (the seeds and their folders) and
``checkpoints/study.pt``, all learners' checkpoints in one atomically written file, from which
``resume=<study dir>`` continues every learner (the per-learner files may be one checkpoint
ahead after a kill between two writes; the study file never is).
"""

from __future__ import annotations

import dataclasses
import logging
from collections.abc import Sequence
from pathlib import Path

import torch
import yaml

from etsac import checkpoint as ckpt
from etsac import run_directory as files
from etsac.agent.stacked_buffer import StackedReplayBuffer
from etsac.agent.stacked_sac import StackedSAC
from etsac.atomic import atomic_torch_save, atomic_write_text
from etsac.run_directory import STUDY_FORMAT, learner_folder
from etsac.sim import make_env
from etsac.training.config import TrainConfig
from etsac.training.periodic_eval import periodic_evaluations
from etsac.training.workspace import Workspace

log = logging.getLogger(__name__)


def learner_config(cfg: TrainConfig, seed: int) -> TrainConfig:
    """The config of a study's learner: the study's, as a single run of ``seed``."""
    return dataclasses.replace(cfg, seed=seed, seeds=None)


def learner_overrides(overrides: Sequence[str], seed: int) -> list[str]:
    """A study's command-line overrides as a single run of ``seed`` would have had them."""
    kept = [o for o in overrides if not o.lstrip("+~").startswith(("seeds=", "seed="))]
    return kept + [f"seed={seed}"]


# --- learner k's part of the shared environment, agent and buffer --------------------------------


class _AgentView:
    def __init__(self, study: StudyWorkspace, k: int):
        self.study, self.k = study, k

    def state_dict(self) -> dict:
        return self.study.agent.learner_state_dict(self.k)

    def load_state_dict(self, state: dict) -> None:
        self.study.pending["agent"][self.k] = state


class _EnvView:
    def __init__(self, study: StudyWorkspace, k: int):
        self.study, self.k = study, k
        n = study.cfg.num_envs
        self.rows = slice(k * n, (k + 1) * n)

    def state_dict(self) -> dict:
        return self.study.env.state_dict(vehicles=self.rows)

    def load_state_dict(self, saved: dict) -> None:
        self.study.pending["env"][self.k] = saved


class _BufferView:
    def __init__(self, study: StudyWorkspace, k: int):
        self.study, self.k = study, k

    def __len__(self) -> int:
        return len(self.study.buffer)

    @property
    def full(self) -> bool:
        return self.study.buffer.full

    def state_dict(self) -> dict:
        return self.study.buffer.learner_state_dict(self.k)

    def load_state_dict(self, state: dict) -> None:
        self.study.pending["buffer"][self.k] = state


class LearnerRecord(Workspace):
    """The bookkeeping of learner k of a study: a ``Workspace`` on views of its part of the
    study's environment, agent and buffer, writing ``run_dir`` as a single run would."""

    def __init__(self, study: StudyWorkspace, k: int, cfg: TrainConfig, run_dir: Path, checkpoint: dict | None):
        self.study, self.k = study, k
        super().__init__(cfg, run_dir, checkpoint)
        self.name = f"seed {cfg.seed}: "

    def _build(self, initial_agent: dict | None) -> None:
        self.env = _EnvView(self.study, self.k)
        self.agent = _AgentView(self.study, self.k)
        self.buffer = _BufferView(self.study, self.k)

    def _first_state(self) -> None:
        return None

    def _parameter_tensors(self) -> list[torch.Tensor]:
        return self.study.agent.learner_parameters(self.k)

    def _rng_state(self) -> dict:
        """A single run's RNG record, its torch generator (CPU, or the CUDA device's) being learner k's."""
        state = ckpt.rng_state(self.device)
        own = self.study.agent.streams.get_state(self.k)
        if self.device.type == "cuda":
            state["cuda"][self.device.index or 0] = own
        else:
            state["torch"] = own
        return state

    def _set_rng_state(self, state: dict) -> None:
        own = state["cuda"][self.device.index or 0] if self.device.type == "cuda" else state["torch"]
        self.study.pending["rng"][self.k] = own


# --- the study ---------------------------------------------------------------------------------


class StudyWorkspace(Workspace):
    """S learners (``cfg.seeds``) in ``run_dir``; ``Workspace.train`` runs them.

    Args:
        cfg: the validated config, ``cfg.seeds`` set. run_dir: the study directory.
        checkpoints: for ``resume=``, the learners' checkpoints (``read_study_checkpoint``'s
            ``learners``), in the order of ``cfg.seeds``.
        initial_agent: for ``init_from=``, the agent every learner starts from.
        overrides: the command-line overrides (each learner's ``.hydra/overrides.yaml`` gets them,
            with ``seed=<its seed>`` for ``seeds=``, so that ``etsac.evaluate sweep=`` groups them).
    """

    def __init__(
        self,
        cfg: TrainConfig,
        run_dir: Path,
        checkpoints: Sequence[dict] | None = None,
        initial_agent: dict | None = None,
        overrides: Sequence[str] = (),
    ):
        self.cfg = cfg
        self.run_dir = Path(run_dir)
        self.checkpoint_dir = files.checkpoints_dir(self.run_dir)
        self.device = torch.device(cfg.device)
        self.name = ""
        self.seeds = list(cfg.seeds)
        learners, n = len(self.seeds), cfg.num_envs
        scenario = cfg.scenario
        # Algorithm 1, lines 2-3, per learner (seeded as its single run), then line 1: the S
        # learners' vehicles in one environment, learner k's on the streams seeds[k] + i.
        self.agent = StackedSAC(scenario.state_dim, scenario.action_dim, cfg.agent, self.seeds, device=self.device)
        if initial_agent is not None and checkpoints is None:
            try:
                self.agent.load_learner_states([initial_agent] * learners, networks_only=True)
            except ValueError as err:
                raise ckpt.CheckpointError(f"init_from={cfg.init_from} cannot start this run: {err}.") from None
        vehicle_seeds = [seed + i for seed in self.seeds for i in range(n)]
        self.env = make_env(
            scenario, learners * n, device=self.device, seed=self.seeds[0], seeds=vehicle_seeds, compile=cfg.compile_env
        )
        # Algorithm 1, line 4: each learner's D, empty.
        self.buffer = StackedReplayBuffer(
            learners,
            cfg.agent.buffer_capacity,
            self.env.state_dim,
            self.env.action_dim,
            self.agent.streams,
            device=self.device,
        )
        self.pending: dict[str, list] = {part: [None] * learners for part in ("agent", "env", "buffer", "rng")}
        self.records = [
            LearnerRecord(
                self,
                k,
                learner_config(cfg, seed),
                self.run_dir / learner_folder(seed),
                checkpoints[k] if checkpoints is not None else None,
            )
            for k, seed in enumerate(self.seeds)
        ]
        if checkpoints is None:
            self.state = self.env.reset()  # Algorithm 1, lines 8-10, every vehicle
        else:
            self.state = self._restore_learners()
        first = self.records[0]
        self.step, self.env_steps, self.updates = first.step, first.env_steps, first.updates
        self.next_eval, self.next_log, self.next_checkpoint = first.next_eval, first.next_log, first.next_checkpoint
        self.evaluations, self.last_eval_step = first.evaluations, first.last_eval_step
        self.last_eval = _mean([r.last_eval for r in self.records]) if first.last_eval else {}
        self.last_selection = dict(first.last_selection)
        self.last_checkpoint_step = first.last_checkpoint_step
        self.stats = first.stats  # every learner's interval has as many vehicle-steps
        self.start_step = self.step
        self.stop_signal = None
        self._signals = None
        self.finished = False
        self._write_study_file(overrides)

    def _write_study_file(self, overrides: Sequence[str]) -> None:
        study = {"format": STUDY_FORMAT, "seeds": self.seeds, "learners": [learner_folder(seed) for seed in self.seeds]}
        atomic_write_text(self.run_dir / files.STUDY_FILE, yaml.safe_dump(study, sort_keys=False))
        for record in self.records:
            hydra_dir = record.run_dir / files.HYDRA
            hydra_dir.mkdir(parents=True, exist_ok=True)
            atomic_write_text(
                hydra_dir / files.OVERRIDES, yaml.safe_dump(learner_overrides(overrides, record.cfg.seed))
            )

    def _restore_learners(self) -> torch.Tensor:
        """Apply the learners' checkpoints, which their records' ``_restore`` handed over."""
        steps = {(r.step, r.env_steps, r.updates) for r in self.records}
        if len(steps) != 1:
            raise ckpt.CheckpointError(
                f"the learners' checkpoints are at different steps {sorted(steps)}; they cannot continue as one study."
            )
        self.agent.load_learner_states(self.pending["agent"])
        buffers = [b is not None for b in self.pending["buffer"]]
        if all(buffers):
            self.buffer.load_learner_states(self.pending["buffer"])
        elif any(buffers):
            raise ckpt.CheckpointError("some learners' checkpoints hold their replay buffer and others do not.")
        for k, state in enumerate(self.pending["rng"]):
            self.agent.streams.set_state(k, state)
        return self.env.load_vehicle_states(self.pending["env"])

    # ------------------------------------------------------------------ the loop's steps
    def _sync(self) -> None:
        """The shared counters into every learner's record."""
        for record in self.records:
            record.step, record.env_steps, record.updates = self.step, self.env_steps, self.updates

    def wall_time(self) -> float:
        return self.records[0].wall_time()

    def collect_and_learn(self) -> None:
        """One vector step of Algorithm 1 for every learner's vehicles, then U updates of every learner."""
        learners, n = len(self.seeds), self.cfg.num_envs
        state = self.state
        # Algorithm 1, lines 12-13, every learner with its own actor and its own noise.
        action = self.agent.act(state.view(learners, n, -1)).reshape(learners * n, -1)
        # Algorithm 1, lines 14-25, all learners' vehicles in one batch.
        next_state, reward, terminated, truncated, info = self.step_env(action)
        # Algorithm 1, line 26: each learner's transitions into its own D.
        self.buffer.add(
            state.view(learners, n, -1),
            action.view(learners, n, -1),
            reward.view(learners, n),
            info["final_state"].view(learners, n, -1),
            terminated.view(learners, n),
            truncated.view(learners, n),
        )
        for k, record in enumerate(self.records):
            rows = slice(k * n, (k + 1) * n)
            record.stats.add_step(reward[rows], terminated[rows], truncated[rows], _rows_of(info, rows))
        self.step += n  # C counts each learner's vehicle-steps
        self.env_steps += 1
        # Algorithm 1, line 27: if |D| == B (every learner's D fills alike).
        if self.learning_started():
            batch_size = self.cfg.agent.batch_size
            for _ in range(self.cfg.agent.updates_per_step):
                batch = self.buffer.sample(batch_size)  # Algorithm 1, line 28, each learner its own
                batch.update(self.agent.update_noise(batch_size))
                metrics = self.agent.update(batch)  # Algorithm 1, lines 29-32, every learner
                names, values = list(metrics), torch.stack(list(metrics.values()))  # (M, S)
                for k, record in enumerate(self.records):
                    record.stats.add_update(dict(zip(names, values[:, k].unbind())))
                self.updates += 1
        self.state = next_state  # Algorithm 1, line 35

    def _policy(self, episodes: int):
        learners, agent = len(self.seeds), self.agent

        def policy(states: torch.Tensor) -> torch.Tensor:
            return agent.act(states.view(learners, episodes, -1), deterministic=True).reshape(learners * episodes, -1)

        return policy

    def evaluate_now(self, progress=None) -> dict[str, float]:
        """Every learner's periodic evaluation (Sec. 4) as one batch; each logged in its own run."""
        cfg = self.cfg
        figure_due = self.records[0].figure_due()
        results = periodic_evaluations(
            self._policy(cfg.eval_episodes),
            cfg.scenario,
            cfg.eval_episodes,
            [cfg.eval_seed_offset + seed for seed in self.seeds],
            device=self.device,
            record_obstacles=figure_due,
        )
        self._sync()
        for record, (summary, episodes) in zip(self.records, results):
            record.record_evaluation(summary, episodes, figure_due)
        first = self.records[0]
        self.evaluations, self.next_eval, self.last_eval_step = first.evaluations, first.next_eval, self.step
        self.last_eval = _mean([summary for summary, _ in results])
        if progress is not None and cfg.progress:
            progress.update(self.step, eval_return=self.last_eval["return_mean"])
        return self.last_eval

    def select_best(self) -> None:
        """Every learner's selection evaluation of best.pt, as one batch."""
        cfg = self.cfg
        if cfg.select_episodes == 0:
            return
        results = periodic_evaluations(
            self._policy(cfg.select_episodes),
            cfg.scenario,
            cfg.select_episodes,
            [cfg.eval_seed_offset + seed for seed in self.seeds],
            device=self.device,
        )
        self._sync()
        for record, (summary, _) in zip(self.records, results):
            record.record_selection(summary)
        self.last_selection = dict(self.records[0].last_selection)
        self.last_selection.update(_mean([r.last_selection for r in self.records]))

    def log_interval(self) -> None:
        self._sync()
        for record in self.records:
            record.log_interval()
        self.next_log = self.records[0].next_log

    def save_checkpoint(self) -> dict:
        """Every learner's checkpoints/latest.pt, then all of them in one atomic study.pt."""
        self._sync()
        for record in self.records:
            record.finished = self.finished
        learners = [record.save_checkpoint() for record in self.records]
        study = {"format": STUDY_FORMAT, "seeds": self.seeds, "learners": learners}
        atomic_torch_save(study, self.checkpoint_path())
        self.last_checkpoint_step = self.step
        self.next_checkpoint = self.records[0].next_checkpoint
        return study

    def checkpoint_path(self) -> Path:
        return files.study_checkpoint(self.run_dir)

    def log_hparams(self) -> None:
        for record in self.records:
            record.log_hparams()

    def close_logs(self) -> None:
        for record in self.records:
            record.logger.close()

    def _parameter_tensors(self) -> list[torch.Tensor]:
        return [t for k in range(len(self.seeds)) for t in self.agent.learner_parameters(k)]


def _rows_of(info: dict, rows: slice) -> dict:
    """The entries of an ``env.step`` info dict that the interval sums read, for vehicles ``rows``."""
    out = {key: info[key][rows] for key in ("clearance", "E_d", "E_r", "episode_return", "episode_length", "outcome")}
    out["reward_components"] = {key: value[rows] for key, value in info["reward_components"].items()}
    return out


def _mean(summaries: Sequence[dict]) -> dict[str, float]:
    """The mean over learners of each numeric entry their summaries share (what a sweeper sees)."""
    keys = [key for key in summaries[0] if all(isinstance(s.get(key), (int, float)) for s in summaries)]
    return {key: sum(float(s[key]) for s in summaries) / len(summaries) for key in keys}
