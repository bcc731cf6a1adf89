"""Every vehicle's next random layout and first state, drawn ahead in large batches.

Drawing a layout costs a few hundred small tensor operations however many vehicles it is drawn
for, so drawing it for the handful of vehicles that finish in one step is mostly overhead. The
queue therefore holds, for every vehicle, the layout of its *next* episode together with that
episode's first observation, and redraws the used entries in one batch once enough of them are
used (or at once when a vehicle needs an entry that is not ready). Layouts depend only on a
vehicle's seed and episode index (``etsac.sim.rng``), so drawing them early changes nothing: the
results are identical to drawing each one when it is needed. The same holds for everything else
drawn once per episode (``episode_draws``: the disturbance conditions and the sensor error
magnitudes, when they are on), which the queue draws in the same batches, and for what is computed
from each layout once (``layout_fields``: the free-path distance field of ``reward.progress_distance=path``).
"""

from __future__ import annotations

import torch

from etsac.sim.config.memory_layout import assign_rows, rows
from etsac.sim.config.scenario import ScenarioConfig
from etsac.sim.layouts.random_layouts import sample_scenes
from etsac.sim.layouts.scene import Scene


class NextEpisodes:
    """Prefetched next-episode layouts of N vehicles.

    Args:
        cfg: the scenario. keys: (N,) int64 stream keys of the vehicles.
        first_observation: ``f(ids, scene, episode, draws) -> (state (M, S), flags (M, 2))``, the
            first state of episode ``episode`` (M,) of vehicles ``ids`` in ``scene``.
        batch: redraw once at least this many entries are used.
        episode_draws: ``g(ids, episode) -> dict`` of what else episode ``episode`` (M,) of
            vehicles ``ids`` draws at its start: each value an (M, ...) tensor or a dataclass of
            them (``None``: nothing).
        layout_fields: ``h(scene) -> dict`` of (M, ...) tensors computed from the M layouts of
            ``scene`` once, handed out with ``episode_draws`` (``None``: nothing).
    """

    def __init__(
        self,
        cfg: ScenarioConfig,
        keys: torch.Tensor,
        first_observation,
        dtype,
        batch: int,
        episode_draws=None,
        layout_fields=None,
    ):
        self.cfg, self.keys, self.dtype = cfg, keys, dtype
        self.first_observation = first_observation
        self.episode_draws = episode_draws or (lambda ids, episode: {})
        self.layout_fields = layout_fields or (lambda scene: {})
        self.batch = max(1, batch)
        self.for_episode = torch.full_like(keys, -1)  # episode index each entry was drawn for
        self.scene: Scene | None = None
        self.state: torch.Tensor | None = None
        self.flags: torch.Tensor | None = None
        self.draws: dict = {}

    def take(self, ids: torch.Tensor, episode: torch.Tensor) -> tuple[Scene, torch.Tensor, torch.Tensor, dict]:
        """Layouts, first states (M, S), flags (M, 2) and ``episode_draws`` of episode
        ``episode[ids] + 1`` of ``ids``.

        ``episode`` is the (N,) episode index of every vehicle before the new episodes start.
        """
        if bool((self.for_episode[ids] != episode[ids] + 1).any()):
            self._refresh(episode, extra=ids)
        scene = rows(self.scene, ids)
        state, flags = self.state[ids], self.flags[ids]
        draws = {name: rows(value, ids) for name, value in self.draws.items()}
        self.for_episode[ids] = -1  # used
        return scene, state, flags, draws

    def refresh_if_due(self, episode: torch.Tensor) -> None:
        """Redraw the used entries when at least ``batch`` of them are used."""
        if int((self.for_episode != episode + 1).sum()) >= self.batch:
            self._refresh(episode)

    def _refresh(self, episode: torch.Tensor, extra: torch.Tensor | None = None) -> None:
        stale = self.for_episode != episode + 1
        if extra is not None:
            stale[extra] = True
        ids = stale.nonzero()[:, 0]
        wanted = episode[ids] + 1
        scene = sample_scenes(self.cfg, self.keys[ids], wanted, self.dtype)
        draws = {**self.episode_draws(ids, wanted), **self.layout_fields(scene)}
        state, flags = self.first_observation(ids, scene, wanted, draws)
        if self.scene is None:  # first use: allocate with the layout of a full draw
            full = torch.arange(self.keys.shape[0], device=self.keys.device)
            if ids.numel() != full.numel():
                raise RuntimeError("the first refresh must cover every vehicle.")
            self.scene, self.state, self.flags, self.draws = scene, state.clone(), flags.clone(), draws
        else:
            assign_rows(self.scene, ids, scene)
            self.state[ids] = state
            self.flags[ids] = flags
            for name, value in draws.items():
                assign_rows(self.draws[name], ids, value)
        self.for_episode[ids] = wanted
