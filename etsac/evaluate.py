"""``python -m etsac.evaluate``: evaluate a trained policy or a baseline (docs/evaluation.md).

Examples::

    python -m etsac.evaluate run=outputs/2026-01-01/12-00-00            # 1,000 random episodes
    python -m etsac.evaluate checkpoint=best.pt layouts=suite.yaml       # a layout suite only
    python -m etsac.evaluate policy=apf scenario=dynamic2d layouts=suite:dynamic2d   # the shipped suite
    python -m etsac.evaluate policy=apf scenario=static2d episodes=200 apf.repulsion=2
    python -m etsac.evaluate policy=random scenario=dynamic3d out=results/random3d
    python -m etsac.evaluate policy=sb3 model=runs/sb3/model.zip scenario=static2d   # pip install 'etsac[bench]'

Each random episode is the first episode of one vehicle of a batch on the evaluation seed stream
(``etsac.evaluation.rollout``); each layout of a suite runs ``episodes_per_layout`` times. The
deterministic policy a = tanh(mu) is used for checkpoints. Results are printed and written to
``out`` as summary.json, summary.csv and episodes.csv. User errors exit with status 2.
"""

from __future__ import annotations

import sys
from pathlib import Path

import torch

import etsac
from etsac.evaluation.cli import Option, UsageError, parse, run_cli, usage
from etsac.evaluation.metrics import episode_metrics, summarize
from etsac.evaluation.report import episode_rows, format_table, write_results
from etsac.evaluation.rollout import EVAL_SEED_OFFSET, run_episodes
from etsac.evaluation.sources import layout_file, policy_source
from etsac.sim import load_layouts, scenario_config
from etsac.sim.layouts import check_layout

OPTIONS = [
    Option("run", str, None, "run directory written by etsac.train (uses checkpoints/<which>.pt)"),
    Option("checkpoint", str, None, "a checkpoint file instead of a run directory"),
    Option("which", str, "best", "checkpoint of a run directory: best or latest"),
    Option("policy", str, None, "sac (the default with run/checkpoint), apf, random or sb3"),
    Option("model", str, None, "Stable-Baselines3 SAC model (.zip) for policy=sb3 (needs stable-baselines3)"),
    Option("scenario", str, None, "static2d, static3d, dynamic2d or dynamic3d (required for apf/random)"),
    Option("episodes", int, 1000, "random evaluation episodes; default 0 when layouts= is given"),
    Option("layouts", str, None, "layout-suite YAML file (format: etsac.sim.layouts), or suite:<scenario> (shipped)"),
    Option("episodes_per_layout", int, 1, "episodes run on each layout of the suite"),
    Option("seed", int, 0, f"evaluation seed: episode j uses simulator seed {EVAL_SEED_OFFSET} + seed + j"),
    Option("batch", int, 1000, "vehicles stepped together (memory vs speed)"),
    Option("device", str, "cpu", "torch device for the environment and the policy"),
    Option("out", str, None, "output folder (default <run dir>/evaluation/, else evaluation/<policy>-<scenario>/)"),
    Option("threads", int, 1, "torch intra-op threads"),
]
PREFIXES = ("scenario", "apf")
SUMMARY = "Evaluate a policy (run dir / checkpoint) or a baseline (policy=apf|random) on seeded episodes."


def _summarize(batches, scenario) -> dict:
    """Concatenate the per-episode metrics of several rollout batches."""
    parts = [episode_metrics(b, scenario.sensing.rho_c, scenario.integration.control_period) for b in batches]
    return {k: torch.cat([p[k].cpu() for p in parts]) for k in parts[0]}


def main(argv: list[str]) -> int:
    if any(a in ("-h", "--help", "help") for a in argv):
        print(usage("etsac.evaluate", SUMMARY, OPTIONS, PREFIXES))
        return 0
    values, given, nested = parse(argv, OPTIONS, PREFIXES)
    torch.set_num_threads(max(1, values["threads"]))
    device = values["device"]
    if values["which"] not in ("best", "latest"):
        raise UsageError(f"which must be best or latest, got '{values['which']}'.")
    for name in ("batch", "episodes_per_layout"):
        if values[name] < 1:
            raise UsageError(f"{name} must be at least 1, got {values[name]}.")
    layouts_path = layout_file(values["layouts"]) if values["layouts"] else None
    layouts = load_layouts(layouts_path) if layouts_path else None
    episodes = values["episodes"] if (layouts is None or "episodes" in given) else 0
    if episodes < 0:
        raise UsageError(f"episodes must be non-negative, got {episodes}.")
    if episodes == 0 and layouts is None:
        raise UsageError("nothing to evaluate: episodes=0 and no layouts= file.")

    source = policy_source(values, given, nested["scenario"], nested["apf"], device=device)
    scenario = source.scenario
    if layouts is not None:  # room for the suite's largest layout (empty slots change nothing)
        most = max(len(lay.obstacles) for lay in layouts)
        if most > scenario.obstacle_slots:
            scenario = scenario_config(scenario, max_obstacles=most)
        for lay in layouts:
            check_layout(lay, scenario.dim, scenario.area_max, scenario.sensing.rho_c, scenario.obstacle_slots)

    results, rows = [], []
    seed, batch = values["seed"], values["batch"]
    if episodes:
        per = _summarize(run_episodes(scenario, source.factory, episodes, seed, None, batch, device), scenario)
        results.append({"set": "random_layouts", "name": scenario.name, "metrics": summarize(per)})
        rows += episode_rows("random_layouts", [f"seed-{seed + j}" for j in range(episodes)], per)
    if layouts is not None:
        count = len(layouts) * values["episodes_per_layout"]
        per = _summarize(run_episodes(scenario, source.factory, count, seed, layouts, batch, device), scenario)
        names = [layouts[j % len(layouts)].name for j in range(count)]
        for lay in layouts:
            mine = torch.tensor([n == lay.name for n in names])
            results.append({"set": "layout", "name": lay.name, "metrics": summarize({k: v[mine] for k, v in per.items()})})
        results.append({"set": "suite", "name": layouts_path.stem, "metrics": summarize(per)})
        rows += episode_rows("layout", names, per)

    out = Path(values["out"]) if values["out"] else _default_out(source)
    meta = {
        "etsac_version": etsac.__version__,
        "command": "python -m etsac.evaluate " + " ".join(argv),
        "policy": source.label,
        "policy_kind": source.kind,
        "scenario": scenario.name,
        "dim": scenario.dim,
        "checkpoint": str(source.checkpoint) if source.checkpoint else None,
        "seed": seed,
        "eval_seed_offset": EVAL_SEED_OFFSET,
        "random_episodes": episodes,
        "layouts": str(layouts_path) if layouts_path else None,
        "episodes_per_layout": values["episodes_per_layout"] if layouts else None,
        "confidence": 0.95,
        "deterministic_policy": source.kind == "sac",
        **(source.details or {}),
    }
    print(f"policy: {source.label}   scenario: {scenario.name}   seed: {seed}")
    print(format_table(results))
    paths = write_results(out, meta, results, rows)
    print("wrote " + ", ".join(str(p) for p in paths))
    return 0


def _default_out(source) -> Path:
    if source.run_dir is not None:
        return source.run_dir / "evaluation"
    if source.checkpoint is not None:
        return source.checkpoint.resolve().parent / "evaluation"
    return Path("evaluation") / f"{source.kind}-{source.scenario.name}"


if __name__ == "__main__":
    sys.exit(run_cli(main))
