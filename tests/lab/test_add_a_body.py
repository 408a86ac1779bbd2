"""Adding a body is one folder plus one line: a toy body, written outside the repository as a user would, is
registered with one ``ROBOTS.add`` and then validates, runs an episode, and appears in the config reference.

The toy is a kinematic unicycle (a point that goes where its twist says) with a PyBullet sphere for the
scene's collision checks, tracked by the lab's own unicycle controller. It runs in a subprocess: the
experiment schema is built from the registries when it is first imported, and this interpreter has imported
it already.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

pytestmark = pytest.mark.episodes  # runs a whole episode

CONFIG = '''
"""The toy body's config section."""
from typing import Literal
from pydantic import Field
from lab.config.strict import Section


class ToyBodyConfig(Section):
    """A point that goes where its twist command says (a kinematic unicycle)."""

    type: Literal["toy"] = "toy"
    speed_max: float = Field(0.5, gt=0, le=2.0, description="top speed [m/s]")
'''

ROBOT = '''
"""The toy body: a kinematic unicycle."""
import math
import pybullet as p
from lab.protocols import Embodiment
from lab.types import Family, Limits, Pose, RobotState, TwistCommand
from robots.rigs import front_rig


class ToyBody(Embodiment):
    family = Family.INDOOR
    default_controller = "unicycle"
    radius = 0.2
    physics_dt = 0.01

    def __init__(self, cfg, scene):
        self.scene, self.client = scene, scene.client
        v = cfg.speed_max
        self.limits = Limits((v, v, 0.5), (1.0, 1.0, 1.0), 1.5, 3.0)  # lateral: bounds plans only (as wheeled)
        self.rig = front_rig()
        shape = p.createCollisionShape(p.GEOM_SPHERE, radius=0.2, physicsClientId=self.client)
        self.body_id = p.createMultiBody(0.0, shape, basePosition=[0, 0, 0.25], physicsClientId=self.client)
        self.pose, self.cmd, self.t = Pose(), TwistCommand(0.0), 0.0

    def reset(self, pose):
        self.pose, self.cmd, self.t = pose, TwistCommand(0.0), 0.0

    def apply(self, command):
        self.cmd = command

    def advance(self, dt):
        v, w = min(self.cmd.vx, self.limits.v_max[0]), self.cmd.wz
        x = self.pose.x + v * math.cos(self.pose.yaw) * dt
        y = self.pose.y + v * math.sin(self.pose.yaw) * dt
        self.pose, self.t = Pose(x, y, 0.0, self.pose.yaw + w * dt), self.t + dt
        p.resetBasePositionAndOrientation(self.body_id, [x, y, 0.25], [0, 0, 0, 1], physicsClientId=self.client)

    def state(self):
        v = min(self.cmd.vx, self.limits.v_max[0])
        vel = (v * math.cos(self.pose.yaw), v * math.sin(self.pose.yaw), 0.0)
        return RobotState(self.t, self.pose, vel, self.cmd.wz)
'''

DRIVER = """
import json, sys
import robots
robots.ROBOTS.add("toy", config="toybody.config:ToyBodyConfig", factory="toybody.robot:ToyBody")  # the one line

from lab.config import validate
from lab.config.doc import reference_markdown
from lab.runner.episode import run_episode

cfg = validate({
    "seed": 3,
    "scene": {"type": "empty", "size": 12.0},
    "robot": {"type": "toy", "speed_max": 0.6},
    "task": {"type": "point_goal", "min_distance": 2.0, "max_distance": 4.0},
    "runner": {"max_time_s": 30},
})
rec = run_episode(cfg, 0)
print(json.dumps({
    "robot": type(cfg.robot).__name__,
    "outcome": rec.outcome.value,
    "path_length": rec.metrics["path_length"],
    "shortest_path": rec.metrics["shortest_path"],
    "spl": rec.metrics["spl"],
    "documented": "### `robot.type: toy`" in reference_markdown(),
}))
"""


def test_a_toy_body_is_one_folder_plus_one_line(tmp_path):
    pkg = tmp_path / "toybody"
    pkg.mkdir()
    (pkg / "__init__.py").write_text('"""A toy body."""\n')
    (pkg / "config.py").write_text(textwrap.dedent(CONFIG))
    (pkg / "robot.py").write_text(textwrap.dedent(ROBOT))
    repo = Path(__file__).resolve().parents[2]
    env_path = f"{tmp_path}:{repo}"
    out = subprocess.run(
        [sys.executable, "-c", DRIVER],
        capture_output=True,
        text=True,
        timeout=300,
        env={"PYTHONPATH": env_path, "PATH": "/usr/bin:/bin"},
        cwd=tmp_path,
    )
    assert out.returncode == 0, out.stderr[-2000:]
    result = json.loads(out.stdout.strip().splitlines()[-1])
    assert result["robot"] == "ToyBodyConfig" and result["documented"]
    assert result["outcome"] == "success"  # the expert drives the toy to the point goal and stops
    # it stops inside the 1 m success radius, so it walks at least the shortest path less that radius
    assert 2.0 <= result["shortest_path"] <= 4.0 and result["path_length"] >= result["shortest_path"] - 1.0
    assert 0.5 < result["spl"] <= 1.0
