"""Episodes as MCAP bags that third-party readers decode, and a rosbag2 imported as a lab dataset."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("rosbags")

from lab.config import load_experiment
from lab.runner.experiment import run_experiment

pytestmark = pytest.mark.episodes


@pytest.fixture(scope="module")
def bag(tmp_path_factory: pytest.TempPathFactory) -> Path:
    cfg = load_experiment("experiments/quickstart.yaml", ["episodes=1", "output.bag=true"])
    run = run_experiment(cfg, tmp_path_factory.mktemp("runs"), quiet=True).run_dir
    return run / "episodes" / "00000.mcap"


def test_bag_holds_every_stream_of_the_episode(bag: Path) -> None:
    from lab.ros.bags import read_topics

    data = np.load(bag.with_suffix(".npz"))
    topics = read_topics(bag)
    assert topics["/odom"] == topics["/tf"] == len(data["t"])  # every control step
    assert topics["/plan"] == len(data["plans"]) and topics["/camera_0/image_raw"] == len(data["request_t_obs"])
    assert topics["/reference"] == topics["/executed"] == topics["/instruction"] == 1


def test_a_third_party_reader_decodes_the_standard_messages(bag: Path) -> None:
    from mcap_ros2.reader import read_ros2_messages

    plans = [m.ros_msg for m in read_ros2_messages(str(bag), topics=["/plan"])]
    first = np.load(bag.with_suffix(".npz"))["plans"][0]
    assert len(plans[0].poses) == 8
    assert plans[0].poses[-1].pose.position.x == pytest.approx(first[-1, 0])
    image = next(iter(read_ros2_messages(str(bag), topics=["/camera_0/image_raw"]))).ros_msg
    assert (image.encoding, image.width, image.height) == ("rgb8", 128, 128)


def test_a_rosbag_becomes_a_dataset_with_future_odometry_labels(bag: Path, tmp_path: Path, capsys) -> None:
    from lab.cli import main
    from lab.data.shards import read_table

    out = tmp_path / "ds"
    assert main(["collect", str(bag), "--rosbag", "--out", str(out), "--instruction", "go to the plant"]) == 0
    steps = read_table(out, "steps").to_pylist()
    t_end = float(np.load(bag.with_suffix(".npz"))["t"][-1])
    assert len(steps) == int(np.ceil(t_end * 2.0 - 1e-9))  # 2 Hz from the first image to the last odometry
    wp = np.array(steps[1]["waypoints"]).reshape(8, 4)
    gaps = np.linalg.norm(np.diff(np.vstack([[0, 0, 0, 0], wp])[:, :2], axis=0), axis=1)
    assert np.all(gaps < 0.14) and gaps.mean() == pytest.approx(0.125, abs=0.01)  # 12.5 cm steps along the path
    assert steps[0]["instruction"] == "go to the plant" and len(steps[0]["images"]) == 1
    assert main(["collect", str(bag), "--rosbag", "--out", str(out), "--camera-topic", "/nope"]) == 2
    assert "/nope" in capsys.readouterr().err


def test_an_imported_rosbag_trains_one_step(bag: Path, tmp_path: Path) -> None:
    from lab.cli import main
    from lab.training.config import TrainConfig
    from lab.training.loop import train

    out = tmp_path / "ds"
    assert main(["collect", str(bag), "--rosbag", "--out", str(out)]) == 0
    cfg = TrainConfig(data=[str(out)], out=str(tmp_path / "run"), steps=1, batch_size=4, warmup_steps=1, threads=1)
    summary = train(cfg.model_copy(update=dict(val_every=1000, ckpt_every=1000, val_fraction=0.0)), quiet=True)
    assert summary["steps"] == 1 and np.isfinite(summary["nav_loss"]) and summary["nav_loss"] > 0
    assert (tmp_path / "run" / "model" / "model.safetensors").is_file()
