"""The ``ros:`` section: topic remapping onto a robot's own names, with real rclpy on loopback."""

from __future__ import annotations

import os
import time

import pytest
from pydantic import ValidationError

from lab.ros.config import RosConfig


def test_remap_becomes_ros2_remapping_rules() -> None:
    cfg = RosConfig(remap={"odom": "/base/odometry", "camera_0/image_raw": "/front/color/image_raw"})
    assert cfg.node_args() == [
        "--ros-args",
        "-r",
        "odom:=/base/odometry",
        "-r",
        "camera_0/image_raw:=/front/color/image_raw",
    ]
    assert RosConfig().node_args() == [] and RosConfig().cmd_rate_hz == 50.0
    with pytest.raises(ValidationError, match="not a ROS topic name"):
        RosConfig(remap={"odom": "/base/9odometry"})
    with pytest.raises(ValidationError, match="namespace"):
        RosConfig(namespace="robot one")


def test_a_remapped_node_talks_on_the_robots_topic() -> None:
    pytest.importorskip("rclpy")
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    os.environ.setdefault("ROS_DOMAIN_ID", str(60 + os.getpid() % 40))
    import rclpy
    from nav_msgs.msg import Odometry
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node

    context = Context()
    rclpy.init(context=context)
    try:
        args = RosConfig(remap={"odom": "/base/odometry"}).node_args()
        lab = Node("navlab_policy", namespace="robot1", context=context, cli_args=args)
        robot = Node("robot_driver", context=context)
        pub = lab.create_publisher(Odometry, "odom", 10)
        assert pub.topic_name == "/base/odometry"  # an absolute target ignores the namespace, as in ROS 2
        got: list[Odometry] = []
        robot.create_subscription(Odometry, "/base/odometry", got.append, 10)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(robot)
        msg = Odometry()
        msg.pose.pose.position.x = 1.5
        deadline = time.monotonic() + 10.0
        while not got and time.monotonic() < deadline:
            pub.publish(msg)
            executor.spin_once(timeout_sec=0.05)
        assert got and got[0].pose.pose.position.x == 1.5
        relative = Node(
            "navlab_sim",
            namespace="robot1",
            context=context,
            cli_args=RosConfig(remap={"odom": "odometry"}).node_args(),
        )
        assert relative.create_publisher(Odometry, "odom", 10).topic_name == "/robot1/odometry"
        executor.shutdown()
    finally:
        rclpy.shutdown(context=context)
