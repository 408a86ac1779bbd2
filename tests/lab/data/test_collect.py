"""navlab collect: samples recorded from expert rollouts, camera randomisation, resumable storage."""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from lab.data.config import RigRandomization
from lab.data.recorder import perturb_plan
from lab.data.rigs import random_rig
from lab.data.shards import DatasetWriter, EpisodeData, decode_image, finished_episodes, read_table
from lab.testing.datasets import collect_tiny, write_collection


@pytest.fixture(scope="module")
def dataset(tmp_path_factory) -> Path:
    return collect_tiny(tmp_path_factory.mktemp("collect"), episodes=3)


def test_samples_hold_frames_targets_and_rig(dataset):
    steps = read_table(dataset, "steps").to_pylist()
    eps = read_table(dataset, "episodes").to_pylist()
    assert [e["episode"] for e in eps] == ["flat/0", "flat/1", "flat/2"]
    assert sum(e["steps"] for e in eps) == len(steps)
    for s in steps:
        n = len(s["images"])
        assert 1 <= n <= 3 and len(s["cam_phi"]) == len(s["cam_hfov"]) == n
        assert s["cam_phi"][0] == 0.0  # camera 0 always looks forward
        assert all(math.radians(75) - 1e-6 <= h <= math.radians(120) + 1e-6 for h in s["cam_hfov"])
        assert all(0.6 <= h <= 1.5 for h in s["cam_height"])
        assert decode_image(s["images"][0]).shape == (64, 64, 3)
        assert len(s["waypoints"]) == 32 and s["family"] == "indoor" and s["valid"] == [True, True, False, True]
        assert s["instruction"].startswith("go to the ")
    # 2 Hz sampling: consecutive steps of an episode are 0.5 s apart
    t0 = [s["t"] for s in steps if s["episode"] == "flat/0"]
    assert np.allclose(np.diff(t0), 0.5)
    # the last recorded step of a successful episode is the expert's stop plan (all zeros)
    last = [s for s in steps if s["episode"] == "flat/0"][-1]
    assert np.allclose(last["waypoints"], 0.0)


def test_qa_rows_point_at_recorded_steps(dataset):
    qa = read_table(dataset, "qa").to_pylist()
    steps = read_table(dataset, "steps", ["episode", "step"]).to_pylist()
    n_steps = {}
    for s in steps:
        n_steps[s["episode"]] = max(n_steps.get(s["episode"], 0), s["step"] + 1)
    assert {q["kind"] for q in qa} == {"image", "video"}
    for q in qa:
        assert all(0 <= f < n_steps[q["episode"]] for f in q["frames"])
        assert q["answer"] and q["question"].endswith("?")


def test_same_config_collects_the_same_samples(dataset, tmp_path):
    again = collect_tiny(tmp_path, episodes=3)
    a = read_table(dataset, "steps", ["episode", "step", "waypoints", "cam_phi", "pose"]).to_pylist()
    b = read_table(again, "steps", ["episode", "step", "waypoints", "cam_phi", "pose"]).to_pylist()
    assert a == b


def test_summary_counts_outcomes_per_source(tmp_path):
    from lab.data.collect import collect
    from lab.data.config import load_collect_config

    cfg, base = load_collect_config(str(write_collection(tmp_path, 2)))
    summary = collect(cfg, base, quiet=True)
    assert list(summary["source_outcomes"]) == ["flat"]
    assert sum(summary["source_outcomes"]["flat"].values()) == 2
    assert summary["outcomes"] == summary["source_outcomes"]["flat"]


def test_outcome_table_gives_each_sources_success_share():
    from rich.console import Console

    from lab.data.collect import outcome_table

    console = Console(record=True, width=100)
    console.print(outcome_table({"car": {"success": 3, "collision": 1}, "uav": {"crashed": 2}}))
    rows = [line for line in console.export_text().splitlines() if "car" in line or "uav" in line]
    assert [[cell.strip() for cell in r.split("│")[1:6]] for r in rows] == [
        ["car", "4", "75 %", "1", "0"],
        ["uav", "2", "0 %", "0", "2"],
    ]


def test_rig_randomisation_ranges_and_uav_layout():
    spec = RigRandomization()
    rng = np.random.default_rng(0)
    counts = set()
    for _ in range(300):
        rig = random_rig(spec, "indoor", rng)
        counts.add(len(rig))
        az = [c["azimuth_deg"] for c in rig]
        assert az[0] == 0.0 and len(set(az)) == len(az)
        assert len({c["height"] for c in rig}) == 1  # one mast per rig
    assert counts == set(range(1, 9))
    uav = random_rig(spec, "uav", rng)
    assert [c["azimuth_deg"] for c in uav] == [0.0, 90.0, 180.0, 270.0]


def test_a_source_rig_replaces_the_collection_rig(tmp_path):
    from lab.data.collect import plan_jobs
    from lab.data.config import load_collect_config

    sources = [
        {"name": "front", "experiment": "flat.yaml", "episodes": 20, "seed": 1000, "rig": {"cameras": [1, 1]}},
        {"name": "many", "experiment": "flat.yaml", "episodes": 20, "seed": 1001},
    ]
    cfg, base = load_collect_config(str(write_collection(tmp_path, sources=sources)))
    counts: dict[str, set[int]] = {"front": set(), "many": set()}
    for job in plan_jobs(cfg, base, set()):
        counts[job.source].add(len(job.cfg.robot.cameras))
        assert job.cfg.robot.cameras[0].azimuth_deg == 0.0
    assert counts["front"] == {1}
    assert counts["many"] == {1, 2, 3}  # the collection's rig: 1 to 3 cameras


def test_a_source_noise_replaces_the_collection_noise(tmp_path, monkeypatch):
    from lab.data.collect import plan_jobs
    from lab.data.config import load_collect_config

    sources = [
        {"name": "car", "experiment": "flat.yaml", "episodes": 2, "seed": 1000, "noise": {"probability": 0.5}},
        {"name": "rest", "experiment": "flat.yaml", "episodes": 2, "seed": 1001},
    ]
    cfg, base = load_collect_config(str(write_collection(tmp_path, sources=sources)))
    noise = {job.source: job.noise for job in plan_jobs(cfg, base, set())}
    assert noise["car"].probability == 0.5 and noise["car"].yaw_deg == 25.0  # unset keys: PlanNoise's defaults
    assert noise["rest"].probability == 0.3  # the collection's
    # and the recorder of a rollout perturbs plans with the source's noise
    import lab.data.recorder as recorder
    from lab.data.collect import rollout

    used = []

    class Spy(recorder.RecordingPolicy):
        def __init__(self, policy, scene, plan_noise, *rest):
            used.append(plan_noise.probability)
            super().__init__(policy, scene, plan_noise, *rest)

    monkeypatch.setattr(recorder, "RecordingPolicy", Spy)
    job = next(j for j in plan_jobs(cfg, base, set()) if j.source == "car")
    rollout(job)
    assert used == [0.5]


def test_perturbed_plan_starts_at_the_body_and_turns_by_the_offset():
    plan = np.zeros((8, 4))
    plan[:, 0] = 0.25 * np.arange(1, 9)
    out = perturb_plan(plan, math.radians(30), 0.4)
    assert np.allclose(out[:, 3], math.radians(30))
    assert out[-1, 1] == pytest.approx(2.0 * math.sin(math.radians(30)) + 0.4)
    assert np.hypot(out[0, 0], out[0, 1] - 0.05) == pytest.approx(0.25)


def test_half_written_shard_is_dropped_and_its_episodes_redone(tmp_path):
    meta = {"name": "t"}
    ep = {"episode": "s/0", "source": "s", "seed": 1, "outcome": "success", "steps": 0, "qa": 0}
    w = DatasetWriter(tmp_path, meta, shard_episodes=1)
    w.add(EpisodeData(ep))
    # a crash between the steps file and the episodes file of the next shard leaves an orphan
    (tmp_path / "steps-00001.parquet").write_bytes((tmp_path / "steps-00000.parquet").read_bytes())
    (tmp_path / "qa-00001.parquet.tmp").write_bytes(b"partial")
    w2 = DatasetWriter(tmp_path, meta, shard_episodes=1)
    assert w2.finished == {"s/0"}
    assert not (tmp_path / "steps-00001.parquet").exists() and not list(tmp_path.glob("*.tmp"))
    w2.add(EpisodeData({**ep, "episode": "s/1"}))
    assert finished_episodes(tmp_path) == {"s/0", "s/1"}
    assert read_table(tmp_path, "episodes").num_rows == 2


def test_sigkilled_collection_resumes_without_loss_or_duplicates(tmp_path):
    path = write_collection(tmp_path, episodes=5, shard_episodes=1)
    data = tmp_path / "data"
    cmd = [sys.executable, "-m", "lab.cli", "collect", str(path), "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and len(finished_episodes(data) if data.exists() else ()) < 2:
            time.sleep(0.2)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(10)
    finally:
        if proc.poll() is None:
            proc.kill()
    kept = finished_episodes(data)
    assert 2 <= len(kept) <= 5
    assert subprocess.run(cmd, capture_output=True).returncode == 0
    eps = read_table(data, "episodes", ["episode"]).column("episode").to_pylist()
    assert sorted(eps) == [f"flat/{i}" for i in range(5)]  # every episode once
    steps = read_table(data, "steps", ["episode", "step"]).to_pylist()
    assert len({(s["episode"], s["step"]) for s in steps}) == len(steps)
    # the resumed dataset holds exactly what an uninterrupted collection holds
    straight = collect_tiny(tmp_path / "straight", episodes=5, shard_episodes=1)
    key = ["episode", "step", "waypoints", "pose"]
    a = sorted(read_table(data, "steps", key).to_pylist(), key=lambda r: (r["episode"], r["step"]))
    b = sorted(read_table(straight, "steps", key).to_pylist(), key=lambda r: (r["episode"], r["step"]))
    assert a == b


def test_bad_collection_file_is_a_one_line_error(tmp_path):
    bad = tmp_path / "c.yaml"
    bad.write_text("sources: []\n")
    res = subprocess.run([sys.executable, "-m", "lab.cli", "collect", str(bad)], capture_output=True, text=True)
    assert res.returncode == 2
    assert res.stderr.count("\n") == 1 and "sources" in res.stderr


def test_dagger_learner_drives_while_samples_keep_the_expert_plans(tmp_path):
    from lab.navfom.model import NavFoM

    NavFoM.from_preset("tiny", seed=0).save_pretrained(tmp_path / "ckpt")
    learner = {"checkpoint": str(tmp_path / "ckpt"), "probability": 1.0, "stop_distance": 0.0}
    data = collect_tiny(tmp_path / "d", episodes=1, learner=learner, noise={"probability": 0.0})
    expert = collect_tiny(tmp_path / "e", episodes=1, noise={"probability": 0.0})
    a = read_table(data, "steps", ["pose", "waypoints"]).to_pylist()
    b = read_table(expert, "steps", ["pose", "waypoints"]).to_pylist()
    assert a[0] == b[0]  # same start, same first expert label
    # the random-weight learner drove, so the poses part from the expert's own rollout
    n = min(len(a), len(b))
    assert any(not np.allclose(a[i]["pose"], b[i]["pose"], atol=1e-3) for i in range(n))
