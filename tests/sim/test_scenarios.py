"""The four named scenarios compose through ``scenario_config`` with the right dimension and
obstacles (the dynamic scenes have two moving obstacles, Sec. 4.2), and overrides apply."""

from __future__ import annotations

import math

import pytest
import torch

from etsac.sim import SCENARIOS, ScenarioConfig, make_env, scenario_config
from etsac.sim.config.scenario import EventFlags, Integrator


@pytest.mark.parametrize(
    "name,dim,moving", [("static2d", 2, 0), ("static3d", 3, 0), ("dynamic2d", 2, 2), ("dynamic3d", 3, 2)]
)
def test_scenarios_compose(name, dim, moving):
    cfg = scenario_config(name)
    assert isinstance(cfg, ScenarioConfig) and cfg.name == name and cfg.dim == dim
    assert cfg.layout.num_moving == moving and cfg.layout.num_static >= 1
    assert cfg.obstacle_slots == cfg.layout.num_static + cfg.layout.num_moving
    assert (cfg.state_dim, cfg.action_dim) == ((26, 3) if dim == 3 else (17, 2))
    assert cfg.area_max == ((50.0,) * dim)
    # the paper's constants (Table 2, Sec. 3)
    s, r = cfg.sensing, cfg.reward
    assert (s.rho_max, s.rho_c, s.rho_s, cfg.target_radius) == (7.0, 1.0, 3.0, 2.0)
    assert (r.zeta_os, r.zeta_ou, r.zeta_b, r.zeta_e) == (0.02, 0.01, 0.01, 0.01)
    assert (r.r_running, r.r_timeout, r.r_failure, r.r_success) == (0.001, -1.0, -1.0, 1.0)
    assert r.zeta_b < r.zeta_os + r.zeta_ou  # Sec. 3.2 (2): approaching the target is rewarded
    assert s.event_flags == EventFlags.memoryless and cfg.integration.method == Integrator.rk4
    assert cfg.integration.pitch_max < math.pi / 2
    env = make_env(name, 3, seed=1)
    env.reset()
    assert bool((env.scene.obstacle_active.sum(1) == cfg.obstacle_slots).all())
    assert bool((env.scene.obstacle_moving.sum(1) == moving).all())
    assert env.scene.obstacle_center.shape == (3, cfg.obstacle_slots, dim)
    assert env.eta.shape == (3, 5 if dim == 3 else 3)


def test_scenario_list():
    assert SCENARIOS == ("static2d", "static3d", "dynamic2d", "dynamic3d")


def test_overrides_and_other_inputs():
    cfg = scenario_config("dynamic3d", max_steps=50, layout={"num_static": 1}, sensing={"event_flags": "latched"})
    assert cfg.max_steps == 50 and cfg.layout.num_static == 1 and cfg.layout.num_moving == 2
    assert cfg.sensing.event_flags == EventFlags.latched
    assert scenario_config(cfg) == cfg
    as_dict = {"name": "mine", "dim": 3, "max_steps": 7, "layout": {"num_static": 2, "num_moving": 1}}
    mine = scenario_config(as_dict)
    assert (mine.name, mine.dim, mine.max_steps, mine.obstacle_slots) == ("mine", 3, 7, 3)
    assert scenario_config("static2d", max_obstacles=9).obstacle_slots == 9
    env = make_env("static2d", 2, seed=0, max_obstacles=9)
    env.reset()
    assert env.scene.obstacle_radius.shape == (2, 9) and env.scene.obstacle_active.sum().item() == 12


def test_make_env_dtype():
    env = make_env("static3d", 2, seed=0, dtype=torch.float64)
    state = env.reset()
    assert state.dtype == torch.float64 and env.eta.dtype == torch.float64
    state, reward, *_ = env.step(torch.zeros(2, 3, dtype=torch.float64))
    assert state.dtype == reward.dtype == torch.float64
