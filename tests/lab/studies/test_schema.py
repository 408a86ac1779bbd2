"""Study files are validated whole before anything runs: ``navlab study`` exits 2 with one line on a bad file, and
``validate_study`` names the cell count of a good one."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

from lab.config import ConfigError
from lab.studies.schema import validate_study

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

STUDIES = Path(__file__).resolve().parents[3] / "experiments" / "studies"
CE = STUDIES / "cross_embodiment.yaml"
READY = STUDIES / "sim2real_readiness.yaml"
NAVFOM = STUDIES / "readiness_navfom.yaml"
DRIVING = STUDIES / "readiness_driving.yaml"
CE_NAVFOM = STUDIES / "cross_embodiment_navfom.yaml"


def _shipped(name: Path) -> dict:
    return yaml.safe_load(name.read_text())


def _write(tmp_path: Path, tree: dict, name: str = "study.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(tree, sort_keys=False))
    return path


def _study_error(capsys, path: Path, *extra: str, out: Path | None = None) -> str:
    """``navlab study PATH ...``: exit 2 and the one stderr line (nothing runs, so this is fast)."""
    from lab.cli import main

    out = out or path.parent / "runs"
    assert STUDIES not in out.parents  # should it run after all, never into the repository
    assert main(["study", str(path), "--serial", "--quiet", "--out", str(out), *extra]) == 2
    out, err = capsys.readouterr()
    assert "Traceback" not in err and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and len(lines[0]) < 300, err
    assert lines[0].startswith(f"error: {path}: ")
    return lines[0]


# ------------------------------------------------------------------------------------------ good files


def test_shipped_studies_validate_with_their_cell_counts():
    assert validate_study(CE) == f"{CE}: ok (cross_embodiment: 5 bodies, 5 cells, 5 episodes)"
    assert validate_study(CE, quick=True) == f"{CE}: ok (cross_embodiment --quick: 4 bodies, 4 cells, 4 episodes)"
    # full: wheeled 1 nominal + 27 levels (8 factors), quadruped 28, uav 31 (+ wind), multibody 31 (+ friction),
    # the Crazyflie and the PX4 quad-X 31 each (their control rates: 3 levels beyond nominal) and the TurtleBot3
    # 28, the A1 profile 31 like the multibody one; 20 episodes each
    assert validate_study(READY) == f"{READY}: ok (readiness: 8 bodies, 10 factors, 239 cells, 4780 episodes)"
    # quick: 3 levels a factor (2 non-nominal), no multibody: 17 + 17 + 19 + 19 + 19 + 17 cells, 2 episodes each
    assert (
        validate_study(READY, quick=True)
        == f"{READY}: ok (readiness --quick: 6 bodies, 9 factors, 108 cells, 216 episodes)"
    )
    # NavFoM's study: 6 bodies x (1 nominal + 24 levels of 7 factors) x 30 episodes; quick: 3 ground bodies, 15 x 10
    assert validate_study(NAVFOM) == f"{NAVFOM}: ok (readiness: 6 bodies, 7 factors, 150 cells, 4500 episodes)"
    assert (
        validate_study(NAVFOM, quick=True)
        == f"{NAVFOM}: ok (readiness --quick: 3 bodies, 7 factors, 45 cells, 450 episodes)"
    )
    # the car's study: 2 bodies x (1 + 11 levels of 4 factors), 20 episodes; quick 2 x 9 cells of 4
    assert validate_study(DRIVING) == f"{DRIVING}: ok (readiness: 2 bodies, 4 factors, 24 cells, 480 episodes)"
    assert (
        validate_study(DRIVING, quick=True)
        == f"{DRIVING}: ok (readiness --quick: 2 bodies, 4 factors, 18 cells, 72 episodes)"
    )
    assert validate_study(CE_NAVFOM) == f"{CE_NAVFOM}: ok (cross_embodiment: 5 bodies, 5 cells, 5 episodes)"
    assert validate_study(READY, ["run_bodies=[uav]"], quick=True).endswith(
        "(readiness --quick: 1 bodies, 9 factors, 19 cells, 38 episodes)"
    )


def test_every_study_kind_has_a_model():
    from pydantic import TypeAdapter

    from lab.studies import STUDIES as RUNNERS
    from lab.studies.schema import MODELS, CrossEmbodimentStudy, StudyConfig

    assert set(MODELS) == set(RUNNERS.keys())
    assert all(RUNNERS.config(k) is MODELS[k] for k in MODELS)
    tree = _shipped(CE)
    assert isinstance(TypeAdapter(StudyConfig).validate_python(tree), CrossEmbodimentStudy)


# ------------------------------------------------------------------------------------------ bad files


def test_unknown_key_exits_2_naming_its_path(tmp_path, capsys):
    tree = _shipped(READY)
    tree["bodies"]["quadruped"]["factors"]["mass"]["levls"] = [1, 2]
    line = _study_error(capsys, _write(tmp_path, tree))
    assert line.endswith(": bodies.quadruped.factors.mass.levls: unknown key (did you mean 'levels'?)")

    tree = _shipped(CE)
    tree["bodys"] = {}
    assert _study_error(capsys, _write(tmp_path, tree)).endswith(": bodys: unknown key (did you mean 'bodies'?)")

    tree = _shipped(CE)  # in the quick block: named as the quick size's
    tree["quick"]["record"]["experimant"] = {}
    line = _study_error(capsys, _write(tmp_path, tree))
    assert line.endswith(": quick: record.experimant: unknown key (did you mean 'experiment'?)")


def test_nan_level_exits_2(tmp_path, capsys):
    tree = _shipped(READY)
    tree["factors"]["latency"]["levels"][2] = float("nan")
    line = _study_error(capsys, _write(tmp_path, tree))
    assert ": factors.latency.levels.2: " in line and "finite" in line
    tree = _shipped(READY)
    tree["factors"]["mass"]["levels"][1] = float("inf")
    assert ": factors.mass.levels.1: " in _study_error(capsys, _write(tmp_path, tree))


def test_base_as_a_list_exits_2(tmp_path, capsys):
    tree = _shipped(CE)
    tree["base"] = [{"seed": 0}, {"episodes": 1}]
    line = _study_error(capsys, _write(tmp_path, tree))
    assert ": base: must be a mapping" in line


def test_no_bodies_exits_2_naming_bodies(tmp_path, capsys):
    for source in (CE, READY):
        tree = _shipped(source)
        del tree["bodies"]
        tree.pop("quick")
        assert _study_error(capsys, _write(tmp_path, tree)).endswith(": bodies: required field is missing")


def test_a_bad_level_fails_in_its_cell(tmp_path, capsys):
    tree = _shipped(READY)
    tree["factors"]["latency"]["levels"][3] = -0.3  # an allowed level, not an allowed latency
    line = _study_error(capsys, _write(tmp_path, tree))
    assert ": cell 3 (bodies.wheeled, factors.latency.levels.3=-0.3): execution.latency_s: " in line
    tree = _shipped(READY)  # a body's own levels are named where they are written
    tree["bodies"]["uav"]["factors"]["control_rate"]["levels"][3] = 0
    line = _study_error(capsys, _write(tmp_path, tree))
    assert "(bodies.uav, bodies.uav.factors.control_rate.levels.3=0): runner.control_hz: " in line
    tree = _shipped(READY)  # the nominal level is checked too, though it only labels the nominal cell
    tree["factors"]["actuator_lag"]["levels"][0] = -1.0
    line = _study_error(capsys, _write(tmp_path, tree))
    assert ": bodies.wheeled, factors.actuator_lag.levels.0 (nominal): perturb.actuator.lag_s: " in line


def test_a_bad_body_or_recording_fails_before_anything_runs(tmp_path, capsys):
    tree = _shipped(CE)
    tree["bodies"]["uav"]["robot"]["type"] = "zeppelin"
    line = _study_error(capsys, _write(tmp_path, tree), out=tmp_path / "runs")
    assert ": cell 3 (bodies.uav): robot.type: unknown robot type 'zeppelin'" in line
    assert not (tmp_path / "runs").exists()  # no recording was made
    tree = _shipped(CE)
    tree["record"]["experiment"]["runner"]["max_time_s"] = -5
    assert ": record.experiment: runner.max_time_s: " in _study_error(capsys, _write(tmp_path, tree))
    tree = _shipped(CE)
    tree["run_bodies"] = ["wheeled", "hovercraft"]
    assert ": run_bodies.1: unknown body 'hovercraft'" in _study_error(capsys, _write(tmp_path, tree))
    tree = _shipped(CE)  # only the quick size is bad
    tree["quick"]["record"]["experiment"]["runner"]["max_time_s"] = 0
    line = _study_error(capsys, _write(tmp_path, tree))
    assert ": quick: record.experiment: runner.max_time_s: " in line


def test_overrides_are_validated(tmp_path, capsys):
    line = _study_error(
        capsys, READY, "--quick", "--set", "base.episodes=0", out=tmp_path / "runs"
    )  # the file at full size fails first
    assert line.endswith(": cell 0 (bodies.wheeled): episodes: must be >= 1, got 0")
    line = _study_error(
        capsys, READY, "--quick", "--set", "quick.base.episodes=0", out=tmp_path / "runs"
    )  # overrides the quick block
    assert line.endswith(": quick: cell 0 (bodies.wheeled): episodes: must be >= 1, got 0")
    line = _study_error(capsys, CE, "--set", "saturation=.nan", out=tmp_path / "runs")
    assert ": saturation: " in line and "finite" in line
    line = _study_error(capsys, CE, "--set", "base.policy.scale=huge", out=tmp_path / "runs")
    assert ": cell 0 (bodies.wheeled): policy.scale: " in line


def test_long_values_are_quoted_by_a_short_prefix(tmp_path, capsys):
    tree = _shipped(CE)
    tree["run_bodies"] = ["x" * 5000]
    line = _study_error(capsys, _write(tmp_path, tree))
    assert "x" * 100 not in line
    tree = _shipped(CE)
    tree["study"] = "y" * 5000
    assert "y" * 100 not in _study_error(capsys, _write(tmp_path, tree))
    with pytest.raises(ConfigError) as exc:
        validate_study(_write(tmp_path, {"study": "readiness", "base": {}, "bodies": {"a" * 500: {}}}))
    assert len(str(exc.value)) < 300 and "\n" not in str(exc.value)


def test_readiness_semantics(tmp_path):
    tree = _shipped(READY)
    bad = copy.deepcopy(tree)
    bad["factors"]["wind"]["values"] = bad["factors"]["wind"]["values"][:3]
    with pytest.raises(ConfigError, match=r"factors\.wind: values: 3 entries for 4 levels"):
        validate_study(_write(tmp_path, bad))
    bad = copy.deepcopy(tree)
    bad["factors"]["wind"]["bodies"] = ["blimp"]
    with pytest.raises(ConfigError, match=r"factors\.wind\.bodies\.0: unknown body 'blimp'"):
        validate_study(_write(tmp_path, bad))
    bad = copy.deepcopy(tree)
    bad["bodies"]["uav"]["factors"]["gust"] = {"levels": [0, 1]}  # a body's new factor needs its path
    with pytest.raises(ConfigError, match=r"bodies\.uav\.factors\.gust\.path: required field is missing"):
        validate_study(_write(tmp_path, bad))
    bad = copy.deepcopy(tree)
    bad["quick"]["levels"] = 1
    with pytest.raises(ConfigError, match=r": quick: levels: must be >= 2"):
        validate_study(_write(tmp_path, bad))
