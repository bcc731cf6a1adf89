"""experiments/reproduce/ablations.py: the cells' commands, the split's metrics pooled per tier, the
table's mean [min, max] over seeds, refusals in one sentence before any work, and (slow) a tiny grid
trained, evaluated, and on a rerun neither trained nor evaluated again."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pytest

from .scripts import run_script

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "experiments" / "reproduce" / "ablations.py"
sys.path.insert(0, str(SCRIPT.parent))
from ablations import PERCENT, arguments, cells, split_metrics, study_dir, train_overrides  # noqa: E402
from leaderboard import spread  # noqa: E402

TINY = [
    "agent.buffer_capacity=256", "agent.batch_size=16", "agent.actor_hidden=[32,32]", "agent.critic_hidden=[32,32]",
    "agent.learning_starts=64", "num_envs=4", "eval_every=100", "log_every=100", "checkpoint_every=100",
    "total_steps=320", "eval_episodes=2", "select_episodes=0", "compile_env=false",
]  # fmt: skip


def test_every_cell_is_one_study_of_the_seeds_with_the_overrides_after_the_dash():
    args = arguments(
        ["--scenarios", "dynamic2d", "--states", "paper", "beams", "--seeds", "4", "5", "--", "max_minutes=9"]
    )
    assert cells(args) == [("dynamic2d", s, r) for s in ("paper", "beams") for r in ("paper", "clearance")]
    assert train_overrides(("dynamic2d", "beams", "clearance"), args) == [
        "scenario=dynamic2d", "task=bench", "preset=bench", "scenario.sensing.state=beams",
        "scenario.reward.obstacle_term=clearance", "seeds=[4,5]", "max_minutes=9",
    ]  # fmt: skip
    assert study_dir(Path("out"), ("dynamic2d", "beams", "clearance")) == Path("out/dynamic2d/beams-clearance")


def cell(name: str, episodes: int, successes: int) -> dict:
    return {"set": "family", "name": name, "metrics": {"episodes": episodes, "success_count": successes}}


def test_the_split_metrics_and_each_tier_pooled_over_its_families():
    whole = {"success_rate": 0.5, "collision_rate": 0.25, "timeout_rate": 0.2, "out_of_area_rate": 0.05}
    whole |= {"barn_score_mean": 0.2, "unsafe_step_fraction_success_mean": None}  # None: no success to average
    families = [cell("cup/easy", 50, 10), cell("forest/easy", 50, 40), cell("cup/hard", 50, 0)]
    summary = {"results": [{"set": "suite", "name": "bench", "metrics": whole}, *families, {"set": "layout"}]}
    metrics = split_metrics(summary)
    assert metrics["success_rate"] == 0.5 and metrics["collision_rate"] == 0.25
    assert math.isnan(metrics["unsafe_step_fraction_success_mean"]) and math.isnan(metrics["transitions"])
    assert split_metrics(summary | {"counters": {"step": 350_000}})["transitions"] == 350_000
    assert metrics["success_easy"] == pytest.approx(0.5) and metrics["success_hard"] == 0.0
    assert math.isnan(metrics["success_medium"])  # no family has a medium cell here


def test_the_spread_is_the_mean_with_min_and_max_over_the_seeds_with_a_value():
    """The table's entries, through the leaderboard's ``spread``: a rate and the BARN score."""
    assert spread([0.4, 0.5, 0.6], *PERCENT, None) == "50.0% [40.0, 60.0]"
    assert spread([0.25, math.nan], 1.0, "{:.3f}", "", None) == "0.250"
    assert spread([math.nan], *PERCENT, None) == "-"


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--", "seeds=[0,1]"], "is the script's own"),
        (["--", "scenario.sensing.state=beams"], "is the script's own"),
        (["--seeds", "1", "1"], "must be distinct"),
        (["--layouts", "cup/easy"], "must start with '/'"),
        (["--parallel", "0"], "must be at least 1"),
    ],
)
def test_mistakes_are_one_sentence_before_any_work(tmp_path, extra, message):
    done = run_script(SCRIPT, "--out", str(tmp_path / "grid"), *extra)
    assert done.returncode == 2 and message in done.stderr
    assert done.stderr.count("\n") == 1 and not (tmp_path / "grid").exists()


@pytest.mark.slow
def test_a_tiny_grid_is_trained_evaluated_and_a_rerun_does_neither_again(tmp_path):
    out = tmp_path / "grid"
    argv = ["--scenarios", "static2d", "--states", "beams", "--rewards", "clearance", "paper", "--seeds", "0", "1",
            "--layouts", "/cup/easy", "--out", str(out), "--", *TINY]  # fmt: skip
    first = run_script(SCRIPT, *argv)
    assert first.returncode == 0, first.stderr
    page = (out / "ablations.md").read_text()
    assert "| `beams` | `clearance` | 2 | 320 |" in page and "| `beams` | `paper` | 2 | 320 |" in page  # C
    assert "layouts=bench:<scenario>/cup/easy" in page and "'seeds=[0,1]'" in page
    summaries = sorted(out.glob("static2d/*/seed*/evaluation/split-static2d-cup-easy/summary.json"))
    assert len(summaries) == 4
    written = [s.stat().st_mtime_ns for s in summaries]
    log = out / "static2d" / "train-beams-clearance.log"
    trained = log.read_text()
    again = run_script(SCRIPT, *argv)
    assert again.returncode == 0, again.stderr
    assert [s.stat().st_mtime_ns for s in summaries] == written  # nothing evaluated again
    assert "training exit 0" in again.stdout and (out / "ablations.md").read_text() == page
    assert log.read_text().startswith(trained) and "nothing left to train" in log.read_text()[len(trained) :]
