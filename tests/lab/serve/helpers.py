"""Shared pieces of the server tests: one tiny model per process, loopback servers, frames, a token."""

from __future__ import annotations

import contextlib
import functools
import math

import numpy as np

from lab.navfom.policy_config import NavFoMPolicyConfig
from lab.serve.app import ServerLimits
from lab.serve.server import LoopbackServer, build_app
from lab.types import Camera, Family, Frame, Observation, Pose, Rig

TOKEN = "test-token-0123456789abcdef"
TOKEN_ENV = "NAVLAB_TEST_TOKEN"
INSTRUCTION = "go to the red chair"


@functools.cache
def tiny_model():
    """The tiny preset with init seed 0: the weights every ``navfom`` policy with defaults builds."""
    from lab.navfom.model import NavFoM

    return NavFoM.from_preset("tiny", seed=0).eval()


@contextlib.contextmanager
def one_torch_thread():
    """One torch thread while the block runs: results do not depend on the calling thread's OpenMP team (the
    server infers in worker threads), and a loaded 2-core machine runs one thread fastest."""
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(before)


def start_server(limits: ServerLimits | None = None, port: int = 0, wrap=None, **cfg) -> tuple[LoopbackServer, object]:
    """A started loopback server on the shared tiny model; ``wrap`` wraps the ASGI app (fault injection)."""
    app, store = build_app(NavFoMPolicyConfig(**cfg), TOKEN, limits, model=tiny_model())
    return LoopbackServer(wrap(app) if wrap else app, port=port).start(), store


def rig(n: int = 2, size: int = 64) -> Rig:
    return Rig(tuple(Camera(phi=2 * math.pi * k / n, width=size, height_px=size) for k in range(n)))


def observations(r: Rig, steps: int, seed: int = 0, dt: float = 0.5) -> list[Observation]:
    """``steps`` observations with random frames, ``dt`` [s] apart."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(steps):
        frames = tuple(Frame(rng.integers(0, 256, (c.height_px, c.width, 3), dtype=np.uint8)) for c in r.cameras)
        out.append(Observation(dt * k, frames, INSTRUCTION, r, Pose(0.3 * k, 0.0, 0.0, 0.1 * k), Family.INDOOR))
    return out


def in_process(encoding: str | None = None):
    """An in-process NavFoM policy on the shared model, fed frames round-tripped through ``encoding``."""
    from lab.navfom.policy import NavFoMPolicy
    from lab.serve import codec

    policy = NavFoMPolicy(NavFoMPolicyConfig(), Family.INDOOR, 0, model=tiny_model())

    def act(obs: Observation) -> np.ndarray:
        if encoding is not None:
            frames = tuple(Frame(codec.round_trip(f.rgb, encoding)) for f in obs.frames)
            obs = Observation(obs.t, frames, obs.instruction, obs.rig, obs.pose, obs.family)
        return policy.act(obs).points

    return policy, act
