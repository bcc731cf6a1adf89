"""StackedSAC and StackedReplayBuffer: learner k of a stack is the single SAC of seed k."""

import pytest
import torch

from etsac.agent import SAC, UPDATE_METRICS, ReplayBuffer, SACConfig
from etsac.agent.stacked_buffer import StackedReplayBuffer
from etsac.agent.stacked_sac import StackedSAC
from etsac.agent.streams import LearnerStreams

S_DIM, A_DIM = 6, 2
SMALL = dict(actor_hidden=[32, 16], critic_hidden=[32, 16, 8], batch_size=8, buffer_capacity=40)
SEEDS = [3, 0, 7]


def config(**overrides):
    return SACConfig(**{**SMALL, **overrides})


def single(seed, cfg):
    """What a single run of ``seed`` builds: its SAC, with torch's global generator where it then stands."""
    torch.manual_seed(seed)
    return SAC(S_DIM, A_DIM, cfg)


def transitions(count, seed):
    g = torch.Generator().manual_seed(seed)
    return dict(
        state=torch.randn(count, S_DIM, generator=g),
        action=torch.rand(count, A_DIM, generator=g) * 2 - 1,
        reward=torch.randn(count, generator=g),
        next_state=torch.randn(count, S_DIM, generator=g),
        terminated=torch.rand(count, generator=g) < 0.2,
        truncated=torch.rand(count, generator=g) < 0.2,
    )


def close(a, b, tol=1e-5):
    return torch.allclose(a, b, rtol=tol, atol=tol)


def drive_single(agent, cfg, data, steps=4):
    """A single run's order: act, sample, update; more data after the second step (the ring wraps)."""
    ring = ReplayBuffer(cfg.buffer_capacity, S_DIM, A_DIM)
    ring.add(**{name: value[:30] for name, value in data.items()})
    for step in range(steps):
        action = agent.act(data["state"][:2])
        metrics = agent.update(ring.sample(cfg.batch_size))
        if step == 1:
            ring.add(**{name: value[30:] for name, value in data.items()})
    return action, metrics


def drive_stacked(stacked, cfg, data, steps=4):
    buffer = StackedReplayBuffer(stacked.num_learners, cfg.buffer_capacity, S_DIM, A_DIM, stacked.streams)
    buffer.add(**{name: value[:, :30] for name, value in data.items()})
    for step in range(steps):
        actions = stacked.act(data["state"][:, :2])
        batch = buffer.sample(cfg.batch_size)
        batch.update(stacked.update_noise(cfg.batch_size))
        metrics = stacked.update(batch)
        if step == 1:
            buffer.add(**{name: value[:, 30:] for name, value in data.items()})
    return actions, metrics


@pytest.mark.parametrize(
    "overrides",
    [{}, {"fused_critic": False}, {"actor_average": 0.01}, {"fused_adam": False, "bootstrap_on_truncation": True}],
)
def test_learner_k_acts_samples_and_updates_as_the_single_run_of_seed_k(overrides):
    cfg = config(**overrides)
    data = [transitions(60, 100 + k) for k in range(len(SEEDS))]  # 60 > B = 40: the ring wraps
    stacked = StackedSAC(S_DIM, A_DIM, cfg, SEEDS)
    actions, metrics = drive_stacked(stacked, cfg, {name: torch.stack([d[name] for d in data]) for name in data[0]})
    for k, seed in enumerate(SEEDS):
        agent = single(seed, cfg)
        single_action, single_metrics = drive_single(agent, cfg, data[k])
        assert close(actions[k], single_action)
        for name, value in single_metrics.items():
            assert close(metrics[name][k], value), name
        mine, theirs = stacked.learner_state_dict(k), agent.state_dict()
        assert mine.keys() == theirs.keys()
        for key in ("actor", "critic", "critic_target") + (("actor_average",) if cfg.actor_average else ()):
            assert list(mine[key]) == list(theirs[key])
            for name in theirs[key]:
                assert close(mine[key][name], theirs[key][name]), (key, name)
        assert close(mine["log_alpha"], theirs["log_alpha"])
        for key in ("actor_optimizer", "critic_optimizer", "alpha_optimizer"):
            assert mine[key]["state"].keys() == theirs[key]["state"].keys()
            for i, saved in theirs[key]["state"].items():
                assert float(mine[key]["state"][i]["step"]) == float(saved["step"])
                assert close(mine[key]["state"][i]["exp_avg"], saved["exp_avg"]), (key, i)
                assert close(mine[key]["state"][i]["exp_avg_sq"], saved["exp_avg_sq"], 1e-4), (key, i)
        # the learner's generator stands where the single run's global one does
        assert torch.equal(stacked.streams.get_state(k), torch.get_rng_state())


def test_one_learner_stacked_is_the_single_run_and_the_metrics_carry_the_learner_dimension():
    """S = 1 is the identity: the stack of one learner updates as the single SAC of its seed; with
    S learners every metric of ``UPDATE_METRICS`` is an (S,) tensor, in the contract's order."""
    cfg = config()
    data = transitions(60, 5)
    stacked = StackedSAC(S_DIM, A_DIM, cfg, [4])
    _, metrics = drive_stacked(stacked, cfg, {name: value[None] for name, value in data.items()}, steps=3)
    _, single_metrics = drive_single(single(4, cfg), cfg, data, steps=3)
    assert tuple(metrics) == tuple(single_metrics) == UPDATE_METRICS
    for name in UPDATE_METRICS:
        assert metrics[name].shape == (1,) and single_metrics[name].shape == (), name
        assert close(metrics[name][0], single_metrics[name]), name
    three = StackedSAC(S_DIM, A_DIM, cfg, SEEDS)
    _, metrics = drive_stacked(three, cfg, {name: torch.stack([value] * 3) for name, value in data.items()}, steps=1)
    assert all(metrics[name].shape == (3,) and not metrics[name].requires_grad for name in UPDATE_METRICS)


@pytest.mark.parametrize(
    "field, single_shape, expected",
    [("action", (5, 3), (5, 2)), ("reward", (5, 1), (5,)), ("next_state", (5, 7), (5, 6)), ("terminated", (4,), (5,))],
)
def test_the_stacked_buffer_refuses_what_the_single_one_refuses_with_the_same_message(field, single_shape, expected):
    good = transitions(5, 0)
    bad = {**good, field: torch.zeros(single_shape, dtype=good[field].dtype)}
    with pytest.raises(ValueError) as refused:
        ReplayBuffer(40, S_DIM, A_DIM).add(**bad)
    assert str(refused.value) == f"ReplayBuffer.add: {field} has shape {single_shape}, expected {expected}."
    buffer = StackedReplayBuffer(3, 40, S_DIM, A_DIM, LearnerStreams([torch.get_rng_state()] * 3, "cpu"))
    with pytest.raises(ValueError) as refused:
        buffer.add(**{name: torch.stack([value] * 3) for name, value in bad.items()})
    assert str(refused.value) == (
        f"StackedReplayBuffer.add: {field} has shape {(3, *single_shape)}, expected {(3, *expected)}."
    )
    assert len(buffer) == 0  # nothing was written
    two_learners = {name: torch.stack([value] * 2) for name, value in good.items()}
    with pytest.raises(ValueError, match=r"StackedReplayBuffer.add: state has shape \(2, 5, 6\), expected \(3, 5, 6\)"):
        buffer.add(**two_learners)
    empty = {name: value[:, :0] for name, value in two_learners.items()}
    with pytest.raises(ValueError, match="StackedReplayBuffer.add needs a batch of at least one transition"):
        buffer.add(**empty)


def test_a_stacked_update_without_the_learners_noise_is_refused_with_the_fix():
    cfg = config()
    stacked = StackedSAC(S_DIM, A_DIM, cfg, SEEDS)
    buffer = StackedReplayBuffer(3, cfg.buffer_capacity, S_DIM, A_DIM, stacked.streams)
    buffer.add(**{name: torch.stack([value] * 3) for name, value in transitions(20, 1).items()})
    with pytest.raises(ValueError, match=r"needs the noise chi \(S, N, A\).*StackedSAC.update_noise"):
        stacked.update(buffer.sample(cfg.batch_size))


def test_a_learner_state_loads_into_a_single_sac_and_back():
    cfg = config()
    stacked = StackedSAC(S_DIM, A_DIM, cfg, SEEDS)
    buffer = StackedReplayBuffer(len(SEEDS), cfg.buffer_capacity, S_DIM, A_DIM, stacked.streams)
    data = {name: torch.stack([transitions(20, k)[name] for k in range(3)]) for name in transitions(1, 0)}
    buffer.add(**data)
    for _ in range(2):
        batch = buffer.sample(cfg.batch_size)
        batch.update(stacked.update_noise(cfg.batch_size))
        stacked.update(batch)
    states = [stacked.learner_state_dict(k) for k in range(3)]
    agent = single(0, cfg)
    agent.load_state_dict(states[1])  # a study's learner checkpoint is a single run's
    assert agent.state_dict().keys() == states[1].keys()
    other = StackedSAC(S_DIM, A_DIM, cfg, [5, 6, 8])
    other.load_learner_states(states)
    for k in range(3):
        again = other.learner_state_dict(k)
        for key in ("actor", "critic", "critic_target"):
            for name, value in states[k][key].items():
                assert torch.equal(again[key][name], value)
        assert torch.equal(
            again["critic_optimizer"]["state"][0]["exp_avg"], states[k]["critic_optimizer"]["state"][0]["exp_avg"]
        )
    buffers = [buffer.learner_state_dict(k) for k in range(3)]
    ring = ReplayBuffer(cfg.buffer_capacity, S_DIM, A_DIM)
    ring.load_state_dict(buffers[2])
    assert torch.equal(ring.storage["state"][:20], data["state"][2])
    other_buffer = StackedReplayBuffer(3, cfg.buffer_capacity, S_DIM, A_DIM, other.streams)
    other_buffer.load_learner_states(buffers)
    assert torch.equal(other_buffer.storage["reward"], buffer.storage["reward"])


def test_loading_refuses_other_shapes_and_layouts():
    stacked = StackedSAC(S_DIM, A_DIM, config(), [0, 1])
    wrong = StackedSAC(S_DIM, A_DIM, config(actor_hidden=[8]), [0, 1])
    with pytest.raises(ValueError, match="other shapes"):
        stacked.load_learner_states([wrong.learner_state_dict(0)] * 2)
    reference = StackedSAC(S_DIM, A_DIM, config(fused_critic=False), [0, 1])
    with pytest.raises(ValueError, match="fused_critic"):
        stacked.load_learner_states([reference.learner_state_dict(0)] * 2)


@pytest.mark.gpu
@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA device")
def test_on_cuda_learner_k_is_the_single_run_and_the_graph_replays_the_eager_stack():
    """On CUDA learner k draws from a CUDA generator standing where a single run's stands; the
    CUDA-graph update (agent.cuda_graph) replays the eager stacked update (noise in the batch)."""
    cfg = config()
    data = [{name: value.cuda() for name, value in transitions(60, 100 + k).items()} for k in range(len(SEEDS))]
    stacked_data = {name: torch.stack([d[name] for d in data]) for name in data[0]}
    stacked = StackedSAC(S_DIM, A_DIM, cfg, SEEDS, device="cuda")
    graphed = StackedSAC(S_DIM, A_DIM, config(cuda_graph=True), SEEDS, device="cuda")
    buffers = [
        StackedReplayBuffer(3, cfg.buffer_capacity, S_DIM, A_DIM, a.streams, device="cuda") for a in (stacked, graphed)
    ]
    for buffer in buffers:
        buffer.add(**stacked_data)
    for step in range(7):  # 3 warm-up calls, the capture, 3 replays
        results = []
        for agent, buffer in zip((stacked, graphed), buffers):
            batch = buffer.sample(cfg.batch_size)
            batch.update(agent.update_noise(cfg.batch_size))
            results.append(agent.update(batch))
        for name in results[0]:
            torch.testing.assert_close(results[1][name], results[0][name], rtol=1e-5, atol=1e-6, msg=f"{step} {name}")
    assert graphed.graphed_update.graph is not None
    torch.manual_seed(SEEDS[1])
    single = SAC(S_DIM, A_DIM, cfg, device="cuda")
    fresh = StackedSAC(S_DIM, A_DIM, cfg, SEEDS, device="cuda")
    ring = ReplayBuffer(cfg.buffer_capacity, S_DIM, A_DIM, device="cuda")
    ring.add(**data[1])
    fresh_buffer = StackedReplayBuffer(3, cfg.buffer_capacity, S_DIM, A_DIM, fresh.streams, device="cuda")
    fresh_buffer.add(**stacked_data)
    want = single.update(ring.sample(cfg.batch_size))
    batch = fresh_buffer.sample(cfg.batch_size)
    batch.update(fresh.update_noise(cfg.batch_size))
    got = fresh.update(batch)
    for name, value in want.items():
        torch.testing.assert_close(got[name][1], value, rtol=1e-4, atol=1e-5, msg=name)
