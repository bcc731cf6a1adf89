"""The batched AUV collision-avoidance environment: N vehicles, each in its own layout, as tensors.

``step`` runs in a fixed order (Algorithm 1, lines 13-25, for every vehicle at once):

1. check the action (shape, finite, in [-1, 1]) and scale it to tau = a * tau_max (through the
   actuator chain of ``etsac.sim.disturbances.actuators`` when ``disturbance.actuator`` is on);
2. move the obstacles (``etsac.sim.task.obstacle_motion``; turning ones first turn);
3. integrate Eq. (1)-(3) over the control period (``etsac.sim.physics.integrators``), in the current and
   with the d of Eq. (3) when ``disturbance`` has them;
4. count the step; compute geometry, E_d / E_r, the terminal flags A, the state s' (Eq. (24))
   and the reward r (Eq. (32)) at the new positions (with ``disturbance.sensors`` the state is
   built from the sensed view, ``etsac.sim.sensing.sensor_errors``; the reward and A keep the truth);
5. keep the final state of every vehicle that finished, before its reset (``info["final_state"]``);
6. auto-reset the finished vehicles to fresh random layouts and return their first states.

Terminated (A = [1, 0] or [1, 1]) and truncated (A = [0, 1], the step limit) are kept apart.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import torch

from etsac.sim import rng
from etsac.sim.config.memory_layout import assign_rows, packed
from etsac.sim.config.scenario import EventFlags, ScenarioConfig
from etsac.sim.disturbances.actuators import delay_line, faulty_input, lagged
from etsac.sim.disturbances.current import SPEED_DEVIATION_CLIP, field_current, uniform_current
from etsac.sim.disturbances.episode_draws import (
    CURRENT_COLUMNS,
    DISTURBANCE_SALT,
    FORCE_COLUMNS,
    TURN_COLUMNS,
    Conditions,
    draw_conditions,
    gauss_markov,
    step_normals,
)
from etsac.sim.disturbances.forces import disturbance_force
from etsac.sim.layouts.layout import Layout, check_layout
from etsac.sim.layouts.next_episodes import NextEpisodes
from etsac.sim.layouts.random_layouts import sample_scenes
from etsac.sim.layouts.scene import Scene, scene_from_layouts
from etsac.sim.physics.integrators import integrate, velocity_limits
from etsac.sim.sensing.geometry import (
    Attitude,
    detected_static_slots,
    nearest_obstacle,
    nearest_wall,
    relative_geometry,
)
from etsac.sim.sensing.sensor_errors import SENSOR_SALT, SensedPose, SensedView, sensed_view
from etsac.sim.sensing.sensor_errors import errors as sensor_errors
from etsac.sim.sensing.sensor_errors import magnitudes as sensor_magnitudes
from etsac.sim.sensing.state_names import scenario_state_names
from etsac.sim.sensing.state_vector import (
    MEMORY_RHO_BAR_MAX,
    assemble_state,
    boundary_terms,
    detection_flag,
    event_flags,
    obstacle_terms,
    obstacle_velocity_terms,
    second_obstacle_terms,
    target_distance_scale,
)
from etsac.sim.task.obstacle_motion import move_obstacles, turn
from etsac.sim.task.reward import reward_components
from etsac.sim.task.terminal import Outcome, left_area, terminal_flags

# Tensors every saved environment state must hold (older checkpoints have them all).
_SAVED_TENSORS = ("eta", "nu", "step_count", "episode", "state", "_latched", "_return")
# The tensor attributes with one row per vehicle (every other tensor attribute is a constant of the
# scenario): what ``state_dict(vehicles=...)`` slices and ``load_vehicle_states`` joins.
_PER_VEHICLE_TENSORS = (
    "_keys",
    "episode",
    "step_count",
    "_latched",
    "_known",
    "_return",
    "_rho_target",
    "eta",
    "nu",
    "state",
    "_disturbance_keys",
    "_sensor_keys",
    "_sensor_magnitudes",
)


TURNING_COMPILE_OPTIONS = {"realize_opcount_threshold": 8}  # inductor: store pointwise chains longer than this


def compile_options(cfg: ScenarioConfig) -> dict:
    """Inductor's options for the compiled advance of scenario ``cfg``: ``TURNING_COMPILE_OPTIONS``
    when moving obstacles turn (``disturbance.obstacles.turn_rate_std`` > 0), else the defaults."""
    return dict(TURNING_COMPILE_OPTIONS) if cfg.disturbance.turning_on and cfg.layout.num_moving else {}


class AUVEnv:
    """N AUVs stepped together. Create with ``etsac.sim.make_env``.

    Attributes:
        num_envs: N. state_dim: 26 (3D) or 17 (2D), +5 / +3 for each of ``sensing.sense_boundary`` and
            ``sensing.second_obstacle``, +3 / +2 for ``sensing.obstacle_velocity``. action_dim: 3 or 2.
        eta: (N, 5|3) poses; nu: (N, 5|3) body velocities; scene: the obstacles and targets.
        step_count: (N,) steps in the current episode; episode: (N,) episodes started per vehicle.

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
        self.slots = cfg.obstacle_slots
        tau_max = cfg.vehicle.tau_max
        tau = tau_max if self.dim == 3 else (tau_max[0], tau_max[2])  # 2D: tau_u, tau_r
        self._tau_max = torch.tensor(tau, dtype=dtype, device=self.device)
        self._nu_max = velocity_limits(cfg.vehicle, self.dim)
        self._area = torch.tensor(cfg.area_max, dtype=dtype, device=self.device)
        if seeds is None:
            self.vehicle_seeds = seed + torch.arange(num_envs, device=self.device, dtype=torch.int64)
        else:
            if len(seeds) != num_envs or any(isinstance(v, bool) or int(v) != v or v < 0 for v in seeds):
                raise ValueError(
                    f"seeds must be {num_envs} non-negative integers (one per vehicle), got {list(seeds)!r}."
                )
            self.vehicle_seeds = torch.tensor([int(v) for v in seeds], device=self.device, dtype=torch.int64)
        self._keys = rng.stream_keys(self.vehicle_seeds)
        self.episode = torch.full((num_envs,), -1, dtype=torch.int64, device=self.device)
        self.step_count = torch.zeros(num_envs, dtype=torch.int64, device=self.device)
        self._latched = torch.zeros(num_envs, 2, dtype=dtype, device=self.device)
        # sensing.obstacle_memory: the static obstacle slots each vehicle has detected in its episode
        self._known = torch.zeros(num_envs, self.slots, dtype=torch.bool, device=self.device)
        self._return = torch.zeros(num_envs, dtype=dtype, device=self.device)
        self._rho_target = torch.zeros(num_envs, dtype=dtype, device=self.device)  # for r_p
        pose_dim = 5 if self.dim == 3 else 3
        # Stored column-major, the layout every step returns (``stack_columns``): the compiled step
        # then sees the same strides at every call and compiles once.
        self.eta = torch.zeros(pose_dim, num_envs, dtype=dtype, device=self.device).T
        self.nu = torch.zeros_like(self.eta)
        self.scene: Scene | None = None
        self._moving_slots: list[int] = []
        self.state: torch.Tensor | None = None
        # The fast path: the same function fused by torch.compile (first step compiles, ~30-60 s
        # on a CPU). Resets stay eager (their batch size varies). Inductor inlines a pointwise
        # producer into each of its consumers unless told to store it: with turning obstacles the
        # turned velocities feed every obstacle slot's geometry, and recomputing them there made the
        # compiled dynamic3d step much slower (docs/performance.md), so then chains of more than 8
        # operations are stored; without turning that slows the step, so not there.
        self._advance = (
            torch.compile(self._advance_vehicles, dynamic=False, options=compile_options(cfg))
            if compile
            else self._advance_vehicles
        )
        # Beyond the paper (etsac/sim/disturbances/config.py): off, none of this exists and the step
        # is the paper's. On, each vehicle's conditions are drawn at its episode start.
        disturbance = cfg.disturbance
        self.conditions: Conditions | None = None
        self._disturbance_keys: torch.Tensor | None = None
        self._sensor_keys: torch.Tensor | None = None
        self._episode_keys: dict[str, torch.Tensor] = {}  # by stream, (N,) int64: _renew_episode_keys
        if disturbance.active:
            # What a step's draws hash first: each stream's episode key (renewed at an episode's
            # start, ``_renew_episode_keys``) and the step's hash, looked up in a table.
            self._step_hashes = rng.step_hashes(cfg.max_steps + 1, self.device)
            self._disturbance_keys = rng.salted_keys(self._keys, DISTURBANCE_SALT)
            self.conditions = draw_conditions(
                disturbance, self.dim, self._disturbance_keys, torch.zeros_like(self.episode), dtype
            )
            dofs = 5 if self.dim == 3 else 3
            force = disturbance.force
            self._force_amplitude = torch.tensor(list(force.amplitude) or [0.0] * dofs, dtype=dtype, device=self.device)
            self._force_noise_std = torch.tensor(list(force.noise_std) or [0.0] * dofs, dtype=dtype, device=self.device)
        # Imperfect sonar and navigation draw from streams of their own (etsac/sim/sensing/sensor_errors.py).
        if disturbance.sensors_on:
            self._sensor_keys = rng.salted_keys(self._keys, SENSOR_SALT)
            self._sensor_magnitudes = sensor_magnitudes(disturbance.sensors, self._sensor_keys, self.episode, dtype)
        self._renew_episode_keys(None)
        self._next = NextEpisodes(
            cfg,
            self._keys,
            self._first_observation,
            dtype,
            batch=max(1, num_envs // 8),
            episode_draws=self._episode_draws,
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
        if self.state is not None:  # never write into a state tensor the caller already holds
            self.state = self.state.clone()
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
            scene = scene_from_layouts(layouts, self.slots, self.cfg.area_max, self.device, self.dtype)
            self.episode[ids] += 1
        elif self.scene is None:  # the very first reset: draw directly
            self.episode[ids] += 1
            scene = sample_scenes(self.cfg, self._keys[ids], self.episode[ids], self.dtype)
        else:
            self._start_random_episodes(ids)
            return self.state
        self._start_episodes(ids, scene)
        return self.state

    def _start_random_episodes(self, ids: torch.Tensor) -> None:
        """Start the next random episode of vehicles ``ids`` from the prefetched layouts."""
        scene, state, flags, draws = self._next.take(ids, self.episode)
        self.episode[ids] += 1
        self._start_episodes(ids, scene, (state, flags), draws)
        self._next.refresh_if_due(self.episode)

    def _renew_episode_keys(self, ids: torch.Tensor | None) -> None:
        """The disturbance and sensor streams' keys of the episodes now running of vehicles ``ids``
        (``None``: all), ``rng.episode_keys``: kept, so that a step does not hash them again."""
        streams = {"disturbance": self._disturbance_keys, "sensor": self._sensor_keys}
        for name, keys in streams.items():
            if keys is None:
                continue
            if ids is None:
                self._episode_keys[name] = rng.episode_keys(keys, self.episode)
            else:
                self._episode_keys[name][ids] = rng.episode_keys(keys[ids], self.episode[ids])

    def _episode_draws(self, ids: torch.Tensor, episode: torch.Tensor) -> dict:
        """What episode ``episode`` (M,) of vehicles ``ids`` draws at its start besides its layout:
        ``conditions`` (its current, forces, actuator faults) and ``sensor_magnitudes`` (M, 7), where on."""
        draws = {}
        if self.conditions is not None:
            draws["conditions"] = draw_conditions(
                self.cfg.disturbance, self.dim, self._disturbance_keys[ids], episode, self.dtype
            )
        if self._sensor_keys is not None:
            draws["sensor_magnitudes"] = sensor_magnitudes(
                self.cfg.disturbance.sensors, self._sensor_keys[ids], episode, self.dtype
            )
        return draws

    def _first_observation(
        self, ids: torch.Tensor, scene: Scene, episode: torch.Tensor, draws: dict
    ) -> tuple[torch.Tensor, ...]:
        """First state (M, S) and event flags (M, 2) of vehicles ``ids`` placed at rest in ``scene``
        at the start of their episodes ``episode`` (M,), with that episode's ``_episode_draws``."""
        eta = scene.start_eta
        nu = torch.zeros_like(eta)
        steps = torch.zeros(eta.shape[0], dtype=torch.int64, device=self.device)
        error = self._sensor_error(ids, episode, steps, draws.get("sensor_magnitudes"))
        obs = observe(self.cfg, eta, nu, scene, steps, None, initial=True, sensor_error=error)
        return obs["state"], obs["flags"]

    def _start_episodes(self, ids: torch.Tensor, scene: Scene, first=None, draws: dict | None = None) -> None:
        """Place vehicles ``ids`` in ``scene`` at rest; ``first`` is their (state, flags) and
        ``draws`` their ``_episode_draws``, if known."""
        if self.scene is None:
            self.scene = scene
        else:
            assign_rows(self.scene, ids, scene)
        moving_slots = scene.obstacle_moving.any(dim=0).nonzero()[:, 0].tolist()
        self._moving_slots = sorted(set(self._moving_slots) | set(moving_slots))
        self.eta[ids] = scene.start_eta
        self.nu[ids] = 0.0
        self.step_count[ids] = 0
        self._latched[ids] = 0.0
        if self.cfg.sensing.obstacle_memory:  # what the first state's sonar detects
            self._known[ids] = detected_static_slots(
                tuple(scene.start_eta[:, : self.dim].unbind(-1)),
                scene.obstacle_center,
                scene.obstacle_radius,
                scene.obstacle_active,
                scene.obstacle_moving,
                self.cfg.sensing.rho_max,
            )
        self._return[ids] = 0.0
        self._rho_target[ids] = torch.linalg.vector_norm(scene.target_center - scene.start_eta[:, : self.dim], dim=-1)
        if draws is None:
            draws = self._episode_draws(ids, self.episode[ids])
        if self.conditions is not None:  # this episode's current, forces, actuator faults
            assign_rows(self.conditions, ids, draws["conditions"])
            self._renew_episode_keys(ids)
        if self._sensor_keys is not None:  # this episode's sensor error magnitudes
            self._sensor_magnitudes[ids] = draws["sensor_magnitudes"]
        state, flags = first if first is not None else self._first_observation(ids, scene, self.episode[ids], draws)
        if self.cfg.sensing.event_flags == EventFlags.latched:
            self._latched[ids] = flags
        if self.state is None:
            self.state = torch.zeros(self.num_envs, self.state_dim, dtype=self.dtype, device=self.device)
        self.state[ids] = state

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
            the episode so far (complete where the vehicle finished).
        """
        if self.state is None:
            raise RuntimeError("call env.reset() before env.step().")
        self._check_action(action)
        cfg, scene = self.cfg, self.scene
        action = action.to(device=self.device, dtype=self.dtype)
        self.step_count += 1
        latched = self._latched if cfg.sensing.event_flags == EventFlags.latched else None
        known = self._known if cfg.sensing.obstacle_memory else None
        self.eta, self.nu, obs = self._advance(
            self.eta,
            self.nu,
            action,
            scene,
            tuple(self._moving_slots),
            self.step_count,
            latched,
            self._rho_target,
            known,
        )
        self._rho_target = obs["rho_target"]
        if known is not None:
            self._known = obs["known"]  # a new tensor: the auto-reset below rewrites its rows
        if latched is not None:
            self._latched = obs["flags"].clone()  # auto-reset rewrites it; info keeps this step's
        reward = obs["components"]["reward"]
        self._return += reward
        outcome = obs["outcome"]
        truncated = outcome == int(Outcome.timeout)
        terminated = (outcome != int(Outcome.running)) & ~truncated
        final_state = obs["state"]  # (N, S) row-major
        info = {
            "final_state": final_state,
            "outcome": outcome,
            "E_d": obs["flags"][:, 0],
            "E_r": obs["flags"][:, 1],
            "clearance": obs["clearance"],
            "reward_components": {k: obs["components"][k] for k in ("r_o", "r_b", "r_e", "r_f", "r_p")},
            "tau": obs["tau"],
            "episode_return": self._return.clone(),
            "episode_length": self.step_count.clone(),
        }
        self.state = final_state.clone()
        done = terminated | truncated
        done_ids = done.nonzero()[:, 0]
        if done_ids.numel():
            self._start_random_episodes(done_ids)  # auto-reset
        return self.state, reward, terminated, truncated, info

    def _advance_vehicles(self, eta, nu, action, scene, moving_slots, step_count, latched, rho_target, known=None):
        """Move the obstacles (in place, slots ``moving_slots`` only), integrate Eq. (1)-(3) over
        the control period and observe (compiled if asked)."""
        disturbance, dt = self.cfg.disturbance, self.cfg.integration.control_period
        normals = self._step_normals(step_count, moving_slots) if self.conditions is not None else {}
        if disturbance.turning_on and moving_slots:  # one normal per moving slot
            turning = normals["turn"]
        for j, k in enumerate(moving_slots):  # only slots that hold a moving obstacle in some vehicle
            velocity = scene.obstacle_velocity[:, k]
            if disturbance.turning_on:  # a random walk of heading, N(0, sigma^2 dt) per step
                velocity = turn(velocity, turning[:, j] * (disturbance.obstacles.turn_rate_std * dt**0.5))
            scene.obstacle_center[:, k], scene.obstacle_velocity[:, k] = move_obstacles(
                scene.obstacle_center[:, k],
                velocity,
                scene.obstacle_radius[:, k],
                self._area,
                dt,
            )
        if self.conditions is None or not disturbance.actuator_on:
            tau = action * self._tau_max  # Eq. (25): a = tau; Algorithm 1, line 13: a scaled to +-tau_max
        else:
            tau = self._actuate(action)
        if self.conditions is None or not (disturbance.current_on or disturbance.force_on):
            eta, nu = integrate(eta, nu, tau, self.cfg.vehicle, self.cfg.integration, self._nu_max)
        else:
            current, current_field, force = self._water(step_count, normals)
            eta, nu = integrate(
                eta,
                nu,
                tau,
                self.cfg.vehicle,
                self.cfg.integration,
                self._nu_max,
                current=current,
                current_field=current_field,
                force=force,
            )
        error = self._sensor_error(None, self.episode, step_count)  # imperfect sonar and navigation, or None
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
        )
        # The state is assembled column-major; hand it out row-major. Inside the compiled
        # function the transpose is fused into the kernel that writes the state.
        obs["state"] = obs["state"].contiguous()
        obs["tau"] = tau
        return eta, nu, obs

    # ------------------------------------------------------------ disturbances
    def _step_normals(self, step_count: torch.Tensor, moving_slots) -> dict[str, torch.Tensor]:
        """This step's standard normals from the vehicles' disturbance streams, by part: ``current``
        (N, 2), ``force`` (N, D), ``turn`` (N, len(moving_slots)) one column per moving slot, only the
        parts that draw.

        Every part's draws have fixed columns (``etsac.sim.disturbances.episode_draws``: CURRENT_COLUMNS, ...), and a
        column's normal comes from its pair of columns (Box-Muller): one draw covers the pairs that
        hold a wanted column, and skips the rest (the static slots' turning columns), without
        changing any value.
        """
        disturbance, parts = self.cfg.disturbance, {}
        if disturbance.current_on and disturbance.current_varies:
            parts["current"] = [CURRENT_COLUMNS + j for j in range(2)]
        if disturbance.force_on and any(s > 0 for s in disturbance.force.noise_std):
            parts["force"] = [FORCE_COLUMNS + j for j in range(self._force_amplitude.shape[0])]
        if disturbance.turning_on and moving_slots:
            parts["turn"] = [TURN_COLUMNS + k for k in moving_slots]
        if not parts:
            return {}
        pairs = tuple(sorted({column // 2 for columns in parts.values() for column in columns}))
        normals = step_normals(
            self._disturbance_keys,
            self.episode,
            step_count,
            pairs,
            self.dtype,
            self._episode_keys["disturbance"],
            self._step_hashes[step_count],
        )
        row = {2 * p + j: 2 * i + j for i, p in enumerate(pairs) for j in range(2)}  # draw column -> normals column
        out = {}
        for name, columns in parts.items():
            first, count = row[columns[0]], len(columns)
            if [row[c] for c in columns] == list(range(first, first + count)):
                out[name] = normals[:, first : first + count]  # a contiguous run: a view
            else:
                out[name] = normals[:, [row[c] for c in columns]]
        return out

    def _sensor_error(
        self, ids: torch.Tensor | None, episode: torch.Tensor, step: torch.Tensor, size: torch.Tensor | None = None
    ) -> dict | None:
        """The sensor errors (``etsac.sim.sensing.sensor_errors.errors``) of vehicles ``ids`` (``None``: all) at
        ``step`` (M,) of ``episode`` (M,), or ``None`` when ``disturbance.sensors`` is off; ``size``:
        that episode's magnitudes (M, 7) where known."""
        if self._sensor_keys is None:
            return None
        errors = self.cfg.disturbance.sensors
        if ids is None:  # a step: the magnitudes and episode keys of the running episodes
            keys, size, episode_key = self._sensor_keys, self._sensor_magnitudes, self._episode_keys["sensor"]
        else:  # a first state, possibly of an episode drawn ahead (etsac.sim.layouts.next_episodes)
            keys, episode_key = self._sensor_keys[ids], None
            size = sensor_magnitudes(errors, keys, episode, self.dtype) if size is None else size
        return sensor_errors(
            errors,
            self.dim,
            self.cfg.sensing.second_obstacle,
            keys,
            episode,
            step,
            size,
            self.dtype,
            episode_key,
            self._step_hashes[step],
        )

    def _actuate(self, action: torch.Tensor) -> torch.Tensor:
        """The force and torques (N, A) the actuators deliver for the commanded ``action`` (N, A)."""
        c = self.conditions
        line, delayed = delay_line(c.delay_line, action, c.delay)  # the action of k periods ago
        c.delay_line.copy_(line)  # the conditions are packed (etsac.sim.config.memory_layout.packed): written in place
        command = faulty_input(delayed, c.stuck, c.stuck_value, c.effectiveness, c.tau_scale) * self._tau_max
        if self.cfg.disturbance.actuator.lag_time[1] > 0:
            command = lagged(c.tau_applied, command, c.lag_time, self.cfg.integration.control_period)
        c.tau_applied.copy_(command)  # a reset rewrites its rows in place; info["tau"] keeps this step's
        return command

    def _water(self, step_count: torch.Tensor, normals: dict):
        """This control period's current: its uniform part (N, 3|2) m/s and its spatial part (a
        function of x, y), each ``None`` where off, and the d of Eq. (3) (N, 5|3) (or ``None``);
        ``normals``: this step's ``_step_normals``."""
        disturbance, c, dt = self.cfg.disturbance, self.conditions, self.cfg.integration.control_period
        current = current_field = force = None
        if disturbance.current_on:
            current_cfg = disturbance.current
            deviation = c.current_speed_dev
            if disturbance.current_varies:  # first-order Gauss-Markov speed and direction
                normal = normals["current"]
                c.current_speed_dev.copy_(
                    gauss_markov(
                        c.current_speed_dev, current_cfg.speed_std, current_cfg.gauss_markov_time, dt, normal[:, 0]
                    )
                )
                c.current_direction_dev.copy_(
                    gauss_markov(
                        c.current_direction_dev,
                        current_cfg.direction_std,
                        current_cfg.gauss_markov_time,
                        dt,
                        normal[:, 1],
                    )
                )
                # The speed's deviation acts clipped (the process itself is not), so the current stays bounded
                # (etsac.sim.disturbances.current.uniform_speed_bound, state_bounds).
                bound = SPEED_DEVIATION_CLIP * current_cfg.speed_std
                deviation = c.current_speed_dev.clamp(-bound, bound)
            speed = (c.current_speed + deviation).clamp(min=0.0)
            current = uniform_current(
                speed, c.current_direction + c.current_direction_dev, c.current_vertical if self.dim == 3 else None
            )
            if disturbance.current_field_on:

                def current_field(x, y):
                    return field_current(
                        x,
                        y,
                        current_cfg.field,
                        c.shear_rate,
                        c.vortex_circulation,
                        current_cfg.vortex_core_radius,
                        self.cfg.area_max,
                    )

        if disturbance.force_on:
            force_cfg = disturbance.force
            if any(s > 0 for s in force_cfg.noise_std):
                normal = normals["force"]
                c.force_noise.copy_(
                    gauss_markov(c.force_noise, self._force_noise_std, force_cfg.noise_time, dt, normal)
                )
            start = (step_count - 1).to(self.dtype) * dt  # d is evaluated at the period's start and held
            force = disturbance_force(
                start,
                self._force_amplitude,
                c.force_scale,
                c.force_frequency,
                c.force_phase,
                c.force_noise,
                self._force_noise_std,
            )
        return current, current_field, force

    # ------------------------------------------------------------- save / load
    def state_dict(self, vehicles: slice | None = None) -> dict:
        """Everything a step depends on, as CPU copies: resume a run mid-episode exactly.

        ``vehicles``: a slice of consecutive vehicles whose stream seeds are consecutive too (one
        learner's vehicles in a study): their state alone, exactly the ``state_dict`` of an
        environment of that many vehicles created with the first one's seed.

        The simulator keeps no hidden random state (its layouts come from counter-based streams
        keyed by seed and episode index, ``etsac.sim.rng``), so its tensors are the whole state:
        every tensor attribute (poses ``eta`` and velocities ``nu`` (N, 5|3), ``step_count`` and
        ``episode`` (N,), the current ``state`` (N, S), the latched flags (N, 2), the known obstacle
        slots of ``sensing.obstacle_memory`` (N, K), the running
        returns (N,), and the constants such as the stream keys), every ``scene`` field, and the
        list of moving obstacle slots. The prefetched next-episode layouts are not saved: they are
        a pure function of the stream keys and episode indices and are drawn again identically.
        The format (``scenario``, ``num_envs``, ``seed``, ``tensors``, ``scene``, ``plain``) is the one
        checkpoints have carried since etsac-checkpoint-v1.
        """
        if self.scene is None:
            raise RuntimeError("state_dict needs a reset environment (env.scene is None).")
        rows, count, seed = slice(None), self.num_envs, self.seed
        if vehicles is not None:
            rows = vehicles
            chosen = self.vehicle_seeds[rows]
            count = chosen.numel()
            if count == 0 or not torch.equal(chosen, chosen[0] + torch.arange(count, device=self.device)):
                raise ValueError(
                    f"state_dict(vehicles=...) needs a non-empty slice of vehicles with consecutive seeds, "
                    f"got seeds {chosen.tolist()}."
                )
            seed = int(chosen[0])

        def saved(name: str, value: torch.Tensor) -> torch.Tensor:
            value = value[rows] if name in _PER_VEHICLE_TENSORS else value
            return value.detach().cpu().clone()

        conditions = None
        if self.conditions is not None:
            conditions = {name: value[rows].clone() for name, value in self.conditions.state_dict().items()}
        return {
            "scenario": self.cfg.name,
            "num_envs": count,
            "seed": seed,
            "tensors": {
                name: saved(name, value)
                for name, value in vars(self).items()
                if isinstance(value, torch.Tensor) and name != "vehicle_seeds"
            },
            "scene": {
                f.name: getattr(self.scene, f.name)[rows].detach().cpu().clone() for f in dataclasses.fields(Scene)
            },
            "plain": {"_moving_slots": list(self._moving_slots)},
            **({"conditions": conditions} if conditions is not None else {}),
        }

    def load_vehicle_states(self, states: Sequence[dict]) -> torch.Tensor:
        """Put this environment into the states of several smaller ones (``state_dict`` of each):
        their vehicles, in order, are this one's, with the same stream seeds. Returns the state (N, S)."""
        joined, start = None, 0
        for saved in states:
            expected = self.vehicle_seeds[start : start + saved["num_envs"]]
            if saved["scenario"] != self.cfg.name or not torch.equal(
                expected.cpu(), saved["seed"] + torch.arange(saved["num_envs"])
            ):
                raise ValueError(
                    f"the saved environment (scenario {saved['scenario']}, seed {saved['seed']}, "
                    f"{saved['num_envs']} vehicles) is not vehicles {start}.. of this one."
                )
            start += saved["num_envs"]
            if joined is None:
                joined = {
                    "scenario": saved["scenario"],
                    "num_envs": 0,
                    "seed": self.seed,
                    "tensors": {},
                    "scene": {},
                    "plain": {"_moving_slots": []},
                }
                if "conditions" in saved:
                    joined["conditions"] = {}
            joined["num_envs"] += saved["num_envs"]
            for group in ("tensors", "scene", "conditions"):
                for name, value in saved.get(group, {}).items():
                    per_vehicle = group != "tensors" or name in _PER_VEHICLE_TENSORS
                    have = joined[group].get(name)
                    joined[group][name] = torch.cat([have, value]) if per_vehicle and have is not None else value
            moving = set(joined["plain"]["_moving_slots"]) | set(saved.get("plain", {}).get("_moving_slots", []))
            joined["plain"]["_moving_slots"] = sorted(moving)
        if start != self.num_envs:
            raise ValueError(f"the saved environments hold {start} vehicles, this one {self.num_envs}.")
        return self.load_state_dict(joined)

    def load_state_dict(self, saved: dict) -> torch.Tensor:
        """Put this environment (same scenario, num_envs and seed) into a ``state_dict``'s state.

        Returns the current state (N, S), the ``s`` the next action is computed from.
        """
        for key in ("scenario", "num_envs", "seed"):
            have = self.cfg.name if key == "scenario" else getattr(self, key)
            if saved[key] != have:
                raise ValueError(f"the saved environment has {key}={saved[key]!r} but this one has {have!r}.")
        missing = [name for name in _SAVED_TENSORS if name not in saved["tensors"]]
        if missing:
            raise ValueError(f"the saved environment state lacks {', '.join(missing)}.")

        def placed(value: torch.Tensor) -> torch.Tensor:
            kind = self.dtype if value.is_floating_point() else value.dtype
            return value.to(device=self.device, dtype=kind).clone()

        own = (
            "_sensor_keys",
            "_sensor_magnitudes",
            "_step_hashes",
        )  # follow this environment's config, not the saved one
        for name, value in saved["tensors"].items():
            if name not in own:
                setattr(self, name, placed(value))
        self.scene = Scene(**{name: placed(value) for name, value in saved["scene"].items()})
        self._moving_slots = list(saved.get("plain", {}).get("_moving_slots", self._moving_slots))
        if self.conditions is not None:
            if "conditions" not in saved:
                raise ValueError(
                    "the saved environment has no disturbance conditions, but this scenario has disturbances on."
                )
            self.conditions = packed(Conditions(**{name: placed(value) for name, value in saved["conditions"].items()}))
        if self._sensor_keys is not None:  # a pure function of the keys and the episodes now running
            self._sensor_magnitudes = sensor_magnitudes(
                self.cfg.disturbance.sensors, self._sensor_keys, self.episode, self.dtype
            )
        self._renew_episode_keys(None)  # the same
        return self.state

    def _check_action(self, action) -> None:
        if not isinstance(action, torch.Tensor):
            raise TypeError(
                f"action must be a torch.Tensor of shape ({self.num_envs}, {self.action_dim}), "
                f"got {type(action).__name__}."
            )
        if action.shape != (self.num_envs, self.action_dim):
            raise ValueError(f"action must have shape ({self.num_envs}, {self.action_dim}), got {tuple(action.shape)}.")
        in_range = action.abs() <= 1.0 + 1e-6  # False for NaN as well
        if not bool(in_range.all()):
            if not bool(torch.isfinite(action).all()):
                raise ValueError("action contains NaN or inf; the policy or controller produced invalid values.")
            worst = action.flatten()[action.abs().flatten().argmax()]
            raise ValueError(f"action must lie in [-1, 1] (it is scaled to +-tau_max); got {float(worst):.8g}.")


def observe(
    cfg: ScenarioConfig,
    eta: torch.Tensor,
    nu: torch.Tensor,
    scene: Scene,
    step_count: torch.Tensor,
    action: torch.Tensor | None,
    latched: torch.Tensor | None = None,
    initial: bool = False,
    previous_rho_target: torch.Tensor | None = None,
    sensor_error: dict | None = None,
    known: torch.Tensor | None = None,
) -> dict:
    """Compose geometry, flags, terminal states, state and reward for M vehicles (pure function).

    Args:
        cfg: the scenario. eta, nu: (M, 5|3) pose and velocity. scene: the M vehicles' world.
        step_count: (M,) steps taken. action: (M, action_dim) normalised action of this step
            (``None`` at a reset: no reward). latched: (M, 2) flags so far in latched mode, else
            ``None``. initial: a first state (A = [0, 0], no reward). previous_rho_target: (M,)
            distance to the target centre before this step, m (for the optional r_p).
            sensor_error: this step's sensor errors (``etsac.sim.sensing.sensor_errors.errors``) when
            ``disturbance.sensors`` is on: the state is then the sensed view, while the reward,
            the terminal flags and every other output keep the true geometry.
            known: (M, K) bool, the static obstacles detected earlier in the episode
            (``sensing.obstacle_memory``; ``None`` at a first state: nothing known yet).

    Returns:
        dict with ``state`` (M, state_dim), ``flags`` (M, 2) = [E_d, E_r], ``clearance`` (M,)
        (nearest obstacle's rho - phi_o, m), ``outcome`` (M,), ``flags_a`` (M, 2) and
        ``components`` (dict of (M,) reward terms, or ``None``); with ``sensing.obstacle_memory``
        also ``known`` (M, K) bool, what is known after this step.
    """
    dim, sensing = cfg.dim, cfg.sensing
    memory = sensing.obstacle_memory
    if memory and known is None:
        known = torch.zeros_like(scene.obstacle_active)
    elif not memory:
        known = None
    pose = eta.unbind(-1)
    position = pose[:dim]
    attitude = Attitude.of(pose[3] if dim == 3 else None, pose[-1])
    nearest = nearest_obstacle(
        position,
        attitude,
        scene.obstacle_center,
        scene.obstacle_radius,
        scene.obstacle_active,
        scene.obstacle_moving,
        sensing.rho_c,
        second=sensing.second_obstacle,
        known=known,
        rho_max=sensing.rho_max,
    )
    recalled = known | nearest.detected_static if memory else None  # (M, K) known after this step
    e_d, e_r = event_flags(nearest.surface, sensing)  # Eq. (16), (26)
    flags = torch.stack((e_d, e_r), dim=-1)
    if latched is not None:
        flags = torch.maximum(flags, latched)  # Algorithm 1, lines 18-23: flags only ever set to 1
        e_d, e_r = flags[:, 0], flags[:, 1]
    rho_bar_o, obstacle = obstacle_terms(e_d, nearest, sensing)  # Eq. (17)-(21)
    target = relative_geometry(position, attitude, scene.target_center.unbind(-1))  # Eq. (5)-(8)
    rho_bar_b = target.rho / target_distance_scale(cfg.area_max, scene.target_radius)  # Eq. (22)
    if initial:
        flags_a = torch.zeros(eta.shape[0], 2, dtype=eta.dtype, device=eta.device)  # Algorithm 1, line 9
        outcome = torch.zeros_like(step_count)
    else:
        flags_a, outcome = terminal_flags(
            nearest.hit_static,
            nearest.hit_moving,
            left_area(position, cfg.area_max),
            target.rho <= scene.target_radius,
            step_count >= cfg.max_steps,
            eta.dtype,
        )
    # The state: what the vehicle knows. The truth, or with sensor errors the sensed view.
    if sensor_error is None:
        seen = SensedView(
            SensedPose(eta, position, attitude), e_d, e_r, rho_bar_o, obstacle, e_d, target, rho_bar_b, nearest.second
        )
    else:
        seen = sensed_view(
            cfg, eta, nearest, scene.target_center, scene.target_radius, sensor_error, (target, rho_bar_b)
        )
    extra = ()  # etsac's optional sensing blocks, not the paper's state
    if sensing.sense_boundary:
        extra += boundary_terms(*nearest_wall(seen.pose.position, cfg.area_max), seen.pose.attitude, sensing)
    if memory:  # the second block: detected now, or a static obstacle detected before
        e_d2 = torch.maximum(
            detection_flag(seen.second.surface, sensing),
            recalled.gather(1, seen.second.index[:, None])[:, 0].to(eta.dtype),
        )
        extra += second_obstacle_terms(seen.second, sensing, e_d2, rho_bar_max=MEMORY_RHO_BAR_MAX)
    elif sensing.second_obstacle:
        extra += second_obstacle_terms(seen.second, sensing, seen.e_d2)
    v = cfg.vehicle
    if sensing.obstacle_velocity:
        index = nearest.index[:, None, None].expand(-1, 1, dim)
        velocity = scene.obstacle_velocity.gather(1, index)[:, 0]  # (M, d) of the nearest obstacle
        extra += obstacle_velocity_terms(seen.real, velocity, attitude, v.v_max)  # the sonar's body frame
    state = assemble_state(
        dim,
        seen.pose.eta,
        nu,
        v.v_max,
        v.q_max,
        v.r_max,
        cfg.area_max,
        seen.e_d,
        seen.e_r,
        seen.rho_bar_o,
        seen.obstacle,
        seen.rho_bar_b,
        seen.target,
        flags_a,
        seen.pose.attitude,
        extra,
    )
    components = None
    if action is not None:
        progress = None if previous_rho_target is None else previous_rho_target - target.rho
        components = reward_components(
            e_r, rho_bar_o, obstacle, rho_bar_b, target, action, flags_a, cfg.reward, progress
        )
    return {
        **({"known": recalled} if memory else {}),
        "state": state,
        "flags": flags,
        "clearance": nearest.surface,
        "outcome": outcome,
        "flags_a": flags_a,
        "components": components,
        "rho_target": target.rho,
    }
