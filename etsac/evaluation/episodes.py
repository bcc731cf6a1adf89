"""The record of M finished episodes as padded per-step tensors: what a rollout produces and what
the metrics and the trajectory figures read.

Time index: step t = 0 .. T-1 is the t-th ``env.step`` of an episode; the pose index runs one
further, t = 0 .. T, where pose 0 is the start. T is the longest episode in the record; entries of
a shorter episode past its end are padding (``valid`` is False there, poses repeat the final one).
Units: metres, radians, seconds; positions in the earth-fixed mission-area frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import torch


@dataclass
class Episodes:
    """M finished episodes, padded to T steps (see module docstring).

    Attributes:
        dim: 2 or 3.
        pose: (T+1, M, 3|5) [x, y, psi] or [x, y, z, theta, psi] before step 0 and after each step.
        action: (T, M, A) normalised actions tau / tau_max in [-1, 1].
        reward: (T, M) the reward of each step, Eq. (32).
        e_d, e_r: (T, M) 0/1 flags of the state reached by each step (``info["E_d"]``,
            ``info["E_r"]``).
        clearance: (T, M) surface distance rho - phi_o of the nearest obstacle after each step
            (``info["clearance"]``; +inf when a layout has no obstacle), m.
        valid: (T, M) bool, step t belongs to episode m (t < length[m]).
        length: (M,) int64 number of steps. outcome: (M,) int64 ``etsac.sim.Outcome`` codes.
        target_center: (M, d) m. target_radius: (M,) m.
        obstacle_center: (T+1, M, K, d) obstacle centres at each pose index, or ``None`` when the
            rollout did not record them. obstacle_radius, obstacle_active, obstacle_moving: (M, K).
        obstacle_velocity: (M, K, d) velocities at the start, m/s.
        names: one label per episode (layout name or "random-<i>").
    """

    dim: int
    pose: torch.Tensor
    action: torch.Tensor
    reward: torch.Tensor
    e_d: torch.Tensor
    e_r: torch.Tensor
    clearance: torch.Tensor
    valid: torch.Tensor
    length: torch.Tensor
    outcome: torch.Tensor
    target_center: torch.Tensor
    target_radius: torch.Tensor
    # The optional scene of the episodes (trajectory figures); a field list like sim.geometry.Bearing's,
    # which the duplicates tool pairs by shape: different records, kept apart on purpose.
    obstacle_center: torch.Tensor | None = None
    obstacle_radius: torch.Tensor | None = None
    obstacle_active: torch.Tensor | None = None
    obstacle_moving: torch.Tensor | None = None
    obstacle_velocity: torch.Tensor | None = None
    names: list[str] = field(default_factory=list)

    @property
    def num_episodes(self) -> int:
        return int(self.length.shape[0])

    @property
    def position(self) -> torch.Tensor:
        """(T+1, M, d) vehicle positions, m."""
        return self.pose[..., : self.dim]

    def select(self, index) -> Episodes:
        """The episodes at ``index`` (a list / tensor of episode indices), trimmed to their length."""
        index = torch.as_tensor(index, dtype=torch.int64)
        t = int(self.length[index].max()) if index.numel() else 0

        def per_step(x, extra=0):
            return None if x is None else x[: t + extra, index]

        def per_episode(x):
            return None if x is None else x[index]

        return Episodes(
            dim=self.dim,
            pose=per_step(self.pose, 1),
            action=per_step(self.action),
            reward=per_step(self.reward),
            e_d=per_step(self.e_d),
            e_r=per_step(self.e_r),
            clearance=per_step(self.clearance),
            valid=per_step(self.valid),
            length=per_episode(self.length),
            outcome=per_episode(self.outcome),
            target_center=per_episode(self.target_center),
            target_radius=per_episode(self.target_radius),
            obstacle_center=per_step(self.obstacle_center, 1),
            obstacle_radius=per_episode(self.obstacle_radius),
            obstacle_active=per_episode(self.obstacle_active),
            obstacle_moving=per_episode(self.obstacle_moving),
            obstacle_velocity=per_episode(self.obstacle_velocity),
            names=[self.names[i] for i in index.tolist()] if self.names else [],
        )
