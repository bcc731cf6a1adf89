"""Running sums of one log interval, kept as tensors on the device (no host sync per step).

``IntervalStats.add_step`` folds in one vector step of the training environment (N vehicles),
``add_update`` one agent update's metric dict; ``summary`` turns the sums into the interval means
of docs/logging.md (one host sync) and starts a new interval. The sums are part of a checkpoint
(``state_dict``), so a resumed run logs the same numbers as an uninterrupted one.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from etsac.evaluation.metrics import RATE_OUTCOMES
from etsac.sim import Outcome
from etsac.sim.task.reward import REWARD_TERMS

# Per vehicle-step sums, in this order (a checkpoint names them: ``state_dict``'s ``step_keys``).
_STEP_KEYS = ("reward", *REWARD_TERMS, "E_d", "E_r", "clearance")
_SAVED_BEFORE_NAMES = ("reward", "r_o", "r_b", "r_e", "r_f", "r_p", "E_d", "E_r", "clearance")  # unnamed sums
_NUM_OUTCOMES = len(Outcome)


class IntervalStats:
    """Sums over the current log interval. ``device``/``dtype``: those of the environment."""

    def __init__(self, device, dtype=torch.float32):
        self.device = torch.device(device)
        self.dtype = dtype
        self.update_keys: list[str] | None = None
        self.reset()

    def reset(self) -> None:
        zeros = lambda n: torch.zeros(n, dtype=torch.float64, device=self.device)  # noqa: E731
        self.step_sums = zeros(len(_STEP_KEYS))
        self.vehicle_steps = 0
        self.clearance_steps = zeros(())  # vehicle-steps with an obstacle (finite clearance)
        self.episode_sums = zeros(2)  # return, length of finished episodes
        self.outcome_counts = zeros(_NUM_OUTCOMES)
        self.update_sums: torch.Tensor | None = None
        self.updates = 0

    def add_step(self, reward: torch.Tensor, terminated: torch.Tensor, truncated: torch.Tensor, info: dict) -> None:
        """One vector step: reward, terminated, truncated (N,) and the env's info dict."""
        components = info["reward_components"]
        clearance = info["clearance"]  # +inf for a vehicle without obstacles: left out of the mean
        finite = torch.isfinite(clearance)
        self.clearance_steps += finite.sum(dtype=torch.float64)
        clearance = torch.where(finite, clearance, torch.zeros_like(clearance))
        values = torch.stack(
            (
                reward,
                *(components[term] for term in REWARD_TERMS),
                info["E_d"],
                info["E_r"],
                clearance,
            )
        )  # (len(_STEP_KEYS), N)
        self.step_sums += values.sum(dim=1, dtype=torch.float64)
        self.vehicle_steps += reward.shape[0]
        done = (terminated | truncated).to(torch.float64)
        finished = torch.stack((info["episode_return"].to(torch.float64), info["episode_length"].to(torch.float64)))
        self.episode_sums += (finished * done).sum(dim=1)
        self.outcome_counts += (F.one_hot(info["outcome"], _NUM_OUTCOMES).to(torch.float64) * done[:, None]).sum(0)

    def add_update(self, metrics: dict[str, torch.Tensor]) -> None:
        """One agent update's metrics (0-dim tensors)."""
        if self.update_keys is None:
            self.update_keys = list(metrics)
        values = torch.stack([metrics[key].to(torch.float64) for key in self.update_keys])
        self.update_sums = values if self.update_sums is None else self.update_sums + values
        self.updates += 1

    def summary(self) -> dict[str, float | None]:
        """Interval means (``None`` where the interval had nothing to average); then ``reset``."""
        out: dict[str, float | None] = {}
        steps = max(self.vehicle_steps, 1)
        step_means = (self.step_sums / steps).tolist()
        names = {"reward": "env/reward", "E_d": "env/E_d_rate", "E_r": "env/E_r_rate", "clearance": "env/clearance"}
        for key, value in zip(_STEP_KEYS, step_means):
            out[names.get(key, f"env/{key}")] = value if self.vehicle_steps else None
        clearance_steps = float(self.clearance_steps)
        out["env/clearance"] = (
            float(self.step_sums[_STEP_KEYS.index("clearance")]) / clearance_steps if clearance_steps else None
        )
        counts = self.outcome_counts.tolist()
        episodes = sum(counts)
        out["env/episodes"] = episodes
        ret_sum, len_sum = self.episode_sums.tolist()
        out["train/episode_return"] = ret_sum / episodes if episodes else None
        out["train/episode_length"] = len_sum / episodes if episodes else None

        for name, codes in RATE_OUTCOMES.items():  # the outcome table of etsac.evaluate
            out[f"env/{name}_rate"] = sum(counts[int(c)] for c in codes) / episodes if episodes else None
        if self.update_sums is not None and self.updates:
            for key, value in zip(self.update_keys, (self.update_sums / self.updates).tolist()):
                out[key] = value
        self.reset()
        return out

    def state_dict(self) -> dict:
        return {
            "step_sums": self.step_sums.cpu(),
            "step_keys": list(_STEP_KEYS),
            "vehicle_steps": self.vehicle_steps,
            "clearance_steps": self.clearance_steps.cpu(),
            "episode_sums": self.episode_sums.cpu(),
            "outcome_counts": self.outcome_counts.cpu(),
            "update_keys": self.update_keys,
            "update_sums": None if self.update_sums is None else self.update_sums.cpu(),
            "updates": self.updates,
        }

    def load_state_dict(self, state: dict) -> None:
        place = lambda t: None if t is None else t.to(self.device)  # noqa: E731
        saved = dict(zip(state.get("step_keys", _SAVED_BEFORE_NAMES), state["step_sums"].tolist()))
        # by name: a sum this version adds (a new reward term) starts at 0, one it dropped is left out
        self.step_sums = torch.tensor(
            [saved.get(key, 0.0) for key in _STEP_KEYS], dtype=state["step_sums"].dtype, device=self.device
        )
        self.vehicle_steps = state["vehicle_steps"]
        self.clearance_steps = place(
            state.get("clearance_steps", torch.tensor(float(state["vehicle_steps"]), dtype=torch.float64))
        )
        self.episode_sums = place(state["episode_sums"])
        self.outcome_counts = place(state["outcome_counts"])
        self.update_keys = state["update_keys"]
        self.update_sums = place(state["update_sums"])
        self.updates = state["updates"]
