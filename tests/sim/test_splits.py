"""The benchmark's frozen test splits: what they hold, that their layouts pass the oracle check
(a sample here, every one under ``slow``), that regenerating reproduces them, and the one-sentence
errors of a wrong split name."""

from __future__ import annotations

import pytest
import torch

from etsac.sim.layouts.families.draw import family_of
from etsac.sim.layouts.families.family import TIERS
from etsac.sim.layouts.families.registry import FAMILIES, bench_families
from etsac.sim.layouts.families.splits import (
    SPLIT_SIZE,
    make_split,
    parse_spec,
    remeasure_split,
    split_layouts,
    split_path,
    split_scenario,
    split_seed,
    split_text,
)
from etsac.sim.layouts.layout import LayoutError, load_layouts
from etsac.sim.planning import OracleRecord, difficulty_score, oracle_check
from etsac.sim.rng import stream_keys

SHIPPED = [(f, t) for f in FAMILIES for t in TIERS if split_path(f, t).is_file()]


def test_the_static2d_splits_are_shipped():
    assert {(f, t) for f in bench_families(2, moving=False) for t in TIERS} <= set(SHIPPED)


SAMPLE = [(f, t) for f, t in SHIPPED if t == TIERS[list(FAMILIES).index(f) % 3]]  # one tier per family


@pytest.mark.parametrize("family, tier", SAMPLE)
def test_a_split_holds_its_layouts_with_step_limits_oracle_paths_and_metrics(family, tier):
    check_split(family, tier)


@pytest.mark.slow
@pytest.mark.parametrize("family, tier", SHIPPED)
def test_every_split_holds_its_layouts_with_step_limits_oracle_paths_and_metrics(family, tier):
    check_split(family, tier)


def check_split(family, tier):
    layouts = load_layouts(split_path(family, tier))
    assert len(layouts) == SPLIT_SIZE
    assert [lay.name for lay in layouts] == [f"{family}-{tier}-{j:03d}" for j in range(SPLIT_SIZE)]
    cfg = split_scenario(family, tier)
    drawn = family_of(
        cfg,
        stream_keys(torch.arange(SPLIT_SIZE) + split_seed(family, tier)),
        torch.zeros(SPLIT_SIZE, dtype=torch.int64),
    )
    assert set(drawn) == {(family, tier)}, "a split draws its own tier only"
    for lay in layouts:
        assert (lay.family, lay.tier, lay.dim) == (family, tier, FAMILIES[family].dim)
        record = OracleRecord.from_dict({**lay.oracle, "metrics": lay.metrics})
        assert lay.step_limit == record.step_limit <= cfg.max_steps
        assert record.waypoints[0] == pytest.approx(lay.start_position, abs=1e-3)
        assert record.min_clearance >= cfg.sensing.rho_c + 0.5 - 1e-6
        assert record.metrics.tortuosity >= 1 - 1e-6 and record.metrics.trap_depth >= 0
        assert difficulty_score(lay.metrics, cfg.sensing.rho_c + 0.5, cfg.sensing.rho_max) == pytest.approx(
            record.score, abs=1e-4
        )


def _passes(layouts, family, tier):
    cfg = split_scenario(family, tier)
    for lay, check in zip(layouts, oracle_check(layouts, cfg)):
        assert check.passed, f"{lay.name}: {check.reason}"
        assert check.record.step_limit == lay.step_limit, lay.name


@pytest.mark.parametrize("family, tier", [("forest", "hard"), ("cup", "easy"), ("wall_gap", "medium")])
def test_a_sample_of_the_splits_passes_the_oracle_check(family, tier):
    _passes(load_layouts(split_path(family, tier))[:1], family, tier)


@pytest.mark.slow
@pytest.mark.parametrize("family, tier", SHIPPED)
def test_every_split_layout_passes_the_oracle_check(family, tier):
    _passes(load_layouts(split_path(family, tier)), family, tier)


@pytest.mark.parametrize("family, tier", [("cup", "hard"), ("forest", "medium")])
def test_regenerating_a_split_reproduces_the_shipped_one(family, tier):
    """The splits are a pure function of the generators: a generator that changed without its
    splits being remade (python -m etsac.sim.layouts.make_splits) fails here."""
    shipped = load_layouts(split_path(family, tier))[:2]
    made = make_split(family, tier, 2, log=lambda line: None)
    assert [lay.to_dict() for lay in made] == [lay.to_dict() for lay in shipped]


def test_remeasuring_a_split_reproduces_its_metrics_and_refuses_a_changed_record(tmp_path):
    """make_splits --metrics-only: the oracle run again on the shipped layouts (a cup with a mover:
    the drive's track and the trap both count) gives the shipped metrics; a record that no longer
    matches is one sentence naming the command that makes the split again."""
    shipped = load_layouts(split_path("cup_mover", "hard"))[:2]
    path = tmp_path / "split.yaml"
    path.write_text(split_text(shipped))
    again = remeasure_split("cup_mover", "hard", path)
    assert [lay.to_dict() for lay in again] == [lay.to_dict() for lay in shipped]
    assert all(lay.metrics["trap_depth"] > 7.0 for lay in again)  # a hard cup: deeper than the sonar range
    shipped[1].oracle["step_limit"] += 1
    path.write_text(split_text(shipped))
    with pytest.raises(RuntimeError, match=r"cup_mover-hard-001: .* --family cup_mover --tier hard\.$"):
        remeasure_split("cup_mover", "hard", path)


def test_make_splits_metrics_only_rewrites_a_shipped_split_as_it_is(tmp_path, capsys):
    from etsac.sim.layouts.make_splits import main as make_splits

    assert make_splits(["--family", "head_on", "--tier", "easy", "--metrics-only", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "head_on-easy.yaml").read_text() == split_path("head_on", "easy").read_text()
    with pytest.raises(SystemExit):
        make_splits(["--family", "head_on", "--metrics-only", "--size", "3"])
    assert "--metrics-only keeps the shipped splits' layouts: leave out --size." in capsys.readouterr().err


def test_split_text_reads_back(tmp_path):
    layouts = load_layouts(split_path("wall_gap", "easy"))[:4]
    path = tmp_path / "split.yaml"
    path.write_text(split_text(layouts))
    assert [lay.to_dict() for lay in load_layouts(path)] == [lay.to_dict() for lay in layouts]


def test_split_names_on_the_command_line():
    assert parse_spec("static2d/cup/hard") == [("cup", "hard")]
    assert parse_spec("static2d/cup") == [("cup", t) for t in TIERS]
    assert {f for f, _ in parse_spec("dynamic2d")} == set(bench_families(2, moving=True))
    assert len(split_layouts("static2d/forest/easy")) == SPLIT_SIZE


@pytest.mark.parametrize(
    "spec, needle",
    [
        ("moon", "use bench:<scenario>[/<family>[/<tier>]] with a scenario among"),
        ("static2d/convoy", "static2d's benchmark has no family 'convoy'"),
        ("static2d/cup/brutal", "no tier 'brutal'"),
    ],
)
def test_a_wrong_split_name_is_one_sentence(spec, needle):
    with pytest.raises(LayoutError) as err:
        parse_spec(spec)
    assert needle in str(err.value) and "\n" not in str(err.value)
