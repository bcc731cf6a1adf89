"""The disturbance process of an environment's N vehicles, step by step (beyond the paper).

``DisturbanceProcess`` holds what the disturbances of ``cfg.disturbance`` keep between steps: each
vehicle's disturbance and sensor stream keys, its episode's ``Conditions`` (current, forces,
actuator faults; ``etsac.sim.disturbances.episode_draws``) and sensor error magnitudes
(``etsac.sim.sensing.sensor_errors``), the episode keys of the running episodes. Its methods are the
parts of a step: ``step_normals`` (the step's standard normals), ``actuate`` (the actuator chain),
``water`` (current and the d of Eq. (3)) and ``sensor_error`` (imperfect sonar and navigation).
With ``disturbance`` off none of it exists and the step is the paper's.
"""

from __future__ import annotations

import torch

from etsac.sim import rng
from etsac.sim.config.memory_layout import assign_rows, packed
from etsac.sim.config.scenario import ScenarioConfig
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
from etsac.sim.sensing.sensor_errors import SENSOR_SALT
from etsac.sim.sensing.sensor_errors import errors as sensor_errors
from etsac.sim.sensing.sensor_errors import magnitudes as sensor_magnitudes


class DisturbanceProcess:
    """The disturbances of N vehicles with stream keys ``keys`` (N, 2) in their episodes ``episode`` (N,).

    Attributes (each ``None`` where its part is off):
        conditions: the running episodes' ``Conditions`` (packed, written in place by a step).
        disturbance_keys, sensor_keys: (N, 2) the vehicles' disturbance and sensor stream keys.
        sensor_magnitudes: (N, 7) the running episodes' sensor error magnitudes.
        episode_keys: by stream (``"disturbance"``, ``"sensor"``), (N,) int64 the running episodes'
            keys (``rng.episode_keys``), kept so that a step does not hash them again.
    """

    def __init__(self, cfg: ScenarioConfig, keys: torch.Tensor, episode: torch.Tensor, dtype, tau_max: torch.Tensor):
        self.cfg, self.dim, self.dtype, self.tau_max = cfg, cfg.dim, dtype, tau_max
        disturbance = cfg.disturbance
        self.conditions: Conditions | None = None
        self.disturbance_keys: torch.Tensor | None = None
        self.sensor_keys: torch.Tensor | None = None
        self.sensor_magnitudes: torch.Tensor | None = None
        self.episode_keys: dict[str, torch.Tensor] = {}
        if disturbance.active:
            # What a step's draws hash first: each stream's episode key (renewed at an episode's
            # start, ``renew_episode_keys``) and the step's hash, looked up in a table.
            self.step_hashes = rng.step_hashes(cfg.max_steps + 1, keys.device)
            self.disturbance_keys = rng.salted_keys(keys, DISTURBANCE_SALT)
            self.conditions = draw_conditions(
                disturbance, self.dim, self.disturbance_keys, torch.zeros_like(episode), dtype
            )
            dofs = 5 if self.dim == 3 else 3
            force = disturbance.force
            self.force_amplitude = torch.tensor(list(force.amplitude) or [0.0] * dofs, dtype=dtype, device=keys.device)
            self.force_noise_std = torch.tensor(list(force.noise_std) or [0.0] * dofs, dtype=dtype, device=keys.device)
        # Imperfect sonar and navigation draw from streams of their own (etsac/sim/sensing/sensor_errors.py).
        if disturbance.sensors_on:
            self.sensor_keys = rng.salted_keys(keys, SENSOR_SALT)
            self.sensor_magnitudes = sensor_magnitudes(disturbance.sensors, self.sensor_keys, episode, dtype)
        self.renew_episode_keys(episode, None)

    # ------------------------------------------------------------ episodes
    def renew_episode_keys(self, episode: torch.Tensor, ids: torch.Tensor | None) -> None:
        """The disturbance and sensor streams' keys of the episodes ``episode`` (N,) now running of
        vehicles ``ids`` (``None``: all), ``rng.episode_keys``."""
        streams = {"disturbance": self.disturbance_keys, "sensor": self.sensor_keys}
        for name, keys in streams.items():
            if keys is None:
                continue
            if ids is None:
                self.episode_keys[name] = rng.episode_keys(keys, episode)
            else:
                self.episode_keys[name][ids] = rng.episode_keys(keys[ids], episode[ids])

    def episode_draws(self, ids: torch.Tensor, episode: torch.Tensor) -> dict:
        """What episode ``episode`` (M,) of vehicles ``ids`` draws at its start besides its layout:
        ``conditions`` (its current, forces, actuator faults) and ``sensor_magnitudes`` (M, 7), where on."""
        draws = {}
        if self.conditions is not None:
            draws["conditions"] = draw_conditions(
                self.cfg.disturbance, self.dim, self.disturbance_keys[ids], episode, self.dtype
            )
        if self.sensor_keys is not None:
            draws["sensor_magnitudes"] = sensor_magnitudes(
                self.cfg.disturbance.sensors, self.sensor_keys[ids], episode, self.dtype
            )
        return draws

    def start_episodes(self, ids: torch.Tensor, episode: torch.Tensor, draws: dict) -> None:
        """Vehicles ``ids`` start the episodes of ``episode`` (N,) with their ``episode_draws``."""
        if self.conditions is not None:  # this episode's current, forces, actuator faults
            assign_rows(self.conditions, ids, draws["conditions"])
            self.renew_episode_keys(episode, ids)
        if self.sensor_keys is not None:  # this episode's sensor error magnitudes
            self.sensor_magnitudes[ids] = draws["sensor_magnitudes"]

    def state_dict(self, rows: slice) -> dict | None:
        """The running episodes' conditions of vehicles ``rows`` by name, or ``None`` where off."""
        if self.conditions is None:
            return None
        return {name: value[rows].clone() for name, value in self.conditions.state_dict().items()}

    def load(self, conditions: dict | None, episode: torch.Tensor, placed) -> None:
        """Continue from saved ``conditions`` (``state_dict``) in the episodes ``episode`` (N,);
        ``placed`` puts a saved tensor on this device and dtype. The sensor magnitudes and episode keys
        are pure functions of the stream keys and the episodes, drawn again."""
        if self.conditions is not None:
            if conditions is None:
                raise ValueError(
                    "the saved environment has no disturbance conditions, but this scenario has disturbances on."
                )
            self.conditions = packed(Conditions(**{name: placed(value) for name, value in conditions.items()}))
        if self.sensor_keys is not None:
            self.sensor_magnitudes = sensor_magnitudes(
                self.cfg.disturbance.sensors, self.sensor_keys, episode, self.dtype
            )
        self.renew_episode_keys(episode, None)

    # ------------------------------------------------------------ a step
    def step_normals(self, episode: torch.Tensor, step_count: torch.Tensor, moving_slots) -> dict[str, torch.Tensor]:
        """This step's standard normals from the vehicles' disturbance streams, by part: ``current``
        (N, 2), ``force`` (N, D), ``turn`` (N, len(moving_slots)) one column per moving slot, only the
        parts that draw.

        Every part's draws have fixed columns (``etsac.sim.disturbances.episode_draws``: CURRENT_COLUMNS,
        ...), and a column's normal comes from its pair of columns (Box-Muller): one draw covers the
        pairs that hold a wanted column, and skips the rest (the static slots' turning columns),
        without changing any value.
        """
        disturbance, parts = self.cfg.disturbance, {}
        if disturbance.current_on and disturbance.current_varies:
            parts["current"] = [CURRENT_COLUMNS + j for j in range(2)]
        if disturbance.force_on and any(s > 0 for s in disturbance.force.noise_std):
            parts["force"] = [FORCE_COLUMNS + j for j in range(self.force_amplitude.shape[0])]
        if disturbance.turning_on and moving_slots:
            parts["turn"] = [TURN_COLUMNS + k for k in moving_slots]
        if not parts:
            return {}
        pairs = tuple(sorted({column // 2 for columns in parts.values() for column in columns}))
        normals = step_normals(
            self.disturbance_keys,
            episode,
            step_count,
            pairs,
            self.dtype,
            self.episode_keys["disturbance"],
            self.step_hashes[step_count],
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

    def sensor_error(
        self, ids: torch.Tensor | None, episode: torch.Tensor, step: torch.Tensor, size: torch.Tensor | None = None
    ) -> dict | None:
        """The sensor errors (``etsac.sim.sensing.sensor_errors.errors``) of vehicles ``ids``
        (``None``: all) at ``step`` (M,) of ``episode`` (M,), or ``None`` when ``disturbance.sensors``
        is off; ``size``: that episode's magnitudes (M, 7) where known."""
        if self.sensor_keys is None:
            return None
        errors = self.cfg.disturbance.sensors
        if ids is None:  # a step: the magnitudes and episode keys of the running episodes
            keys, size, episode_key = self.sensor_keys, self.sensor_magnitudes, self.episode_keys["sensor"]
        else:  # a first state, possibly of an episode drawn ahead (etsac.sim.layouts.next_episodes)
            keys, episode_key = self.sensor_keys[ids], None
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
            self.step_hashes[step],
        )

    def actuate(self, action: torch.Tensor) -> torch.Tensor:
        """The force and torques (N, A) the actuators deliver for the commanded ``action`` (N, A)."""
        c = self.conditions
        line, delayed = delay_line(c.delay_line, action, c.delay)  # the action of k periods ago
        c.delay_line.copy_(line)  # the conditions are packed (etsac.sim.config.memory_layout.packed): written in place
        command = faulty_input(delayed, c.stuck, c.stuck_value, c.effectiveness, c.tau_scale) * self.tau_max
        if self.cfg.disturbance.actuator.lag_time[1] > 0:
            command = lagged(c.tau_applied, command, c.lag_time, self.cfg.integration.control_period)
        c.tau_applied.copy_(command)  # a reset rewrites its rows in place; info["tau"] keeps this step's
        return command

    def water(self, step_count: torch.Tensor, normals: dict):
        """This control period's current: its uniform part (N, 3|2) m/s and its spatial part (a
        function of x, y), each ``None`` where off, and the d of Eq. (3) (N, 5|3) (or ``None``);
        ``normals``: this step's ``step_normals``."""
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
                c.force_noise.copy_(gauss_markov(c.force_noise, self.force_noise_std, force_cfg.noise_time, dt, normal))
            start = (step_count - 1).to(self.dtype) * dt  # d is evaluated at the period's start and held
            force = disturbance_force(
                start,
                self.force_amplitude,
                c.force_scale,
                c.force_frequency,
                c.force_phase,
                c.force_noise,
                self.force_noise_std,
            )
        return current, current_field, force
