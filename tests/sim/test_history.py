"""Memory in the state (``sensing.history``): the stacked layout and its names, the stacking rule on
hand-written tensors, a new episode's first stacked state (its own first observation, zero actions)
across auto-resets and partial resets, batched = one-by-one, resume mid-episode, compiled = eager,
and the configuration's refusals."""

from __future__ import annotations

import pytest
import torch

from etsac.sim import Layout, make_env, scenario_config
from etsac.sim.sensing.history import base_name, first_stacked_state, pushed_state
from etsac.sim.sensing.state_names import state_names
from etsac.sim.sensing.state_vector import state_bounds

from .test_batching import _rollout, assert_batch_equals_singles
from .test_compile import assert_steps_agree, eager_twin


def _blocks(state: torch.Tensor, observation_dim: int, action_dim: int, steps: int, actions: bool = True):
    """A stacked state (N, S) cut into its k + 1 observations (N, O) and k actions (N, A)."""
    observations = list(state[:, : (steps + 1) * observation_dim].split(observation_dim, dim=-1))
    past = state[:, (steps + 1) * observation_dim :]
    return observations, list(past.split(action_dim, dim=-1)) if actions and steps else []


# ------------------------------------------------------------------------------- the pure functions
def test_the_push_and_the_first_state_on_hand_written_tensors():
    """O = 2, A = 1, k = 2: [o_t | o_{t-1} | o_{t-2} | a_{t-1} | a_{t-2}]."""
    previous = torch.tensor([[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]])
    observation, action = torch.tensor([[9.0, 10.0]]), torch.tensor([[11.0]])
    assert pushed_state(observation, previous, action, 2).tolist() == [[9.0, 10.0, 1.0, 2.0, 3.0, 4.0, 11.0, 7.0]]
    without = previous[:, :6]  # history_actions = false: the observations alone
    assert pushed_state(observation, without, action, 2, actions=False).tolist() == [[9.0, 10.0, 1.0, 2.0, 3.0, 4.0]]
    assert pushed_state(observation, previous, action, 0) is observation  # k = 0: the observation itself
    first = first_stacked_state(torch.tensor([[1.0, 2.0], [3.0, 4.0]]), 1, 2)
    assert first.tolist() == [[1.0, 2.0, 1.0, 2.0, 1.0, 2.0, 0.0, 0.0], [3.0, 4.0, 3.0, 4.0, 3.0, 4.0, 0.0, 0.0]]
    assert first_stacked_state(torch.tensor([[1.0, 2.0]]), 1, 1, actions=False).tolist() == [[1.0, 2.0, 1.0, 2.0]]


# --------------------------------------------------------------------------------- layout and names
@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("steps", [0, 1, 3])
def test_the_stacked_layout_names_and_bounds(dim, steps):
    scenario = "static2d" if dim == 2 else "static3d"
    plain = scenario_config(scenario)
    cfg = scenario_config(scenario, sensing={"history": steps})
    observation, action_dim = state_names(dim), cfg.action_dim
    o = len(observation)
    assert o == (17 if dim == 2 else 26) and action_dim == dim
    names = make_env(cfg, 1).state_names
    assert len(names) == cfg.state_dim == (steps + 1) * o + steps * action_dim
    assert names[:o] == observation  # o_t keeps its own names and places
    for j in range(1, steps + 1):
        assert names[j * o : (j + 1) * o] == tuple(f"{name}@-{j}" for name in observation)
        start = (steps + 1) * o + (j - 1) * action_dim
        assert names[start : start + action_dim] == tuple(f"a_{i}@-{j}" for i in range(action_dim))
    assert len(set(names)) == len(names)
    low, high = state_bounds(cfg)
    plain_low, plain_high = state_bounds(plain)
    for position, name in enumerate(names):  # a past entry repeats its own bounds, a past action [-1, 1]
        if name.startswith("a_"):
            assert (low[position], high[position]) == (-1.0, 1.0)
        else:
            index = observation.index(base_name(name))
            assert (low[position], high[position]) == (plain_low[index], plain_high[index])


def test_history_actions_false_stacks_the_observations_alone_and_is_ignored_without_history():
    cfg = scenario_config("static3d", sensing={"history": 2, "history_actions": False})
    assert cfg.state_dim == 3 * 26 and not any(name.startswith("a_") for name in make_env(cfg, 1).state_names)
    off = scenario_config("static2d", sensing={"history": 0, "history_actions": False})
    assert off.state_dim == 17 and make_env(off, 1).state_names == state_names(2)


@pytest.mark.parametrize("steps", [0, 1, 3])
def test_a_first_state_is_the_first_observation_repeated_with_zero_actions(steps):
    plain = make_env("static3d", 3, seed=4)
    env = make_env("static3d", 3, seed=4, sensing={"history": steps})
    first = plain.reset()
    stacked = env.reset()
    observations, actions = _blocks(stacked, 26, 3, steps)
    assert len(observations) == steps + 1 and len(actions) == steps
    assert all(torch.equal(block, first) for block in observations)
    assert all(bool((block == 0).all()) for block in actions)


def test_an_explicit_layout_starts_from_its_own_first_observation_mid_run():
    env = make_env("static2d", 2, seed=4, sensing={"history": 2})
    env.reset()
    for _ in range(3):
        env.step(torch.full((2, 2), 0.5))
    probe = Layout("probe", 2, [10.0, 10.0], 0.0, [40.0, 10.0])
    state = env.reset(layouts=[probe], env_ids=[1])
    observations, actions = _blocks(state, 17, 2, 2)
    assert state[1, 3].item() == pytest.approx(10.0 / 50.0)  # x of the probe's start
    assert all(torch.equal(block[1], observations[0][1]) for block in observations)
    assert all(bool((block[1] == 0).all()) for block in actions)
    assert not torch.equal(observations[1][0], observations[0][0])  # vehicle 0's history goes on
    assert torch.equal(actions[0][0], torch.full((2,), 0.5))


# ------------------------------------------------------------------ stacking across auto-resets
# An imperfect sonar and a delayed, weak actuator: the past observations are the sensed ones, the
# past actions the commanded ones.
SENSED_AND_DELAYED = {
    "sensors": {"range_noise_std": [0.3, 0.3], "miss_probability": [0.1, 0.1], "position_noise_std": [0.3, 0.3]},
    "actuator": {"delay_steps": [1, 1], "weak_input": [0.5, 0.5]},
}


@pytest.mark.parametrize("disturbance", [None, SENSED_AND_DELAYED], ids=["paper", "sensed-and-delayed"])
def test_stacking_follows_a_one_by_one_reference_across_auto_resets_and_partial_resets(disturbance):
    """Each vehicle's stacked state is its observations (those of the memoryless environment: the
    history changes no dynamics) stacked by hand: a finished vehicle starts from its new first
    observation repeated and zero actions, while the other vehicles' histories go on."""
    steps, n = 3, 4
    extra = {"disturbance": disturbance} if disturbance else {}
    plain = make_env("dynamic2d", n, seed=5, max_steps=6, **extra)
    env = make_env("dynamic2d", n, seed=5, max_steps=6, sensing={"history": steps}, **extra)
    o, a = 17, 2
    generator = torch.Generator().manual_seed(1)
    current = plain.reset().clone()
    past = [[current[i]] * steps for i in range(n)]
    done = [[torch.zeros(a)] * steps for _ in range(n)]

    def expected(observation_rows, past_rows, action_rows) -> torch.Tensor:
        return torch.stack([torch.cat([observation_rows[i], *past_rows[i], *action_rows[i]]) for i in range(n)])

    assert torch.equal(env.reset(), expected(current, past, done))
    restarts = 0
    for t in range(14):
        if t == 2:  # vehicle 1 starts over mid-episode: it finishes two steps after the others
            current[1] = plain.reset(env_ids=[1])[1]
            past[1], done[1] = [current[1]] * steps, [torch.zeros(a)] * steps
            assert torch.equal(env.reset(env_ids=[1]), expected(current, past, done))
        action = torch.rand(n, a, generator=generator) * 2 - 1
        state_p, _, term_p, trunc_p, info_p = plain.step(action)
        state, _, terminated, truncated, info = env.step(action)
        assert torch.equal(terminated, term_p) and torch.equal(truncated, trunc_p)
        past = [[current[i], *past[i][:-1]] for i in range(n)]
        done = [[action[i], *done[i][:-1]] for i in range(n)]
        assert torch.equal(info["final_state"], expected(info_p["final_state"], past, done))  # the finished episode's
        current = state_p.clone()
        finished = (terminated | truncated).tolist()
        for i in range(n):
            if finished[i]:  # its own first observation, zero actions: nothing of the finished episode
                past[i], done[i] = [current[i]] * steps, [torch.zeros(a)] * steps
                restarts += 1
        assert torch.equal(state, expected(current, past, done))
        if t == 5:  # vehicles 0, 2, 3 time out at step 6, vehicle 1 (reset at t = 2) goes on
            assert finished == [True, False, True, True]
            observations, actions = _blocks(state, o, a, steps)
            assert all(torch.equal(block[0], state_p[0]) for block in observations)
            assert all(bool((block[0] == 0).all()) for block in actions)
            assert torch.equal(actions[0][1], action[1])  # vehicle 1's history goes on
    assert restarts >= 2 * n - 1


def test_a_batch_with_history_equals_single_vehicle_runs():
    n, seed, steps = 4, 40, 16
    batch = make_env("dynamic2d", n, seed=seed, max_steps=6, sensing={"history": 2})
    g = torch.Generator().manual_seed(99)
    actions = 2 * torch.rand(steps, n, batch.action_dim, generator=g) - 1
    batched = _rollout(batch, actions)
    assert sum(int((r["terminated"] | r["truncated"]).sum()) for r in batched[1:]) >= n
    assert_batch_equals_singles(batched, batch.cfg, seed, actions)


@pytest.mark.parametrize("scenario", ["static2d", "dynamic3d"])
def test_every_stacked_state_lies_within_its_bounds_and_apf_reads_the_current_observation(scenario):
    """Random and APF rollouts across auto-resets, final states included; APF (which reads entries by
    name) acts on the stacked state as on the observation alone."""
    from etsac.baselines import APFPolicy, RandomPolicy

    cfg = scenario_config(scenario, max_steps=40, sensing={"history": 2, "sense_boundary": True})
    low, high = (torch.tensor(b, dtype=torch.float64) for b in state_bounds(cfg))
    observation_dim = (cfg.state_dim - 2 * cfg.action_dim) // 3
    for policy in (RandomPolicy(cfg.action_dim, seed=1), APFPolicy(cfg)):
        env = make_env(cfg, 32, seed=7)
        state = env.reset()
        for _ in range(50):
            action = policy(state)
            if isinstance(policy, APFPolicy):
                assert torch.equal(action, policy(state[:, :observation_dim]))
            state, _, _, _, info = env.step(action)
            for emitted in (state, info["final_state"]):
                x = emitted.to(torch.float64)
                bad = ((x < low - 1e-5) | (x > high + 1e-5)).any(dim=0)
                assert not bool(bad.any()), [env.state_names[i] for i in torch.nonzero(bad).flatten()]


# --------------------------------------------------------------------------------------- resume
def test_a_state_dict_round_trip_resumes_the_history_exactly():
    cfg = scenario_config("dynamic2d", max_steps=7, sensing={"history": 3})
    env = make_env(cfg, 4, seed=11)
    env.reset()
    generator = torch.Generator().manual_seed(2)
    actions = torch.rand(12, 4, 2, generator=generator) * 2 - 1
    for action in actions[:4]:
        env.step(action)
    saved = env.state_dict()
    twin = make_env(cfg, 4, seed=11)
    assert torch.equal(twin.load_state_dict(saved), env.state)
    part = make_env(cfg, 2, seed=13)  # vehicles 2 and 3 (seeds 13, 14) alone
    part.load_state_dict(env.state_dict(vehicles=slice(2, 4)))
    for action in actions[4:]:  # across the auto-resets at step 7
        state, *_, info = env.step(action)
        state_t, *_, info_t = twin.step(action)
        state_p, *_ = part.step(action[2:])
        assert torch.equal(state, state_t) and torch.equal(info["final_state"], info_t["final_state"])
        assert torch.equal(state[2:], state_p)


def test_a_state_of_another_history_is_refused_in_one_sentence():
    env = make_env("static2d", 2, seed=0, sensing={"history": 2})
    env.reset()
    other = make_env("static2d", 2, seed=0, sensing={"history": 1})
    with pytest.raises(ValueError, match=r"^the saved environment's state has 55 entries but this one's has 36; "):
        other.load_state_dict(env.state_dict())


# -------------------------------------------------------------------------------- compiled = eager
@pytest.mark.slow  # a compile of its own (tests/sim/test_compile.py holds the default tier's)
def test_the_compiled_step_with_history_equals_eager():
    """One integrator step per control period keeps the compile short (the stacking is what is new)."""
    integration = {"physics_dt": 0.5}
    fast = make_env("static2d", 4, seed=3, max_steps=5, integration=integration, sensing={"history": 2}, compile=True)
    fast.reset()
    assert fast.advance is not fast.advance_vehicles
    eager = eager_twin(fast)
    assert_steps_agree(eager, fast, steps=7)  # across the auto-resets at step 5
    torch.testing.assert_close(fast.reset(env_ids=[1]), eager.reset(env_ids=[1]), rtol=1e-4, atol=5e-5)
    assert_steps_agree(eager, fast, steps=3, seed=1)


# ------------------------------------------------------------------------------------ configuration
@pytest.mark.parametrize("value", [-1, 101])
def test_a_history_out_of_range_is_refused_in_one_sentence(value):
    """At most the step limit (static2d: 100): an episode holds no older observation."""
    with pytest.raises(
        ValueError,
        match=r"^scenario 'static2d': sensing\.history must be a whole number of past steps from 0 \(off\) to "
        rf"max_steps \(100: an episode holds no older observation\), got {value}; set it in that range\.$",
    ):
        make_env("static2d", 1, sensing={"history": value})
    assert make_env("static2d", 1, max_steps=20, sensing={"history": 20}).state_dim == 21 * 17 + 20 * 2


@pytest.mark.parametrize("field, value", [("history", 1.5), ("history", True), ("history_actions", "yes")])
def test_a_history_of_another_type_built_in_python_is_refused_in_one_sentence(field, value):
    """Composition converts or refuses the types (the schema); a config built in Python is checked too."""
    cfg = scenario_config("static2d", sensing={"history": 1})
    setattr(cfg.sensing, field, value)
    expected = "a whole number of past steps" if field == "history" else "true or false, got 'yes'"
    with pytest.raises(ValueError, match=rf"^scenario 'static2d': sensing\.{field} must be {expected}"):
        cfg.validate()
