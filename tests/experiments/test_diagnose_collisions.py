"""experiments/diagnose/collisions.py: a smoke run on an untrained policy, whose outcomes add up and
whose per-collision lines match the collision counts."""

from __future__ import annotations

import re
from pathlib import Path

from .scripts import run_script

SCRIPT = Path(__file__).resolve().parents[2] / "experiments" / "diagnose" / "collisions.py"


def test_every_collision_gets_a_line_and_the_outcomes_add_up(run_dir):
    result = run_script(SCRIPT, str(run_dir), "--which", "latest", "--episodes", "64")
    assert result.returncode == 0, result.stderr
    out = result.stdout
    counts = {name: int(n) for name, n in re.findall(r"(\w+) (\d+)", out.split("outcomes:")[1].splitlines()[0])}
    assert sum(counts.values()) == 64
    for kind in ("static", "moving"):
        lines = re.findall(rf"^episode \d+: collision_{kind} at step (\d+); seen (\d+) steps", out, flags=re.M)
        assert len(lines) == counts.get(f"collision_{kind}", 0)
        assert all(1 <= int(step) <= 200 and int(seen) <= int(step) for step, seen in lines)
        if lines:
            assert f"{kind} collisions: {len(lines)};" in out


def test_which_and_seed_pick_the_checkpoint_and_the_layouts(run_dir):
    def outcomes(*args: str) -> tuple[str, str]:
        result = run_script(SCRIPT, str(run_dir), "--episodes", "8", *args)
        assert result.returncode == 0, result.stderr
        header, counts = result.stdout.splitlines()[:2]
        return header, counts

    header, counts = outcomes("--which", "best", "--seed", "5")
    assert "(best)" in header and sum(int(n) for n in re.findall(r" (\d+)", counts)) == 8
    assert outcomes("--which", "best", "--seed", "5") == (header, counts)  # the same layouts again
