"""Gradient updates per second at the paper's sizes (Table 2 networks; batch 64 in 2D, 128 in 3D).

Every variant is timed in the same process, interleaved round by round, one torch thread; the
median per-update time is printed with the 10th-90th percentile range. Variants: the readable
reference (two separate critics, for-loop Adam) and the fast switches over the same maths (fused
critic, fused Adam).

    python experiments/bench/updates.py
    python experiments/bench/updates.py --device cuda --rounds 20 --batch-sizes 64 128 256 1024

On CUDA a fifth variant, ``cuda graph`` (``agent.cuda_graph=true``), replays the whole update as
one CUDA graph.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import torch

from etsac.agent import SAC, ReplayBuffer, SACConfig

SIZES = {"2d": (17, 2, 64, -0.5), "3d": (26, 3, 128, -3.0)}  # state, action, batch, H0
VARIANTS = {
    "reference": dict(fused_critic=False, fused_adam=False),
    "fused critic": dict(fused_critic=True, fused_adam=False),
    "fused adam": dict(fused_critic=False, fused_adam=True),
    "fused both": dict(fused_critic=True, fused_adam=True),
}


def make(dim: str, variant: dict | None = None, device: str = "cpu", batch: int | None = None):
    """A SAC learner at the paper's sizes for ``dim`` with the ``variant`` switches, a buffer of
    10,000 random transitions of those sizes, and the minibatch size (the paper's by default)."""
    state_dim, action_dim, paper_batch, entropy = SIZES[dim]
    batch = batch or paper_batch
    cfg = SACConfig(batch_size=batch, buffer_capacity=10_000, target_entropy=entropy, **(variant or {}))
    agent = SAC(state_dim, action_dim, cfg, device=device)
    buffer = ReplayBuffer(10_000, state_dim, action_dim, device=device)
    n = 10_000
    buffer.add(
        torch.randn(n, state_dim, device=device),
        torch.rand(n, action_dim, device=device) * 2 - 1,
        torch.randn(n, device=device) * 0.01,
        torch.randn(n, state_dim, device=device),
        torch.rand(n, device=device) < 0.01,
        torch.zeros(n, dtype=torch.bool, device=device),
    )
    return agent, buffer, batch


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--device", default="cpu")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--rounds", type=int, default=10, help="interleaved rounds")
    parser.add_argument("--updates", type=int, default=50, help="updates per variant per round")
    parser.add_argument(
        "--batch-sizes",
        nargs="+",
        type=int,
        default=None,
        help="minibatch sizes to time (default: the paper's, 64 in 2D and 128 in 3D)",
    )
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    print(f"# {platform.machine()}, torch {torch.__version__}, device {args.device}, {args.threads} thread(s)")
    variants = dict(VARIANTS)
    if args.device.startswith("cuda"):  # the CUDA-graph switch exists only there
        variants["cuda graph"] = dict(fused_critic=True, fused_adam=True, cuda_graph=True)
    for dim, batch_size in [(dim, b) for dim in SIZES for b in (args.batch_sizes or [None])]:
        runs = {name: make(dim, variant, args.device, batch_size) for name, variant in variants.items()}
        times: dict[str, list[float]] = {name: [] for name in runs}
        for agent, buffer, batch in runs.values():  # warm-up
            for _ in range(10):
                agent.update(buffer.sample(batch))
        for _ in range(args.rounds):
            for name, (agent, buffer, batch) in runs.items():
                if args.device.startswith("cuda"):
                    torch.cuda.synchronize()
                start = time.perf_counter()
                for _ in range(args.updates):
                    agent.update(buffer.sample(batch))
                if args.device.startswith("cuda"):
                    torch.cuda.synchronize()
                times[name].append((time.perf_counter() - start) / args.updates)
        reference = statistics.median(times["reference"])
        batch = runs["reference"][2]
        for name, values in times.items():
            values = sorted(values)
            median = statistics.median(values)
            low, high = values[len(values) // 10], values[-1 - len(values) // 10]
            print(
                f"{dim} b{batch:<4} {name:<13} {median * 1e3:7.2f} ms  [{low * 1e3:.2f}-{high * 1e3:.2f}]  "
                f"{1 / median:7.0f} updates/s  x{reference / median:.2f} vs reference",
                flush=True,
            )


if __name__ == "__main__":
    main()
