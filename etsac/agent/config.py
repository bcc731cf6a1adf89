"""Typed configuration of the SAC learner (paper Sec. 3.3, Table 2; its open points: docs/environment.md).

Also the Hydra schema of the ``agent`` config group. The learner knows nothing of AUVs: state and
action sizes come from the environment at construction time.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from etsac.configuration import yaml_defaults
from etsac.finite import non_finite


class Activation(Enum):
    relu = "relu"
    tanh = "tanh"
    elu = "elu"


@dataclass
@yaml_defaults("agent/sac.yaml")
class SACConfig:
    """Hyperparameters of ET-SAC. Every value is written once, in ``conf/agent/sac.yaml``; the
    defaults of ``SACConfig()`` are read from it (``etsac.configuration.yaml_defaults``), resolved
    for a 2D scenario: the paper's 2D values (Table 2).

    ``target_entropy`` is H0 of Eq. (45) (-0.5 in 2D, -3.0 in 3D). ``buffer_capacity`` is B and
    ``batch_size`` is b_s. ``learning_starts`` = 0 means "when the buffer is full" (Algorithm 1,
    line 27: |D| == B); a positive value starts updates once |D| reaches it. ``validate`` refuses
    NaN and +-inf in every float setting (no setting gives inf a meaning).
    """

    actor_hidden: list[int]  # hidden sizes of pi_omega
    critic_hidden: list[int]  # hidden sizes of each Q_theta
    activation: Activation
    actor_lr: float  # lambda_omega
    critic_lr: float  # lambda_theta
    alpha_lr: float  # lambda_alpha
    gamma: float
    tau: float  # soft update weight rho of Eq. (39)
    init_alpha: float  # initial temperature alpha_0 (open point: docs/environment.md)
    target_entropy: float  # H0, per dimension
    log_std_min: float  # bounds of ln(sigma) (open point)
    log_std_max: float
    batch_size: int  # b_s, per dimension
    buffer_capacity: int  # B, per dimension
    learning_starts: int  # 0: when |D| == B (the paper)
    updates_per_step: int  # U gradient updates per environment step
    bootstrap_on_truncation: bool  # False: the paper's done on every terminal
    fused_critic: bool  # the twin critics as one batched network (same maths)
    fused_adam: bool  # torch's fused/foreach Adam where available (same maths)
    cuda_graph: bool  # CUDA only: the update captured once as a CUDA graph, then replayed
    # Not in the paper (0 keeps it exact): after every actor step an average of the actor's weights
    # moves towards them by this weight, omega_avg <- omega_avg + w (omega - omega_avg) (Eq. (39)'s
    # form); the deterministic policy (evaluation, best.pt, exported policies) is the average.
    actor_average: float

    def validate(self) -> SACConfig:
        def need(ok: bool, message: str) -> None:
            if not ok:
                raise ValueError(f"agent: {message}")

        bad = non_finite(self)  # every float setting: NaN and +-inf are refused
        if bad is not None:
            need(False, f"{bad[0]} must be a finite number, got {bad[1]}.")
        valid_activations = [a.value for a in Activation]
        need(
            self.activation in list(Activation) or self.activation in valid_activations,
            f"activation must be one of {valid_activations}, got {self.activation!r}.",
        )
        need(
            len(self.actor_hidden) >= 1 and all(h >= 1 for h in self.actor_hidden),
            f"actor_hidden must be a non-empty list of positive sizes, got {self.actor_hidden}.",
        )
        need(
            len(self.critic_hidden) >= 1 and all(h >= 1 for h in self.critic_hidden),
            f"critic_hidden must be a non-empty list of positive sizes, got {self.critic_hidden}.",
        )
        for name in ("actor_lr", "critic_lr", "alpha_lr", "init_alpha"):
            need(getattr(self, name) > 0, f"{name} must be positive, got {getattr(self, name)}.")
        need(0 < self.gamma <= 1, f"gamma must be in (0, 1], got {self.gamma}.")
        need(0 < self.tau <= 1, f"tau must be in (0, 1], got {self.tau}.")
        need(0 <= self.actor_average <= 1, f"actor_average must be in [0, 1] (0: off), got {self.actor_average}.")
        need(
            self.log_std_min < self.log_std_max,
            f"log_std_min ({self.log_std_min}) must be below log_std_max ({self.log_std_max}).",
        )
        need(self.batch_size >= 1, f"batch_size must be at least 1, got {self.batch_size}.")
        need(
            self.buffer_capacity >= self.batch_size,
            f"buffer_capacity ({self.buffer_capacity}) must be at least batch_size ({self.batch_size}).",
        )
        need(
            0 <= self.learning_starts <= self.buffer_capacity,
            f"learning_starts must be in [0, buffer_capacity], got {self.learning_starts}.",
        )
        need(self.updates_per_step >= 1, f"updates_per_step must be at least 1, got {self.updates_per_step}.")
        need(
            not self.cuda_graph or self.fused_adam,
            "cuda_graph=true needs fused_adam=true (the for-loop Adam keeps its step counts on the CPU, "
            "which a CUDA graph cannot capture).",
        )
        return self
