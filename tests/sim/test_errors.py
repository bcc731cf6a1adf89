"""Every bad input is one clear error: the right exception type and a message that names the problem."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import LayoutError, Obstacle, load_layouts, make_env, scenario_config

from .conftest import layout


@pytest.fixture(scope="module")
def env2d():
    env = make_env("static2d", 2, seed=0)
    env.reset()
    return env


# ------------------------------------------------------------------------------- actions
@pytest.mark.parametrize(
    "action,error,match",
    [
        (torch.zeros(2, 3), ValueError, r"action must have shape \(2, 2\), got \(2, 3\)"),
        (torch.zeros(3, 2), ValueError, r"action must have shape \(2, 2\), got \(3, 2\)"),
        (torch.zeros(2), ValueError, r"action must have shape \(2, 2\)"),
        (torch.tensor([[0.0, float("nan")], [0.0, 0.0]]), ValueError, r"NaN or inf"),
        (torch.tensor([[0.0, float("inf")], [0.0, 0.0]]), ValueError, r"NaN or inf"),
        (torch.tensor([[0.0, 1.5], [0.0, 0.0]]), ValueError, r"must lie in \[-1, 1\].*1\.5"),
        (torch.tensor([[-1.01, 0.0], [0.0, 0.0]]), ValueError, r"must lie in \[-1, 1\]"),
        (
            torch.tensor([[-1.0001, 0.0], [0.5, 0.0]], dtype=torch.float64),
            ValueError,
            r"; got -1\.0001\.$",
        ),  # sign, digits
        ([[0.0, 0.0], [0.0, 0.0]], TypeError, r"action must be a torch.Tensor"),
    ],
)
def test_bad_actions(env2d, action, error, match):
    with pytest.raises(error, match=match):
        env2d.step(action)


def test_bounds_of_the_action_are_accepted(env2d):
    env2d.step(torch.tensor([[1.0, -1.0], [-1.0, 1.0]]))


def test_step_before_reset():
    with pytest.raises(RuntimeError, match=r"call env.reset\(\) before env.step\(\)"):
        make_env("static2d", 1).step(torch.zeros(1, 2))


# -------------------------------------------------------------------------- configuration
@pytest.mark.parametrize(
    "overrides,match",
    [
        (dict(bogus=1), r"Key 'bogus' not in 'ScenarioConfig'"),
        (dict(layout={"bogus": 1}), r"Key 'bogus' not in 'LayoutConfig'"),
        (
            dict(sensing={"rho_max": 0.5}),
            r"sensing.rho_max \(0.5\) is the detection range and must exceed the collision radius",
        ),
        (dict(sensing={"rho_s": 6.5}), r"the unsafe area .* must lie within the detection range sensing.rho_max"),
        (dict(dim=4), r"dim must be 2 or 3"),
        (dict(max_steps=0), r"max_steps must be at least 1"),
        (dict(integration={"physics_dt": 0.04, "control_period": 0.1}), r"whole multiple of physics_dt"),
        (dict(integration={"physics_dt": 0.2, "control_period": 0.1}), r"must be >= physics_dt"),
        (dict(integration={"method": "midpoint"}), r"invalid scenario configuration"),
        (dict(max_steps="many"), r"invalid scenario configuration"),
        (dict(layout={"min_start_target_distance": 100.0}), r"min_start_target_distance .* cannot be met"),
        (dict(vehicle={"m11": -1.0}), r"m11 must be positive"),
    ],
)
def test_bad_configuration(overrides, match):
    with pytest.raises(ValueError, match=match):
        scenario_config("static2d", **overrides)


def test_bad_configuration_through_make_env():
    with pytest.raises(ValueError, match=r"sensing.rho_max"):
        make_env("static2d", 1, sensing={"rho_max": 0.5})


def test_unknown_scenario_name():
    with pytest.raises(
        ValueError, match=r"unknown scenario 'static4d'; choose one of static2d, static3d, dynamic2d, dynamic3d"
    ):
        scenario_config("static4d")
    with pytest.raises(ValueError, match=r"unknown scenario"):
        make_env("nowhere", 1)


@pytest.mark.parametrize("num_envs", [0, -3, 2.5, True])
def test_bad_num_envs(num_envs):
    with pytest.raises(ValueError, match=r"num_envs must be a positive integer"):
        make_env("static2d", num_envs)


@pytest.mark.skipif(torch.cuda.is_available(), reason="needs a machine without CUDA")
def test_cuda_without_cuda():
    with pytest.raises(ValueError, match=r"no CUDA device"):
        make_env("static2d", 1, device="cuda")


# -------------------------------------------------------------------------------- resets
def test_first_reset_must_reset_everything():
    env = make_env("static2d", 3)
    with pytest.raises(ValueError, match=r"the first reset must reset every vehicle"):
        env.reset(env_ids=[0])


def test_env_ids_out_of_range(env2d):
    with pytest.raises(ValueError, match=r"env_ids must lie in \[0, 1\], got \[2\]"):
        env2d.reset(env_ids=[2])


def test_wrong_number_of_layouts(env2d):
    lays = [layout(2, [10, 25]), layout(2, [10, 26]), layout(2, [10, 27])]
    with pytest.raises(ValueError, match=r"reset got 3 layouts for 2 vehicles"):
        env2d.reset(layouts=lays)


@pytest.mark.parametrize(
    "lay,match",
    [
        (layout(2, [10, 25], obstacles=[([12.5, 25], 2.0)]), r"obstacle 0 overlaps the start"),
        (layout(2, [10, 25], obstacles=[([40, 27], 1.0)]), r"obstacle 0 overlaps the target"),
        (layout(2, [10, 25], target=[55, 25]), r"target center \[55.0, 25.0\] lies outside the mission area"),
        (layout(2, [-1, 25]), r"start position \[-1.0, 25.0\] lies outside the mission area"),
        (layout(2, [39, 25]), r"the start lies inside the target"),
        (layout(3, [10, 25, 25]), r"is 3D but the scenario is 2D"),
        (
            layout(2, [10, 25], obstacles=[([30, 10 + 5 * k], 1.0) for k in range(7)]),
            r"has 7 obstacles but the environment holds at most 6",
        ),
    ],
    ids=[
        "overlaps start",
        "overlaps target",
        "target outside",
        "start outside",
        "start in target",
        "wrong dim",
        "too many obstacles",
    ],
)
def test_bad_layouts(env2d, lay, match):
    with pytest.raises(LayoutError, match=match):
        env2d.reset(layouts=[lay, layout(2, [10, 25])])


def test_bad_3d_start_pitch():
    env = make_env("static3d", 1)
    with pytest.raises(LayoutError, match=r"start pitch must be in \(-pi/2, pi/2\)"):
        env.reset(layouts=[layout(3, [10, 25, 25], pitch=math.pi / 2)])


# A Layout built in Python (not read from a file) skips the loader's checks; the environment's
# check_layout must still reject it with a LayoutError.
PYTHON_LAYOUTS = [
    pytest.param(layout(2, [10, 25, 3]), r"start position", id="start with 3 numbers in 2D"),
    pytest.param(
        layout(2, [10, 25], obstacles=[([30, 25, 1], 1.0)]), r"obstacle 0", id="obstacle centre with 3 numbers"
    ),
    pytest.param(
        layout(2, [10, 25], obstacles=[([30, 25], 1.0, [1.0, 0.0, 0.0])]), r"velocity", id="velocity with 3 numbers"
    ),
    pytest.param(layout(2, [10, 25], heading=float("nan")), r"heading", id="NaN heading"),
    pytest.param(layout(2, [10, 25], obstacles=[([float("nan"), 25], 1.0)]), r"obstacle 0", id="NaN obstacle centre"),
    pytest.param(layout(2, [10, 25], obstacles=[([30, 25], -1.0)]), r"radius", id="negative obstacle radius"),
    pytest.param(layout(2, [10, 25], target_radius=0.0), r"target radius", id="zero target radius"),
]


@pytest.mark.parametrize("lay,match", PYTHON_LAYOUTS)
def test_bad_python_built_layouts(lay, match):
    env = make_env("static2d", 1)
    with pytest.raises(LayoutError, match=match):
        env.reset(layouts=[lay])


# --------------------------------------------------------------------------- layout files
GOOD = """layouts:
  - name: a
    dim: 2
    start: {position: [5.0, 5.0], heading: 0.5}
    target: {center: [45.0, 45.0], radius: 2.0}
    obstacles:
      - {center: [25.0, 25.0], radius: 3.0}
"""


@pytest.mark.parametrize(
    "text,match",
    [
        (GOOD.replace("    target: {center: [45.0, 45.0], radius: 2.0}\n", ""), r"is missing key\(s\) \['target'\]"),
        (GOOD.replace("heading: 0.5", "heading: 0.5, speed: 1"), r"unknown key\(s\) \['speed'\]"),
        (GOOD.replace("dim: 2", "dim: 4"), r"dim must be 2 or 3, got 4"),
        (
            GOOD.replace("[25.0, 25.0], radius", "[25.0, 25.0, 1.0], radius"),
            r"obstacle 0 center must be a list of 2 numbers",
        ),
        (GOOD.replace("radius: 3.0", "radius: -3.0"), r"radius must be positive"),
        (GOOD.replace("heading: 0.5", "heading: north"), r"start heading must be a number"),
        (GOOD.replace("[45.0, 45.0]", "[45.0, .nan]"), r"target center must be finite"),
        (
            GOOD.replace("{position: [5.0, 5.0], heading: 0.5}", "{position: [5.0, 5.0], heading: 0.5, pitch: 0.1}"),
            r"unknown key\(s\) \['pitch'\]",
        ),
        ("layouts: [unclosed\n", r"is not valid YAML"),
        ("layouts: []\n", r"must hold a non-empty list under the key 'layouts'"),
        ("something: else\n", r"must hold a non-empty list under the key 'layouts'"),
        (GOOD + GOOD[len("layouts:\n") :], r"repeats a layout name"),
    ],
    ids=[
        "missing key",
        "unknown key",
        "wrong dim",
        "wrong width",
        "negative radius",
        "not a number",
        "NaN",
        "pitch in 2D",
        "bad YAML",
        "empty list",
        "no layouts key",
        "repeated name",
    ],
)
def test_malformed_layout_files(tmp_path, text, match):
    path = tmp_path / "layouts.yaml"
    path.write_text(text)
    with pytest.raises(LayoutError, match=match):
        load_layouts(path)


def test_missing_layout_file(tmp_path):
    with pytest.raises(LayoutError, match=r"does not exist"):
        load_layouts(tmp_path / "nope.yaml")


def test_layout_error_is_a_value_error():
    assert issubclass(LayoutError, ValueError)
    assert Obstacle([1.0, 2.0], 1.0).moving is False


def test_enum_fields_of_a_python_built_config_are_checked_and_converted():
    from etsac.sim.config.scenario import IntegrationConfig, Integrator, ScenarioConfig

    with pytest.raises(ValueError, match=r"method must be one of rk4, euler, got 'midpoint'"):
        ScenarioConfig(integration=IntegrationConfig(method="midpoint")).validate()
    cfg = ScenarioConfig(integration=IntegrationConfig(method="euler")).validate()
    assert cfg.integration.method is Integrator.euler
