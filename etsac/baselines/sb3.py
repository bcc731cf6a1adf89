"""A Stable-Baselines3 SAC model as a policy of etsac's evaluator (optional; needs stable-baselines3).

Used to evaluate SB3 models trained on the same task through ``etsac.integrations.gymnasium`` with the same
episodes and metrics as etsac's own policies (``python -m etsac.evaluate policy=sb3 model=<zip>
scenario=<name>``; ``experiments/reproduce/sb3_control.py``). Nothing else in etsac imports this module.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch


class SB3Policy:
    """States (N, S) -> deterministic actions (N, A) in [-1, 1] of a saved SB3 ``SAC`` model.

    Args:
        model: path of the ``.zip`` written by ``SAC.save``, or a loaded SB3 model.
        state_dim: S of the scenario it will run on; a model with another observation size is
            rejected. device: torch device the returned actions live on (the model runs on CPU).

    The action space of models trained through the adapter is [-1, 1]^A, so SB3's
    ``predict(..., deterministic=True)`` (tanh of the Gaussian mean, rescaled to the space) is
    the same deterministic action as etsac's a = tanh(mu).
    """

    def __init__(self, model, state_dim: int, device="cpu"):
        if isinstance(model, (str, Path)):
            try:
                from stable_baselines3 import SAC
            except ImportError as err:
                raise ImportError("policy=sb3 needs stable-baselines3: pip install 'etsac[bench]'.") from err
            path = Path(model)
            if not path.is_file():
                raise FileNotFoundError(f"Stable-Baselines3 model file '{path}' does not exist.")
            model = SAC.load(str(path), device="cpu")
        shape = tuple(model.observation_space.shape)
        if shape != (state_dim,):
            raise ValueError(
                f"the Stable-Baselines3 model observes {shape} but the scenario's state has shape "
                f"({state_dim},); pick the scenario it was trained on."
            )
        low, high = model.action_space.low, model.action_space.high
        if not (np.all(low == -1.0) and np.all(high == 1.0)):
            raise ValueError(
                "the Stable-Baselines3 model's action space is not [-1, 1]; it was not trained through "
                "etsac.integrations.gymnasium."
            )
        self.model = model
        self.device = torch.device(device)

    @torch.no_grad()
    def __call__(self, state: torch.Tensor) -> torch.Tensor:
        action, _ = self.model.predict(state.detach().cpu().numpy().astype(np.float32), deterministic=True)
        return torch.as_tensor(np.asarray(action), dtype=state.dtype, device=self.device)

    def act(self, state: torch.Tensor, deterministic: bool = True) -> torch.Tensor:
        """The agent-style interface (``act(state, deterministic=True)``); only the deterministic action
        is offered (the policy itself is the callable that ``etsac.training.periodic_eval.periodic_evaluation``
        takes)."""
        if not deterministic:
            raise ValueError("SB3Policy gives the deterministic action only; call act(state, deterministic=True).")
        return self(state)
