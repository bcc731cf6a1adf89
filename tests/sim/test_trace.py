"""Memory of the whole episode in the state (``sensing.trace``): the traces' rule on hand-written
tensors, their place and names after the history, their bounds, a one-by-one reference of the
recursion m = lambda m + (1 - lambda) o across auto-resets and partial resets (a new episode's
traces start at its own first observation), batched = one-by-one, resume mid-episode, compiled =
eager, a trace of some entries alone (``sensing.trace_of``), and the configuration's refusals."""

from __future__ import annotations

import pytest
import torch

from etsac.sim import make_env, scenario_config
from etsac.sim.sensing.history import base_name, first_stacked_state, history_names, pushed_state, traced_columns
from etsac.sim.sensing.state_names import state_names
from etsac.sim.sensing.state_vector import state_bounds

from .test_batching import _rollout, assert_batch_equals_singles
from .test_compile import assert_steps_agree, eager_twin

DECAYS = (0.9, 0.99)


# ------------------------------------------------------------------------------- the pure functions
def test_the_traces_follow_the_history_and_move_towards_each_new_observation():
    """O = 2, A = 1, k = 1, decays 0.5 and 0.75: [o_t | o_{t-1} | a_{t-1} | m_0.5 | m_0.75]."""
    previous = torch.tensor([[1.0, 2.0, 3.0, 4.0, 5.0, 8.0, 8.0, 4.0, 0.0]])
    observation, action = torch.tensor([[10.0, 20.0]]), torch.tensor([[7.0]])
    pushed = pushed_state(observation, previous, action, 1, decays=(0.5, 0.75))
    # m_0.5 = 0.5 [8, 8] + 0.5 [10, 20] = [9, 14]; m_0.75 = 0.75 [4, 0] + 0.25 [10, 20] = [5.5, 5]
    assert pushed.tolist() == [[10.0, 20.0, 1.0, 2.0, 7.0, 9.0, 14.0, 5.5, 5.0]]
    alone = pushed_state(observation, torch.tensor([[1.0, 2.0, 8.0, 8.0]]), action, 0, decays=(0.5,))
    assert alone.tolist() == [[10.0, 20.0, 9.0, 14.0]]  # k = 0: the observation and its trace
    without = pushed_state(observation, torch.tensor([[1.0, 2.0, 3.0, 4.0, 8.0, 8.0]]), action, 1, False, (0.5,))
    assert without.tolist() == [[10.0, 20.0, 1.0, 2.0, 9.0, 14.0]]  # history_actions = false
    first = first_stacked_state(torch.tensor([[1.0, 2.0]]), 1, 1, decays=(0.5, 0.75))
    assert first.tolist() == [[1.0, 2.0, 1.0, 2.0, 0.0, 1.0, 2.0, 1.0, 2.0]]  # each trace at o_0


def test_a_trace_of_some_entries_holds_those_entries_alone_in_the_observation_order():
    """O = 3, k = 0, the trace of entries 0 and 2 (scattered) and of entries 1 and 2 (one block)."""
    observation, action = torch.tensor([[10.0, 20.0, 30.0]]), torch.tensor([[7.0]])
    previous = torch.tensor([[1.0, 2.0, 3.0, 8.0, 4.0]])  # o_{t-1}, m = [8, 4] of entries 0 and 2
    scattered = pushed_state(observation, previous, action, 0, decays=(0.5,), columns=(0, 2))
    assert scattered.tolist() == [[10.0, 20.0, 30.0, 9.0, 17.0]]  # 0.5 [8, 4] + 0.5 [10, 30]
    block = pushed_state(observation, previous, action, 0, decays=(0.5,), columns=(1, 2))
    assert block.tolist() == [[10.0, 20.0, 30.0, 14.0, 17.0]]  # 0.5 [8, 4] + 0.5 [20, 30]
    first = first_stacked_state(torch.tensor([[1.0, 2.0, 3.0]]), 1, 1, decays=(0.5, 0.75), columns=(0, 2))
    assert first.tolist() == [[1.0, 2.0, 3.0, 1.0, 2.0, 3.0, 0.0, 1.0, 3.0, 1.0, 3.0]]
    assert traced_columns(("x", "y", "psi"), ("psi", "x")) == (0, 2)  # the observation's order
    assert traced_columns(("x", "y"), ()) is None  # every entry
    assert history_names(("x", "y", "psi"), 1, 0, True, (0.5,), (0, 2)) == ("x", "y", "psi", "x~0.5", "psi~0.5")


def test_the_names_mark_each_trace_by_its_decay_and_keep_their_entry_as_base_name():
    names = history_names(("x", "y"), 2, 1, True, (0.9, 0.99))
    assert names == ("x", "y", "x@-1", "y@-1", "a_0@-1", "a_1@-1", "x~0.9", "y~0.9", "x~0.99", "y~0.99")
    assert [base_name(name) for name in names[-4:]] == ["x", "y", "x", "y"]
    assert history_names(("x",), 2, 0, True, (0.5,)) == ("x", "x~0.5")


@pytest.mark.parametrize("scenario", ["static2d", "dynamic3d"])
def test_the_layout_and_bounds_with_history_and_traces(scenario):
    plain = scenario_config(scenario)
    cfg = scenario_config(scenario, sensing={"history": 1, "trace": list(DECAYS)})
    observation = state_names(plain.dim)
    o, a = len(observation), cfg.action_dim
    names = make_env(cfg, 1).state_names
    assert len(names) == cfg.state_dim == 2 * o + a + len(DECAYS) * o
    start = 2 * o + a
    for j, decay in enumerate(DECAYS):
        assert names[start + j * o : start + (j + 1) * o] == tuple(f"{name}~{decay:g}" for name in observation)
    assert len(set(names)) == len(names)
    low, high = state_bounds(cfg)
    plain_low, plain_high = state_bounds(plain)
    for position in range(start, len(names)):  # a trace is a weighted mean: its entry's own bounds
        index = observation.index(base_name(names[position]))
        assert (low[position], high[position]) == (plain_low[index], plain_high[index])


def test_a_trace_of_the_pose_names_and_bounds_its_two_entries_alone():
    plain = scenario_config("static2d")
    cfg = scenario_config("static2d", sensing={"trace": list(DECAYS), "trace_of": ["y", "x"]})
    names = make_env(cfg, 1).state_names
    assert names[17:] == ("x~0.9", "y~0.9", "x~0.99", "y~0.99") and cfg.state_dim == 21
    low, high = state_bounds(cfg)
    plain_low, plain_high = state_bounds(plain)
    assert tuple(low[17:]) == (plain_low[3], plain_low[4]) * 2
    assert tuple(high[17:]) == (plain_high[3], plain_high[4]) * 2


# ------------------------------------------------------------------ the recursion across auto-resets
@pytest.mark.parametrize("trace_of", [[], ["x", "y"], ["cos_psi", "v_x", "y"]])
def test_the_traces_follow_a_one_by_one_reference_across_auto_resets_and_partial_resets(trace_of):
    """Each vehicle's traces are its observations (those of the memoryless environment: a trace changes
    no dynamics) averaged by hand, of every entry or of the ``trace_of`` entries alone (in the
    observation's order, one block or scattered); a finished or reset vehicle's traces start again at
    its new first observation, while the others' go on. Every state, final ones included, lies within
    the bounds."""
    n, o = 4, 17
    plain = make_env("dynamic2d", n, seed=5, max_steps=6)
    env = make_env("dynamic2d", n, seed=5, max_steps=6, sensing={"trace": list(DECAYS), "trace_of": trace_of})
    columns = [i for i, name in enumerate(plain.state_names) if name in trace_of] if trace_of else list(range(o))
    assert env.state_dim == o + len(DECAYS) * len(columns)
    low, high = (torch.tensor(b) for b in state_bounds(env.cfg))
    generator = torch.Generator().manual_seed(1)
    current = plain.reset().clone()
    traces = [current[:, columns].clone() for _ in DECAYS]

    def expected(observations, averages) -> torch.Tensor:
        return torch.cat([observations, *averages], dim=-1)

    assert torch.equal(env.reset(), expected(current, traces))
    restarts = 0
    for t in range(14):
        if t == 2:  # vehicle 1 starts over mid-episode
            current[1] = plain.reset(env_ids=[1])[1]
            for trace in traces:
                trace[1] = current[1, columns]
            torch.testing.assert_close(env.reset(env_ids=[1]), expected(current, traces), rtol=0, atol=1e-6)
        action = torch.rand(n, 2, generator=generator) * 2 - 1
        state_p, _, term_p, trunc_p, info_p = plain.step(action)
        state, _, terminated, truncated, info = env.step(action)
        assert torch.equal(terminated, term_p) and torch.equal(truncated, trunc_p)
        final_p = info_p["final_state"]
        final = [decay * trace + (1 - decay) * final_p[:, columns] for decay, trace in zip(DECAYS, traces)]
        torch.testing.assert_close(info["final_state"], expected(final_p, final), rtol=0, atol=1e-6)
        current = state_p.clone()
        traces = [decay * trace + (1 - decay) * current[:, columns] for decay, trace in zip(DECAYS, traces)]
        for i in torch.nonzero(terminated | truncated).flatten().tolist():
            for trace in traces:  # nothing of the finished episode
                trace[i] = current[i, columns]
            restarts += 1
        torch.testing.assert_close(state, expected(current, traces), rtol=0, atol=1e-6)
        lagging = not torch.equal(state[:, o : o + len(columns)], state[:, columns])
        assert lagging or t == 0  # the traces lag the observation
        for emitted in (state, info["final_state"]):
            assert bool(((emitted >= low - 1e-5) & (emitted <= high + 1e-5)).all())
    assert restarts >= 2 * n - 1


def test_a_batch_with_traces_equals_single_vehicle_runs():
    n, seed, steps = 4, 40, 16
    batch = make_env("dynamic2d", n, seed=seed, max_steps=6, sensing={"trace": [0.95], "history": 1})
    g = torch.Generator().manual_seed(99)
    actions = 2 * torch.rand(steps, n, batch.action_dim, generator=g) - 1
    batched = _rollout(batch, actions)
    assert sum(int((r["terminated"] | r["truncated"]).sum()) for r in batched[1:]) >= n
    assert_batch_equals_singles(batched, batch.cfg, seed, actions)


# --------------------------------------------------------------------------------------- resume
def test_a_state_dict_round_trip_resumes_the_traces_exactly_and_another_trace_is_refused():
    cfg = scenario_config("dynamic2d", max_steps=7, sensing={"trace": list(DECAYS)})
    env = make_env(cfg, 4, seed=11)
    env.reset()
    generator = torch.Generator().manual_seed(2)
    actions = torch.rand(12, 4, 2, generator=generator) * 2 - 1
    for action in actions[:4]:
        env.step(action)
    twin = make_env(cfg, 4, seed=11)
    assert torch.equal(twin.load_state_dict(env.state_dict()), env.state)
    for action in actions[4:]:  # across the auto-resets at step 7
        state, *_ = env.step(action)
        assert torch.equal(state, twin.step(action)[0])
    other = make_env("dynamic2d", 4, seed=11, sensing={"trace": [0.9]})
    with pytest.raises(ValueError, match=r"^the saved environment's state has 51 entries but this one's has 34; "):
        other.load_state_dict(env.state_dict())


# -------------------------------------------------------------------------------- compiled = eager
@pytest.mark.slow  # a compile of its own (tests/sim/test_compile.py holds the default tier's)
def test_the_compiled_step_with_traces_equals_eager():
    integration = {"physics_dt": 0.5}
    sensing = {"history": 1, "trace": list(DECAYS), "trace_of": ["v_x", "y", "cos_psi"]}  # scattered columns
    fast = make_env("static2d", 4, seed=3, max_steps=5, integration=integration, sensing=sensing, compile=True)
    fast.reset()
    assert fast.advance is not fast.advance_vehicles
    eager = eager_twin(fast)
    assert_steps_agree(eager, fast, steps=7)  # across the auto-resets at step 5
    torch.testing.assert_close(fast.reset(env_ids=[1]), eager.reset(env_ids=[1]), rtol=1e-4, atol=5e-5)
    assert_steps_agree(eager, fast, steps=3, seed=1)


# ------------------------------------------------------------------------------------ configuration
@pytest.mark.parametrize("value", [[1.0], [0.0], [0.9, 0.9], [True], 0.9, ["fast"]])
def test_a_trace_that_is_not_a_list_of_distinct_decays_in_0_1_is_refused_in_one_sentence(value):
    cfg = scenario_config("static2d")
    cfg.sensing.trace = value  # as a config built in Python (composition checks the types first)
    with pytest.raises(
        ValueError,
        match=r"^scenario 'static2d': sensing\.trace must be a list of distinct decays between 0 and 1 \(for "
        r"example \[0\.9,0\.99\]; \[\] is off\), got .+\.$",
    ):
        cfg.validate()
    assert scenario_config("static2d", sensing={"trace": []}).state_dim == 17  # off: Eq. (24) exact


@pytest.mark.parametrize(
    ("sensing", "message"),
    [
        ({"trace_of": ["x"]}, r"sensing\.trace_of names the entries a trace holds, but sensing\.trace is \[\] "),
        ({"trace": [0.9], "trace_of": ["z"]}, r"sensing\.trace_of names 'z', not an entry of this observation; name "),
        ({"trace": [0.9], "trace_of": ["x", "x"]}, r"sensing\.trace_of must be a list of distinct entry names "),
        ({"trace": [0.9], "state": "beams", "trace_of": ["rho_o"]}, r"sensing\.trace_of names 'rho_o', not an entry"),
    ],
)
def test_a_trace_of_entries_the_observation_lacks_or_without_a_trace_is_refused_in_one_sentence(sensing, message):
    with pytest.raises(ValueError, match=rf"^scenario 'static2d': {message}.+\.$"):
        scenario_config("static2d", sensing=sensing)
