"""The ``ros:`` section of an experiment: how its nodes meet a ROS 2 robot (namespace, topic names, rates).

The nodes' own names are the lab's (``camera_<i>/image_raw``, ``camera_<i>/camera_info``, ``odom``,
``instruction``, ``plan``, ``cmd_vel``, ``clock``); ``remap`` renames any of them to a robot's topics with ROS 2's
own remapping rules (``odom: /base/odometry``), so ``navlab ros policy`` drives a robot whose drivers publish
elsewhere without a relay node. The camera azimuths, FoVs and heights are the ``robot`` section's rig, the limits
and control rate its ``robot`` / ``runner`` / ``timing`` sections: one file describes one robot.
"""

from __future__ import annotations

import re

from pydantic import Field, field_validator

from lab.config.fields import bounded
from lab.config.strict import Section

TOPIC_NAME = re.compile(r"^~?/?[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*$")  # ROS 2 topic name rules


class RosConfig(Section):
    """ROS 2 settings of ``navlab ros sim`` / ``navlab ros policy`` for this experiment's robot."""

    namespace: str = Field("", description="namespace of every topic (robot1: /robot1/odom); --namespace wins")
    remap: dict[str, str] = Field(
        default_factory=dict, description="lab topic name -> the robot's topic (odom: /base/odometry)"
    )
    cmd_rate_hz: bounded(1.0, 1000.0) = Field(50.0, description="cmd_vel rate of `ros policy --cmd-vel` [Hz]")

    @field_validator("namespace")
    @classmethod
    def _namespace(cls, v: str) -> str:
        if v and not TOPIC_NAME.match(v):
            raise ValueError("namespace: letters, digits, _ and / only, not starting with a digit")
        return v

    @field_validator("remap")
    @classmethod
    def _remap(cls, v: dict[str, str]) -> dict[str, str]:
        for src, dst in v.items():
            for name in (src, dst):
                if not TOPIC_NAME.match(name):
                    raise ValueError(f"remap: {name[:60]!r} is not a ROS topic name")
        return v

    def node_args(self) -> list[str]:
        """The node's ``cli_args``: ROS 2 remapping rules (``--ros-args -r from:=to ...``), or none."""
        if not self.remap:
            return []
        out = ["--ros-args"]
        for src, dst in self.remap.items():
            out += ["-r", f"{src}:={dst}"]
        return out
