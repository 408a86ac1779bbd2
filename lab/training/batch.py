"""Turning sample specs into a padded mixed batch: pooled features -> projector -> TVI-organised sequences.

Features come from the feature cache when there is one (no encoder pass at all) or from the frozen towers on
decoded images (the slow path, also what a run without cache measures). Either way every distinct frame of a
batch is projected once, and the sequences are built by the model's own ``build_nav_sequence`` /
``qa_sequence``, so training sees exactly the layout the policy feeds at deployment.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch

from lab.data.features import FeatureCache
from lab.data.shards import decode_image, read_table
from lab.training.samples import FrameRef, NavSpec, QASpec


class FrameFeatures:
    """Pooled (pre-projector) features of frame references, from caches or by encoding images.

    Args:
        roots: dataset directories (index = the ``dataset`` of a FrameRef).
        caches: one FeatureCache per dataset, or None to encode images every time.
        vision: the model's VisionEncoder (used without caches).
    """

    def __init__(self, roots: Sequence[Path], caches: list[FeatureCache] | None, vision) -> None:
        self.caches = caches
        self.vision = vision
        self._images = None
        if caches is None:
            # JPEG bytes stay in memory (a few kB each); decoding happens per batch
            self._images = [read_table(r, "steps", ["images"]).column("images").to_pylist() for r in roots]

    def get(self, refs: Sequence[FrameRef]) -> tuple[torch.Tensor, torch.Tensor]:
        """``(n, K_fine, C_v)`` and ``(n, K_coarse, C_v)`` float32 features of ``refs``."""
        if self.caches is not None:
            fine = np.stack([self.caches[d].fine[self.caches[d].index(r, c)] for d, r, c in refs])
            coarse = np.stack([self.caches[d].coarse[self.caches[d].index(r, c)] for d, r, c in refs])
            return torch.from_numpy(fine.astype(np.float32)), torch.from_numpy(coarse.astype(np.float32))
        imgs = [decode_image(self._images[d][r][c]) for d, r, c in refs]
        fine, coarse = [None] * len(imgs), [None] * len(imgs)
        with torch.no_grad():
            for shape in {im.shape for im in imgs}:
                idx = [i for i, im in enumerate(imgs) if im.shape == shape]
                f, c = self.vision.pooled_features(np.stack([imgs[i] for i in idx]))
                for j, i in enumerate(idx):
                    fine[i], coarse[i] = f[j], c[j]
        return torch.stack(fine).float(), torch.stack(coarse).float()


def build_batch(model, specs: Sequence[NavSpec | QASpec], features: FrameFeatures):
    """A collated :class:`lab.navfom.loss.Batch` of ``specs`` (graph through the projector, TVI, head, LLM)."""
    from lab.navfom.loss import collate
    from lab.navfom.model import FrameTokens

    fine_refs: dict[FrameRef, int] = {}
    coarse_refs: dict[FrameRef, int] = {}
    for s in specs:
        if isinstance(s, NavSpec):
            for ref, _, _ in s.current:
                fine_refs.setdefault(ref, len(fine_refs))
            for ref, _, _ in s.history:
                coarse_refs.setdefault(ref, len(coarse_refs))
        elif s.kind == "image":
            for ref, _, _ in s.frames:
                fine_refs.setdefault(ref, len(fine_refs))
        else:
            for ref, _, _ in s.frames:
                coarse_refs.setdefault(ref, len(coarse_refs))
    refs = list(dict.fromkeys([*fine_refs, *coarse_refs]))
    pos = {ref: i for i, ref in enumerate(refs)}
    fine_feats, coarse_feats = features.get(refs)
    dev = model.device
    fine_tok = model.vision.project(fine_feats[[pos[r] for r in fine_refs]].to(dev)) if fine_refs else None
    coarse_tok = model.vision.project(coarse_feats[[pos[r] for r in coarse_refs]].to(dev)) if coarse_refs else None
    samples = []
    for s in specs:
        if isinstance(s, NavSpec):
            current = [FrameTokens(t, phi, fine_tok[fine_refs[ref]]) for ref, t, phi in s.current]
            history = [FrameTokens(t, phi, coarse_tok[coarse_refs[ref]]) for ref, t, phi in s.history]
            seq = model.build_nav_sequence(s.instruction, history, current)
            samples.append(model.nav_sample(seq, s.waypoints, s.family))
        else:
            table, tok = (fine_refs, fine_tok) if s.kind == "image" else (coarse_refs, coarse_tok)
            frames = [FrameTokens(t, phi, tok[table[ref]]) for ref, t, phi in s.frames]
            samples.append(model.qa_sample(s.question, frames, s.kind, s.answer))
    return collate(samples, model.config.num_waypoints)
