"""Configuration of a demonstration collection (``navlab collect CONFIG``), validated like experiments.

A collection is a list of *sources*: each names an experiment file (task, scene, body) and how many
episodes of it the expert drives. Every episode gets a freshly randomised camera rig (paper, Data: a fixed
front camera plus random others, 1 to 8 cameras, mount heights 0.6 to 1.5 m, HFoV 75 to 120 degrees; UAVs
keep front / left / right / rear), and every planning step (the experiment's ``runner.policy_hz``, 2 Hz by
default: the paper's 2 FPS) becomes one sample.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import Field, model_validator

from lab.config.strict import Strict


class _Section(Strict):
    """Strict (lab.config.strict): unknown keys, non-finite numbers and booleans as numbers are errors."""


class RigRandomization(_Section):
    """How each episode's camera rig is drawn.

    Attributes:
        enabled: false keeps the experiment's own rig.
        cameras: inclusive range of the camera count (ground bodies; camera 0 always looks forward).
        height: mount height range above the body origin [m].
        hfov_deg: horizontal field of view range [deg] (one draw per rig: cameras of a rig match).
        pitch_deg: pitch range [deg] (negative looks down).
        size: image width and height [px].
        uav_fixed: UAVs fly the paper's front / left / right / rear rig (heights and FoV still drawn).
    """

    enabled: bool = True
    cameras: tuple[int, int] = (1, 8)
    height: tuple[float, float] = (0.6, 1.5)
    hfov_deg: tuple[float, float] = (75.0, 120.0)
    pitch_deg: tuple[float, float] = (-15.0, 0.0)
    size: tuple[int, int] = (128, 128)
    uav_fixed: bool = True

    @model_validator(mode="after")
    def _ranges(self) -> RigRandomization:
        lo, hi = self.cameras
        if not 1 <= lo <= hi <= 8:
            raise ValueError(f"cameras: need 1 <= min <= max <= 8, got {self.cameras}")
        for name in ("height", "hfov_deg", "pitch_deg"):
            lo_f, hi_f = getattr(self, name)
            if lo_f > hi_f:
                raise ValueError(f"{name}: min {lo_f} > max {hi_f}")
        if not self.hfov_deg[0] > 10 and self.hfov_deg[1] < 170:
            raise ValueError(f"hfov_deg: must lie in (10, 170), got {self.hfov_deg}")
        return self


class PlanNoise(_Section):
    """DART-style noise injection: the body sometimes executes a perturbed plan while the sample keeps the
    expert's clean one, so the data covers the states a learned policy drifts into.

    Attributes:
        probability: chance a planning step executes a perturbed plan.
        yaw_deg: standard deviation of the heading offset of the perturbed plan [deg].
        lateral: standard deviation of the sideways offset of the perturbed plan [m].
    """

    probability: float = Field(0.0, ge=0, le=1)
    yaw_deg: float = Field(25.0, ge=0, le=90)
    lateral: float = Field(0.3, ge=0, le=2)


class LearnerConfig(_Section):
    """DAgger: a trained policy drives (some of) the steps, the expert labels every step, so the data holds
    the states the learner itself gets into and the expert's way out of them (Ross et al., 2011).

    Attributes:
        checkpoint: NavFoM checkpoint directory of the learner (null: no learner, the expert drives).
        probability: chance a planning step executes the learner's plan instead of the expert's.
        stop_distance: the learner's STOP rule (see the navfom policy); its stops are not executed (the
            expert decides when the episode ends).
    """

    checkpoint: str | None = None
    probability: float = Field(0.5, ge=0, le=1)
    stop_distance: float = Field(0.15, ge=0)


class CounterfactualConfig(_Section):
    """Instruction relabelling of camera-view object-goal episodes (``lab.data.counterfactual``).

    Attributes:
        instructions: per such episode, this many extra copies of it (keys ``name/index~k``) under the
            instruction of another object of the scene, every step labelled by the camera-view expert
            searching for that object along the same frames; 0: none. Other episodes get no copies.
    """

    instructions: int = Field(0, ge=0, le=8)


class QAConfig(_Section):
    """QA pairs generated from scene metadata per episode (``lab.data.qa``)."""

    image_per_episode: int = Field(4, ge=0, le=100)
    video_per_episode: int = Field(1, ge=0, le=20)
    video_frames: int = Field(8, ge=2, le=64, description="steps in a video-QA clip")


class SourceConfig(_Section):
    """One experiment the expert drives for ``episodes`` episodes.

    Attributes:
        name: key of the source in the dataset (episode keys are ``name/index``).
        experiment: path of an experiment YAML (relative to the collection file).
        episodes: episodes to record.
        seed: the experiment's seed for this source (episode seeds derive from it); keep training and
            evaluation seeds apart so evaluation scenes are held out.
        overrides: ``--set``-style ``path=value`` strings applied to the experiment.
        rig: this source's camera randomisation (null: the collection's ``rig``), e.g. front-camera-only
            episodes whose expert sees exactly what a one-camera policy will see.
        noise: this source's plan noise (null: the collection's ``noise``), e.g. a car at highway speed, which a
            25 deg heading offset puts off the road within a second.
    """

    name: str = Field(..., min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")
    experiment: str
    episodes: int = Field(..., ge=1, le=100000)
    seed: int = Field(1000, ge=0, le=2**32 - 1)
    overrides: list[str] = Field(default_factory=list)
    rig: RigRandomization | None = None
    noise: PlanNoise | None = None


class CollectConfig(_Section):
    """A demonstration collection.

    Attributes:
        name: dataset name.
        out: dataset directory (created; an existing one is resumed).
        seed: seed of the rig draws, plan noise and QA draws (mixed with each episode's key).
        sources: what to roll out.
        rig: camera randomisation.
        noise: plan-noise injection.
        learner: DAgger's learner policy.
        qa: QA pairs per episode.
        counterfactual: relabelled copies of object-goal episodes under other objects' instructions.
        image_format: frame encoding in the shards (``jpeg`` ~4x smaller, ``png`` lossless).
        jpeg_quality: JPEG quality (1-100).
        shard_episodes: episodes per shard file; a killed collection loses at most the shard being filled.
        workers: episodes rolled out in parallel (processes); 1 runs in this process.
    """

    name: str = Field("demos", min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")
    out: str = "data/demos"
    seed: int = Field(0, ge=0, le=2**32 - 1)
    sources: list[SourceConfig] = Field(..., min_length=1)
    rig: RigRandomization = Field(default_factory=RigRandomization)
    noise: PlanNoise = Field(default_factory=PlanNoise)
    learner: LearnerConfig = Field(default_factory=LearnerConfig)
    qa: QAConfig = Field(default_factory=QAConfig)
    counterfactual: CounterfactualConfig = Field(default_factory=CounterfactualConfig)
    image_format: Literal["jpeg", "png"] = "jpeg"
    jpeg_quality: int = Field(90, ge=1, le=100)
    shard_episodes: int = Field(8, ge=1, le=10000)
    workers: int = Field(1, ge=1, le=64)

    @model_validator(mode="after")
    def _unique(self) -> CollectConfig:
        names = [s.name for s in self.sources]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise ValueError(f"sources: duplicate names {sorted(dup)}")
        return self


def load_collect_config(path: str, overrides: list[str] | tuple[str, ...] = ()) -> tuple[CollectConfig, Any]:
    """Read and validate a collection file; returns the config and the file's directory.

    Raises:
        lab.config.ConfigError: one line naming the field and the reason.
    """
    from pathlib import Path

    from lab.config.loader import load_yaml_model

    return load_yaml_model(path, CollectConfig, "collection", overrides), Path(path).parent
