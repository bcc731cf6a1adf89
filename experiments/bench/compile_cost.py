"""What the compiled simulator step (``make_env(..., compile=True)``, ``compile_env: true``) costs
once: its first call, on an empty inductor cache (cold) and again on the cache that call filled
(warm), per scenario.

Each measurement is a fresh process (nothing in memory), its default scenario config, one torch
thread; every scenario gets its own empty cache directory (``TORCHINDUCTOR_CACHE_DIR``), so the
cold figure includes what a machine's first compile pays once (an upper bound for the later
scenarios of a first test run). The warm figure is what a test process pays per scenario once
torch's on-disk cache (``/tmp/torchinductor_<user>`` by default) holds the step.

    python experiments/bench/compile_cost.py
    python experiments/bench/compile_cost.py --scenarios static2d --num-envs 8 64
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def first_steps(scenario: str, num_envs: int) -> dict:
    """Run in the child: the first (compiling) and second compiled step of ``scenario``, seconds."""
    import torch

    from etsac.sim import make_env

    torch.set_num_threads(1)
    env = make_env(scenario, num_envs, seed=0, compile=True)
    env.reset()
    action = torch.zeros(num_envs, env.action_dim)
    times = []
    for _ in range(2):
        start = time.perf_counter()
        env.step(action)
        times.append(time.perf_counter() - start)
    return {"first_s": times[0], "second_s": times[1]}


def measure(scenario: str, num_envs: int, cache: Path) -> dict:
    """One fresh process with inductor's cache in ``cache``; returns its ``first_steps``."""
    env = dict(os.environ, TORCHINDUCTOR_CACHE_DIR=str(cache), OMP_NUM_THREADS="1")
    done = subprocess.run(
        [sys.executable, __file__, "--child", scenario, str(num_envs)], capture_output=True, text=True, env=env
    )
    if done.returncode != 0:
        raise SystemExit(f"the compiled step of {scenario} failed: {done.stderr.strip().splitlines()[-1]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    scenarios = ["static2d", "static3d", "dynamic2d", "dynamic3d"]  # etsac.sim.SCENARIOS
    parser.add_argument("--scenarios", nargs="+", default=scenarios, choices=scenarios)
    parser.add_argument("--num-envs", nargs="+", type=int, default=[8])
    parser.add_argument("--child", nargs=2, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        print(json.dumps(first_steps(args.child[0], int(args.child[1]))))
        return
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, load average {os.getloadavg()[0]:.1f}")
    print(f"{'scenario':<10} {'N':>5} {'cold s':>7} {'warm s':>7} {'step ms':>8}")
    for scenario in args.scenarios:
        for num_envs in args.num_envs:
            with tempfile.TemporaryDirectory(prefix="inductor-cold-") as cache:
                cold = measure(scenario, num_envs, Path(cache))
                warm = measure(scenario, num_envs, Path(cache))
            print(
                f"{scenario:<10} {num_envs:>5} {cold['first_s']:>7.1f} {warm['first_s']:>7.1f} "
                f"{1000 * warm['second_s']:>8.2f}",
                flush=True,
            )


if __name__ == "__main__":
    main()
