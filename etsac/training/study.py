"""A study: S independent learners of Algorithm 1 in one process (``seeds=[s_1, ..., s_S]``).

Learner k is the single run of seed s_k: its own vehicles (``num_envs`` of them, on the streams
s_k + i), its own replay buffer of capacity B, networks, target networks, optimizer state,
temperature and random generator, learning from its own |D| == B with U updates per step. What the
study shares is the work: the S learners' vehicles are one batch of the simulator, their networks
are stacked along a leading learner dimension (``etsac.agent.StackedSAC``), so one call acts, and
one update updates, all S; their evaluations run as one batch. Learner k draws exactly what the
single run of seed s_k draws, in the same order (``tests/training/test_study.py``).

The loop is the single run's (``etsac.training.loop.train``). Each learner's bookkeeping is a
``LearnerRecord`` writing learner k's run directory ``<study dir>/seed<s_k>/`` exactly as a single
run writes its own (config.yaml with its seed, eval.csv, train.csv, selection.csv, tb/,
checkpoints/latest.pt and best.pt in the single-run format), so ``load_policy``, ``resume=``,
``init_from=``, ``etsac.evaluate sweep=`` and ``etsac.plot curves`` take them as they take a
multirun's jobs. The study directory holds ``study.yaml`` (the seeds and their folders) and
``checkpoints/study.pt``, all learners' checkpoints in one atomically written file, from which
``resume=<study dir>`` continues every learner (the per-learner files may be one checkpoint ahead
after a kill between two writes; the study file never is). File names: ``etsac.run_directory``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from pathlib import Path

import torch
import yaml

from etsac import checkpoint as ckpt
from etsac import run_directory as files
from etsac.agent.stacked_buffer import StackedReplayBuffer
from etsac.agent.stacked_sac import StackedSAC
from etsac.atomic import atomic_torch_save, atomic_write_text
from etsac.sim import make_env
from etsac.training.config import TrainConfig, learning_threshold
from etsac.training.counters import Counters
from etsac.training.diverged import step_or_diverge
from etsac.training.periodic_eval import periodic_evaluations
from etsac.training.record import LearnerParts, LearnerRecord, learner_parts


def learner_config(cfg: TrainConfig, seed: int) -> TrainConfig:
    """The config of a study's learner: the study's, as a single run of ``seed``."""
    return dataclasses.replace(cfg, seed=seed, seeds=None)


def learner_overrides(overrides: Sequence[str], seed: int) -> list[str]:
    """A study's command-line overrides as a single run of ``seed`` would have had them."""
    kept = [o for o in overrides if not o.lstrip("+~").startswith(("seeds=", "seed="))]
    return kept + [f"seed={seed}"]


class Study:
    """S learners (``cfg.seeds``) in ``run_dir``; ``study.train()`` runs them.

    Args:
        cfg: the validated config, ``cfg.seeds`` set. run_dir: the study directory.
        checkpoints: for ``resume=``, the learners' checkpoints (``read_study_checkpoint``'s
            ``learners``), in the order of ``cfg.seeds``.
        initial_agents: for ``init_from=``, the agent each learner starts from, in the order of ``cfg.seeds``.
        overrides: the command-line overrides (each learner's ``.hydra/overrides.yaml`` gets them,
            with ``seed=<its seed>`` for ``seeds=``, so that ``etsac.evaluate sweep=`` groups them).
    """

    def __init__(
        self,
        cfg: TrainConfig,
        run_dir: Path,
        checkpoints: Sequence[dict] | None = None,
        initial_agents: Sequence[dict] | None = None,
        overrides: Sequence[str] = (),
    ):
        self.cfg, self.run_dir, self.device = cfg, Path(run_dir), torch.device(cfg.device)
        self.seeds = list(cfg.seeds)
        learners, n = len(self.seeds), cfg.num_envs
        scenario = cfg.scenario
        # Algorithm 1, lines 2-3, per learner (seeded as its single run), then line 1: the S
        # learners' vehicles in one environment, learner k's on the streams seeds[k] + i.
        self.agent = StackedSAC(scenario.state_dim, scenario.action_dim, cfg.agent, self.seeds, device=self.device)
        if initial_agents is not None and checkpoints is None:
            try:
                self.agent.load_learner_states(list(initial_agents), networks_only=True)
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
            self.device,
        )
        self.learning_threshold = learning_threshold(cfg.agent)  # every learner's D fills alike
        self.learning = False
        self.rows = [slice(k * n, (k + 1) * n) for k in range(learners)]  # learner k's vehicles
        if checkpoints is None:
            self.counters = Counters.new(cfg)  # Algorithm 1, line 5
            self.state = self.env.reset()  # Algorithm 1, lines 8-10, every vehicle
        else:
            self.counters = self._restored_counters(checkpoints)
            self.state = self._load([learner_parts(saved) for saved in checkpoints])
        self.records = [
            LearnerRecord(
                learner_config(cfg, seed),
                self.run_dir / files.learner_folder(seed),
                self.counters,
                checkpoints[k] if checkpoints is not None else None,
                name=f"seed {seed}: ",
            )
            for k, seed in enumerate(self.seeds)
        ]
        self._write_study_file(overrides)
        self.learning_started()

    def _restored_counters(self, checkpoints: Sequence[dict]) -> Counters:
        counters = [Counters.restored(saved, self.cfg) for saved in checkpoints]
        places = {c.same_place() for c in counters}
        if len(places) != 1:
            raise ckpt.CheckpointError(
                f"the learners' checkpoints are at different steps {sorted(places)}; they cannot continue as one study."
            )
        return counters[0]

    def _load(self, parts: list[LearnerParts]) -> torch.Tensor:
        """Put every learner into its checkpoint's states; returns the state (S * N, S_dim)."""
        self.agent.load_learner_states([p.agent for p in parts])
        buffers = [p.buffer is not None for p in parts]
        if all(buffers):
            self.buffer.load_learner_states([p.buffer for p in parts])
        elif any(buffers):
            raise ckpt.CheckpointError("some learners' checkpoints hold their replay buffer and others do not.")
        for k, p in enumerate(parts):
            self.agent.streams.set_state(k, p.rng["cuda"][self.device.index or 0] if self._cuda else p.rng["torch"])
        return self.env.load_vehicle_states([p.env for p in parts])

    @property
    def _cuda(self) -> bool:
        return self.device.type == "cuda"

    def _write_study_file(self, overrides: Sequence[str]) -> None:
        folders = [files.learner_folder(seed) for seed in self.seeds]
        study = {"format": files.STUDY_FORMAT, "seeds": self.seeds, "learners": folders}
        atomic_write_text(self.run_dir / files.STUDY_FILE, yaml.safe_dump(study, sort_keys=False))
        for record in self.records:
            hydra_dir = record.run_dir / files.HYDRA
            hydra_dir.mkdir(parents=True, exist_ok=True)
            atomic_write_text(
                hydra_dir / files.OVERRIDES, yaml.safe_dump(learner_overrides(overrides, record.cfg.seed))
            )

    def train(self) -> dict[str, float]:
        """Algorithm 1 for every learner until C reaches ``total_steps`` (``etsac.training.loop.train``)."""
        from etsac.training.loop import train

        return train(self)

    # ------------------------------------------------------------------ the loop's steps
    def learning_started(self) -> bool:
        """Algorithm 1, line 27, for every learner at once (their D fill alike)."""
        if not self.learning:
            self.learning = len(self.buffer) >= self.learning_threshold
        return self.learning

    def collect_and_learn(self) -> None:
        """One vector step of Algorithm 1 for every learner's vehicles, then U updates of every learner."""
        learners, n, counters = len(self.seeds), self.cfg.num_envs, self.counters
        state = self.state
        # Algorithm 1, lines 12-13, every learner with its own actor and its own noise.
        action = self.agent.act(state.view(learners, n, -1)).reshape(learners * n, -1)
        # Algorithm 1, lines 14-25, all learners' vehicles in one batch.
        next_state, reward, terminated, truncated, info = step_or_diverge(
            self.env, action, self.counters, self.checkpoint_path
        )
        # Algorithm 1, line 26: each learner's transitions into its own D.
        self.buffer.add(
            state.view(learners, n, -1),
            action.view(learners, n, -1),
            reward.view(learners, n),
            info["final_state"].view(learners, n, -1),
            terminated.view(learners, n),
            truncated.view(learners, n),
        )
        for record, rows in zip(self.records, self.rows):
            record.stats.add_step(reward[rows], terminated[rows], truncated[rows], _rows_of(info, rows))
        counters.step += n  # C counts each learner's vehicle-steps
        counters.env_steps += 1
        # Algorithm 1, line 27: if |D| == B (every learner's D fills alike).
        if self.learning or self.learning_started():
            batch_size = self.cfg.agent.batch_size
            for _ in range(self.cfg.agent.updates_per_step):
                batch = self.buffer.sample(batch_size)  # Algorithm 1, line 28, each learner its own
                batch.update(self.agent.update_noise(batch_size))
                metrics = self.agent.update(batch)  # Algorithm 1, lines 29-32, every learner
                names, values = list(metrics), torch.stack(list(metrics.values()))  # (M, S)
                for k, record in enumerate(self.records):
                    record.stats.add_update(dict(zip(names, values[:, k].unbind())))
                counters.updates += 1
        self.state = next_state  # Algorithm 1, line 35

    def evaluate(self, episodes: int, record_obstacles: bool = False) -> list[tuple[dict, object]]:
        """Every learner's ``episodes`` deterministic episodes of its evaluation seed, as one batch."""
        learners, agent, cfg = len(self.seeds), self.agent, self.cfg

        def policy(states: torch.Tensor) -> torch.Tensor:
            return agent.act(states.view(learners, episodes, -1), deterministic=True).reshape(learners * episodes, -1)

        seeds = [cfg.eval_seed_offset + seed for seed in self.seeds]
        return periodic_evaluations(
            policy, cfg.scenario, episodes, seeds, device=self.device, record_obstacles=record_obstacles
        )

    # ------------------------------------------------------------------ checkpoints
    def parameters(self, k: int) -> list[torch.Tensor]:
        """Learner k's networks and temperature (for the NaN/inf check)."""
        return self.agent.learner_parameters(k)

    def parts(self, k: int, with_buffer: bool = False) -> LearnerParts:
        """Learner k's states, as its single run would checkpoint them: its RNG record is a single
        run's, its torch generator (CPU, or the CUDA device's) being learner k's own stream."""
        rng = ckpt.rng_state(self.device)
        own = self.agent.streams.get_state(k)
        if self._cuda:
            rng["cuda"][self.device.index or 0] = own
        else:
            rng["torch"] = own
        buffer = self.buffer.learner_state_dict(k) if with_buffer else None
        agent = self.agent.learner_state_dict(k)
        return LearnerParts(agent, self.env.state_dict(vehicles=self.rows[k]), buffer, rng)

    def checkpoint_path(self) -> Path:
        """The checkpoint a ``resume=`` of this study continues from."""
        return files.study_checkpoint(self.run_dir)

    def save_checkpoint(self) -> dict:
        """Every learner's checkpoints/latest.pt, then all of them in one atomic study.pt."""
        with_buffer = self.cfg.save_buffer
        learners = [
            record.save_latest(self.parts(k, with_buffer), self.parameters(k)) for k, record in enumerate(self.records)
        ]
        study = {"format": files.STUDY_FORMAT, "seeds": self.seeds, "learners": learners}
        atomic_torch_save(study, self.checkpoint_path())
        return study


def _rows_of(info: dict, rows: slice) -> dict:
    """The entries of an ``env.step`` info dict that the interval sums read, for vehicles ``rows``."""
    out = {key: info[key][rows] for key in ("clearance", "E_d", "E_r", "episode_return", "episode_length", "outcome")}
    out["reward_components"] = {key: value[rows] for key, value in info["reward_components"].items()}
    return out
