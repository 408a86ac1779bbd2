"""``navlab ros sim EXPERIMENT`` and ``navlab ros policy EXPERIMENT``: the two ends of the lab's ROS 2 bridge.

Run them in two shells (or on two machines of one ROS domain); the simulator waits for each plan (lockstep), so
the run is ``navlab run``'s episode for episode, scored into the same kind of run directory.
"""

from __future__ import annotations

import argparse
import os


def add_parser(sub: argparse._SubParsersAction) -> None:
    from lab.sweep.cli import add_override_arg

    ros = sub.add_parser("ros", help="ROS 2: an experiment as a ROS robot, or a policy as a ROS planning node")
    kinds = ros.add_subparsers(dest="ros_command", metavar="{sim,policy}", required=True)
    sim = kinds.add_parser("sim", help="publish cameras, odometry, instruction and /clock; track each /plan")
    sim.add_argument("file", help="experiment YAML")
    sim.add_argument("--episodes", type=int, default=None, help="episodes to run (default: the file's)")
    sim.add_argument("--out", default=None, help="root of run directories (default: output.dir)")
    sim.add_argument("--realtime", action="store_true", help="run on the wall clock; plans take over as they arrive")
    sim.add_argument(
        "--namespace",
        default=None,
        help="ROS namespace of every topic (e.g. robot1: /robot1/odom; default ros.namespace)",
    )
    sim.add_argument("--cmd-vel-in", action="store_true", help="with --realtime: the body obeys /cmd_vel")
    add_override_arg(sim, "robot.mass=8")
    sim.set_defaults(func=_sim)
    pol = kinds.add_parser("policy", help="plan from /camera_<i>/image_raw, /odom, /instruction onto /plan")
    pol.add_argument("file", help="experiment YAML (its policy and robot sections)")
    add_override_arg(pol, "policy.checkpoint=navfom-tiny")
    pol.add_argument("--cmd-vel", action="store_true", help="also time each plan and publish /cmd_vel (Twist)")
    pol.add_argument("--cmd-rate", type=float, default=None, help="cmd_vel rate [Hz] (default ros.cmd_rate_hz, 50)")
    pol.add_argument("--namespace", default=None, help="ROS namespace of every topic (default ros.namespace)")
    pol.set_defaults(func=_policy)


def _context():
    os.environ.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")  # this machine unless told otherwise
    import rclpy
    from rclpy.executors import SingleThreadedExecutor

    rclpy.init()
    return rclpy, SingleThreadedExecutor()


def _node(rclpy, name: str, args: argparse.Namespace):
    """The node ``name`` with the experiment's ``ros:`` section applied (namespace, topic remapping)."""
    from lab.config import load_experiment

    ros = load_experiment(args.file, list(args.overrides)).ros
    namespace = args.namespace if args.namespace is not None else ros.namespace
    return rclpy.create_node(name, namespace=namespace, cli_args=ros.node_args()), ros


def _sim(args: argparse.Namespace) -> int:
    from lab.ros.sim import RosSim

    rclpy, executor = _context()
    node, _ = _node(rclpy, "navlab_sim", args)
    executor.add_node(node)
    sim = RosSim(args.file, node, lambda timeout: executor.spin_once(timeout_sec=timeout), list(args.overrides))
    try:
        if args.cmd_vel_in and not args.realtime:
            from lab.config import ConfigError

            raise ConfigError("--cmd-vel-in drives the body on the wall clock: add --realtime")
        print(f"results: {sim.run(args.episodes, args.out, args.realtime, args.cmd_vel_in)}")
    finally:
        sim.close()
        rclpy.shutdown()
    return 0


def _policy(args: argparse.Namespace) -> int:
    from lab.ros.policy_node import RosPolicy

    rclpy, executor = _context()
    node, ros = _node(rclpy, "navlab_policy", args)
    executor.add_node(node)
    rate = args.cmd_rate if args.cmd_rate is not None else ros.cmd_rate_hz
    planner = RosPolicy.from_experiment(
        args.file, node, overrides=list(args.overrides), cmd_vel=args.cmd_vel, cmd_rate_hz=rate
    )
    print(f"planning for {len(planner.rig)} camera(s) on /plan (Ctrl-C stops)")
    try:
        executor.spin()
    finally:
        planner.close()
        rclpy.shutdown()
    return 0
