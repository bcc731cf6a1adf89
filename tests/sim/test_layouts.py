"""Layout files: the YAML format with and without obstacle velocities, save/load round trips, and the
suites shipped in etsac/sim/layouts/suite."""

from __future__ import annotations

import pytest
import torch
import yaml

from etsac.sim import Layout, Obstacle, load_layouts, make_env, save_layouts
from etsac.sim.layouts.suite import SUITES, suite_path

from .conftest import assert_close_list, hand_state, layout

TEXT = """layouts:
  - name: crossing
    dim: 2
    start: {position: [5.0, 5.0], heading: 0.78}
    target: {center: [45.0, 45.0], radius: 2.5}
    obstacles:
      - {center: [25.0, 25.0], radius: 3.0}
      - {center: [30.0, 10.0], radius: 2.0, velocity: [0.0, 0.8]}
      - {center: [12.0, 30.0], radius: 1.5, velocity: [0.0, 0.0]}
  - name: open water
    dim: 3
    start: {position: [5, 25, 10], heading: 0, pitch: 0.1}
    target: {center: [45, 25, 40]}
  - name: with a null obstacle list
    dim: 2
    start: {position: [5, 5], heading: 1}
    target: {center: [40, 40], radius: 2}
    obstacles:
"""


def test_format_with_and_without_velocities(tmp_path):
    path = tmp_path / "suite.yaml"
    path.write_text(TEXT)
    crossing, open_water, empty = load_layouts(path)
    assert crossing == Layout(
        name="crossing",
        dim=2,
        start_position=[5.0, 5.0],
        start_heading=0.78,
        target_center=[45.0, 45.0],
        target_radius=2.5,
        start_pitch=0.0,
        obstacles=[
            Obstacle([25.0, 25.0], 3.0, None),
            Obstacle([30.0, 10.0], 2.0, [0.0, 0.8]),
            Obstacle([12.0, 30.0], 1.5, [0.0, 0.0]),
        ],
    )
    assert [o.moving for o in crossing.obstacles] == [False, True, False]  # zero velocity is static
    assert open_water.dim == 3 and open_water.start_pitch == 0.1 and open_water.target_radius == 2.0  # default
    assert open_water.start_position == [5.0, 25.0, 10.0] and open_water.obstacles == []
    assert empty.obstacles == []
    # the environment takes them: moving flags and velocities land in the scene
    env = make_env("dynamic2d", 1, seed=0, dtype=torch.float64)
    state = env.reset(layouts=[crossing])
    assert env.scene.obstacle_moving[0, :3].tolist() == [False, True, False]
    assert env.scene.obstacle_velocity[0, 1].tolist() == [0.0, 0.8]
    assert env.scene.obstacle_radius[0].tolist() == [3.0, 2.0, 1.5, 0.0, 0.0]
    obstacles = [(o.center, o.radius) for o in crossing.obstacles]
    assert_close_list(state[0], hand_state(2, [5, 5, 0.78], [0, 0, 0], obstacles, [45, 45], target_radius=2.5), 1e-9)


def test_save_load_round_trip(tmp_path):
    lays = [
        layout(
            2, [5, 6], 0.25, target=[44, 43], obstacles=[([20, 20], 2.0), ([30, 12], 2.5, [0.3, -0.7])], name="two-d"
        ),
        layout(
            3,
            [5, 6, 7],
            -1.5,
            target=[44, 43, 42],
            pitch=-0.2,
            target_radius=3.0,
            obstacles=[([20, 20, 20], 2.0), ([30, 12, 9], 2.5, [0.3, -0.7, 0.1])],
            name="three-d",
        ),
        layout(2, [1, 1], 0.0, name="empty"),
    ]
    path = tmp_path / "out.yaml"
    save_layouts(path, lays)
    assert load_layouts(path) == lays
    # the file is the documented format: velocity only on moving obstacles, pitch only in 3D
    data = yaml.safe_load(path.read_text())
    first, second = data["layouts"][0], data["layouts"][1]
    assert set(first) == {"name", "dim", "start", "target", "obstacles"}
    assert "velocity" not in first["obstacles"][0] and first["obstacles"][1]["velocity"] == [0.3, -0.7]
    assert "pitch" not in first["start"] and second["start"]["pitch"] == -0.2
    # saving what was loaded gives the same file
    again = tmp_path / "again.yaml"
    save_layouts(again, load_layouts(path))
    assert again.read_text() == path.read_text()


def test_zero_velocity_round_trips_as_static(tmp_path):
    lay = layout(2, [5, 5], obstacles=[([20, 20], 2.0, [0.0, 0.0])])
    path = tmp_path / "z.yaml"
    save_layouts(path, [lay])
    (loaded,) = load_layouts(path)
    assert not loaded.obstacles[0].moving and loaded.obstacles[0].center == [20.0, 20.0]


@pytest.mark.parametrize("scenario", SUITES)
def test_shipped_suites_load_and_run(scenario):
    lays = load_layouts(suite_path(scenario))
    assert lays and len({lay.name for lay in lays}) == len(lays)
    env = make_env(scenario, len(lays), seed=0, dtype=torch.float64)
    assert all(lay.dim == env.dim for lay in lays)
    state = env.reset(layouts=lays)
    for i, lay in enumerate(lays):
        start = lay.start_position + ([lay.start_pitch, lay.start_heading] if lay.dim == 3 else [lay.start_heading])
        obstacles = [(o.center, o.radius) for o in lay.obstacles]
        expected = hand_state(
            lay.dim, start, [0.0] * len(start), obstacles, lay.target_center, target_radius=lay.target_radius
        )
        assert_close_list(state[i], expected, 1e-9)
    # a dynamic suite has moving obstacles, a static one none
    assert any(o.moving for lay in lays for o in lay.obstacles) == scenario.startswith("dynamic")
    env.step(torch.zeros(len(lays), env.action_dim, dtype=torch.float64))


def test_unknown_suite():
    with pytest.raises(ValueError, match=r"no layout suite named 'static4d'"):
        suite_path("static4d")
