"""navlab recipe: stages in order, finished ones skipped, an edited stage and everything after it rerun, and a
real collection stage run through the recipe."""

from __future__ import annotations

import json

import pytest
import yaml

from lab.cli import main
from lab.config import ConfigError
from lab.recipe import load_recipe, plan, read_state, run_recipe
from lab.testing.datasets import write_collection


@pytest.fixture
def recipe(tmp_path):
    collect = write_collection(tmp_path, episodes=1)
    train = {"name": "t", "data": [str(tmp_path / "data")], "out": str(tmp_path / "train"), "steps": 1}
    (tmp_path / "train.yaml").write_text(yaml.safe_dump(train))
    body = {
        "name": "r",
        "out": str(tmp_path / "state"),
        "stages": [
            {"name": "demos", "collect": collect.name},
            {"name": "stage1", "train": "train.yaml"},
            {"name": "again", "collect": collect.name},
        ],
    }
    path = tmp_path / "recipe.yaml"
    path.write_text(yaml.safe_dump(body))
    return path


def test_stages_run_in_order_and_a_rerun_skips_the_finished_ones(recipe, tmp_path):
    cfg, base = load_recipe(recipe)
    calls: list[str] = []

    def runner(stage, where, quiet):
        calls.append(stage.name)
        if stage.name == "again" and calls.count("again") == 1:
            raise KeyboardInterrupt  # killed in the third stage

    with pytest.raises(KeyboardInterrupt):
        run_recipe(cfg, base, quiet=True, runner=runner)
    assert calls == ["demos", "stage1", "again"]
    assert set(read_state(cfg)) == {"demos", "stage1"}
    state = run_recipe(cfg, base, quiet=True, runner=runner)  # resumes with the unfinished stage
    assert calls == ["demos", "stage1", "again", "again"]
    assert set(state) == {"demos", "stage1", "again"} and all(v["wall_s"] >= 0 for v in state.values())
    # an edited stage file runs again, and so does every stage after it
    (tmp_path / "train.yaml").write_text((tmp_path / "train.yaml").read_text() + "seed: 3\n")
    assert [done for _, done in plan(cfg, base)] == [True, False, False]
    run_recipe(cfg, base, quiet=True, runner=runner, until="stage1")
    assert calls[-1] == "stage1" and [done for _, done in plan(cfg, base)] == [True, True, False]


def test_a_collection_stage_runs_for_real_and_status_reports_it(recipe, tmp_path, capsys):
    cfg, base = load_recipe(recipe)
    state = run_recipe(cfg, base, until="demos", quiet=True)
    assert list(state) == ["demos"]
    meta = json.loads((tmp_path / "data" / "dataset.json").read_text())
    assert meta["name"] == "tiny"
    assert main(["recipe", str(recipe), "--status"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].split()[:2] == ["demos", "done"] and out[1].split()[:3] == ["stage1", "to", "run"]


def test_bad_recipes_are_one_line(tmp_path, recipe, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({"stages": [{"name": "x", "collect": "a.yaml", "train": "b.yaml"}]}))
    with pytest.raises(ConfigError, match="exactly one of"):
        load_recipe(bad)
    bad.write_text(yaml.safe_dump({"stages": [{"name": "x", "collect": "missing.yaml"}]}))
    with pytest.raises(ConfigError, match=r"stage x: no such file missing\.yaml"):
        load_recipe(bad)
    assert main(["recipe", str(recipe), "--until", "nope"]) == 2
    err = capsys.readouterr().err
    assert "no stage 'nope'" in err and len(err.strip().splitlines()) == 1
