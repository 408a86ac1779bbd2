"""NavFoM as a lab Policy: per-camera history, a coarse-token cache, BATS every step.

Each frame is encoded exactly once, when it is the current frame: its fine tokens (64 per camera) go into
that step's sequence and its coarse tokens (4 per camera) are cached for every later step, so a step costs
one encoder pass over the current cameras whatever the horizon. BATS then chooses which cached history
frames enter the sequence, keeping the token count within the budget.
"""

from __future__ import annotations

import numpy as np

from lab.navfom.policy_config import NavFoMPolicyConfig
from lab.policies.base import PolicyError
from lab.protocols import Policy
from lab.types import VALID_DIMS, Family, Observation, Rig, Waypoints


class NavFoMPolicy(Policy):
    """Runs a NavFoM checkpoint (or a preset with random weights) on the lab's observations.

    Args:
        cfg: the policy's config section.
        family: the body's family; selects ``alpha_task`` and the valid dims of the output.
        seed: the episode seed (drives BATS's Bernoulli draws; the weights come from the checkpoint or
            ``cfg.init_seed``, never from the episode).
        model: an already loaded model to use instead of loading one (the policy server shares one model
            between its sessions); ``cfg.checkpoint`` and ``cfg.preset`` are then ignored.
    """

    def __init__(self, cfg: NavFoMPolicyConfig, family: Family, seed: int, model=None) -> None:
        import torch

        from lab.navfom.model import NavFoM

        if cfg.threads:
            torch.set_num_threads(cfg.threads)
        self.cfg = cfg
        self.family = family
        self.seed = seed
        if model is not None:
            self.model = model
        elif cfg.checkpoint is not None:
            from lab.navfom.shipped import resolve_checkpoint

            try:
                self.model = NavFoM.from_pretrained(resolve_checkpoint(cfg.checkpoint))
            except (OSError, ValueError) as exc:
                raise PolicyError(f"cannot load NavFoM checkpoint {cfg.checkpoint}: {exc}") from exc
        else:
            towers = {k: v for k, v in (("dinov2_path", cfg.dinov2_path), ("siglip_path", cfg.siglip_path)) if v}
            try:
                self.model = NavFoM.from_preset(cfg.preset, seed=cfg.init_seed, **towers)
            except (OSError, ValueError) as exc:
                raise PolicyError(f"cannot load the vision towers {towers}: {exc}") from exc
        self.model.eval()
        self._history: list[list] = []  # per past step: one FrameTokens (coarse) per camera
        self._instruction = ""
        self._sampler = None
        self._rng = np.random.default_rng(seed)
        self.last_tokens = 0  # visual + text tokens of the last step's sequence (for benchmarks and logs)

    def reset(self, instruction: str, rig: Rig, oracle=None) -> None:
        """Start an episode: forget the history; size BATS for this rig's camera count."""
        from lab.navfom.bats import BatsSampler

        self._instruction = instruction
        self._history = []
        self._rng = np.random.default_rng(self.seed)
        self._sampler = BatsSampler(self.budget, len(rig), eps=self.cfg.eps, mode=self.cfg.bats_mode)

    @property
    def budget(self) -> int:
        """The BATS token budget: the config's, else the model's (a checkpoint's training budget)."""
        return self.cfg.budget if self.cfg.budget is not None else self.model.config.budget

    @property
    def history_length(self) -> int:
        """Past steps held in the cache."""
        return len(self._history)

    def prefill_history(self, observation: Observation, steps: int) -> None:
        """Fill the cache with ``steps`` past frames (the observation's coarse tokens at t = 0 .. steps - 1).

        For benchmarks and tests that need a long horizon without running every step before it.
        """
        import torch

        from lab.navfom.model import FrameTokens

        with torch.inference_mode():
            _, coarse = self._encode(observation)
        phis = [cam.phi for cam in observation.rig.cameras]
        self._history = [[FrameTokens(float(t), phi, coarse[i]) for i, phi in enumerate(phis)] for t in range(steps)]

    def truncate_history(self, steps: int) -> None:
        """Keep only the first ``steps`` past frames."""
        del self._history[steps:]

    def act(self, observation: Observation) -> Waypoints:
        """Encode the current frames, pick history with BATS, predict 8 waypoints in the body frame."""
        import torch

        from lab.navfom.model import FrameTokens

        if self._sampler is None:
            raise PolicyError("reset() must be called before act()")
        if len(observation.frames) != len(observation.rig):
            raise PolicyError(f"{len(observation.frames)} frames for a rig of {len(observation.rig)} cameras")
        step = len(self._history)
        with torch.inference_mode():
            fine, coarse = self._encode(observation)
            current = [FrameTokens(float(step), cam.phi, fine[i]) for i, cam in enumerate(observation.rig.cameras)]
            kept = self._sampler.select(step, self._rng)
            history = [ft for idx in kept for ft in self._history[int(idx)]]
            points = self.model.predict(self._instruction, history, current, observation.family)
            self.last_tokens = self._sampler.tokens(step, kept)
        self._history.append(
            [FrameTokens(float(step), cam.phi, coarse[i]) for i, cam in enumerate(observation.rig.cameras)]
        )
        if not np.isfinite(points).all():
            raise PolicyError("NavFoM produced non-finite waypoints")
        valid = VALID_DIMS[observation.family]
        if self._is_stop(points, valid):
            return Waypoints.stop(valid, observation.pose, observation.t)
        return Waypoints(
            np.asarray(points, dtype=float), VALID_DIMS[observation.family], observation.pose, observation.t
        )

    def _is_stop(self, points: np.ndarray, valid: tuple[bool, bool, bool, bool]) -> bool:
        """STOP: every waypoint within ``stop_distance`` [m] of the body and turned less than ``stop_yaw_deg``
        (the expert's stop plan is all zeros, so a trained model regresses to a near-zero plan where the expert
        stopped; a turn on the spot has near-zero positions too, hence the yaw test; the paper leaves the rule
        open, see docs/navfom.md)."""
        if self.cfg.stop_distance <= 0:
            return False
        pos = np.asarray(valid[:3])
        near = np.all(np.linalg.norm(points[:, :3][:, pos], axis=1) < self.cfg.stop_distance)
        still = not valid[3] or np.all(np.abs(points[:, 3]) < np.radians(self.cfg.stop_yaw_deg))
        return bool(near and still)

    def _encode(self, observation: Observation):
        """Fine and coarse tokens of the current frames; cameras of different resolutions are encoded in groups."""
        import torch

        shapes = {f.rgb.shape for f in observation.frames}
        if len(shapes) == 1:
            return self.model.encode_images(np.stack([f.rgb for f in observation.frames]))
        fine, coarse = [None] * len(observation.frames), [None] * len(observation.frames)
        for shape in shapes:
            idx = [i for i, f in enumerate(observation.frames) if f.rgb.shape == shape]
            f_tok, c_tok = self.model.encode_images(np.stack([observation.frames[i].rgb for i in idx]))
            for j, i in enumerate(idx):
                fine[i], coarse[i] = f_tok[j], c_tok[j]
        return torch.stack(fine), torch.stack(coarse)
