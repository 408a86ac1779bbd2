"""navlab evaluate: held-out closed-loop SR / SPL tables over policies x rigs."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import yaml

from lab.testing.datasets import TINY_EXPERIMENT, collect_tiny
from lab.training.evaluate import (
    EvalConfig,
    collection_seeds,
    evaluate,
    held_out_check,
    task_cells,
    training_seeds,
)


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("eval")
    data = collect_tiny(tmp / "train", episodes=2)
    from lab.navfom.model import NavFoM

    NavFoM.from_preset("tiny", seed=0).save_pretrained(tmp / "ckpt")
    (tmp / "flat.yaml").write_text(yaml.safe_dump({**TINY_EXPERIMENT, "runner": {"max_time_s": 4}}))
    cfg = EvalConfig(
        name="t",
        seed=7,
        episodes=1,
        out=str(tmp / "runs"),
        data=[str(data)],
        policies={"navfom": {"type": "navfom", "checkpoint": str(tmp / "ckpt"), "threads": 1}, "expert": {}},
        rigs={"1 cam": [{"azimuth_deg": 0, "height": 1.0}], "2 cams": [{"azimuth_deg": 0}, {"azimuth_deg": 180}]},
        tasks=[{"name": "flat", "experiment": "flat.yaml"}],
    )
    return tmp, cfg, data


def test_cells_cross_policies_and_rigs_and_keep_the_experts_own_section():
    raw = {"policy": {"type": "expert", "spacing": 0.4}}
    cfg = EvalConfig(
        policies={"expert": {"type": "expert"}, "cv": {"type": "constant_velocity"}},
        rigs={"a": [{"azimuth_deg": 0}], "b": [{"azimuth_deg": 0}, {"azimuth_deg": 90}]},
        tasks=[{"name": "x", "experiment": "x.yaml"}],
    )
    cells = task_cells(cfg, raw)
    assert len(cells) == 4
    assert cells[0].overrides["policy"] == {"type": "expert", "spacing": 0.4}
    assert cells[2].overrides["policy"] == {"type": "constant_velocity"}
    assert len(cells[3].overrides["robot.cameras"]) == 2


def test_one_episode_per_cell_gives_the_table_and_a_held_out_check(setup):
    tmp, cfg, data = setup
    table = evaluate(cfg, tmp, executor="serial", quiet=True)
    assert [(r["policy"], r["rig"]) for r in table] == [
        ("navfom", "1 cam"),
        ("navfom", "2 cams"),
        ("expert", "1 cam"),
        ("expert", "2 cams"),
    ]
    assert all(r["episodes"] == 1 and 0.0 <= r["sr"] <= 1.0 for r in table)
    out = Path(cfg.out) / "t"
    res = json.loads((out / "results.json").read_text())
    assert res["held_out"].startswith("held-out check: 0 of 1 ")
    md = (out / "table.md").read_text()
    assert "| flat | navfom |" in md and "SR 2 cams" in md
    assert len(training_seeds([data])) == 2


def test_collection_files_give_the_datasets_seeds_without_the_data(setup):
    tmp, _, data = setup
    assert collection_seeds([tmp / "train" / "collect.yaml"]) == training_seeds([data])


def test_held_out_check_counts_overlap_and_names_absent_datasets(setup):
    tmp, cfg, data = setup
    seeds = training_seeds([data])
    check = cfg.model_copy(update={"data": [str(data), str(tmp / "gone")], "collections": []})
    line = held_out_check(check, tmp, {*seeds, 5}, set())
    assert line.startswith("held-out check: 2 of 3 evaluation scene seeds occur")
    assert "(1 datasets checked)" in line and line.endswith(f"not checked: {tmp / 'gone'}")
    only_files = cfg.model_copy(update={"data": [], "collections": ["train/collect.yaml"]})
    collected = collection_seeds([tmp / "train" / "collect.yaml"])
    assert held_out_check(only_files, tmp, {5}, collected).startswith("held-out check: 0 of 1 ")
    assert "(1 collection files checked)" in held_out_check(only_files, tmp, {5}, collected)


@pytest.mark.parametrize("name", ["evaluate.yaml", "validate.yaml", "evaluate_towers.yaml"])
def test_shipped_evaluations_are_held_out_from_every_collection_file(name):
    from lab.runner.episode import episode_seed
    from lab.training.evaluate import load_eval_config

    root = Path(__file__).resolve().parents[3] / "experiments" / "navfom_tiny"
    cfg, base = load_eval_config(root / name)
    files = sorted(p.name for p in root.glob("collect*.yaml") if p.name != "collect_dagger7.yaml")  # 7: side branch
    assert sorted(cfg.collections) == files
    train = collection_seeds([base / c for c in cfg.collections])
    # every episode of the 10 collections, distinct: 3650 + 700 + 660 + 660 + 3 x 1080 + 3 x 1180 (lab-tower rounds)
    assert len(train) == 12450
    episodes = max([cfg.episodes, *(t.episodes or 0 for t in cfg.tasks)])
    assert not train & {episode_seed(cfg.seed, i) for i in range(episodes)}


def test_protocol_columns_are_means_with_intervals_and_dashes_where_a_task_lacks_them():
    from lab.training.evaluate import _cell_text, _row

    rows = [
        {"outcome": "success", "metrics": {"spl": 0.8, "ndtw": 0.9, "collided": 0.0, "collisions": 0.0}},
        {"outcome": "success", "metrics": {"spl": 0.6, "ndtw": 0.7, "collided": 1.0, "collisions": 2.0}},
        {"outcome": "stopped_outside", "metrics": {"spl": 0.0, "ndtw": 0.5, "collided": 0.0, "collisions": 0.0}},
        {"outcome": "timeout", "metrics": {"ndtw": 0.3, "collided": 0.0, "collisions": 0.0}},
    ]
    row = _row("vln", "expert", "1 cam", rows, ["sr", "spl", "ndtw", "tr", "cr"])
    assert row["sr"] == pytest.approx(0.5) and row["spl"] == pytest.approx(0.35)
    assert row["ndtw"] == pytest.approx(0.6) and row["cr"] == pytest.approx(0.25)
    assert row["sr_lo95"] == pytest.approx(0.150, abs=1e-3) and row["sr_hi95"] == pytest.approx(0.850, abs=1e-3)
    assert 0.3 <= row["ndtw_lo95"] < 0.6 < row["ndtw_hi95"] <= 0.9  # a bootstrap inside the values' range
    assert math.isnan(row["tr"])  # no tracking_rate in VLN rows
    assert row["collisions"] == pytest.approx(0.5) and row["outcomes"] == {
        "success": 2,
        "stopped_outside": 1,
        "timeout": 1,
    }
    assert _cell_text(row, "sr") == "50 % [15, 85]" and _cell_text(row, "tr") == "-"
    assert _cell_text(row, "spl") == "0.35" and _cell_text(None, "sr") == "-"


def test_driving_columns_are_the_pdms_and_the_at_fault_collision_rate():
    from lab.training.evaluate import _cell_text, _row

    rows = [
        {"outcome": "success", "metrics": {"pdms": 0.9, "nc": 1.0}},
        {"outcome": "collided", "metrics": {"pdms": 0.0, "nc": 0.0}},
        {"outcome": "success", "metrics": {"pdms": 0.6, "nc": 0.5}},  # a static object only: not at fault
        {"outcome": "success", "metrics": {"pdms": 0.75, "nc": 1.0}},
    ]
    row = _row("highway", "navfom", "six", rows, ["sr", "pdms", "afc"])
    assert row["pdms"] == pytest.approx(0.5625) and row["afc"] == pytest.approx(0.25)
    assert 0.0 <= row["pdms_lo95"] < 0.5625 < row["pdms_hi95"] <= 0.9
    assert _cell_text(row, "afc") == "25 % [5, 70]"
    assert _cell_text(row, "pdms") == f"0.56 [{row['pdms_lo95']:.2f}, {row['pdms_hi95']:.2f}]"  # a score, not %
    assert math.isnan(_row("vln", "navfom", "1 cam", [{"outcome": "success", "metrics": {}}], ["afc"])["afc"])


def test_a_null_rig_keeps_the_experiments_own_cameras():
    cfg = EvalConfig(
        policies={"expert": {"type": "expert"}},
        rigs={"own": None, "front": [{"azimuth_deg": 0}]},
        tasks=[{"name": "x", "experiment": "x.yaml"}],
    )
    cells = task_cells(cfg, {"policy": {"type": "expert"}})
    assert "robot.cameras" not in cells[0].overrides and len(cells[1].overrides["robot.cameras"]) == 1


@pytest.mark.parametrize("name", ["evaluate.yaml", "evaluate_driving.yaml", "validate.yaml", "validate_driving.yaml"])
def test_multi_body_evaluations_are_held_out_from_the_recipes_collection(name):
    from lab.runner.episode import episode_seed
    from lab.training.evaluate import load_eval_config

    root = Path(__file__).resolve().parents[3] / "experiments" / "navfom_multi"
    cfg, base = load_eval_config(root / name)
    train = collection_seeds([base / c for c in cfg.collections])
    # distinct seeds of every source of every training set (demos, object-goal DAgger rounds, multi-body DAgger rounds)
    assert len(train) == 3650 + 3100 + 3 * 1180 + 700 + 710 + 160 + 470
    episodes = max([cfg.episodes, *(t.episodes or 0 for t in cfg.tasks)])
    assert not train & {episode_seed(cfg.seed, i) for i in range(episodes)}
