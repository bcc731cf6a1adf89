"""The oracle as a policy: A* on the true map and the pursuit follower, ``policy=oracle``.

A reference for path length and time, not a competitor: unlike every other baseline it reads the
true layout from the environment (``env.scene``: the obstacles, their radii and the movers'
velocities). At each vehicle's episode start (``reset``) it plans that vehicle's path with
``etsac.sim.planning.plan_path``, trying the oracle's ``buffers`` in order and taking the first
that gives a path (the straight line to the target when none does); every control period
``PursuitController.act`` drives the paths, slowing for the movers' known motion. Unlike
``oracle_check`` it does not drive each buffer to choose among them, nor plan around the regions
movers sweep, so on a layout that needs either it can do worse than the oracle's record.
With ``first_episodes_only`` it plans only each vehicle's first episode, the one ``etsac.evaluate``
records (``policy=oracle`` does so): the later episodes a batch steps through until its last
vehicle finishes drive straight at their targets, unplanned and unrecorded.

On a layout that stores the oracle's record (the benchmark's frozen splits: its ``oracle`` field,
``etsac.sim.planning.OracleRecord``), the first episode follows the stored waypoints instead of
planning again (``first_layouts``, from the rollout): the path that passed ``oracle_check``, with
the buffer it chose and, where movers needed it, round their sweeps; and no A* at evaluation time.
Layouts without it (user files, random episodes, every later episode) are planned as above.
Settings: ``OracleConfig`` (docs/environment.md, "The oracle").
"""

from __future__ import annotations

import numpy as np
import torch

from etsac.sim import AUVEnv
from etsac.sim.layouts.layout import Layout, Obstacle
from etsac.sim.planning import OracleConfig, PursuitController, plan_path


def scene_layout(env: AUVEnv, vehicle: int) -> Layout:
    """The layout vehicle ``vehicle`` of ``env`` runs now: its start pose, target and obstacles
    (movers at their present positions and velocities)."""
    scene, dim = env.scene, env.dim
    start = scene.start_eta[vehicle].double().tolist()
    obstacles = [
        Obstacle(
            scene.obstacle_center[vehicle, k].double().tolist(),
            float(scene.obstacle_radius[vehicle, k]),
            scene.obstacle_velocity[vehicle, k].double().tolist() if bool(scene.obstacle_moving[vehicle, k]) else None,
        )
        for k in range(scene.obstacle_radius.shape[1])
        if bool(scene.obstacle_active[vehicle, k])
    ]
    return Layout(
        name=f"vehicle-{vehicle}",
        dim=dim,
        start_position=start[:dim],
        start_heading=start[-1],
        start_pitch=start[3] if dim == 3 else 0.0,
        target_center=scene.target_center[vehicle].double().tolist(),
        target_radius=float(scene.target_radius[vehicle]),
        obstacles=obstacles,
    )


def stored_waypoints(layout: Layout) -> np.ndarray | None:
    """The oracle's path (W, d) m that ``layout`` stores (its ``oracle`` field's ``waypoints``, from
    the start to the target centre), or ``None`` when it stores none."""
    record = layout.oracle or {}
    points = record.get("waypoints")
    if not points:
        return None
    return np.asarray(points, dtype=np.float64).reshape(-1, layout.dim)


class OraclePolicy:
    """The planner and follower of ``etsac.sim.planning`` on ``env``'s true map, as a policy.

    ``waypoints``: each vehicle's planned path (W_i, d) m; ``planned`` (N,) bool: whether A* found
    it or a stored one was followed (else the straight line); ``stored`` (N,) bool: whether the
    vehicle's first episode followed its layout's stored path; ``first_episodes_only``: plan only each vehicle's
    first episode (module docstring). Actions (N, A) in [-1, 1].
    """

    needs = frozenset({"pose", "velocity"})

    def __init__(self, env: AUVEnv, oracle: OracleConfig | None = None, first_episodes_only: bool = False):
        self.env, self.cfg = env, env.cfg
        self.oracle = (oracle or OracleConfig()).validate()
        self.first_episodes_only = first_episodes_only
        self.started = torch.zeros(env.num_envs, dtype=torch.bool)
        self.waypoints: list[np.ndarray] | None = None
        self.planned = torch.zeros(env.num_envs, dtype=torch.bool)
        self.stored = torch.zeros(env.num_envs, dtype=torch.bool)
        self.stored_paths: list[np.ndarray | None] = [None] * env.num_envs
        self.controller: PursuitController | None = None

    def first_layouts(self, layouts: list[Layout]) -> None:
        """The N layouts of the vehicles' first episodes (``etsac.evaluation.policy_protocol``): keep
        the waypoints (W, d) m of those that store the oracle's record (``oracle.waypoints``)."""
        self.stored_paths = [stored_waypoints(lay) for lay in layouts]

    def plan(self, vehicle: int) -> np.ndarray:
        """Vehicle ``vehicle``'s path (W, d) m for the episode it starts now (with
        ``first_episodes_only``, after its first episode: the straight line to the target)."""
        again = bool(self.started[vehicle])
        self.started[vehicle] = True
        if not again and self.stored_paths[vehicle] is not None:  # the split's own path
            self.planned[vehicle] = self.stored[vehicle] = True
            return self.stored_paths[vehicle]
        layout = scene_layout(self.env, vehicle)
        if again and self.first_episodes_only:
            self.planned[vehicle] = False
            return np.array([layout.start_position, layout.target_center], dtype=np.float64)
        for buffer in self.oracle.buffers:
            path = plan_path(layout, self.cfg, self.oracle, buffer)
            if path is not None:
                self.planned[vehicle] = True
                return path.waypoints
        self.planned[vehicle] = False
        return np.array([layout.start_position, layout.target_center], dtype=np.float64)

    def reset(self, episode_start: torch.Tensor) -> None:
        """Plan the paths of the vehicles whose episode starts now, (N,) bool; the others keep theirs."""
        starting = episode_start.nonzero()[:, 0].tolist()
        if self.waypoints is None:
            self.waypoints = [None] * self.env.num_envs
            starting = list(range(self.env.num_envs))
        for i in starting:
            self.waypoints[i] = self.plan(i)
        progress = self.controller.progress.clone() if self.controller is not None else None
        self.controller = PursuitController(self.cfg, self.waypoints, self.oracle, torch.float64, self.env.device)
        if progress is not None:
            self.controller.progress = torch.where(episode_start.to(progress.device), 0.0, progress)

    def __call__(self, state: torch.Tensor, readings: dict) -> torch.Tensor:
        if self.controller is None:
            self.reset(torch.ones(self.env.num_envs, dtype=torch.bool))
        scene = self.env.scene
        action, _ = self.controller.act(
            readings["pose"].double(),
            readings["velocity"].double(),
            scene.obstacle_center.double(),
            scene.obstacle_velocity.double(),
            scene.obstacle_radius.double(),
            list(self.env.episode_state.moving_slots),
            moving=scene.obstacle_moving & scene.obstacle_active,  # a vehicle slows for its own movers only
        )
        return action.to(state.dtype)
