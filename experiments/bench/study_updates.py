"""Learner-updates per second of a study: S learners updated as one ``StackedSAC`` against one ``SAC``.

At the paper's sizes (Table 2 networks; b_s 64 in 2D, 128 in 3D), each S of ``--learners`` and the
single learner are timed in the same process, interleaved round by round; every call is one update
of every learner (minibatch draw and noise included). Printed per S: the median time of one call,
learner-updates per second (S / that time) and the time per learner against the single ``SAC``.
With ``--graph`` (CUDA only) each S is also timed with ``agent.cuda_graph=true``.

    python experiments/bench/study_updates.py                                   # CPU, one thread
    python experiments/bench/study_updates.py --device cuda --learners 1 4 16 64 256 --graph
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import torch

from etsac.agent import SAC, ReplayBuffer, SACConfig
from etsac.agent.stacked_buffer import StackedReplayBuffer
from etsac.agent.stacked_sac import StackedSAC

SIZES = {"2d": (17, 2, 64, -0.5), "3d": (26, 3, 128, -3.0)}  # state, action, b_s, H0
FILL = 4096


def random_transitions(shape: tuple[int, ...], state_dim: int, action_dim: int, device) -> dict:
    return dict(
        state=torch.randn(*shape, state_dim, device=device),
        action=torch.rand(*shape, action_dim, device=device) * 2 - 1,
        reward=torch.randn(*shape, device=device) * 0.01,
        next_state=torch.randn(*shape, state_dim, device=device),
        terminated=torch.rand(*shape, device=device) < 0.01,
        truncated=torch.zeros(*shape, dtype=torch.bool, device=device),
    )


def single_update(dim: str, device: str):
    state_dim, action_dim, batch, entropy = SIZES[dim]
    cfg = SACConfig(batch_size=batch, buffer_capacity=FILL, target_entropy=entropy)
    torch.manual_seed(0)
    agent = SAC(state_dim, action_dim, cfg, device=device)
    buffer = ReplayBuffer(FILL, state_dim, action_dim, device=device)
    buffer.add(**random_transitions((FILL,), state_dim, action_dim, device))
    return lambda: agent.update(buffer.sample(batch))


def stacked_update(dim: str, learners: int, device: str, graph: bool):
    state_dim, action_dim, batch, entropy = SIZES[dim]
    cfg = SACConfig(batch_size=batch, buffer_capacity=FILL, target_entropy=entropy, cuda_graph=graph)
    agent = StackedSAC(state_dim, action_dim, cfg, list(range(learners)), device=device)
    buffer = StackedReplayBuffer(learners, FILL, state_dim, action_dim, agent.streams, device=device)
    buffer.add(**random_transitions((learners, FILL), state_dim, action_dim, device))

    def update():
        sample = buffer.sample(batch)
        sample.update(agent.update_noise(batch))
        return agent.update(sample)

    return update


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dims", nargs="+", default=["2d", "3d"], choices=sorted(SIZES))
    parser.add_argument("--learners", type=int, nargs="+", default=[1, 2, 3, 4, 8])
    parser.add_argument("--device", default="cpu")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--updates", type=int, default=20, help="timed calls per variant per round")
    parser.add_argument("--graph", action="store_true", help="also agent.cuda_graph=true (CUDA only)")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    cuda = args.device.startswith("cuda")
    name = torch.cuda.get_device_name(args.device) if cuda else platform.processor() or platform.machine()
    print(
        f"# {name}, torch {torch.__version__}, {args.threads} thread(s); median of {args.rounds} interleaved rounds "
        f"of {args.updates} calls"
    )
    for dim in args.dims:
        variants = {"SAC": (1, single_update(dim, args.device))}
        for learners in args.learners:
            variants[f"S={learners}"] = (learners, stacked_update(dim, learners, args.device, graph=False))
            if args.graph:
                variants[f"S={learners} graph"] = (learners, stacked_update(dim, learners, args.device, graph=True))
        times: dict[str, list[float]] = {key: [] for key in variants}
        for _ in range(args.rounds):
            for key, (_, call) in variants.items():
                for _ in range(5):  # warm-up (and, with a graph, the capture)
                    call()
                if cuda:
                    torch.cuda.synchronize(args.device)
                start = time.perf_counter()
                for _ in range(args.updates):
                    call()
                if cuda:
                    torch.cuda.synchronize(args.device)
                times[key].append((time.perf_counter() - start) / args.updates)
        single = statistics.median(times["SAC"])
        print(f"\n| {dim} | learners | ms per call | learner-updates/s | ms per learner | per learner / SAC |")
        print("|---|---|---|---|---|---|")
        for key, (learners, _) in variants.items():
            median = statistics.median(times[key])
            print(
                f"| {key} | {learners} | {1000 * median:.2f} | {learners / median:,.0f} "
                f"| {1000 * median / learners:.2f} "
                f"| {median / learners / single:.2f} |"
            )


if __name__ == "__main__":
    main()
