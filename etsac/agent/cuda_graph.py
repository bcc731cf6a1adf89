"""The update captured as one CUDA graph and replayed (``agent.cuda_graph=true``, CUDA only).

On a GPU an update at the paper's sizes is ~100 small kernels whose launch cost, not their
arithmetic, sets the speed. A CUDA graph records them once and replays them with one launch. The
maths is ``SACUpdate.update``'s (``etsac.agent.sac``; one learner or S stacked), unchanged: the
graph records exactly the kernels that the eager update runs, reading the minibatch from fixed
("static") input tensors.

How one call works (every call is exactly one update):

* calls 1 .. ``warmup``: the eager update on a side stream (CUDA's rule before a capture; it also
  lets Adam create its state and autograd its buffers);
* call ``warmup + 1``: the batch is copied into the static inputs, the eager update is captured
  into a graph (capture runs nothing), then the graph is replayed once;
* later calls: copy the batch in (one device-to-device copy per field) and replay.

Random draws (the policy's noise chi) come in the batch (a study's learners) or from torch's CUDA
generator (one learner), which CUDA graphs support: each replay advances the generator as the
eager kernels would. Learning rates are read when the graph is captured; change them (a
scheduler) and the graph keeps the old ones, so this class refuses to be used with a changed
learning rate. The metrics are returned as fresh tensors (one
copy), so a caller may keep them across updates.
"""

from __future__ import annotations

from collections.abc import Callable

import torch


class GraphedUpdate:
    """Callable ``batch -> metrics`` with the contract of ``SACUpdate.update``, replaying a CUDA graph.

    Args:
        update: the eager update (the bound ``SACUpdate._eager_update``); it must only use
            ``batch`` and state that lives on the GPU.
        optimizers: the optimizers the update steps, to check their learning rates at replay.
        device: the CUDA device everything lives on.
        warmup: eager updates (on a side stream) before the capture; at least 1.
    """

    def __init__(
        self,
        update: Callable[[dict], dict],
        optimizers: list[torch.optim.Optimizer],
        device: torch.device,
        warmup: int = 3,
    ):
        if device.type != "cuda":
            raise ValueError(
                f"agent.cuda_graph=true needs a CUDA device, but the agent is on {device}; "
                f"set device=cuda or agent.cuda_graph=false."
            )
        if warmup < 1:
            raise ValueError(f"GraphedUpdate: warmup must be at least 1, got {warmup}.")
        self.update = update
        self.optimizers = optimizers
        self.device = device
        self.warmup = warmup
        self.calls = 0
        self.graph: torch.cuda.CUDAGraph | None = None
        self.static_batch: dict[str, torch.Tensor] | None = None
        self.static_metrics: torch.Tensor | None = None  # (M, *L) the M metrics, packed
        self.metric_names: list[str] = []
        self.captured_lrs: list[float] = []
        self.side_stream = torch.cuda.Stream(device=device)

    def reset(self) -> None:
        """Forget the graph (it points at the tensors it was captured with): the next calls warm up
        and capture again. Loading an agent's state calls it (``SACUpdate._reset_graph``), since
        loading an optimizer's state makes new moment tensors."""
        self.calls = 0
        self.graph = None
        self.static_batch = None
        self.static_metrics = None

    def _learning_rates(self) -> list[float]:
        return [group["lr"] for optimizer in self.optimizers for group in optimizer.param_groups]

    def _eager_on_side_stream(self, batch: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        self.side_stream.wait_stream(torch.cuda.current_stream(self.device))
        with torch.cuda.stream(self.side_stream):
            metrics = self.update(batch)
        torch.cuda.current_stream(self.device).wait_stream(self.side_stream)
        return metrics

    def _capture(self, batch: dict[str, torch.Tensor]) -> None:
        self.static_batch = {key: value.clone() for key, value in batch.items()}  # every input, noise included
        torch.cuda.synchronize(self.device)
        self.graph = torch.cuda.CUDAGraph()
        with torch.cuda.graph(self.graph):
            metrics = self.update(self.static_batch)
            self.metric_names = list(metrics)
            self.static_metrics = torch.stack([metrics[name] for name in self.metric_names])
        self.captured_lrs = self._learning_rates()

    def __call__(self, batch: dict[str, torch.Tensor]) -> dict[str, torch.Tensor]:
        self.calls += 1
        if self.calls <= self.warmup:
            return self._eager_on_side_stream(batch)
        if self.graph is None:
            self._capture(batch)
        elif self._learning_rates() != self.captured_lrs:
            raise RuntimeError(
                "A learning rate changed after the CUDA graph of the update was captured; "
                "set agent.cuda_graph=false to change learning rates during training."
            )
        if batch.keys() != self.static_batch.keys():
            raise ValueError(
                f"The CUDA graph of the update was captured for a batch of {sorted(self.static_batch)}, "
                f"got {sorted(batch)}."
            )
        for key in self.static_batch:
            if batch[key].shape != self.static_batch[key].shape:
                raise ValueError(
                    f"The CUDA graph of the update was captured for {key} of shape "
                    f"{tuple(self.static_batch[key].shape)}, got {tuple(batch[key].shape)}; keep "
                    f"the batch size fixed or set agent.cuda_graph=false."
                )
            self.static_batch[key].copy_(batch[key], non_blocking=True)
        self.graph.replay()
        values = self.static_metrics.clone()
        return dict(zip(self.metric_names, values.unbind()))
