"""Where a policy comes from on the command line: a run directory, a checkpoint, or a baseline.

``policy_source(...)`` turns the ``run= / checkpoint= / policy= / scenario=`` arguments shared by
``etsac.evaluate`` and ``etsac.plot trajectory`` into the scenario to run and a factory that
builds the policy for an environment. Mistakes raise ``UsageError`` / ``PolicyError``.

A trained policy is loaded by a loader given from above: evaluation sits below the inference API
(``etsac.policy``) and does not import it: the commands pass theirs (``load=etsac.policy.load_policy``).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass, fields
from importlib import resources
from pathlib import Path

from omegaconf import OmegaConf

from etsac import run_directory as files
from etsac.baselines import APFGains, APFPolicy, BugGains, BugPolicy, DWAGains, DWAPolicy, OraclePolicy, RandomPolicy
from etsac.baselines.gains import load_gains
from etsac.command_line import Option, UsageError
from etsac.configuration import ConfigError  # importing it registers by_dim, which the YAML files use
from etsac.sim import SCENARIOS, AUVEnv, scenario_config
from etsac.sim.config.scenario import ScenarioConfig, StateChoice
from etsac.sim.disturbances.config import DisturbanceConfig
from etsac.sim.sensing.state_names import scenario_state_names

POLICIES = ("sac", "random", "apf", "dwa", "bug", "oracle", "sb3")
PLANNERS = ("dwa", "bug")
"""Baselines whose gains ship in conf/baseline/<name>.yaml and take ``<name>.<gain>=`` overrides."""

# The arguments that say where a policy comes from; ``etsac.evaluate`` and ``etsac.plot trajectory`` share them.
POLICY_OPTIONS = [
    Option(
        "run", str, None, "run directory written by etsac.train (uses checkpoints/<which>.pt; a folder of runs: sweep=)"
    ),
    Option("checkpoint", str, None, "a checkpoint file instead of a run directory"),
    Option(
        "which",
        str,
        files.DEFAULT_WHICH,
        "checkpoint of a run directory: latest (the final policy, as sweep= and the "
        "published figures) or best (chosen during training)",
    ),
    Option(
        "policy", str, None, "sac (the default with run/checkpoint), apf, dwa, bug, oracle (true map), random or sb3"
    ),
    Option("model", str, None, "Stable-Baselines3 SAC model (.zip) for policy=sb3 (needs stable-baselines3)"),
    Option("scenario", str, None, "static2d, static3d, dynamic2d or dynamic3d (required for a baseline)"),
    Option(
        "disturbance",
        str,
        None,
        "conditions of the episodes: a set of conf/disturbance/ (none: the paper's "
        "simulator); default: the run's own, none for a baseline",
    ),
]


@dataclass
class PolicySource:
    """What to evaluate: ``kind`` in POLICIES, the scenario, a policy factory and provenance."""

    kind: str
    scenario: ScenarioConfig
    factory: Callable[[AUVEnv], Callable]
    label: str
    run_dir: Path | None = None
    checkpoint: Path | None = None
    details: dict | None = None


def apf_gains(overrides: dict) -> APFGains:
    known = {f.name for f in fields(APFGains)}
    unknown = set(overrides) - known
    if unknown:
        raise UsageError(f"unknown APF gain(s) {sorted(unknown)}; known: {', '.join(sorted(known))}.")
    try:
        values = {k: float(v) for k, v in overrides.items()}
    except (TypeError, ValueError):
        raise UsageError(f"APF gains must be numbers, got {overrides}.") from None
    for name, value in values.items():
        if not math.isfinite(value):
            raise UsageError(f"apf.{name} must be a finite number, got {overrides[name]}.")
    try:
        return APFGains(**values).validate()
    except ValueError as err:  # APFGains.<gain> must ...: named as on the command line
        raise UsageError(str(err).replace("APFGains.", "apf.", 1)) from None


def policy_source(
    values: dict,
    given: set[str],
    scenario_overrides: dict,
    apf_overrides: dict,
    device: str = "cpu",
    sweep_key: bool = True,
    load: Callable | None = None,
    planner_overrides: dict | None = None,
) -> PolicySource:
    """Resolve ``run``, ``checkpoint``, ``which``, ``policy``, ``scenario`` and ``seed`` arguments.

    ``load`` loads a trained policy (``etsac.policy.load_policy``: path, device=, which=); only
    ``policy=sac`` needs it.

    ``planner_overrides``: ``{"dwa": {gain: value}, "bug": {...}}``, put over conf/baseline/<name>.yaml.

    ``which`` defaults to ``latest`` (``checkpoints/latest.pt``, the final policy). A ``run=``
    that is a folder of runs (a Hydra multirun) is refused with a pointer to one of its runs and,
    where the command has it (``sweep_key``), to ``sweep=<dir>``.
    """
    run, checkpoint, kind = values.get("run"), values.get("checkpoint"), values.get("policy")
    scenario_name = values.get("scenario")
    if run and checkpoint:
        raise UsageError("give either run=<run dir> or checkpoint=<file.pt>, not both.")
    if kind is None:
        kind = "sac" if (run or checkpoint) else None
    if kind is None:
        raise UsageError(
            "say what to evaluate: run=<run dir>, checkpoint=<file.pt>, or "
            "policy=apf|dwa|bug|oracle|random scenario=<name>."
        )
    if kind not in POLICIES:
        raise UsageError(f"policy must be one of {', '.join(POLICIES)}, got '{kind}'.")
    if apf_overrides and kind != "apf":
        raise UsageError("apf.<gain>=... overrides only apply to policy=apf.")
    for planner, overrides in (planner_overrides or {}).items():
        if overrides and kind != planner:
            raise UsageError(f"{planner}.<gain>=... overrides only apply to policy={planner}.")
    if scenario_name is not None and scenario_name not in SCENARIOS:
        raise UsageError(f"unknown scenario '{scenario_name}'; choose one of {', '.join(SCENARIOS)}.")

    if kind == "sac":
        if not (run or checkpoint):
            raise UsageError("policy=sac needs run=<run dir> or checkpoint=<file.pt>.")
        if run and not Path(run).is_dir():
            raise UsageError(f"run directory '{run}' does not exist.")
        if run:
            _refuse_folder_of_runs(Path(run), sweep_key)
        if checkpoint and not Path(checkpoint).is_file():
            raise UsageError(f"checkpoint file '{checkpoint}' does not exist.")
        if load is None:
            raise TypeError("policy_source needs load=etsac.policy.load_policy for policy=sac.")
        policy = load(run or checkpoint, device=device, which=values.get("which", files.DEFAULT_WHICH))
        trained = policy.scenario
        if scenario_name is not None and scenario_name != trained.name:
            raise UsageError(
                f"checkpoint '{policy.checkpoint}' was trained on scenario '{trained.name}' "
                f"but scenario={scenario_name} was asked for; drop scenario= or pick a checkpoint of that scenario."
            )
        if values.get("disturbance") is not None:  # other conditions than the run trained in
            trained = dataclasses.replace(trained, disturbance=disturbance_set(values["disturbance"], trained.dim))
        scenario = scenario_config(trained, **scenario_overrides) if scenario_overrides else trained.validate()
        if scenario.dim != trained.dim:
            raise UsageError(
                f"scenario overrides change dim to {scenario.dim}; the policy was trained in {trained.dim}D."
            )
        if scenario.state_dim != trained.state_dim:  # a sensing block, sensing.history or a trace added or dropped
            raise UsageError(
                f"scenario overrides change the state to {scenario.state_dim} entries but the policy takes "
                f"{trained.state_dim}; keep the sensing options it was trained with (sensing.history and "
                "sensing.trace included)."
            )
        names, trained_names = scenario_state_names(scenario), scenario_state_names(trained)
        if names != trained_names:  # as long, other entries (another decay)
            changed = next(a for a, b in zip(names, trained_names) if a != b)
            raise UsageError(
                f"scenario overrides change the state's entries ({changed!r} is not the policy's); keep the "
                "sensing options it was trained with (sensing.history and sensing.trace included)."
            )
        run_dir = Path(run) if run else files.run_of_checkpoint(checkpoint)
        return PolicySource(
            "sac",
            scenario,
            lambda env: policy,
            f"sac:{policy.checkpoint}",
            run_dir,
            policy.checkpoint,
            {"counters": policy.counters},
        )

    model = values.get("model")
    if model is not None and kind != "sb3":
        raise UsageError("model=<file.zip> only applies to policy=sb3.")
    if run or checkpoint:
        raise UsageError(f"policy={kind} takes no run= or checkpoint=; give scenario=<name> instead.")
    if scenario_name is None:
        raise UsageError(f"policy={kind} needs scenario=<name> (one of {', '.join(SCENARIOS)}).")
    scenario = scenario_config(scenario_name)
    if values.get("disturbance") is not None:
        scenario = dataclasses.replace(scenario, disturbance=disturbance_set(values["disturbance"], scenario.dim))
    scenario = scenario_config(scenario, **scenario_overrides)
    if kind == "sb3":
        return _sb3_source(model, scenario, device)
    return baseline_source(kind, scenario, apf_overrides, planner_overrides)


BASELINES = ("apf", "dwa", "bug", "oracle", "random")


def baseline_source(
    kind: str, scenario: ScenarioConfig, apf_overrides: dict | None = None, planner_overrides: dict | None = None
) -> PolicySource:
    """The baseline ``kind`` on ``scenario``: ``apf`` with ``apf_overrides`` of its gains, ``dwa`` / ``bug``
    with ``planner_overrides`` (``{"dwa": {gain: value}, ...}``) over their YAML gains, ``oracle``, or ``random``."""
    if kind not in BASELINES:
        raise UsageError(f"baseline must be one of {', '.join(BASELINES)}, got '{kind}'.")
    scenario = paper_state(scenario)
    if kind == "random":
        return PolicySource(
            "random",
            scenario,
            lambda env: RandomPolicy(env.action_dim, seed=env.seed, device=env.device),
            "random",
            details={"policy_seed": "the batch's simulator seed"},
        )
    if kind in PLANNERS or kind == "oracle":
        return planner_source(kind, scenario, (planner_overrides or {}).get(kind) or {})
    gains = apf_gains(apf_overrides or {})
    return PolicySource(
        "apf",
        scenario,
        lambda env: APFPolicy(env.cfg, gains),
        "apf",
        details={"gains": {f.name: getattr(gains, f.name) for f in fields(gains)}},
    )


def paper_state(scenario: ScenarioConfig) -> ScenarioConfig:
    """``scenario`` with the paper's state (``sensing.state=paper``): the baselines read its terms (and
    their own readings, ``needs``) whatever state a learner beside them sees; the episodes are the same."""
    if scenario.sensing.state == StateChoice.paper:
        return scenario
    sensing = dataclasses.replace(scenario.sensing, state=StateChoice.paper)
    return dataclasses.replace(scenario, sensing=sensing).validate()


def planner_source(kind: str, scenario: ScenarioConfig, overrides: dict) -> PolicySource:
    """``policy=dwa`` / ``policy=bug`` with the gains of conf/baseline/<kind>.yaml and ``overrides``
    over them, or ``policy=oracle`` (the true map, ``OracleConfig``'s defaults)."""
    if kind == "oracle":
        return PolicySource(
            "oracle",
            scenario,
            lambda env: OraclePolicy(env, first_episodes_only=True),  # a rollout records only those
            "oracle",
            details={"map": "true (a reference)"},
        )
    schema, policy = {"dwa": (DWAGains, DWAPolicy), "bug": (BugGains, BugPolicy)}[kind]
    try:
        gains = load_gains(schema, kind, overrides)
        if kind == "bug" and scenario.dim != 2:
            BugPolicy(scenario, gains)  # refuses a 3D scenario in one sentence
    except ValueError as err:
        raise UsageError(str(err)) from None
    return PolicySource(
        kind,
        scenario,
        lambda env: policy(env.cfg, gains, env.dtype, env.device),
        kind,
        details={"gains": gains.as_dict()},
    )


def disturbance_sets() -> list[str]:
    """The names of the disturbance sets shipped in conf/disturbance/."""
    folder = resources.files("etsac.conf").joinpath("disturbance")
    return sorted(p.name[: -len(".yaml")] for p in folder.iterdir() if p.name.endswith(".yaml"))


def disturbance_set(name: str, dim: int) -> DisturbanceConfig:
    """The set ``name`` of conf/disturbance/ for a ``dim``-D scenario (``none``: the paper's simulator),
    with the values ``python -m etsac.train disturbance=<name>`` gives: the file (``# @package
    scenario.disturbance``) over the ``DisturbanceConfig`` schema, its ``${by_dim:${scenario.dim},..}``
    resolved for ``dim``."""
    if name == "none":
        return DisturbanceConfig()
    sets = disturbance_sets()
    if name not in sets:
        raise UsageError(f"unknown disturbance set '{name}'; choose one of {', '.join(sets)}.")
    text = resources.files("etsac.conf").joinpath("disturbance", f"{name}.yaml").read_text()
    schema = OmegaConf.create({"scenario": {"dim": dim, "disturbance": OmegaConf.structured(DisturbanceConfig)}})
    try:
        merged = OmegaConf.merge(schema, {"scenario": {"disturbance": OmegaConf.create(text)}})
        OmegaConf.resolve(merged)  # as train_config does: in the typed node, so lists stay lists
        disturbance = OmegaConf.to_object(merged.scenario.disturbance)
        disturbance.validate(dim)
    except (ConfigError, ValueError) as err:  # omegaconf's errors are ValueErrors too
        raise UsageError(f"disturbance set '{name}' cannot be used: {str(err).splitlines()[0]}") from None
    return disturbance


def _sb3_source(model: str | None, scenario: ScenarioConfig, device: str) -> PolicySource:
    """A Stable-Baselines3 SAC model saved by ``experiments/reproduce/sb3_control.py`` (or any SB3 SAC
    trained through ``etsac.integrations.gymnasium`` on this scenario)."""
    if model is None:
        raise UsageError("policy=sb3 needs model=<file.zip> (a Stable-Baselines3 SAC model).")
    if not Path(model).is_file():
        raise UsageError(f"Stable-Baselines3 model file '{model}' does not exist.")
    from etsac.baselines.sb3 import SB3Policy

    try:
        policy = SB3Policy(model, scenario.state_dim, device=device)
    except ImportError as err:
        raise UsageError(str(err)) from None
    except ValueError as err:
        raise UsageError(f"{model}: {err}") from None
    return PolicySource("sb3", scenario, lambda env: policy, f"sb3:{model}", details={"model": str(model)})


def layout_file(value: str) -> Path:
    """The layout file named on the command line: a path, or ``suite:<scenario>`` for the suite
    shipped with etsac (``etsac.sim.layouts.suite``). (``bench:`` splits: ``layout_source``.)"""
    if value.startswith("suite:"):
        from etsac.sim.layouts.suite import SUITES, suite_path

        name = value[len("suite:") :]
        if name not in SUITES:
            raise UsageError(f"no shipped layout suite '{name}'; choose suite:<one of {', '.join(SUITES)}>.")
        return suite_path(name)
    return Path(value)


def layout_source(value: str) -> tuple[Path, list]:
    """The layouts named on the command line and a path that names them: a file, ``suite:<scenario>``,
    or ``bench:<scenario>[/<family>[/<tier>]]`` (the benchmark's frozen splits,
    ``etsac.sim.layouts.families.splits``; its path is ``bench-<scenario>[-<family>[-<tier>]]``)."""
    from etsac.sim.layouts.layout import LayoutError, load_layouts

    if value.startswith("bench:"):
        from etsac.sim.layouts.families.splits import split_layouts

        try:
            layouts = split_layouts(value[len("bench:") :])
        except LayoutError as err:
            raise UsageError(str(err)) from None
        return Path("bench-" + value[len("bench:") :].replace("/", "-")), layouts
    path = layout_file(value)
    return path, load_layouts(path)


def _refuse_folder_of_runs(run: Path, sweep_key: bool) -> None:
    """Refuse ``run=<dir>`` when ``dir`` is a study directory (its learners are the runs: say so, and
    what to give instead) or has no ``checkpoints/``: runs below it make it a sweep directory (say
    so, and what to give instead); with none, say that no checkpoint was written.
    """
    learners = files.study_learners(run)
    if learners is not None:  # a study directory holds checkpoints/study.pt, not a policy
        names = ", ".join(p.name for p in learners) or "none written yet"
        one = learners[0] if learners else run / "seed<s>"
        fix = (
            f"evaluate every learner with sweep={run}, or one with run={one}"
            if sweep_key
            else f"pick one with run={one}"
        )
        what = f"{len(learners)} learner{'s' if len(learners) != 1 else ''}: {names}"
        raise UsageError(f"'{run}' is a study directory ({what}), not a run directory: {fix}.")
    if files.checkpoints_dir(run).is_dir():
        return
    from etsac.evaluation.aggregate import find_runs

    runs = find_runs(run)
    if not runs:
        raise UsageError(
            f"run directory '{run}' has no checkpoints/ folder (etsac.train writes it at the first "
            "checkpoint); give a run directory that has one, or checkpoint=<file.pt>."
        )
    what = f"{len(runs)} run{'s' if len(runs) != 1 else ''} below it"
    fix = (
        f"evaluate every run with sweep={run}, or one with run={runs[0]}"
        if sweep_key
        else f"pick one with run={runs[0]}"
    )
    raise UsageError(f"'{run}' is a sweep directory ({what}), not a run directory: {fix}.")
