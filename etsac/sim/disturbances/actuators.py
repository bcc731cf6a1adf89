"""From the policy's action to the force and torques of Eq. (3), with actuator faults and delay.

The chain, in order (each part a pure function): the delay line (the action of k control periods
ago), stuck inputs, loss of effectiveness and a lower tau_max, then a first-order lag of the force
itself. Off (``disturbance.actuator`` at its defaults) the environment skips all of it and applies
tau = a * tau_max, Eq. (25).
"""

from __future__ import annotations

import torch


def delay_line(line: torch.Tensor, action: torch.Tensor, delay: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Push ``action`` (M, A) into ``line`` (M, L, A), newest first; return (line', the action of
    ``delay`` (M,) int64 steps ago). A delay of 0 returns ``action`` itself; the line starts each
    episode at zeros, so the first k steps of an episode apply a zero action."""
    line = torch.cat((action[:, None], line[:, :-1]), dim=1)
    index = delay.view(-1, 1, 1).expand(-1, 1, action.shape[-1])
    return line, line.gather(1, index)[:, 0]


def faulty_input(
    action: torch.Tensor,
    stuck: torch.Tensor,
    stuck_value: torch.Tensor,
    effectiveness: torch.Tensor,
    tau_scale: torch.Tensor,
) -> torch.Tensor:
    """The normalised input the actuators deliver, (M, A): stuck inputs (M, A) bool held at
    ``stuck_value``, then each input times its ``effectiveness`` (M, A) and ``tau_scale`` (M,)."""
    held = torch.where(stuck, stuck_value, action)
    return held * effectiveness * tau_scale[:, None]


def lagged(tau_applied: torch.Tensor, tau_command: torch.Tensor, lag_time: torch.Tensor, dt: float) -> torch.Tensor:
    """The force of the next control period through a first-order lag T tau_dot = tau_command - tau,
    discretised over ``dt`` s: tau' = tau_command + (tau - tau_command) e^{-dt/T} (the lag's exact
    value at the period's end, held over the period like the action); T = 0 (M,) gives
    tau_command at once. Shapes (M, A), N and N*m."""
    decay = torch.where(lag_time > 0, torch.exp(-dt / lag_time.clamp(min=1e-12)), torch.zeros_like(lag_time))
    return tau_command + (tau_applied - tau_command) * decay[:, None]


__all__ = ["delay_line", "faulty_input", "lagged"]
