"""The explicit state of N vehicles' running episodes (in the spirit of gymnax / brax env states), and
its saved form: tensors by name, the scene by field, the moving obstacle slots.

Everything a step depends on besides the scenario's constants and the stream keys (functions of the
stream seeds, ``etsac.sim.rng``) and the disturbance conditions (``etsac.sim.disturbances.process``).
"""

from __future__ import annotations

import dataclasses

import torch

from etsac.sim.layouts.scene import Scene


@dataclasses.dataclass
class EpisodeState:
    """The running episodes of N vehicles (every tensor has one row per vehicle).

    Attributes:
        eta, nu: (N, 5|3) poses and body velocities, stored column-major (the layout every step
            returns, so that the compiled step sees the same strides at every call).
        step_count: (N,) int64 steps taken in the current episode.
        episode: (N,) int64 episodes started per vehicle (-1 before the first reset).
        latched: (N, 2) the event flags so far, with ``sensing.event_flags = latched``.
        known: (N, K) bool, the static obstacle slots detected in the episode (``sensing.obstacle_memory``).
        episode_return: (N,) the return of the episode so far.
        rho_target: (N,) the distance to the target that r_p measures after the last step, m (with
            ``reward.progress_credit=record`` the least one of the episode so far).
        state: (N, S) the current state s, ``None`` before the first reset; with ``sensing.history`` the
            stacked state, which holds the history the next state is built from (``etsac.sim.sensing.history``).
        scene: the obstacles and targets, ``None`` before the first reset.
        moving_slots: the obstacle slots that hold a moving obstacle in some vehicle.
    """

    eta: torch.Tensor
    nu: torch.Tensor
    step_count: torch.Tensor
    episode: torch.Tensor
    latched: torch.Tensor
    known: torch.Tensor
    episode_return: torch.Tensor
    rho_target: torch.Tensor
    state: torch.Tensor | None = None
    scene: Scene | None = None
    moving_slots: list[int] = dataclasses.field(default_factory=list)

    @classmethod
    def empty(cls, num_envs: int, pose_dim: int, slots: int, dtype, device) -> EpisodeState:
        """N vehicles before their first reset."""
        eta = torch.zeros(pose_dim, num_envs, dtype=dtype, device=device).T  # column-major
        return cls(
            eta=eta,
            nu=torch.zeros_like(eta),
            step_count=torch.zeros(num_envs, dtype=torch.int64, device=device),
            episode=torch.full((num_envs,), -1, dtype=torch.int64, device=device),
            latched=torch.zeros(num_envs, 2, dtype=dtype, device=device),
            known=torch.zeros(num_envs, slots, dtype=torch.bool, device=device),
            episode_return=torch.zeros(num_envs, dtype=dtype, device=device),
            rho_target=torch.zeros(num_envs, dtype=dtype, device=device),
        )


# The saved tensors, by name; a saved state must hold the first seven (older ones lack known and rho_target).
TENSORS = ("eta", "nu", "step_count", "episode", "state", "latched", "episode_return", "known", "rho_target")
REQUIRED = TENSORS[:7]
# Environment states saved before EpisodeState held its attributes by these names, and constants of the
# scenario and the stream seeds among them (stream keys, tau_max, ...): those are dropped on load.
_OLD_NAMES = {"_latched": "latched", "_known": "known", "_return": "episode_return", "_rho_target": "rho_target"}


def upgraded(saved: dict) -> dict:
    """A saved environment state in today's names: one written before ``EpisodeState`` (its tensors
    under the old attribute names, ``plain["_moving_slots"]``) is mapped to them; others pass as they are."""
    plain = saved.get("plain", {})
    if "_moving_slots" not in plain and "_return" not in saved.get("tensors", {}):
        return saved
    tensors = {_OLD_NAMES.get(name, name): value for name, value in saved["tensors"].items()}
    return {
        **saved,
        "tensors": {name: value for name, value in tensors.items() if name in TENSORS},
        "plain": {"moving_slots": list(plain.get("_moving_slots", []))},
    }


def saved_state(state: EpisodeState, rows: slice) -> dict:
    """The ``tensors``, ``scene`` and ``plain`` parts of the saved state of vehicles ``rows``, as CPU copies."""
    return {
        "tensors": {name: getattr(state, name)[rows].detach().cpu().clone() for name in TENSORS},
        "scene": {f.name: getattr(state.scene, f.name)[rows].detach().cpu().clone() for f in dataclasses.fields(Scene)},
        "plain": {"moving_slots": list(state.moving_slots)},
    }


def vehicle_rows(vehicle_seeds: torch.Tensor, vehicles: slice | None, seed: int) -> tuple[slice, int, int]:
    """The rows, count and first seed of the vehicles a ``state_dict(vehicles=...)`` saves: all, or
    a non-empty slice of vehicles with consecutive seeds."""
    if vehicles is None:
        return slice(None), vehicle_seeds.numel(), seed
    chosen = vehicle_seeds[vehicles]
    count = chosen.numel()
    if count == 0 or not torch.equal(chosen, chosen[0] + torch.arange(count, device=chosen.device)):
        raise ValueError(
            f"state_dict(vehicles=...) needs a non-empty slice of vehicles with consecutive seeds, "
            f"got seeds {chosen.tolist()}."
        )
    return vehicles, count, int(chosen[0])


def check_vehicle_states(states: list[dict], scenario: str, vehicle_seeds: torch.Tensor) -> None:
    """Refuse saved states (of consecutive groups of vehicles) that are not, in order, the vehicles of
    an environment of scenario ``scenario`` with stream seeds ``vehicle_seeds`` (N,)."""
    start = 0
    for saved in states:
        expected = vehicle_seeds[start : start + saved["num_envs"]]
        if saved["scenario"] != scenario or not torch.equal(
            expected.cpu(), saved["seed"] + torch.arange(saved["num_envs"])
        ):
            raise ValueError(
                f"the saved environment (scenario {saved['scenario']}, seed {saved['seed']}, "
                f"{saved['num_envs']} vehicles) is not vehicles {start}.. of this one."
            )
        start += saved["num_envs"]
    if start != vehicle_seeds.numel():
        raise ValueError(f"the saved environments hold {start} vehicles, this one {vehicle_seeds.numel()}.")


def joined_states(states: list[dict], seed: int) -> dict:
    """Saved states of consecutive groups of vehicles (``upgraded``) joined into one of them all."""
    joined = {"scenario": states[0]["scenario"], "num_envs": 0, "seed": seed, "tensors": {}, "scene": {}}
    if "conditions" in states[0]:
        joined["conditions"] = {}
    moving = set()
    for saved in states:
        joined["num_envs"] += saved["num_envs"]
        for group in ("tensors", "scene", "conditions"):
            for name, value in saved.get(group, {}).items():
                have = joined[group].get(name)
                joined[group][name] = torch.cat([have, value]) if have is not None else value
        moving |= set(saved["plain"]["moving_slots"])
    joined["plain"] = {"moving_slots": sorted(moving)}
    return joined


def load_into(state: EpisodeState, saved: dict, placed, max_steps: int = 0) -> None:
    """Put ``state`` into the ``saved`` one (``upgraded``); ``placed`` puts a saved tensor on the
    environment's device and dtype. A scene saved before scenes held a step limit gets ``max_steps``."""
    missing = [name for name in REQUIRED if name not in saved["tensors"]]
    if missing:
        raise ValueError(f"the saved environment state lacks {', '.join(missing)}.")
    for name, value in saved["tensors"].items():
        setattr(state, name, placed(value))
    scene = dict(saved["scene"])
    if "step_limit" not in scene:
        scene["step_limit"] = torch.full((scene["start_eta"].shape[0],), max_steps, dtype=torch.int64)
    state.scene = Scene(**{name: placed(value) for name, value in scene.items()})
    state.moving_slots = list(saved["plain"].get("moving_slots", state.moving_slots))
