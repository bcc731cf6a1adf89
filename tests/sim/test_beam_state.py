"""The sonar's beams in the state (``sensing.state``: paper / beams / both): the layout and names of every
choice, the beam entries equal to the readings over rho_max (a new episode's first after an auto-reset
included), the entries the choices share equal, batched = one by one, the bounds, the refusal of a
misspelt choice, and the baselines on the paper's state whatever the learner's."""

from __future__ import annotations

import pytest
import torch

from etsac.sim import make_env, scenario_config, state_names
from etsac.sim.sensing.state_names import OBSTACLE_BLOCK_2D, STATE_NAMES_2D, STATE_NAMES_3D
from etsac.sim.sensing.state_vector import state_bounds

BEAMS = {"state": "beams"}
BOTH = {"state": "both"}


@pytest.mark.parametrize(
    "scenario, state, size",
    [
        ("static2d", "paper", 17),
        ("static2d", "beams", 17 - 5 + 32),  # the five obstacle entries out, 32 beams in
        ("static2d", "both", 17 + 32),
        ("dynamic3d", "paper", 26),
        ("dynamic3d", "beams", 26 - 7 + 49),  # seven obstacle entries out, a 7 x 7 grid in
        ("dynamic3d", "both", 26 + 49),
    ],
)
def test_each_choice_has_its_size_and_names(scenario, state, size):
    cfg = scenario_config(scenario, sensing={"state": state})
    env = make_env(cfg, 2, seed=0)
    names = env.state_names
    assert cfg.state_dim == env.state_dim == len(names) == size == env.reset().shape[1]
    paper = STATE_NAMES_3D if cfg.dim == 3 else STATE_NAMES_2D
    beams = [n for n in names if n.startswith("beam_")]
    if state == "paper":
        assert names == paper and not beams
    else:
        assert len(beams) == cfg.sensing.beams.num_beams and beams[0] == "beam_00" and names[-1] == beams[-1]
        assert names.index("A_1") == len(names) - len(beams) - 1  # the beams follow Eq. (24)'s last entry
        kept = [
            n for n in paper if state == "both" or n not in ("E_d", "E_r") and not n.endswith("_o") and n != "rho_o"
        ]
        assert list(names[: len(kept)]) == kept


def test_the_optional_blocks_follow_the_beams():
    names = state_names(2, sense_boundary=True, second_obstacle=True, state="beams", num_beams=4)
    assert names == tuple(n for n in STATE_NAMES_2D if n not in OBSTACLE_BLOCK_2D) + (
        "beam_00",
        "beam_01",
        "beam_02",
        "beam_03",
        "rho_w",
        "sin_alpha_w",
        "cos_alpha_w",
        "rho_o2",
        "sin_alpha_o2",
        "cos_alpha_o2",
    )
    assert state_names(3, state="both", num_beams=120)[-1] == "beam_119"  # three digits past 99


@pytest.mark.parametrize("scenario", ["static2d", "dynamic3d"])
@pytest.mark.parametrize("state", ["beams", "both"])
def test_the_beam_entries_are_the_readings_over_rho_max(scenario, state):
    env = make_env(scenario, 4, seed=1, max_steps=7, sensing={"state": state})
    rho_max = env.cfg.sensing.rho_max
    columns = [i for i, n in enumerate(env.state_names) if n.startswith("beam_")]
    state_now = env.reset()
    torch.testing.assert_close(state_now[:, columns], env.beams / rho_max, rtol=0, atol=0)
    generator = torch.Generator().manual_seed(3)
    resets = 0
    for _ in range(16):  # past the step limit: every vehicle starts a new episode at least twice
        action = torch.rand(4, env.action_dim, generator=generator) * 2 - 1
        state_now, _, terminated, truncated, info = env.step(action)
        resets += int((terminated | truncated).sum())
        torch.testing.assert_close(state_now[:, columns], info["beams"] / rho_max, rtol=0, atol=0)
        torch.testing.assert_close(info["final_state"][:, columns], info["final_beams"] / rho_max, rtol=0, atol=0)
        assert float(state_now[:, columns].min()) >= 0.0 and float(state_now[:, columns].max()) <= 1.0
    assert resets >= 8


@pytest.mark.parametrize("scenario", ["static2d", "dynamic3d"])
def test_the_choices_share_their_common_entries(scenario):
    envs = {
        state: make_env(scenario, 3, seed=4, max_steps=6, sensing={"state": state})
        for state in ("paper", "beams", "both")
    }
    states = {state: env.reset() for state, env in envs.items()}
    generator = torch.Generator().manual_seed(5)
    for _ in range(10):
        paper_names = envs["paper"].state_names
        for state in ("beams", "both"):
            names = envs[state].state_names
            shared = [n for n in paper_names if n in names]
            torch.testing.assert_close(
                states[state][:, [names.index(n) for n in shared]],
                states["paper"][:, [paper_names.index(n) for n in shared]],
                rtol=0,
                atol=0,
            )
        beam_columns = [i for i, n in enumerate(envs["both"].state_names) if n.startswith("beam_")]
        beam_only = [i for i, n in enumerate(envs["beams"].state_names) if n.startswith("beam_")]
        torch.testing.assert_close(states["both"][:, beam_columns], states["beams"][:, beam_only], rtol=0, atol=0)
        action = torch.rand(3, envs["paper"].action_dim, generator=generator) * 2 - 1
        rewards = {}
        for state, env in envs.items():
            states[state], rewards[state], *_ = env.step(action)
        torch.testing.assert_close(rewards["beams"], rewards["paper"], rtol=0, atol=0)  # the reward is the paper's


def test_batched_equals_one_by_one_with_sensor_errors():
    overrides = {
        "sensing": BEAMS,
        "disturbance": {"sensors": {"range_noise_std": [0.2, 0.2], "miss_probability": [0.1, 0.1]}},
        "max_steps": 5,
    }
    batch = make_env("static2d", 3, seed=10, **overrides)
    singles = [make_env("static2d", 1, seed=10 + i, **overrides) for i in range(3)]
    got, want = batch.reset(), torch.cat([env.reset() for env in singles])
    torch.testing.assert_close(got, want, rtol=0, atol=0)
    generator = torch.Generator().manual_seed(0)
    for _ in range(12):
        action = torch.rand(3, 2, generator=generator) * 2 - 1
        got = batch.step(action)[0]
        want = torch.cat([env.step(action[i : i + 1])[0] for i, env in enumerate(singles)])
        torch.testing.assert_close(got, want, rtol=0, atol=1e-6)


@pytest.mark.parametrize("state", ["beams", "both"])
def test_the_bounds_hold_the_beams(state):
    cfg = scenario_config("dynamic2d", sensing={"state": state})
    low, high = state_bounds(cfg)
    names = cfg.state_dim
    assert len(low) == len(high) == names
    env = make_env(cfg, 8, seed=2, max_steps=20)
    states = [env.reset()]
    generator = torch.Generator().manual_seed(1)
    for _ in range(30):
        states.append(env.step(torch.rand(8, 2, generator=generator) * 2 - 1)[0])
    states = torch.cat(states)
    beam_columns = [i for i, n in enumerate(env.state_names) if n.startswith("beam_")]
    assert all(low[i] == 0.0 and high[i] == 1.0 for i in beam_columns)
    assert bool((states >= torch.tensor(low) - 1e-6).all()) and bool((states <= torch.tensor(high) + 1e-6).all())


def test_a_misspelt_choice_is_one_sentence():
    with pytest.raises(
        ValueError,
        match=r"^invalid scenario configuration: sensing\.state: Invalid value 'beam', expected one of \[paper, ",
    ):
        scenario_config("static2d", sensing={"state": "beam"})
    cfg = scenario_config("static2d")
    cfg.sensing.state = "beam"  # a config built in Python
    with pytest.raises(
        ValueError, match=r"^scenario 'static2d': state must be one of paper, beams, both, got 'beam'\.$"
    ):
        cfg.validate()


def test_baselines_read_the_paper_state_on_the_same_episodes():
    from etsac.evaluation.sources import baseline_source
    from etsac.sim.config.scenario import StateChoice

    beams = scenario_config("static2d", sensing=BEAMS)
    source = baseline_source("apf", beams)
    assert source.scenario.sensing.state == StateChoice.paper and source.scenario.state_dim == 17
    assert beams.sensing.state == StateChoice.beams  # the learner's scenario is left as it was


@pytest.mark.slow  # two compiles of the step (about a minute on 2 cores)
@pytest.mark.parametrize("scenario, state", [("static2d", "beams"), ("dynamic3d", "both")])
def test_compiled_equals_eager(scenario, state):
    eager = make_env(scenario, 3, seed=5, max_steps=20, sensing={"state": state})
    compiled = make_env(scenario, 3, seed=5, max_steps=20, sensing={"state": state}, compile=True)
    torch.testing.assert_close(compiled.reset(), eager.reset(), rtol=0, atol=1e-5)
    generator = torch.Generator().manual_seed(0)
    for _ in range(40):  # through auto-resets
        action = torch.rand(3, eager.action_dim, generator=generator) * 2 - 1
        torch.testing.assert_close(compiled.step(action)[0], eager.step(action)[0], rtol=0, atol=1e-4)
