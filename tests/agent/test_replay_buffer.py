"""The replay buffer D: FIFO ring of capacity B, batched adds of any size, uniform sampling."""

import collections

import pytest
import torch

from etsac.agent import ReplayBuffer

S, A = 3, 2


def transitions(first: int, count: int):
    """Transitions numbered first .. first + count - 1; every field encodes its number."""
    k = torch.arange(first, first + count, dtype=torch.float32)
    return dict(
        state=k[:, None].repeat(1, S),
        action=-k[:, None].repeat(1, A),
        reward=k * 10,
        next_state=k[:, None].repeat(1, S) + 0.5,
        terminated=(k % 3 == 0),
        truncated=(k % 5 == 0),
    )


def numbers_in_slots(buffer: ReplayBuffer) -> list[int]:
    return buffer.storage["state"][:, 0].long().tolist()


def test_add_below_capacity_keeps_order_and_size():
    buffer = ReplayBuffer(10, S, A)
    buffer.add(**transitions(0, 3))
    buffer.add(**transitions(3, 4))
    assert len(buffer) == 7 and not buffer.full and buffer.position == 7 and buffer.capacity == 10
    assert numbers_in_slots(buffer)[:7] == list(range(7))
    data = transitions(0, 7)
    for name, value in data.items():
        assert torch.equal(buffer.storage[name][:7], value.to(buffer.storage[name].dtype)), name


def test_filling_exactly_to_capacity_makes_it_full():
    buffer = ReplayBuffer(5, S, A)
    buffer.add(**transitions(0, 2))
    buffer.add(**transitions(2, 3))
    assert len(buffer) == 5 and buffer.full and buffer.position == 0


def test_wrap_around_replaces_the_oldest_first():
    buffer = ReplayBuffer(5, S, A)
    buffer.add(**transitions(0, 3))
    buffer.add(**transitions(3, 4))  # 3, 4 fill the end, 5, 6 wrap to the front
    assert numbers_in_slots(buffer) == [5, 6, 2, 3, 4]
    assert len(buffer) == 5 and buffer.full and buffer.position == 2
    assert buffer.storage["reward"].tolist() == [50.0, 60.0, 20.0, 30.0, 40.0]
    assert buffer.storage["terminated"].tolist() == [False, True, False, True, False]
    assert buffer.storage["truncated"].tolist() == [True, False, False, False, False]


def test_a_batch_larger_than_the_capacity_keeps_the_newest_in_one_by_one_order():
    buffer = ReplayBuffer(4, S, A)
    buffer.add(**transitions(0, 1))
    buffer.add(**transitions(1, 10))  # numbers 1..10; one by one, number j lands in slot j % 4
    assert numbers_in_slots(buffer) == [8, 9, 10, 7]
    assert buffer.position == 11 % 4 and len(buffer) == 4
    assert buffer.storage["next_state"][:, 0].tolist() == [8.5, 9.5, 10.5, 7.5]


@pytest.mark.parametrize(
    "capacity, sizes", [(7, [1, 2, 3, 4, 5, 6, 7, 8, 1, 1, 20, 3]), (1, [1, 3, 1]), (16, [16, 5, 11, 17, 2])]
)
def test_batched_adds_match_a_one_by_one_fifo(capacity, sizes):
    buffer = ReplayBuffer(capacity, S, A)
    slots = [None] * capacity  # the one-by-one reference ring
    order = collections.deque(maxlen=capacity)
    number = 0
    for count in sizes:
        buffer.add(**transitions(number, count))
        for j in range(number, number + count):
            slots[j % capacity] = j
            order.append(j)
        number += count
        assert len(buffer) == len(order)
        held = numbers_in_slots(buffer)[: len(order)] if len(order) < capacity else numbers_in_slots(buffer)
        assert held == [s for s in slots if s is not None]
    # reading from the position onwards gives the oldest-to-newest order
    ring = numbers_in_slots(buffer)
    assert ring[buffer.position :] + ring[: buffer.position] == list(order)


def test_sample_draws_only_held_transitions_with_the_right_shapes():
    buffer = ReplayBuffer(10, S, A)
    buffer.add(**transitions(0, 3))
    torch.manual_seed(0)
    batch = buffer.sample(500)
    assert set(batch) == {"state", "action", "reward", "next_state", "terminated", "truncated"}
    assert batch["state"].shape == (500, S) and batch["next_state"].shape == (500, S)
    assert batch["action"].shape == (500, A) and batch["reward"].shape == (500,)
    assert batch["terminated"].dtype == torch.bool and batch["truncated"].shape == (500,)
    numbers = batch["state"][:, 0].long()
    assert set(numbers.tolist()) == {0, 1, 2}
    # every field of a sampled row belongs to the same transition
    assert torch.equal(batch["reward"], numbers.float() * 10)
    assert torch.equal(batch["action"][:, 0], -numbers.float())
    assert torch.equal(batch["terminated"], numbers % 3 == 0)


def test_sampling_is_uniform_and_follows_the_global_torch_rng():
    buffer = ReplayBuffer(8, S, A)
    buffer.add(**transitions(0, 13))
    torch.manual_seed(3)
    first = buffer.sample(8000)
    torch.manual_seed(3)
    again = buffer.sample(8000)
    assert torch.equal(first["state"], again["state"])
    counts = torch.bincount(first["state"][:, 0].long() - 5, minlength=8)
    assert counts.shape == (8,) and counts.min() > 850 and counts.max() < 1150  # 1000 expected, sd ~30


def test_state_dict_round_trip_restores_contents_position_and_the_next_sample():
    buffer = ReplayBuffer(6, S, A, dtype=torch.float64)
    buffer.add(**transitions(0, 9))
    restored = ReplayBuffer(6, S, A, dtype=torch.float64)
    restored.add(**transitions(100, 2))  # stale contents must be overwritten
    restored.load_state_dict(buffer.state_dict())
    assert len(restored) == 6 and restored.position == buffer.position and restored.full
    for name in buffer.storage:
        assert torch.equal(restored.storage[name], buffer.storage[name]), name
    torch.manual_seed(1)
    a = buffer.sample(4)
    torch.manual_seed(1)
    b = restored.sample(4)
    assert all(torch.equal(a[k], b[k]) for k in a)
    buffer.add(**transitions(9, 2))
    restored.add(**transitions(9, 2))
    assert numbers_in_slots(restored) == numbers_in_slots(buffer)


def test_state_dict_of_a_partly_filled_buffer_round_trips():
    buffer = ReplayBuffer(6, S, A)
    buffer.add(**transitions(0, 2))
    restored = ReplayBuffer(6, S, A)
    restored.load_state_dict(buffer.state_dict())
    assert len(restored) == 2 and restored.position == 2 and numbers_in_slots(restored)[:2] == [0, 1]


def test_clear_errors():
    buffer = ReplayBuffer(4, S, A)
    with pytest.raises(RuntimeError, match="empty buffer"):
        buffer.sample(2)
    bad = transitions(0, 2)
    bad["action"] = bad["action"][:, :1]
    with pytest.raises(ValueError, match="action has shape"):
        buffer.add(**bad)
    with pytest.raises(ValueError, match="capacity 4"):
        ReplayBuffer(5, S, A).load_state_dict(buffer.state_dict())
    with pytest.raises(ValueError, match="capacity"):
        ReplayBuffer(0, S, A)
