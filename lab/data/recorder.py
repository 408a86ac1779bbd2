"""Recording an expert's rollout: a policy wrapper that keeps every planning step as a training sample.

The wrapper sits between the episode loop and the expert (``run_episode(..., wrap_policy=...)``): each
``act`` forwards the observation to the expert, keeps the frames, pose and the expert's plan, and returns
the plan to the loop, or, with plan noise on, a perturbed copy of it (the sample keeps the clean plan).
QA pairs are drawn while the world is alive: image QA at a few steps, video QA over the latest clip.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from lab.data.config import PlanNoise, QAConfig
from lab.policies.wrapper import PolicyWrapper
from lab.types import Observation, Waypoints


@dataclass
class RecordedStep:
    """One planning step: what the cameras saw and what the expert planned (body frame)."""

    step: int
    t: float  # [s]
    pose: np.ndarray  # (4,) world x, y, z, yaw [m, rad]
    waypoints: np.ndarray  # (8, 4) body frame [m, rad]
    valid: tuple[bool, bool, bool, bool]
    family: str
    images: list[np.ndarray]  # uint8 (H, W, 3) per camera
    cameras: list[tuple[float, float, float, float]]  # per camera: phi, height [m], pitch, hfov [rad]


@dataclass
class Recording:
    """Everything a wrapped rollout kept."""

    steps: list[RecordedStep] = field(default_factory=list)
    qa: list[Any] = field(default_factory=list)  # lab.data.qa.QAPair
    instruction: str = ""
    labelers: list[Any] = field(default_factory=list)  # lab.data.counterfactual.CounterfactualLabeler


def perturb_plan(points: np.ndarray, yaw: float, lateral: float) -> np.ndarray:
    """The plan turned by ``yaw`` [rad] about the body origin and sheared sideways by up to ``lateral`` [m]
    (0 at the robot, ``lateral`` at the last waypoint), so the perturbed path still starts where the body is."""
    out = np.array(points, dtype=float)
    c, s = math.cos(yaw), math.sin(yaw)
    x, y = out[:, 0].copy(), out[:, 1].copy()
    frac = np.arange(1, len(out) + 1) / len(out)
    out[:, 0] = c * x - s * y
    out[:, 1] = s * x + c * y + lateral * frac
    out[:, 3] = out[:, 3] + yaw
    return out


class RecordingPolicy(PolicyWrapper):
    """Wraps a policy (the expert), records each step, optionally executes noisy plans or a learner's plans.

    Args:
        inner: the wrapped policy.
        scene: the episode's world (QA pairs are asked about it).
        noise: plan-noise settings.
        qa: QA quotas.
        rng: draws of noise and QA.
        learner: DAgger's learner (a policy), or None.
        learner_probability: chance a step executes the learner's plan (the sample keeps the expert's).
        labelers: :class:`lab.data.counterfactual.CounterfactualLabeler` s that label every step for another
            object's instruction (their plans are kept, never executed).
    """

    def __init__(
        self,
        inner: Any,
        scene: Any,
        noise: PlanNoise,
        qa: QAConfig,
        rng: np.random.Generator,
        learner: Any = None,
        learner_probability: float = 0.0,
        labelers: list[Any] | None = None,
    ) -> None:
        super().__init__(inner)
        self.inner = inner
        self.labelers = list(labelers or [])
        self.learner = learner
        self.learner_probability = learner_probability
        self.scene = scene
        self.noise = noise
        self.qa_cfg = qa
        self.rng = rng
        self.recording = Recording()
        self.recording.labelers = self.labelers
        self._rig = None

    def reset(self, instruction: str, rig: Any, oracle: Any = None) -> None:
        self.recording.instruction = instruction
        self._rig = rig
        self.inner.reset(instruction, rig, oracle=oracle)
        if self.learner is not None:
            self.learner.reset(instruction, rig)

    def act(self, observation: Observation) -> Waypoints:
        plan = self.inner.act(observation)
        step = len(self.recording.steps)
        self.recording.steps.append(
            RecordedStep(
                step=step,
                t=float(observation.t),
                pose=observation.pose.as_array(),
                waypoints=np.asarray(plan.points, dtype=float),
                valid=tuple(bool(v) for v in plan.valid),
                family=str(getattr(observation.family, "value", observation.family)),
                images=[np.asarray(f.rgb) for f in observation.frames],
                cameras=[(c.phi, c.height, c.pitch, c.hfov) for c in observation.rig.cameras],
            )
        )
        for labeler in self.labelers:
            labeler.label(observation)
        self._ask(observation, step)
        if self.learner is not None:
            # the learner sees every step (its history must be the real one) but only drives some of them
            mine = self.learner.act(observation)
            if not plan.is_stop() and not mine.is_stop() and self.rng.random() < self.learner_probability:
                return mine
        if self.noise.probability > 0 and not plan.is_stop() and self.rng.random() < self.noise.probability:
            yaw = math.radians(self.rng.normal(0.0, self.noise.yaw_deg))
            lateral = float(self.rng.normal(0.0, self.noise.lateral)) if plan.valid[1] else 0.0
            return Waypoints(perturb_plan(plan.points, yaw, lateral), plan.valid, plan.origin, plan.t_obs)
        return plan

    def _ask(self, observation: Observation, step: int) -> None:
        """Image QA every third step until the quota is met; video QA at the end of each full clip."""
        if not (self.qa_cfg.image_per_episode or self.qa_cfg.video_per_episode):
            return
        from lab.data.qa import image_qa, video_qa

        n_image = sum(1 for p in self.recording.qa if p.kind == "image")
        n_video = len(self.recording.qa) - n_image
        if n_image < self.qa_cfg.image_per_episode and step % 3 == 0:
            self.recording.qa += image_qa(self.scene, observation.pose, observation.rig, step, self.rng, max_pairs=1)
        clip = self.qa_cfg.video_frames
        if n_video < self.qa_cfg.video_per_episode and step + 1 >= clip and (step + 1) % clip == 0:
            steps = list(range(step + 1 - clip, step + 1))
            poses = [_pose(self.recording.steps[s].pose) for s in steps]
            self.recording.qa += video_qa(self.scene, poses, steps, self.rng, max_pairs=1)


def _pose(arr: np.ndarray):
    from lab.types import Pose

    return Pose(float(arr[0]), float(arr[1]), float(arr[2]), float(arr[3]))
