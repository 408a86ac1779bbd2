"""The quadruped (``type: quadruped``): the Unitree A1 on Drake, at one of two fidelities.

``template`` (:class:`QuadrupedRobot`) is a reduced-order Drake LeafSystem of the locomotion controller's
twist response; ``multibody`` (:class:`robots.quadruped.multibody.MultibodyQuadruped`) is the A1 on Drake's
MultibodyPlant walked by the trot controller of ``robots.quadruped.locomotion``. Both take the same
``TwistCommand`` interface and mirror the A1 into the scene's PyBullet world.
"""

from lab.lazy import lazy_exports

__all__ = ["QuadrupedRobot", "make_quadruped"]
__getattr__ = lazy_exports(
    __name__, {"QuadrupedRobot": "robots.quadruped.robot", "make_quadruped": "robots.quadruped.body"}
)
