"""The batched AUV collision-avoidance environment: N vehicles, each in its own layout, as tensors.

``step`` runs in a fixed order (Algorithm 1, lines 13-25, for every vehicle at once):

1. check the action (shape, finite, in [-1, 1]) and scale it to tau = a * tau_max (through the
   actuator chain of ``etsac.sim.disturbances.actuators`` when ``disturbance.actuator`` is on);
2. move the obstacles (``etsac.sim.task.obstacle_motion``; turning ones first turn);
3. integrate Eq. (1)-(3) over the control period (``etsac.sim.physics.integrators``), in the current and
   with the d of Eq. (3) when ``disturbance`` has them;
4. count the step; compute geometry, E_d / E_r, the terminal flags A, the state s' (Eq. (24))
   and the reward r (Eq. (32)) at the new positions (with ``disturbance.sensors`` the state is
   built from the sensed view, ``etsac.sim.sensing.sensor_errors``; the reward and A keep the truth;
   with ``reward.progress_distance=path`` r_p measures progress along each episode's free-path field,
   ``etsac.sim.task.path_distance``);
   with ``sensing.beams`` also the sonar's beam readings (``etsac.sim.sensing.beam_sensor``);
   with ``sensing.history`` s' is stacked behind the previous observations and actions, with
   ``sensing.trace`` followed by its exponential traces (``etsac.sim.sensing.history``);
5. keep the final state of every vehicle that finished, before its reset (``info["final_state"]``);
6. auto-reset the finished vehicles to fresh random layouts and return their first states.

Terminated (A = [1, 0] or [1, 1]) and truncated (A = [0, 1], the step limit) are kept apart.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch

from etsac.sim import rng
from etsac.sim.config.memory_layout import assign_rows, index_tensor
from etsac.sim.config.scenario import EventFlags, ProgressDistance, ScenarioConfig, StateChoice
from etsac.sim.disturbances.process import DisturbanceProcess
from etsac.sim.episode_state import (
    EpisodeState,
    check_vehicle_states,
    joined_states,
    load_into,
    saved_state,
    upgraded,
    vehicle_rows,
)
from etsac.sim.layouts.layout import Layout, check_layout
from etsac.sim.layouts.next_episodes import NextEpisodes
from etsac.sim.layouts.random_layouts import sample_scenes
from etsac.sim.layouts.scene import Scene, scene_from_layouts
from etsac.sim.observation import Observation, observe
from etsac.sim.physics.integrators import integrate, velocity_limits
from etsac.sim.sensing.beam_sensor import BeamSensor
from etsac.sim.sensing.geometry import detected_static_slots
from etsac.sim.sensing.history import first_stacked_state, pushed_state
from etsac.sim.sensing.state_names import scenario_state_names, scenario_trace_columns
from etsac.sim.task.actions import check_action
from etsac.sim.task.obstacle_motion import move_obstacles, turn
from etsac.sim.task.path_distance import path_distance_at, path_distance_field
from etsac.sim.task.reward import REWARD_TERMS
from etsac.sim.task.terminal import Outcome

# The free-path progress of one step is clipped to this many times the metres moved: the field grows
# by at most the octile bound (1.08 in 2D, 1.13 in 3D) per metre in free water, and inside an obstacle,
# where a colliding vehicle ends, it may hold the far side's distance (etsac.sim.task.path_distance).
PATH_STEP_BOUND = 1.15
TURNING_COMPILE_OPTIONS = {"realize_opcount_threshold": 8}  # inductor: store pointwise chains longer than this


def compile_options(cfg: ScenarioConfig) -> dict:
    """Inductor's options for the compiled advance of scenario ``cfg``: ``TURNING_COMPILE_OPTIONS``
    when moving obstacles turn (``disturbance.obstacles.turn_rate_std`` > 0), else the defaults."""
    return dict(TURNING_COMPILE_OPTIONS) if cfg.disturbance.turning_on and cfg.layout.num_moving else {}


class AUVEnv:
    """N AUVs stepped together. Create with ``etsac.sim.make_env``.

    Attributes:
        num_envs: N. state_dim: 26 (3D) or 17 (2D), +5 / +3 for each of ``sensing.sense_boundary`` and
            ``sensing.second_obstacle``, +3 / +2 for ``sensing.obstacle_velocity``; with ``sensing.history``
            = k that observation k + 1 times, then k actions, then one trace of it (of its
            ``sensing.trace_of`` entries) per ``sensing.trace`` decay (``etsac.sim.sensing.history``).
            action_dim: 3 or 2.
        episode_state: the running episodes (``EpisodeState``); ``eta``, ``nu``, ``step_count``,
            ``episode``, ``state`` and ``scene`` read its fields.
        disturbances: the disturbance process (``DisturbanceProcess``); ``conditions`` reads its own.
        beam_sensor: the sonar's beams (``BeamSensor``, ``sensing.beams``), ``None`` until enabled;
            ``beams`` reads the current readings.

    ``compile=True`` runs the step's physics and observation through ``torch.compile`` (same
    maths, tested equal to the eager path within float tolerance).

    Vehicle i draws its random layouts from the stream of seed ``seed + i``: vehicle i of a batch
    behaves like vehicle 0 of a single-vehicle environment created with that seed. ``seeds`` (N
    integers) gives each vehicle its stream seed instead: a study of S learners steps its learners'
    vehicles in one environment, learner k's n vehicles on seeds ``seeds_k + i`` as its own run would.
    """

    def __init__(
        self,
        cfg: ScenarioConfig,
        num_envs: int,
        device="cpu",
        seed: int = 0,
        dtype=torch.float32,
        compile: bool = False,
        seeds: Sequence[int] | None = None,
    ):
        if isinstance(num_envs, bool) or not isinstance(num_envs, int) or num_envs < 1:
            raise ValueError(f"num_envs must be a positive integer, got {num_envs!r}.")
        self.cfg = cfg.validate()
        self.dim = cfg.dim
        self.num_envs = num_envs
        self.device = torch.device(device)
        if self.device.type == "cuda" and not torch.cuda.is_available():
            raise ValueError("device='cuda' was asked for but torch sees no CUDA device; use device='cpu'.")
        self.dtype = dtype
        self.seed = seed
        self.state_dim = cfg.state_dim
        self.action_dim = cfg.action_dim
        self.state_names = scenario_state_names(cfg)
        self._traced = scenario_trace_columns(cfg)  # the observation's entries a trace holds (None: all)
        self.slots = cfg.obstacle_slots
        tau_max = cfg.vehicle.tau_max
        tau = tau_max if self.dim == 3 else (tau_max[0], tau_max[2])  # 2D: tau_u, tau_r
        self._tau_max = torch.tensor(tau, dtype=dtype, device=self.device)
        self._nu_max = velocity_limits(cfg.vehicle, self.dim)
        self._area = torch.tensor(cfg.area_max, dtype=dtype, device=self.device)
        self.vehicle_seeds = rng.vehicle_seeds(seed, seeds, num_envs, self.device)
        self._keys = rng.stream_keys(self.vehicle_seeds)
        self.episode_state = EpisodeState.empty(num_envs, 5 if self.dim == 3 else 3, self.slots, dtype, self.device)
        # The fast path: the same function fused by torch.compile (first step compiles, ~30-60 s
        # on a CPU). Resets stay eager (their batch size varies). Inductor inlines a pointwise
        # producer into each of its consumers unless told to store it: with turning obstacles the
        # turned velocities feed every obstacle slot's geometry, and recomputing them there made the
        # compiled dynamic3d step much slower (docs/performance.md), so then chains of more than 8
        # operations are stored; without turning that slows the step, so not there.
        self.advance = (
            torch.compile(self.advance_vehicles, dynamic=False, options=compile_options(cfg))
            if compile
            else self.advance_vehicles
        )
        # Beyond the paper (etsac/sim/disturbances/): off, none of it exists and the step is the
        # paper's. On, each vehicle's conditions are drawn at its episode start.
        self.disturbances = DisturbanceProcess(cfg, self._keys, self.episode_state.episode, dtype, self._tau_max)
        # Beyond the paper: the sonar's beam readings beside the state, computed only when asked.
        self.beam_sensor: BeamSensor | None = None
        self._beams: torch.Tensor | None = None
        if cfg.sensing.beams.enabled or cfg.sensing.state != StateChoice.paper:
            self.enable_beams()
        # Beyond the paper: the free-path distance field of every vehicle's episode, for r_p.
        self._path_field: torch.Tensor | None = None  # (N, n_x, n_y(, n_z)) m
        self._path_on = cfg.reward.progress_distance == ProgressDistance.path  # validate() asks a progress_weight
        self._next = NextEpisodes(
            cfg,
            self._keys,
            self._first_observation,
            dtype,
            batch=max(1, num_envs // 8),
            episode_draws=self.disturbances.episode_draws,
            layout_fields=self._layout_fields,
        )

    # The running episodes' fields, read-only (``episode_state`` holds them).
    eta = property(lambda self: self.episode_state.eta, doc="(N, 5|3) poses.")
    nu = property(lambda self: self.episode_state.nu, doc="(N, 5|3) body velocities.")
    step_count = property(lambda self: self.episode_state.step_count, doc="(N,) steps in the current episode.")
    episode = property(lambda self: self.episode_state.episode, doc="(N,) episodes started per vehicle.")
    state = property(lambda self: self.episode_state.state, doc="(N, S) the current state, None before a reset.")
    scene = property(lambda self: self.episode_state.scene, doc="the obstacles and targets, None before a reset.")
    conditions = property(lambda self: self.disturbances.conditions, doc="the disturbance conditions, or None.")
    beams = property(
        lambda self: self._beams,
        doc="(N, K) the beam readings of the current state, m (``sensing.beams``), or None where off.",
    )

    def enable_beams(self) -> None:
        """Compute the sonar's beam readings (``sensing.beams``: its geometry, whatever ``enabled`` says)
        from now on: ``beams`` and ``info["beams"]``; a reset environment reads them at once."""
        if self.beam_sensor is not None:
            return
        self.beam_sensor = BeamSensor(self.cfg, self._keys, self.dtype, self.device)
        if self.scene is not None:
            self._beams = self._read_beams()

    def _read_beams(self) -> torch.Tensor:
        """The beam readings (N, K) of every vehicle's current state."""
        s = self.episode_state
        return self.beam_sensor.read(s.eta, s.scene, s.episode, s.step_count, self.disturbances.sensor_magnitudes)

    def _layout_fields(self, scene: Scene) -> dict:
        """What the prefetched layouts of ``scene`` carry besides their draws: ``path_field`` (M, ...)
        with ``reward.progress_distance=path``, computed for the whole batch at once."""
        return {"path_field": self._path_fields(scene)} if self._path_on else {}

    def _path_fields(self, scene: Scene) -> torch.Tensor:
        """The free-path distance fields (M, n_x, n_y(, n_z)) of ``scene``'s M layouts, m
        (``etsac.sim.task.path_distance``): a cell is blocked when its centre lies within rho_c - h / 2
        of a static obstacle (h the cell side), so that a gap the vehicle passes (wider than 2 rho_c)
        keeps a row of free cells, whatever the grid's alignment."""
        return path_distance_field(
            scene.target_center,
            scene.target_radius,
            scene.obstacle_center,
            scene.obstacle_radius,
            scene.obstacle_active & ~scene.obstacle_moving,
            self.cfg.area_max,
            self.cfg.reward.path_resolution,
            max(0.0, self.cfg.sensing.rho_c - self.cfg.reward.path_resolution / 2),
        )

    # ------------------------------------------------------------------ reset
    def reset(self, layouts: Sequence[Layout] | None = None, env_ids=None) -> torch.Tensor:
        """Start new episodes for all vehicles, or for those in ``env_ids``.

        Args:
            layouts: ``None`` for random layouts, or explicit layouts: one per reset vehicle, or a
                single one for all of them.
            env_ids: indices of the vehicles to reset (sequence or (M,) tensor); ``None``: all.

        Returns:
            The state of every vehicle, (N, state_dim).
        """
        if env_ids is None:
            ids = torch.arange(self.num_envs, device=self.device)
        else:
            ids = torch.as_tensor(env_ids, dtype=torch.int64, device=self.device).reshape(-1)
            if ids.numel() and (int(ids.min()) < 0 or int(ids.max()) >= self.num_envs):
                raise ValueError(f"env_ids must lie in [0, {self.num_envs - 1}], got {ids.tolist()}.")
        if self.scene is None and ids.numel() != self.num_envs:
            raise ValueError("the first reset must reset every vehicle (env_ids=None).")
        s = self.episode_state
        if s.state is not None:  # never write into a state tensor the caller already holds
            s.state = s.state.clone()
        if self._beams is not None:
            self._beams = self._beams.clone()
        if layouts is not None:
            layouts = list(layouts)
            if len(layouts) == 1 and ids.numel() > 1:
                layouts = layouts * ids.numel()
            if len(layouts) != ids.numel():
                raise ValueError(
                    f"reset got {len(layouts)} layouts for {ids.numel()} vehicles; give one per vehicle or one for all."
                )
            for lay in layouts:
                check_layout(lay, self.dim, self.cfg.area_max, self.cfg.sensing.rho_c, self.slots)
            scene = scene_from_layouts(
                layouts, self.slots, self.cfg.area_max, self.device, self.dtype, self.cfg.max_steps
            )
            s.episode[ids] += 1
        elif self.scene is None:  # the very first reset: draw directly
            s.episode[ids] += 1
            scene = sample_scenes(self.cfg, self._keys[ids], s.episode[ids], self.dtype)
        else:
            self.start_random_episodes(ids)
            return s.state
        self._start_episodes(ids, scene)
        return s.state

    def start_random_episodes(self, ids: torch.Tensor) -> None:
        """Start the next random episode of vehicles ``ids`` from the prefetched layouts (the auto-reset)."""
        s = self.episode_state
        scene, state, flags, draws = self._next.take(ids, s.episode)
        s.episode[ids] += 1
        self._start_episodes(ids, scene, (state, flags), draws)
        self._next.refresh_if_due(s.episode)

    def _first_observation(
        self, ids: torch.Tensor, scene: Scene, episode: torch.Tensor, draws: dict
    ) -> tuple[torch.Tensor, ...]:
        """First state (M, S) and event flags (M, 2) of vehicles ``ids`` placed at rest in ``scene``
        at the start of their episodes ``episode`` (M,), with that episode's ``episode_draws``."""
        eta = scene.start_eta
        nu = torch.zeros_like(eta)
        steps = torch.zeros(eta.shape[0], dtype=torch.int64, device=self.device)
        magnitudes = draws.get("sensor_magnitudes")
        error = self.disturbances.sensor_error(ids, episode, steps, magnitudes)
        beams = None
        if self.cfg.sensing.state != StateChoice.paper:  # the beams in the state: the first reading
            beams = self.beam_sensor.read(eta, scene, episode, steps, magnitudes, ids)
        obs = observe(self.cfg, eta, nu, scene, steps, None, initial=True, sensor_error=error, beams=beams)
        return obs.state, obs.flags

    def _start_episodes(self, ids: torch.Tensor, scene: Scene, first=None, draws: dict | None = None) -> None:
        """Place vehicles ``ids`` in ``scene`` at rest; ``first`` is their (state, flags) and
        ``draws`` their ``episode_draws``, if known."""
        s = self.episode_state
        if s.scene is None:
            s.scene = scene
        else:
            assign_rows(s.scene, ids, scene)
        moving_slots = scene.obstacle_moving.any(dim=0).nonzero()[:, 0].tolist()
        if moving_slots and self.cfg.layout.families:
            # The families put their movers in other slots from family to family: a growing union would
            # recompile the compiled step at each new slot (eager past dynamo's limit). Moving every slot
            # is the same motion (a static obstacle never moves; each slot has its own turning column).
            moving_slots = list(range(scene.obstacle_moving.shape[1]))
        s.moving_slots = sorted(set(s.moving_slots) | set(moving_slots))
        s.eta[ids] = scene.start_eta
        s.nu[ids] = 0.0
        s.step_count[ids] = 0
        s.latched[ids] = 0.0
        if self.cfg.sensing.obstacle_memory:  # what the first state's sonar detects
            s.known[ids] = detected_static_slots(
                tuple(scene.start_eta[:, : self.dim].unbind(-1)),
                scene.obstacle_center,
                scene.obstacle_radius,
                scene.obstacle_active,
                scene.obstacle_moving,
                self.cfg.sensing.rho_max,
            )
        s.episode_return[ids] = 0.0
        if self._path_on:  # r_p along the free path: this episode's field, and the start's distance on it
            field = (draws or {}).get("path_field")
            if field is None:  # explicit layouts, or the first reset
                field = self._path_fields(scene)
            if self._path_field is None:
                self._path_field = field.new_zeros(self.num_envs, *field.shape[1:])
            self._path_field[ids] = field
            s.rho_target[ids] = path_distance_at(field, scene.start_eta[:, : self.dim], self.cfg.reward.path_resolution)
        else:
            s.rho_target[ids] = torch.linalg.vector_norm(scene.target_center - scene.start_eta[:, : self.dim], dim=-1)
        if draws is None:
            draws = self.disturbances.episode_draws(ids, s.episode[ids])
        self.disturbances.start_episodes(ids, s.episode, draws)  # current, forces, faults, sensor errors
        state, flags = first if first is not None else self._first_observation(ids, scene, s.episode[ids], draws)
        if self.cfg.sensing.event_flags == EventFlags.latched:
            s.latched[ids] = flags
        if s.state is None:
            s.state = torch.zeros(self.num_envs, self.state_dim, dtype=self.dtype, device=self.device)
        sensing = self.cfg.sensing
        if sensing.history or sensing.trace:  # the first observation repeated, zero actions: nothing of the last one
            state = first_stacked_state(
                state, self.action_dim, sensing.history, sensing.history_actions, tuple(sensing.trace), self._traced
            )
        s.state[ids] = state
        if self.beam_sensor is not None:  # the new episodes' first readings
            magnitudes = self.disturbances.sensor_magnitudes
            magnitudes = None if magnitudes is None else magnitudes[ids]
            first_beams = self.beam_sensor.read(
                scene.start_eta, scene, s.episode[ids], s.step_count[ids], magnitudes, ids
            )
            if self._beams is None:
                self._beams = torch.zeros(
                    self.num_envs, self.beam_sensor.num_beams, dtype=self.dtype, device=self.device
                )
            self._beams[ids] = first_beams

    # ------------------------------------------------------------------- step
    def step(self, action: torch.Tensor):
        """Advance every vehicle by one control period.

        Args:
            action: (N, action_dim) normalised action in [-1, 1]; tau = action * tau_max.

        Returns:
            ``(state, reward, terminated, truncated, info)``: (N, state_dim), (N,), (N,) bool,
            (N,) bool, and a dict with, for every vehicle, ``final_state`` (N, state_dim): the state
            reached in this step before any auto-reset (the true s' of a finished vehicle; sensed,
            like every state, with ``disturbance.sensors``), ``outcome`` (N,) int64 ``Outcome``
            codes, ``E_d`` and ``E_r`` (N,), ``clearance`` (N,)
            the nearest obstacle's surface distance rho - phi_o in m, ``reward_components`` (dict
            of (N,) r_o, r_b, r_e, r_f and the optional r_p), ``tau`` (N, action_dim) the force and
            torques that acted in this step, N and N*m (a * tau_max, or what the actuator chain of
            ``disturbance.actuator`` delivered), and ``episode_return`` / ``episode_length`` (N,) of
            the episode so far (complete where the vehicle finished). With the beams on
            (``sensing.beams``, ``enable_beams``): ``beams`` (N, K) the readings of the returned state
            (a new episode's first where a vehicle was reset) and ``final_beams`` (N, K) those of
            ``final_state``, m.
        """
        s = self.episode_state
        if s.state is None:
            raise RuntimeError("call env.reset() before env.step().")
        check_action(action, self.num_envs, self.action_dim)
        cfg = self.cfg
        action = action.to(device=self.device, dtype=self.dtype)
        s.step_count += 1
        latched = s.latched if cfg.sensing.event_flags == EventFlags.latched else None
        known = s.known if cfg.sensing.obstacle_memory else None
        previous = s.state if cfg.sensing.history or cfg.sensing.trace else None  # the stacked state holds the memory
        s.eta, s.nu, obs = self.advance(
            s.eta,
            s.nu,
            action,
            s.scene,
            tuple(s.moving_slots),
            s.step_count,
            s.episode,
            latched,
            s.rho_target,
            known,
            previous,
            self._path_field,
        )
        s.rho_target = obs.rho_target
        if known is not None:
            s.known = obs.known  # a new tensor: the auto-reset below rewrites its rows
        if latched is not None:
            s.latched = obs.flags.clone()  # auto-reset rewrites it; info keeps this step's
        reward = obs.components["reward"]
        s.episode_return += reward
        truncated = obs.outcome == int(Outcome.timeout)
        terminated = (obs.outcome != int(Outcome.running)) & ~truncated
        info = {
            "final_state": obs.state,  # (N, S) row-major
            "outcome": obs.outcome,
            "E_d": obs.flags[:, 0],
            "E_r": obs.flags[:, 1],
            "clearance": obs.clearance,
            "reward_components": {k: obs.components[k] for k in REWARD_TERMS},
            "tau": obs.tau,
            "episode_return": s.episode_return.clone(),
            "episode_length": s.step_count.clone(),
        }
        s.state = obs.state.clone()
        if obs.beams is not None:
            info["final_beams"] = obs.beams
            self._beams = obs.beams.clone()  # the auto-reset below rewrites its rows
        done_ids = (terminated | truncated).nonzero()[:, 0]
        if done_ids.numel():
            self.start_random_episodes(done_ids)  # auto-reset
        if obs.beams is not None:
            info["beams"] = self._beams
        return s.state, reward, terminated, truncated, info

    def advance_vehicles(
        self,
        eta,
        nu,
        action,
        scene,
        moving_slots,
        step_count,
        episode,
        latched,
        rho_target,
        known=None,
        previous=None,
        path_field=None,
    ) -> tuple[torch.Tensor, torch.Tensor, Observation]:
        """Move the obstacles (in place, slots ``moving_slots`` only), integrate Eq. (1)-(3) over
        the control period and observe (``advance``: compiled if asked).

        eta, nu: (N, 5|3) poses (m, rad) and body velocities (m/s, rad/s); action: (N, action_dim) in
        [-1, 1]; step_count, episode: (N,) int64; latched: (N, 2) or ``None``; rho_target: (N,) the
        distance to the target before the step that r_p measures, m; known: (N, K) bool or ``None``;
        previous: (N, S) the stacked state before the step with ``sensing.history`` or ``sensing.trace``, else ``None``;
        path_field: (N, n_x, n_y(, n_z)) the free-path distance fields with
        ``reward.progress_distance=path``, else ``None``. Returns the new eta, nu and
        the ``Observation`` (its state row-major, stacked with ``sensing.history``; its ``tau``
        (N, action_dim) in N and N*m)."""
        disturbance, dt, d = self.cfg.disturbance, self.cfg.integration.control_period, self.disturbances
        normals = d.step_normals(episode, step_count, moving_slots) if d.conditions is not None else {}
        if moving_slots:  # only slots that hold a moving obstacle in some vehicle, all at once
            first, last = moving_slots[0], moving_slots[-1]  # sorted; a contiguous run is a view
            index = (
                slice(first, last + 1)
                if last - first + 1 == len(moving_slots)
                else index_tensor(moving_slots, self.device)
            )
            velocity = scene.obstacle_velocity[:, index]  # (N, J, d)
            if disturbance.turning_on:  # a random walk of heading, N(0, sigma^2 dt) per step, one normal per slot
                angle = normals["turn"] * (disturbance.obstacles.turn_rate_std * dt**0.5)
                velocity = turn(velocity.reshape(-1, self.dim), angle.reshape(-1)).view(velocity.shape)
            center, velocity = move_obstacles(
                scene.obstacle_center[:, index], velocity, scene.obstacle_radius[:, index], self._area, dt
            )
            scene.obstacle_center[:, index] = center
            scene.obstacle_velocity[:, index] = velocity
        if d.conditions is None or not disturbance.actuator_on:
            tau = action * self._tau_max  # Eq. (25): a = tau; Algorithm 1, line 13: a scaled to +-tau_max
        else:
            tau = d.actuate(action)
        current = current_field = force = None  # still water, no d of Eq. (3)
        if d.conditions is not None and (disturbance.current_on or disturbance.force_on):
            current, current_field, force = d.water(step_count, normals)
        water = {"current": current, "current_field": current_field, "force": force}
        before = eta[:, : self.dim]
        eta, nu = integrate(eta, nu, tau, self.cfg.vehicle, self.cfg.integration, self._nu_max, **water)
        error = d.sensor_error(None, episode, step_count)  # imperfect sonar and navigation, or None
        beams = None
        if self.beam_sensor is not None:  # the sonar's beams, beside the state (and in it: sensing.state)
            beams = self.beam_sensor.read(eta, scene, episode, step_count, d.sensor_magnitudes)
        path_distance = None
        if path_field is not None:  # r_p along the free path; a step gains at most its metres (x the moves' bound)
            # (with reward.progress_credit=record, rho_target is the episode's least distance so far: the
            # clip then bounds the gain below it, and a distance clipped above it pays nothing either way)
            path_distance = path_distance_at(path_field, eta[:, : self.dim], self.cfg.reward.path_resolution)
            moved = PATH_STEP_BOUND * torch.linalg.vector_norm(eta[:, : self.dim] - before, dim=-1)
            path_distance = torch.minimum(torch.maximum(path_distance, rho_target - moved), rho_target + moved)
        obs = observe(
            self.cfg,
            eta,
            nu,
            scene,
            step_count,
            action,
            latched=latched,
            previous_rho_target=rho_target,
            sensor_error=error,
            known=known,
            beams=beams,
            path_distance=path_distance,
        )
        # The state is assembled column-major; hand it out row-major. Inside the compiled
        # function the transpose is fused into the kernel that writes the state.
        state = obs.state.contiguous()
        if previous is not None:  # o_{t+1}, the k previous observations and actions, the traces moved to o_{t+1}
            sensing = self.cfg.sensing
            state = pushed_state(
                state, previous, action, sensing.history, sensing.history_actions, tuple(sensing.trace), self._traced
            )
        return eta, nu, obs._replace(state=state, tau=tau, beams=beams)

    # ------------------------------------------------------------- save / load
    def state_dict(self, vehicles: slice | None = None) -> dict:
        """Everything a step depends on, as CPU copies: resume a run mid-episode exactly.

        ``vehicles``: a slice of consecutive vehicles whose stream seeds are consecutive too (one
        learner's vehicles in a study): their state alone, exactly the ``state_dict`` of an
        environment of that many vehicles created with the first one's seed.

        The simulator keeps no hidden random state (its layouts come from counter-based streams
        keyed by seed and episode index, ``etsac.sim.rng``), so its episode state is the whole state:
        ``tensors``, the ``EpisodeState`` tensors by name (``etsac.sim.episode_state.TENSORS``),
        ``scene``, its fields, ``plain``, the moving obstacle slots, and ``conditions``, the disturbance
        conditions by name where disturbances are on. The stream keys and the scenario's constants
        are not saved (functions of the seeds and the config), nor the sensor error magnitudes and
        the prefetched next-episode layouts: pure functions of the stream keys and episode indices,
        drawn again identically. States saved before ``EpisodeState`` load too (``upgraded``).
        """
        if self.scene is None:
            raise RuntimeError("state_dict needs a reset environment (env.scene is None).")
        rows, count, seed = vehicle_rows(self.vehicle_seeds, vehicles, self.seed)
        conditions = self.disturbances.state_dict(rows)
        return {
            "scenario": self.cfg.name,
            "num_envs": count,
            "seed": seed,
            **saved_state(self.episode_state, rows),
            **({"conditions": conditions} if conditions is not None else {}),
        }

    def load_vehicle_states(self, states: Sequence[dict]) -> torch.Tensor:
        """Put this environment into the states of several smaller ones (``state_dict`` of each):
        their vehicles, in order, are this one's, with the same stream seeds. Returns the state (N, S)."""
        states = [upgraded(saved) for saved in states]
        check_vehicle_states(states, self.cfg.name, self.vehicle_seeds)
        return self.load_state_dict(joined_states(states, self.seed))

    def load_state_dict(self, saved: dict) -> torch.Tensor:
        """Put this environment (same scenario, num_envs and seed) into a ``state_dict``'s state (or
        one saved before ``EpisodeState``: ``etsac.sim.episode_state.upgraded``).

        Returns the current state (N, S), the ``s`` the next action is computed from.
        """
        for key in ("scenario", "num_envs", "seed"):
            have = self.cfg.name if key == "scenario" else getattr(self, key)
            if saved[key] != have:
                raise ValueError(f"the saved environment has {key}={saved[key]!r} but this one has {have!r}.")

        def placed(value: torch.Tensor) -> torch.Tensor:
            kind = self.dtype if value.is_floating_point() else value.dtype
            return value.to(device=self.device, dtype=kind).clone()

        saved = upgraded(saved)
        width = saved["tensors"]["state"].shape[-1] if "state" in saved["tensors"] else self.state_dim
        if width != self.state_dim:
            raise ValueError(
                f"the saved environment's state has {width} entries but this one's has {self.state_dim}; "
                "load it into an environment of the same sensing options (sensing.history and sensing.trace included)."
            )
        load_into(self.episode_state, saved, placed, self.cfg.max_steps)
        self.disturbances.load(saved.get("conditions"), self.episode, placed)
        if self.beam_sensor is not None:  # a function of the loaded state: read again
            self._beams = self._read_beams()
        if self._path_on:  # a function of the loaded layouts: computed again
            self._path_field = self._path_fields(self.scene)
        return self.state
