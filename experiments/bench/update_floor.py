"""How close one SAC update is to its floor: the update's own matrix products, replayed alone.

Records every ATen operation that one ``SAC.update`` runs (forward, autograd backward, Adam, the
soft update; a ``TorchDispatchMode`` sees them all, in order, with their operands), then times,
side by side and interleaved with the real update:

* ``update``: ``SAC.update`` on a sampled batch, as training runs it;
* ``all ops replayed``: the same ATen calls on the same operands, with no Python, no autograd
  bookkeeping and no module calls in between (what is left is the kernels and the dispatcher);
* ``matrix products replayed``: only the ``mm``/``addmm``/``bmm``/``baddbmm`` calls, in their
  order, on their operands (the cache then holds what it holds in the update, roughly);
* ``FLOP floor``: the products' floating-point operations over the rate of one large
  matrix product (1,024 x 1,024 x 1,024) measured in the same process.

    python experiments/bench/update_floor.py                 # 2D batch 64 and 3D batch 128, 1 thread
    python experiments/bench/update_floor.py --rounds 20 --threads 1

With ``--sb3`` (needs ``pip install -e ".[bench]"``) it also times Stable-Baselines3 SAC's update
at the same sizes in the same rounds (as ``sb3_updates.py`` does).
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import torch
from torch.utils._python_dispatch import TorchDispatchMode
from updates import SIZES, make  # this folder's helper: a learner and a filled buffer at the paper's sizes

aten = torch.ops.aten
MATMULS = {aten.mm.default, aten.addmm.default, aten.bmm.default, aten.baddbmm.default}


def matmul_flops(func, args) -> int:
    """Floating-point operations (2 per multiply-add) of one recorded matrix product."""
    if func in (aten.mm.default, aten.bmm.default):
        a, b = args[0], args[1]
    else:  # addmm(bias, a, b) / baddbmm(bias, a, b)
        a, b = args[1], args[2]
    batch = a.shape[0] if a.dim() == 3 else 1
    return 2 * batch * a.shape[-2] * a.shape[-1] * b.shape[-1]


class Recorder(TorchDispatchMode):
    """Keeps (func, args, kwargs) of every ATen call made while active."""

    def __init__(self):
        super().__init__()
        self.calls: list[tuple] = []

    def __torch_dispatch__(self, func, types, args=(), kwargs=None):
        kwargs = kwargs or {}
        self.calls.append((func, args, kwargs))
        return func(*args, **kwargs)


@torch.no_grad()
def replay(calls) -> None:
    for func, args, kwargs in calls:
        func(*args, **kwargs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--rounds", type=int, default=12, help="interleaved rounds")
    parser.add_argument("--updates", type=int, default=30, help="updates (or replays) per variant per round")
    parser.add_argument("--sb3", action="store_true", help="also time Stable-Baselines3 SAC in the same rounds")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    print(f"# {platform.machine()}, torch {torch.__version__}, {args.threads} thread(s)")
    big_a, big_b = torch.randn(1024, 1024), torch.randn(1024, 1024)
    for dim in SIZES:
        agent, buffer, batch = make(dim)
        for _ in range(20):
            agent.update(buffer.sample(batch))
        recorder = Recorder()
        with recorder:
            agent.update(buffer.sample(batch))
        calls = recorder.calls
        products = [call for call in calls if call[0] in MATMULS]
        flops = sum(matmul_flops(func, call_args) for func, call_args, _ in products)

        def repeat(function):
            return lambda count: [function() for _ in range(count)]

        variants = {  # name -> run(count): count updates (or replays) in a row
            "update": repeat(lambda: agent.update(buffer.sample(batch))),
            "all ops replayed": repeat(lambda: replay(calls)),
            "matrix products replayed": repeat(lambda: replay(products)),
            "1024^3 product": repeat(lambda: torch.mm(big_a, big_b)),
        }
        sb3 = None
        if args.sb3:
            from sb3_updates import make_sb3_sac  # this folder's helper

            sb3 = make_sb3_sac(dim)
            variants["Stable-Baselines3 update"] = lambda count: sb3.train(gradient_steps=count, batch_size=batch)
        times: dict[str, list[float]] = {name: [] for name in variants}
        for _ in range(args.rounds):
            for name, run in variants.items():
                count = 3 if name == "1024^3 product" else args.updates
                start = time.perf_counter()
                run(count)
                times[name].append((time.perf_counter() - start) / count)
        median = {name: statistics.median(values) for name, values in times.items()}
        rate = 2 * 1024**3 / median["1024^3 product"]
        print(
            f"{dim}, batch {batch}: {len(calls)} ATen calls per update, {len(products)} matrix products, "
            f"{flops / 1e6:.0f} MFLOP; large-product rate {rate / 1e9:.1f} GFLOP/s"
        )
        floor = flops / rate
        for name in ("update", "all ops replayed", "matrix products replayed", "Stable-Baselines3 update"):
            if name in median:
                print(f"  {name:<26} {median[name] * 1e3:7.2f} ms  ({median[name] / floor:.2f} x FLOP floor)")
        print(f"  {'FLOP floor':<26} {floor * 1e3:7.2f} ms")
        if sb3 is not None:
            print(
                f"  etsac / SB3 {median['update'] / median['Stable-Baselines3 update']:.2f}; matrix products alone "
                f"/ SB3 {median['matrix products replayed'] / median['Stable-Baselines3 update']:.2f}",
                flush=True,
            )


if __name__ == "__main__":
    main()
