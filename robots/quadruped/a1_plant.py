"""The Unitree A1 as a Drake MultibodyPlant on a flat floor: discrete SAP, point contact, in-plant joint PD.

Built from ``pybullet_data/a1/a1.urdf`` (the same file the PyBullet mirror loads; meshes are visual only).
The plant's floor is the half-space z <= 0 of its own world; the body shifts that to the scene's floor
height. What is modelled and why:

* Discrete SAP (``discrete_contact_approximation="sap"``): convex contact that stays stable at millisecond
  steps with stiff feet, and the only discrete solver that runs the actuators' PD *implicitly* (their
  stiffness enters the step's Hessian), so joint gains that would make an explicit loop ring are stable.
* Point contact on the toe spheres (r = 0.02 m) and the trunk box against the floor, friction ``friction``.
  Every other pair (the robot with itself, hips, thighs and calves with the floor) is filtered out: on a
  flat floor a walking A1 touches it with its toes only, and each extra geometry pair costs broad- and
  narrow-phase time every step. The trunk box stays so a fallen robot lies on the floor instead of sinking.
* PD joint control in the plant: each actuator gets ``PdControllerGains(kp, kd)``; its torque is
  ``kp (q_d - q) + kd (v_d - v) + u_ff`` from the desired-state and actuation input ports, clamped to the
  URDF effort limits (20 N m hip, 55 N m thigh and calf) by the plant.
* ``mass_scale`` multiplies every link's mass and rotational inertia (the centres of mass stay), for
  model-mismatch studies: the controller keeps the nominal A1 mass.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

import numpy as np
import pybullet_data

from robots.quadruped.config import QuadrupedMultibodyConfig
from robots.quadruped.mirror import LEG_JOINTS

URDF = os.path.join(pybullet_data.getDataPath(), "a1", "a1.urdf")
TRUNK = "trunk"
TOES = tuple(f"{leg}_toe" for leg in ("FR", "FL", "RR", "RL"))


@dataclass
class A1Plant:
    """The built diagram and the handles the body steps it with.

    ``q_joints`` and ``v_joints`` index the plant's position and velocity vectors in ``LEG_JOINTS`` order
    (FR, FL, RR, RL x hip, upper, lower); ``actuator_of_leg`` maps that order onto the actuation ports'
    order. The floating base is ``q[0:4]`` (quaternion w, x, y, z), ``q[4:7]`` (trunk origin [m]),
    ``v[0:3]`` (angular velocity, world [rad/s]) and ``v[3:6]`` (trunk origin velocity, world [m/s]).
    """

    diagram: Any
    plant: Any
    simulator: Any
    context: Any  # the plant's context inside the simulator's
    trunk: Any  # the trunk RigidBody
    desired_state: Any  # input port of the PD's (q_d, v_d), actuator order
    feedforward: Any  # actuation input port (u_ff), actuator order
    q_joints: np.ndarray
    v_joints: np.ndarray
    actuator_of_leg: np.ndarray
    total_mass: float
    effort_limit: np.ndarray  # [N m] the URDF's effort limit of each joint, LEG_JOINTS order


def build_a1(cfg: QuadrupedMultibodyConfig) -> A1Plant:
    """The A1 plant of ``cfg`` in a ``Simulator``, initialised, its input ports fixed to zeros."""
    from pydrake.geometry import CollisionFilterDeclaration, GeometrySet, HalfSpace, ProximityProperties, RoleAssign
    from pydrake.math import RigidTransform
    from pydrake.multibody.parsing import Parser
    from pydrake.multibody.plant import AddMultibodyPlant, CoulombFriction, MultibodyPlantConfig
    from pydrake.multibody.tree import PdControllerGains, SpatialInertia
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder

    builder = DiagramBuilder()
    plant, scene_graph = AddMultibodyPlant(
        MultibodyPlantConfig(time_step=cfg.time_step, discrete_contact_approximation="sap", contact_model="point"),
        builder,
    )
    model = Parser(plant).AddModels(URDF)[0]
    friction = CoulombFriction(cfg.friction, cfg.friction)
    ground = plant.RegisterCollisionGeometry(plant.world_body(), RigidTransform(), HalfSpace(), "floor", friction)
    for index in plant.GetJointActuatorIndices():  # (the per-instance query is empty before Finalize)
        plant.get_mutable_joint_actuator(index).set_controller_gains(PdControllerGains(p=cfg.kp, d=cfg.kd))
    plant.Finalize()

    robot_geometries: list[Any] = []
    non_contact: list[Any] = []
    for body_index in plant.GetBodyIndices(model):
        body = plant.get_body(body_index)
        ids = plant.GetCollisionGeometriesForBody(body)
        robot_geometries += ids
        if body.name() not in (*TOES, TRUNK):
            non_contact += ids
    filters = CollisionFilterDeclaration().ExcludeWithin(GeometrySet(robot_geometries))
    filters.ExcludeBetween(GeometrySet(non_contact), GeometrySet(ground))
    scene_graph.collision_filter_manager().Apply(filters)
    # The URDF gives its links no friction; Drake combines a pair's coefficients as 2 a b / (a + b), so the
    # contact geometries get the floor's value and every foot-floor pair has exactly ``friction``.
    inspector = scene_graph.model_inspector()
    for gid in set(robot_geometries) - set(non_contact):
        props = ProximityProperties(inspector.GetProximityProperties(gid))
        props.UpdateProperty("material", "coulomb_friction", friction)
        scene_graph.AssignRole(plant.get_source_id(), gid, props, RoleAssign.kReplace)

    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = plant.GetMyMutableContextFromRoot(simulator.get_mutable_context())
    if cfg.mass_scale != 1.0:
        for body_index in plant.GetBodyIndices(model):
            body = plant.get_body(body_index)
            m = body.CalcSpatialInertiaInBodyFrame(context)
            scaled = SpatialInertia(m.get_mass() * cfg.mass_scale, m.get_com(), m.get_unit_inertia())
            body.SetSpatialInertiaInBodyFrame(context, scaled)

    actuators = {plant.get_joint_actuator(i).joint().name(): i for i in plant.GetJointActuatorIndices(model)}
    names = list(actuators)
    joints = [plant.GetJointByName(n, model) for n in LEG_JOINTS]
    nu = plant.num_actuators()
    desired = plant.get_desired_state_input_port(model)
    feedforward = plant.get_actuation_input_port(model)
    # Each tick re-fixes these (3 us): editing a FixedInputPortValue in place does not reach the plant's
    # caches from Python.
    desired.FixValue(context, np.zeros(2 * nu))
    feedforward.FixValue(context, np.zeros(nu))
    simulator.Initialize()
    return A1Plant(
        diagram=diagram,
        plant=plant,
        simulator=simulator,
        context=context,
        trunk=plant.GetBodyByName(TRUNK, model),
        desired_state=desired,
        feedforward=feedforward,
        q_joints=np.array([j.position_start() for j in joints]),
        v_joints=np.array([j.velocity_start() for j in joints]),
        actuator_of_leg=np.array([names.index(n) for n in LEG_JOINTS]),
        total_mass=float(plant.CalcTotalMass(context)),
        effort_limit=np.array([plant.get_joint_actuator(actuators[n]).effort_limit() for n in LEG_JOINTS]),
    )
