"""Malformed experiments exit 2 with one line naming the field; overrides and the resolved config."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from lab.cli import main
from lab.config import ConfigError, config_hash, dump_resolved, load_experiment

pytestmark = pytest.mark.episodes  # runs whole episodes, sweeps or studies

ROOT = Path(__file__).resolve().parents[3]

# (file content, text the one-line error must contain)
MALFORMED = [
    ("name: x\nscene: {type: indoor\n", "invalid YAML (line"),
    ("name: x\nrobot: {type: wheeled, mas: 3}\n", "robot.mas: unknown key"),
    ("episodes: many\n", "episodes: input should be a valid integer"),
    ("robot: {type: wheeled, mass: -1}\n", "robot.mass: must be >= 0.5"),
    ("scene: {type: castle}\n", "scene.type: unknown scene type 'castle'"),
    ("policy: {type: oracle_gpt}\n", "policy.type: unknown policy type 'oracle_gpt'"),
    ("task: {type: object_goal, success_radius: 0}\n", "task.success_radius: must be > 0"),
    ("runner: {policy_hz: 2, control_hz: 1}\n", "control_hz"),
    ("robot: {type: wheeled, cameras: [{width: 4}]}\n", "robot.cameras.0.width: must be >= 8"),
    ("- just\n- a list\n", "top level must be a mapping"),
    ("scene: {rooms: 0}\n", "scene.rooms: must be >= 1"),
    ("task: {type: point_goal, min_distance: 5, max_distance: 2}\n", "task: max_distance must exceed"),
    ("timing: {grid_points: 2.5}\n", "timing.grid_points"),
    ("scene: {type: indoor, size: [9, .nan]}\n", "scene.size.1"),
]


@pytest.mark.parametrize("content,expected", MALFORMED)
def test_malformed_file_exits_2_with_one_line(tmp_path, capsys, content, expected):
    path = tmp_path / "bad.yaml"
    path.write_text(content)
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert expected in err, err
    assert "Traceback" not in err


def test_missing_file_exits_2(capsys):
    assert main(["validate", "/nonexistent/exp.yaml"]) == 2
    assert "no such config file" in capsys.readouterr().err


def test_console_script_prints_no_traceback(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("robot: {type: wheeled, wheel_radius: 9}\n")
    proc = subprocess.run([sys.executable, "-m", "lab.cli", "validate", str(path)], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.strip() == "error: robot.wheel_radius: must be <= 0.3, got 9"


def test_overrides_reach_nested_fields(tmp_path):
    path = tmp_path / "e.yaml"
    path.write_text("name: e\nrobot: {type: wheeled}\n")
    cfg = load_experiment(path, ["robot.mass=8.5", "runner.policy_hz=4", "task.target=red chair", "episodes=3"])
    assert cfg.robot.mass == 8.5
    assert cfg.runner.policy_hz == 4.0
    assert cfg.task.target == "red chair"
    assert cfg.episodes == 3


def test_bad_override_is_a_config_error(tmp_path):
    path = tmp_path / "e.yaml"
    path.write_text("name: e\n")
    with pytest.raises(ConfigError, match="expected PATH=VALUE"):
        load_experiment(path, ["robot.mass"])
    with pytest.raises(ConfigError, match="name is not a mapping"):
        load_experiment(path, ["name.x=1"])


def test_resolved_config_round_trips_and_hash_is_stable(tmp_path):
    path = tmp_path / "e.yaml"
    path.write_text("name: e\nepisodes: 2\n")
    cfg = load_experiment(path)
    again = tmp_path / "resolved.yaml"
    again.write_text(dump_resolved(cfg))
    cfg2 = load_experiment(again)
    assert cfg2 == cfg
    assert config_hash(cfg2) == config_hash(cfg)
    assert config_hash(load_experiment(path, ["seed=5"])) != config_hash(cfg)
    # output settings do not change which results a config owns
    assert config_hash(load_experiment(path, ["output.plot=false"])) == config_hash(cfg)
    assert config_hash(load_experiment(path, ["ros.namespace=robot1"])) == config_hash(cfg)  # nor do topic names
    assert yaml.safe_load(again.read_text())["robot"]["type"] == "wheeled"


def test_hash_changes_with_the_checkpoints_weights_not_its_location(tmp_path):
    import os
    import shutil

    from lab.navfom.shipped import checkpoint_fingerprint

    ckpt = tmp_path / "ckpt"
    ckpt.mkdir()
    (ckpt / "navfom_config.json").write_text("{}")
    (ckpt / "model.safetensors").write_bytes(b"weights-a" * 1000)
    path = tmp_path / "e.yaml"
    path.write_text(f"name: e\npolicy: {{type: navfom, checkpoint: {ckpt}}}\n")
    before = config_hash(load_experiment(path))
    assert config_hash(load_experiment(path)) == before
    shutil.copytree(ckpt, tmp_path / "copy")
    assert checkpoint_fingerprint(str(tmp_path / "copy")) == checkpoint_fingerprint(str(ckpt))
    # retrained in place, same size: a new experiment, so a resumed run does not mix two models
    (ckpt / "model.safetensors").write_bytes(b"weights-b" * 1000)
    os.utime(ckpt / "model.safetensors", ns=(1, 1))
    assert checkpoint_fingerprint(str(ckpt)) != checkpoint_fingerprint(str(tmp_path / "copy"))
    assert config_hash(load_experiment(path)) != before
    assert checkpoint_fingerprint("navfom-tiny") is not None and checkpoint_fingerprint(str(tmp_path / "no")) is None


def test_every_shipped_file_validates():
    """Every YAML under experiments/ (discovered, not listed) validates as the kind of file it is."""
    import yaml

    from lab.config.files import file_kind, validate_file

    files = sorted((ROOT / "experiments").rglob("*.yaml"))
    kinds = {}
    for f in files:
        kind = file_kind(yaml.safe_load(f.read_text()))
        kinds.setdefault(kind, []).append(f.name)
        if kind == "evaluation":  # its cells name checkpoints a fresh clone has not trained: the file's schema only
            from lab.training.evaluate import load_eval_config

            assert load_eval_config(f), f
        else:
            assert validate_file(f), f
        if kind == "experiment":
            assert load_experiment(f).episodes >= 1, f
    assert {
        "experiment",
        "collection",
        "training",
        "evaluation",
        "study",
        "pretraining",
        "protocol cases",
        "recipe",
    } <= set(kinds)
    assert len(kinds["experiment"]) >= 20 and len(kinds["training"]) >= 10


def test_unwritable_output_is_one_line(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    exp = tmp_path / "e.yaml"
    exp.write_text("name: e\n")
    assert main(["run", str(exp), "--out", str(blocker / "runs"), "--quiet"]) == 1
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: ") and len(err.splitlines()) == 1
