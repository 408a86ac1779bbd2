"""Camera rig rendering through PyBullet: TinyRenderer on the CPU, the EGL plugin when asked and present."""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from lab.types import Camera, Frame, Pose, Rig


def camera_eye_and_target(cam: Camera, pose: Pose) -> tuple[list[float], list[float]]:
    """World eye and look-at points [m] of ``cam`` mounted on a body at ``pose``."""
    heading = pose.yaw + cam.phi
    ch, sh = math.cos(heading), math.sin(heading)
    eye = [pose.x + cam.forward_offset * ch, pose.y + cam.forward_offset * sh, pose.z + cam.height]
    cp = math.cos(cam.pitch)
    target = [eye[0] + ch * cp, eye[1] + sh * cp, eye[2] + math.sin(cam.pitch)]
    return eye, target


def linearize_depth(buffer: np.ndarray, near: float, far: float) -> np.ndarray:
    """OpenGL depth buffer values in ``[0, 1]`` to metric depth [m] along the optical axis."""
    return (far * near / (far - (far - near) * buffer)).astype(np.float32)


class RigRenderer:
    """Renders every camera of a rig in one PyBullet client. Projection matrices are cached per camera.

    With ``use_egl`` the EGL plugin of the pybullet wheel renders on the GPU; where it cannot load (no EGL
    device), rendering stays on TinyRenderer and ``renderer_name`` says so.
    """

    def __init__(self, client: int, use_egl: bool = False) -> None:
        self.client = client
        self.renderer = p.ER_TINY_RENDERER
        self._egl_plugin = -1
        if use_egl:
            self._egl_plugin = enable_egl(client)
            if self._egl_plugin >= 0:
                self.renderer = p.ER_BULLET_HARDWARE_OPENGL
        self._projections: dict[Camera, list[float]] = {}

    @property
    def renderer_name(self) -> str:
        return "egl" if self.renderer == p.ER_BULLET_HARDWARE_OPENGL else "tiny"

    def _projection(self, cam: Camera) -> list[float]:
        if cam not in self._projections:
            self._projections[cam] = p.computeProjectionMatrixFOV(
                fov=math.degrees(cam.vfov), aspect=cam.width / cam.height_px, nearVal=cam.near, farVal=cam.far
            )
        return self._projections[cam]

    def render(self, rig: Rig, pose: Pose, depth: bool = True) -> tuple[Frame, ...]:
        """One frame per camera, in rig order: RGB uint8 ``(H, W, 3)`` and depth float32 ``(H, W)`` [m]."""
        frames = []
        for cam in rig.cameras:
            eye, target = camera_eye_and_target(cam, pose)
            view = p.computeViewMatrix(eye, target, [0, 0, 1])
            _, _, rgba, zbuf, _ = p.getCameraImage(
                cam.width,
                cam.height_px,
                view,
                self._projection(cam),
                renderer=self.renderer,
                flags=p.ER_NO_SEGMENTATION_MASK,
                physicsClientId=self.client,
            )
            rgb = np.asarray(rgba, dtype=np.uint8).reshape(cam.height_px, cam.width, 4)[:, :, :3].copy()
            d = (
                linearize_depth(np.asarray(zbuf, dtype=np.float64).reshape(cam.height_px, cam.width), cam.near, cam.far)
                if depth
                else None
            )
            frames.append(Frame(rgb=rgb, depth=d))
        return tuple(frames)


def enable_egl(client: int) -> int:
    """Load PyBullet's EGL renderer plugin into ``client``; returns the plugin id, or -1 when unavailable."""
    import importlib.util

    # The plugin ships inside the pybullet wheel; importing it as a module fails, so only locate the file.
    spec = importlib.util.find_spec("eglRenderer")
    if spec is None or spec.origin is None:
        return -1
    return p.loadPlugin(spec.origin, "_eglRendererPlugin", physicsClientId=client)
