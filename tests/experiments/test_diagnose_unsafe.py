"""experiments/diagnose/unsafe.py: the safe-path test on hand-built layouts, and a smoke run on an
untrained policy whose outcomes add up."""

from __future__ import annotations

import importlib.util
import math
import re
import subprocess
import sys
from pathlib import Path

import pytest
import torch

from .scripts import run_script

SCRIPT = Path(__file__).resolve().parents[2] / "experiments" / "diagnose" / "unsafe.py"
pytest.importorskip("scipy")


def load_script():
    spec = importlib.util.spec_from_file_location("diagnose_unsafe", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_safe_path_exists_unless_unsafe_areas_wall_the_target_off():
    safe_path_exists = load_script().safe_path_exists
    start, target = torch.tensor([[5.0, 25.0]] * 3), torch.tensor([[45.0, 25.0]] * 3)
    # Layout 0: one obstacle on the line, room around it. Layout 1: a wall of touching unsafe
    # discs across the whole area at x = 25. Layout 2: the same wall with one obstacle missing.
    wall_y = torch.arange(2.5, 50.0, 5.0)  # ten centres, 5 m apart: unsafe discs of radius 2 + 4 overlap
    centres = torch.zeros(3, 10, 2)
    centres[:, :, 0], centres[:, :, 1] = 25.0, wall_y
    radii = torch.full((3, 10), 2.0)
    active = torch.ones(3, 10, dtype=torch.bool)
    active[0, :] = False
    active[0, 5] = True  # the obstacle at y = 27.5
    active[2, 5] = False
    active[2, 4] = False  # a 15 m gap between the centres at 17.5 and 32.5: 3 m outside both unsafe discs
    found = safe_path_exists(start, target, torch.full((3,), 2.0), centres, radii, active, 4.0, (50.0, 50.0), 0.25)
    assert found.tolist() == [True, False, True]


def test_shortest_paths_go_round_an_obstacle_as_the_tangents_and_arc_do():
    shortest_paths = load_script().shortest_paths
    # One obstacle of radius 2 centred on the line from the start to a small target disc, 20 m from
    # each: around a circle of radius R the shortest way is two tangents and an arc,
    # 2 sqrt(D^2 - R^2) + R (pi - 2 acos(R / D)), less the target disc's radius 0.5.
    start, target = torch.tensor([[5.0, 25.0], [5.0, 25.0]]), torch.tensor([[45.0, 25.0], [45.0, 25.0]])
    centres = torch.tensor([[[25.0, 25.0]], [[25.0, 25.0]]])
    radii = torch.tensor([[2.0], [2.0]])
    active = torch.tensor([[True], [False]])
    paths = shortest_paths(start, target, torch.full((2,), 0.5), centres, radii, active, (1.0, 4.0), (50.0, 50.0), 0.25)

    def around(radius, distance=20.0):
        return 2 * math.sqrt(distance**2 - radius**2) + radius * (math.pi - 2 * math.acos(radius / distance)) - 0.5

    # The grid metric is up to 2.75% longer than the Euclidean (16 neighbours), the start and the cells
    # along the boundary add a little: within 4%, and never shorter.
    assert around(3.0) <= paths[0, 0] <= 1.04 * around(3.0)  # clearance 1 m: R = 2 + 1
    assert around(6.0) <= paths[0, 1] <= 1.04 * around(6.0)  # clearance 4 m: R = 2 + 4
    assert paths[0, 1] > paths[0, 0]
    assert paths[1, 0] == paths[1, 1] == pytest.approx(39.5, rel=0.01)  # no obstacle: the straight line


def test_shortest_paths_are_infinite_where_a_wall_of_unsafe_areas_blocks_the_way():
    shortest_paths = load_script().shortest_paths
    wall_y = torch.arange(2.5, 50.0, 5.0)  # unsafe discs of radius 2 + 4 overlap, surfaces 1 m apart
    centres = torch.stack([torch.full((10,), 25.0), wall_y], dim=-1)[None]
    paths = shortest_paths(
        torch.tensor([[5.0, 25.0]]),
        torch.tensor([[45.0, 25.0]]),
        torch.tensor([2.0]),
        centres,
        torch.full((1, 10), 2.0),
        torch.ones(1, 10, dtype=torch.bool),
        (0.2, 4.0),
        (50.0, 50.0),
        0.25,
    )
    assert math.isfinite(float(paths[0, 0]))  # 0.2 m from each surface fits in the 1 m gaps
    assert paths[0, 1] == float("inf")


def test_sightings_count_the_steps_the_entered_obstacle_was_the_one_in_the_state():
    sightings_before = load_script().sightings_before
    detected = [False, True, True, True, True, True]
    # Obstacle 0 was the nearest for steps 1-2, then obstacle 2 (entered at step 5) for steps 3-4.
    assert sightings_before(detected, [0, 0, 0, 2, 2, 2], 5) == (4, 2)
    assert sightings_before(detected, [2, 2, 2, 2, 2, 2], 5) == (4, 4)
    assert sightings_before(detected, [0, 0, 0, 0, 0, 2], 5) == (4, 0)  # it appeared with the entry
    assert sightings_before([True, False, True, True], [1, 1, 1, 1], 3) == (1, 1)  # a gap ends the run
    assert sightings_before(detected, [2] * 6, 0) == (0, 0)


@pytest.mark.slow  # by hand under experiments/ or a long case: the slow tier
def test_smoke_run_outcomes_add_up(run_dir):
    result = subprocess.run(
        [sys.executable, str(SCRIPT), str(run_dir), "--episodes", "16", "--safe-distance", "2", "--detour"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert "unsafe: clearance - rho_c <= 2 m" in out
    counts = [int(n) for n in re.findall(r" (\d+)", out.split("outcomes:")[1].splitlines()[0])]
    assert sum(counts) == 16
    if "first entry:" in out:
        assert re.search(r"the entered obstacle in the state before 0 steps \d+\.\d%", out)
    assert re.search(r"layouts with a safe path \(point vehicle, 0.25 m grid\): \d+\.\d%", out)
    bands = re.findall(r"^  (\[[\d.]+, [\w.]+\)|no safe path) +(\d+) ", out, flags=re.MULTILINE)
    assert bands and sum(int(n) for _, n in bands) <= 16


def test_smoke_run_of_apf_with_detour_bands():
    result = run_script(SCRIPT, "apf:static2d", "--episodes", "8", "--detour")
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert out.startswith("apf:static2d, static2d, 8 held-out episodes")
    counts = [int(n) for n in re.findall(r" (\d+)", out.split("outcomes:")[1].splitlines()[0])]
    assert sum(counts) == 8
    bands = re.findall(r"^  (\[[\d.]+, [\w.]+\)|no safe path) +(\d+) ", out, flags=re.MULTILINE)
    assert sum(int(n) for _, n in bands) == 8  # the first 8 layouts each have a collision-free path


def test_dynamic_scenes_split_the_first_entries_into_moving_and_static_obstacles():
    result = run_script(SCRIPT, "apf:dynamic2d", "--episodes", "24")
    assert result.returncode == 0, result.stderr
    found = re.search(r"the entered obstacle moving (\d+\.\d)%, static (\d+\.\d)%", result.stdout)
    assert found and float(found[1]) + float(found[2]) == pytest.approx(100.0, abs=0.11)
    static = run_script(SCRIPT, "apf:static2d", "--episodes", "24")
    assert "first entry: detected before" in static.stdout  # unsafe successes are summarised ...
    assert "the entered obstacle moving" not in static.stdout  # ... without a split: nothing moves


@pytest.mark.parametrize(
    "argv, message",
    [
        (["apf:static3d", "--detour"], "--detour measures 2D layouts only; static3d is 3D."),
        (["apf:nope"], "unknown scenario 'nope'"),
    ],
)
def test_refuses_a_3d_detour_and_an_unknown_scenario_in_one_sentence(argv, message):
    result = run_script(SCRIPT, *argv, "--episodes", "2")
    assert result.returncode == 2
    assert message in result.stderr
