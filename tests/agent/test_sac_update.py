"""SAC.update: Algorithm 1, lines 28-32, its metrics, its fast-path switches and its checkpoints."""

import copy
import io
import itertools
import math

import pytest
import torch

from etsac.agent import (
    SAC,
    UPDATE_METRICS,
    FusedTwinCritic,
    SACConfig,
    actor_loss,
    alpha_loss,
    critic_loss,
    done_mask,
    soft_q_target,
)

S, A, N = 6, 2, 16
SMALL = dict(actor_hidden=[32, 16], critic_hidden=[32, 16, 8])
METRICS = UPDATE_METRICS


def make_batch(n=N, dtype=torch.float64, seed=7):
    g = torch.Generator().manual_seed(seed)
    return dict(
        state=torch.randn(n, S, generator=g, dtype=dtype),
        action=torch.rand(n, A, generator=g, dtype=dtype) * 2 - 1,
        reward=torch.randn(n, generator=g, dtype=dtype),
        next_state=torch.randn(n, S, generator=g, dtype=dtype),
        terminated=torch.rand(n, generator=g) < 0.2,
        truncated=torch.rand(n, generator=g) < 0.2,
    )


def make_agent(seed=0, dtype=torch.float64, **overrides):
    torch.manual_seed(seed)
    return SAC(S, A, SACConfig(**{**SMALL, **overrides}), dtype=dtype)


def critic_in_fused_layout(agent, target=False):
    """The critic's numbers as the fused (2, in, out) stacks, whichever class holds them."""
    critic = agent.critic_target if target else agent.critic
    if not isinstance(critic, FusedTwinCritic):
        critic = FusedTwinCritic(S, A, SMALL["critic_hidden"], "relu").to(agent.dtype).copy_from_(critic)
    return [p.detach().clone() for p in critic.parameters()]


def run_updates(agent, batch, count, seed=11):
    torch.manual_seed(seed)
    return [agent.update(batch) for _ in range(count)]


def test_metrics_are_detached_0_dim_tensors_with_the_contract_keys():
    agent = make_agent(dtype=torch.float32)
    metrics = agent.update(make_batch(dtype=torch.float32))
    assert tuple(metrics) == METRICS  # the names of the contract, in its order
    assert len(set(METRICS)) == 8 and {"loss/critic", "sac/alpha", "sac/target_q"} <= set(METRICS)
    for name, value in metrics.items():
        assert isinstance(value, torch.Tensor) and value.dim() == 0 and not value.requires_grad, name
        assert torch.isfinite(value), name


@pytest.mark.parametrize("updates", [1, 3])
@pytest.mark.parametrize("fused_critic, fused_adam", list(itertools.product([False, True], repeat=2)))
def test_fast_paths_give_the_reference_update(fused_critic, fused_adam, updates):
    batch = make_batch()
    reference = make_agent(fused_critic=False, fused_adam=False)
    fast = make_agent(fused_critic=fused_critic, fused_adam=fused_adam)
    ref_metrics = run_updates(reference, batch, updates)
    fast_metrics = run_updates(fast, batch, updates)
    tight = dict(rtol=1e-9, atol=1e-10)
    for got, want in zip(fast_metrics, ref_metrics):
        for name in METRICS:
            torch.testing.assert_close(got[name], want[name], **tight, msg=name)
    for got, want in zip(fast.actor.parameters(), reference.actor.parameters()):
        torch.testing.assert_close(got, want, **tight)
    for target in (False, True):
        for got, want in zip(critic_in_fused_layout(fast, target), critic_in_fused_layout(reference, target)):
            torch.testing.assert_close(got, want, **tight)
    torch.testing.assert_close(fast.log_alpha, reference.log_alpha, **tight)


def test_fused_paths_match_the_reference_in_float32_too():
    batch = make_batch(dtype=torch.float32)
    reference = make_agent(dtype=torch.float32, fused_critic=False, fused_adam=False)
    fast = make_agent(dtype=torch.float32, fused_critic=True, fused_adam=True)
    run_updates(reference, batch, 3)
    run_updates(fast, batch, 3)
    for got, want in zip(critic_in_fused_layout(fast), critic_in_fused_layout(reference)):
        torch.testing.assert_close(got, want, rtol=1e-5, atol=1e-5)
    for got, want in zip(fast.actor.parameters(), reference.actor.parameters()):
        torch.testing.assert_close(got, want, rtol=1e-5, atol=1e-5)
    torch.testing.assert_close(fast.log_alpha, reference.log_alpha, rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize("fused_critic", [False, True])
def test_update_follows_algorithm_1_step_by_step(fused_critic):
    """Replays lines 29-32 by hand on a copy of the agent, with the same random draws."""
    cfg = dict(fused_critic=fused_critic, tau=0.1, gamma=0.9, init_alpha=0.3, target_entropy=-1.0)
    agent = make_agent(**cfg)
    batch = make_batch()
    run_updates(agent, make_batch(seed=1), 2)  # so that the targets differ from the critics
    manual = copy.deepcopy(agent)
    torch.manual_seed(5)
    metrics = agent.update(batch)

    torch.manual_seed(5)
    alpha = manual.log_alpha.detach().exp()
    done = done_mask(batch["terminated"], batch["truncated"], False)
    with torch.no_grad():  # line 29: critic step, next actions from the current policy, target critics
        next_action, next_log_prob = manual.actor.sample(batch["next_state"])
        y = soft_q_target(
            batch["reward"], done, *manual.critic_target(batch["next_state"], next_action), next_log_prob, alpha, 0.9
        )
    loss_q = critic_loss(*manual.critic(batch["state"], batch["action"]), y)
    manual.critic_optimizer.zero_grad()
    loss_q.backward()
    manual.critic_optimizer.step()
    action, log_prob = manual.actor.sample(batch["state"])  # line 30: actor step on the updated critic
    loss_pi = actor_loss(log_prob, *manual.critic(batch["state"], action), alpha)
    manual.actor_optimizer.zero_grad()
    loss_pi.backward()
    manual.actor_optimizer.step()
    loss_alpha = alpha_loss(manual.log_alpha, log_prob, -1.0)  # line 31: temperature step
    manual.alpha_optimizer.zero_grad()
    loss_alpha.backward()
    manual.alpha_optimizer.step()
    with torch.no_grad():  # line 32: soft target update
        for p_bar, p in zip(manual.critic_target.parameters(), manual.critic.parameters()):
            p_bar.copy_(0.1 * p + 0.9 * p_bar)

    for name, value in [
        ("loss/critic", loss_q),
        ("loss/actor", loss_pi),
        ("loss/alpha", loss_alpha),
        ("sac/alpha", alpha),
        ("sac/entropy", -log_prob.mean()),
        ("sac/target_q", y.mean()),
    ]:
        torch.testing.assert_close(metrics[name], value.detach(), rtol=1e-10, atol=1e-12, msg=name)
    for module in ("actor", "critic", "critic_target"):
        for got, want in zip(getattr(agent, module).parameters(), getattr(manual, module).parameters()):
            torch.testing.assert_close(got, want, rtol=1e-10, atol=1e-12, msg=module)
    torch.testing.assert_close(agent.log_alpha, manual.log_alpha, rtol=1e-12, atol=1e-12)


def test_noise_given_in_the_batch_gives_the_update_that_draws_it():
    """chi of a' and of a in the batch (next_noise, noise: a study's learners) or drawn from torch's
    global generator in that order (a single run): the same update, bit for bit."""
    batch = make_batch()
    drawing, given = make_agent(), make_agent()
    torch.manual_seed(3)
    want = drawing.update(batch)
    torch.manual_seed(3)
    noise = {"next_noise": torch.randn(N, A, dtype=torch.float64), "noise": torch.randn(N, A, dtype=torch.float64)}
    torch.manual_seed(4)  # the update must not draw: another generator state changes nothing
    got = given.update({**batch, **noise})
    for name in METRICS:
        assert torch.equal(got[name], want[name]), name
    for module in ("actor", "critic", "critic_target"):
        for p, q in zip(getattr(given, module).parameters(), getattr(drawing, module).parameters()):
            assert torch.equal(p, q), module


@pytest.mark.parametrize("fused_critic", [False, True])
def test_actor_loss_leaves_no_gradient_on_the_critics(fused_critic):
    agent = make_agent(fused_critic=fused_critic)
    after_critic_step = {}

    def snapshot(optimizer, args, kwargs):
        after_critic_step["grads"] = [p.grad.clone() for p in agent.critic.parameters()]

    agent.critic_optimizer.register_step_post_hook(snapshot)
    agent.update(make_batch())
    for p, grad in zip(agent.critic.parameters(), after_critic_step["grads"]):
        assert torch.equal(p.grad, grad)  # the actor backward added nothing
        assert p.requires_grad  # and the critics are trainable again
    assert all(p.grad is not None and p.grad.abs().sum() > 0 for p in agent.actor.parameters())


def test_update_moves_every_part_and_the_targets_by_tau():
    agent = make_agent(tau=0.25)
    before_actor = [p.detach().clone() for p in agent.actor.parameters()]
    before_target = critic_in_fused_layout(agent, target=True)
    log_alpha = agent.log_alpha.detach().clone()
    metrics = agent.update(make_batch())
    assert all(not torch.equal(p, q) for p, q in zip(agent.actor.parameters(), before_actor))
    for p_bar, p_bar_0, p in zip(
        critic_in_fused_layout(agent, target=True), before_target, critic_in_fused_layout(agent)
    ):
        torch.testing.assert_close(p_bar, 0.25 * p + 0.75 * p_bar_0)  # Eq. (39)
    # Eq. (47): alpha rises when the entropy is below H0 and falls when above
    moved = agent.log_alpha.detach() - log_alpha
    assert moved != 0 and torch.sign(moved) == torch.sign(agent.cfg.target_entropy - metrics["sac/entropy"])
    torch.testing.assert_close(metrics["sac/alpha"], log_alpha.exp())


@pytest.mark.parametrize("bootstrap_on_truncation", [False, True])
def test_truncated_transitions_bootstrap_only_when_asked(bootstrap_on_truncation):
    batch = make_batch()
    batch["terminated"] = torch.zeros(N, dtype=torch.bool)
    batch["truncated"] = torch.ones(N, dtype=torch.bool)  # every transition hit the step limit
    agent = make_agent(bootstrap_on_truncation=bootstrap_on_truncation)
    target_q = agent.update(batch)["sac/target_q"]
    if bootstrap_on_truncation:
        assert not torch.isclose(target_q, batch["reward"].mean())
    else:
        torch.testing.assert_close(target_q, batch["reward"].mean())  # y = r: no bootstrap (the paper)
    batch["terminated"] = torch.ones(N, dtype=torch.bool)
    torch.testing.assert_close(agent.update(batch)["sac/target_q"], batch["reward"].mean())  # never through a terminal


@pytest.mark.parametrize("fused_critic, fused_adam", [(False, False), (True, True)])
def test_state_dict_round_trip_reproduces_the_next_update_exactly(fused_critic, fused_adam):
    batch = make_batch(dtype=torch.float32)
    agent = make_agent(dtype=torch.float32, fused_critic=fused_critic, fused_adam=fused_adam)
    run_updates(agent, batch, 2)
    buffer = io.BytesIO()
    torch.save(agent.state_dict(), buffer)
    buffer.seek(0)
    restored = make_agent(seed=99, dtype=torch.float32, fused_critic=fused_critic, fused_adam=fused_adam)
    restored.load_state_dict(torch.load(buffer, weights_only=True))
    a = run_updates(agent, batch, 2, seed=3)
    b = run_updates(restored, batch, 2, seed=3)
    for got, want in zip(b, a):
        for name in METRICS:
            assert torch.equal(got[name], want[name]), name
    for module in ("actor", "critic", "critic_target"):
        for got, want in zip(getattr(restored, module).parameters(), getattr(agent, module).parameters()):
            assert torch.equal(got, want), module
    assert torch.equal(restored.log_alpha, agent.log_alpha)


@pytest.mark.parametrize("fused_adam", [False, True])
def test_an_agent_loaded_from_another_in_memory_shares_no_state_with_it(fused_adam):
    batch = make_batch(dtype=torch.float32)
    source = make_agent(dtype=torch.float32, fused_adam=fused_adam)
    run_updates(source, batch, 2)
    copy_ = make_agent(seed=5, dtype=torch.float32, fused_adam=fused_adam)
    copy_.load_state_dict(source.state_dict())
    before = copy.deepcopy(source.state_dict())
    run_updates(copy_, batch, 3)  # training the copy leaves the source as it was
    after = source.state_dict()
    for part in ("actor_optimizer", "critic_optimizer", "alpha_optimizer"):
        for key, values in before[part]["state"].items():
            for name, value in values.items():
                assert torch.equal(after[part]["state"][key][name], value), (part, name)
    for part in ("actor", "critic", "critic_target"):
        for name, value in before[part].items():
            assert torch.equal(after[part][name], value), (part, name)


def test_loading_a_checkpoint_of_the_other_critic_layout_is_refused_with_the_fix():
    saved = make_agent(fused_critic=True).state_dict()
    with pytest.raises(ValueError, match="fused_critic=True"):
        make_agent(fused_critic=False).load_state_dict(saved)


def test_init_alpha_target_entropy_and_optimizer_implementations():
    agent = make_agent(init_alpha=0.2, fused_adam=True)
    torch.testing.assert_close(agent.alpha, torch.tensor(0.2, dtype=torch.float64))
    torch.testing.assert_close(agent.log_alpha.detach(), torch.tensor(math.log(0.2), dtype=torch.float64))
    assert agent.optimizer_implementation in ("fused", "foreach")
    assert agent.critic_optimizer.defaults["lr"] == 3e-4
    assert make_agent(fused_adam=False).optimizer_implementation == "for-loop"


def test_bad_config_is_rejected_with_the_field_name():
    with pytest.raises(ValueError, match="tau"):
        SAC(S, A, SACConfig(tau=0.0))


@pytest.mark.gpu
@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA device")
def test_update_runs_on_cuda_with_fused_adam():
    batch = make_batch(dtype=torch.float32)
    cpu = make_agent(dtype=torch.float32)
    torch.manual_seed(0)
    gpu = SAC(S, A, SACConfig(**SMALL), device="cuda")
    gpu.load_state_dict(cpu.state_dict())
    assert gpu.optimizer_implementation == "fused"
    metrics = gpu.update({k: v.cuda() for k, v in batch.items()})
    assert all(v.device.type == "cuda" for v in metrics.values())
    assert torch.isfinite(torch.stack(list(metrics.values()))).all()


def test_cuda_graph_is_refused_off_cuda_and_without_fused_adam():
    with pytest.raises(ValueError, match="needs a CUDA device.*device=cuda or agent.cuda_graph=false"):
        SAC(S, A, SACConfig(**SMALL, cuda_graph=True), device="cpu")
    with pytest.raises(ValueError, match="cuda_graph=true needs fused_adam=true"):
        SACConfig(cuda_graph=True, fused_adam=False).validate()


@pytest.mark.gpu
@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a CUDA device")
def test_cuda_graph_replays_the_eager_update():
    """Warm-up calls, the capture call and replays each make one update equal to the eager one
    (the same CUDA random draws: the generator is re-seeded before every update in both)."""
    torch.manual_seed(0)
    eager = SAC(S, A, SACConfig(**SMALL), device="cuda")
    torch.manual_seed(0)
    graphed = SAC(S, A, SACConfig(**SMALL, cuda_graph=True), device="cuda")
    batches = [{k: v.cuda() for k, v in make_batch(dtype=torch.float32, seed=seed).items()} for seed in range(7)]
    for index, batch in enumerate(batches):  # 3 warm-up calls, the capture, 3 replays
        torch.cuda.manual_seed(100 + index)
        want = eager.update(batch)
        torch.cuda.manual_seed(100 + index)
        got = graphed.update(batch)
        for name in METRICS:
            torch.testing.assert_close(got[name], want[name], rtol=1e-5, atol=1e-6, msg=f"update {index}: {name}")
    assert graphed.graphed_update.graph is not None
    for module in ("actor", "critic", "critic_target"):
        for got, want in zip(getattr(graphed, module).parameters(), getattr(eager, module).parameters()):
            torch.testing.assert_close(got, want, rtol=1e-5, atol=1e-6, msg=module)
    kept = graphed.update(batches[0])
    kept_values = {name: value.clone() for name, value in kept.items()}
    graphed.update(batches[1])  # a replay does not overwrite the metrics an earlier call returned
    for name in METRICS:
        assert torch.equal(kept[name], kept_values[name]), name
    with pytest.raises(ValueError, match="captured for state of shape"):
        graphed.update({k: v[:4] for k, v in batches[0].items()})
    eager.load_state_dict(graphed.state_dict())  # loading makes new optimizer state: capture again
    graphed.load_state_dict(graphed.state_dict())
    assert graphed.graphed_update.graph is None
    for index, batch in enumerate(batches):
        torch.cuda.manual_seed(200 + index)
        want = eager.update(batch)
        torch.cuda.manual_seed(200 + index)
        got = graphed.update(batch)
        torch.testing.assert_close(got["loss/critic"], want["loss/critic"], rtol=1e-5, atol=1e-6)
