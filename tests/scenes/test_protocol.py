"""The protocol scene: case files (schema, the shipped sets, the generator's determinism) and building a case."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

import scenes
from lab.config import ConfigError
from scenes.protocol.cases import Case, load_cases
from scenes.protocol.config import ProtocolSceneConfig
from scenes.protocol.generate import COUNTS, draw_case


def test_the_shipped_sets_hold_the_papers_110_cases():
    counts = {k: len(load_cases(k).cases) for k in ("vln", "search", "tracking")}
    assert counts == {"vln": 50, "search": 30, "tracking": 30} == COUNTS
    ids = [c.id for k in counts for c in load_cases(k).cases]
    assert len(set(ids)) == 110
    for case in load_cases("vln").cases:
        assert case.via != case.target and len(case.route) == 3
        assert (
            case.obstacles[case.via].label in case.instruction and case.obstacles[case.target].label in case.instruction
        )
    for case in load_cases("tracking").cases:
        assert 1 <= len(case.distractors) <= 2 and len(case.walk_points) >= 3
        assert case.person.shirt not in {d.shirt for d in case.distractors}
        assert case.person.shirt in case.instruction


@pytest.mark.parametrize("kind", ["vln", "search", "tracking"])
def test_the_generator_redraws_the_shipped_cases(kind):
    shipped = load_cases(kind).cases
    for i in (0, 7):
        assert draw_case(kind, i) == shipped[i]


@pytest.mark.parametrize("kind", ["vln", "search", "tracking"])
def test_training_cases_come_from_another_seed_and_share_no_room_with_the_test_cases(kind, tmp_path):
    from scenes.protocol.generate import TRAINING_SEED, main

    assert main(["--seed", str(TRAINING_SEED), "--count", "4", "--kind", kind, "--out", str(tmp_path)]) == 0
    training = load_cases(str(tmp_path / f"{kind}.yaml")).cases
    assert [c.id for c in training] == [f"{kind}-s{TRAINING_SEED}-{i:04d}" for i in range(4)]
    test_rooms = {tuple(o.centre for o in c.obstacles) for c in load_cases(kind).cases}
    assert not {tuple(o.centre for o in c.obstacles) for c in training} & test_rooms
    assert training[2] == draw_case(kind, 2, TRAINING_SEED)  # deterministic, like the test cases


def test_training_cases_never_overwrite_the_shipped_ones(capsys):
    from scenes.protocol.generate import main

    with pytest.raises(SystemExit):
        main(["--seed", "5"])
    assert "own --out" in capsys.readouterr().err


def test_the_scene_holds_the_case_furniture_where_the_case_puts_it():
    cfg = ProtocolSceneConfig(cases="search")
    case = load_cases("search").cases[3]
    scene = scenes.make(cfg, seed=123, episode=3 + 30)  # episode 33 of 30 cases: case 3
    try:
        assert scene.case.id == case.id == "search-003"
        assert [o.label for o in scene.objects] == [o.label for o in case.obstacles]
        for obj, ob in zip(scene.objects, case.obstacles, strict=True):
            assert obj.position[:2] == pytest.approx(ob.centre)
            assert obj.position[2] == pytest.approx(ob.half[2])
    finally:
        scene.close()
    fixed = scenes.make(ProtocolSceneConfig(cases="search", case=5), seed=0, episode=0)
    try:
        assert fixed.case.id == "search-005"
    finally:
        fixed.close()


def test_scene_occupancy_marks_walls_and_furniture():
    scene = scenes.make(ProtocolSceneConfig(cases="vln"), seed=0, episode=0)
    try:
        grid = scene.occupancy
        obj = scene.case.obstacles[0]
        assert grid.occupied[tuple(grid.to_cell(np.array(obj.centre)))]
        assert grid.occupied[tuple(grid.to_cell(np.array([2.5, 0.0])))]  # the east wall's centre line
        free = scene.clearance_map > 0.45
        # a furnished 5 x 5 m room in a 6 x 6 m grid: at most its 4 x 4 m core clears a 0.45 m disc
        assert 0.15 < free.mean() < 16 / 36
    finally:
        scene.close()


def test_bad_case_files_are_one_line(tmp_path):
    good = load_cases("vln").model_dump(mode="json")
    bad = {**good, "cases": [{**good["cases"][0], "target": 99}]}
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(bad))
    with pytest.raises(ConfigError, match="target 99 names no obstacle") as err:
        load_cases(str(path))
    assert "\n" not in str(err.value)
    with pytest.raises(ValueError, match="no such case file"):
        ProtocolSceneConfig(cases=str(tmp_path / "missing.yaml"))
    mixed = {**good, "cases": [{**good["cases"][0], "kind": "search"}]}
    path.write_text(yaml.safe_dump(mixed))
    with pytest.raises(ConfigError, match="is not a vln case"):
        load_cases(str(path))
    with pytest.raises(ValueError, match="needs a person"):
        Case.model_validate({**good["cases"][0], "kind": "tracking"})
