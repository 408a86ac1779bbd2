"""Training samples from lab datasets: which frames, instruction and targets make up each sample.

A navigation sample is one recorded step: its cameras' current frames (fine tokens), the history frames BATS
keeps of the earlier steps of the same episode (coarse tokens; the same sampler the policy runs, in
deterministic mode, so training and deployment see the same token layout), the instruction, and the
expert's 8 waypoints. A QA sample is one QA row with the frames it names. Frames are referenced as
``(dataset, row, camera)``; :mod:`lab.training.batch` turns references into tokens.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lab.data.shards import read_table

FrameRef = tuple[int, int, int]  # (dataset index, step row, camera)


@dataclass(frozen=True)
class NavSpec:
    """One navigation sample: current frames, kept history ``(ref, t, phi)``, instruction, target."""

    current: tuple[tuple[FrameRef, float, float], ...]
    history: tuple[tuple[FrameRef, float, float], ...]
    instruction: str
    family: str
    waypoints: np.ndarray  # (8, 4) body frame [m, rad]


@dataclass(frozen=True)
class QASpec:
    """One QA sample: frames ``(ref, t, phi)``, kind (``image`` / ``video``), question and answer."""

    frames: tuple[tuple[FrameRef, float, float], ...]
    kind: str
    question: str
    answer: str


def held_out(key: str, fraction: float) -> bool:
    """Whether episode ``key`` belongs to the validation split (a stable hash, not an RNG draw); a
    counterfactual copy (``name/index~k``) goes with its episode."""
    if fraction <= 0:
        return False
    key = key.split("~", 1)[0]
    h = int.from_bytes(hashlib.sha256(key.encode()).digest()[:8], "big")
    return h / 2**64 < fraction


def _camera_subset(n: int, max_cameras: int | None, key: str) -> list[int]:
    """Camera indices an episode keeps: all, or the front one plus a random (key-seeded) subset of the others."""
    if max_cameras is None or n <= max_cameras:
        return list(range(n))
    rng = np.random.default_rng(int.from_bytes(hashlib.sha256(key.encode()).digest()[:8], "big"))
    k = int(rng.integers(1, max_cameras + 1))
    return [0, *sorted(int(c) for c in rng.choice(np.arange(1, n), size=k - 1, replace=False))]


class SampleIndex:
    """Every sample of one or more datasets, split into train / validation by episode.

    Args:
        roots: dataset directories.
        budget / eps: BATS settings for the history of each nav sample.
        val_fraction: share of episodes held out.
        max_cameras: keep at most this many cameras per episode: the front one and a random subset of the
            others, the same for every step of the episode (fewer tokens per sample; camera count still
            varies from episode to episode).
    """

    def __init__(
        self,
        roots: list[str | Path],
        budget: int,
        eps: float = 0.1,
        val_fraction: float = 0.0,
        max_cameras: int | None = None,
    ) -> None:
        from lab.navfom.bats import BatsSampler

        self.roots = [Path(r) for r in roots]
        self.nav: dict[str, list[NavSpec]] = {"train": [], "val": []}
        self.qa: dict[str, list[QASpec]] = {"train": [], "val": []}
        # per nav sample, the index of its source (dataset, source name) in ``self.sources``
        self.nav_source: dict[str, list[int]] = {"train": [], "val": []}
        source_ids: dict[tuple[int, str], int] = {}
        self.episode_seeds: set[int] = set()
        samplers: dict[int, BatsSampler] = {}
        cols = ["episode", "seed", "step", "instruction", "family", "waypoints", "cam_phi"]
        for d, root in enumerate(self.roots):
            steps = read_table(root, "steps", cols).to_pydict()
            by_episode: dict[str, list[int]] = {}
            for r, key in enumerate(steps["episode"]):
                by_episode.setdefault(key, []).append(r)
            self.episode_seeds |= set(steps["seed"])
            for key, rows in by_episode.items():
                rows.sort(key=lambda r: steps["step"][r])
                split = "val" if held_out(key, val_fraction) else "train"
                source = source_ids.setdefault((d, key.split("/", 1)[0]), len(source_ids))
                cams = _camera_subset(len(steps["cam_phi"][rows[0]]), max_cameras, key)
                n = len(cams)
                sampler = samplers.setdefault(n, BatsSampler(budget, n, eps=eps, mode="deterministic"))
                for pos, r in enumerate(rows):
                    phis = steps["cam_phi"][r]
                    kept = sampler.select(pos)
                    history = tuple(
                        ((d, rows[int(h)], c), float(h), float(steps["cam_phi"][rows[int(h)]][c]))
                        for h in kept
                        for c in cams
                    )
                    current = tuple(((d, r, c), float(pos), float(phis[c])) for c in cams)
                    wp = np.asarray(steps["waypoints"][r], dtype=np.float32).reshape(8, 4)
                    self.nav[split].append(NavSpec(current, history, steps["instruction"][r], steps["family"][r], wp))
                    self.nav_source[split].append(source)
            self._add_qa(d, root, steps, by_episode, val_fraction)
        self.sources: list[tuple[int, str]] = list(source_ids)  # first-seen order: a source's id is its index
        self._groups: dict[str, list[np.ndarray]] = {}

    def _add_qa(self, d: int, root: Path, steps: dict, by_episode: dict[str, list[int]], val_fraction: float) -> None:
        qa = read_table(root, "qa").to_pydict()
        for i, key in enumerate(qa["episode"]):
            rows = by_episode.get(key)
            if not rows:
                continue
            camera = qa["camera"][i]
            frames = []
            for s in qa["frames"][i]:
                if s >= len(rows):
                    break
                r = rows[s]
                phis = steps["cam_phi"][r]
                cams = [camera] if qa["kind"][i] == "image" else [min(camera, len(phis) - 1)]
                frames += [((d, r, c), float(s), float(phis[c])) for c in cams if c < len(phis)]
            if frames:
                split = "val" if held_out(key, val_fraction) else "train"
                self.qa[split].append(QASpec(tuple(frames), qa["kind"][i], qa["question"][i], qa["answer"][i]))

    def source_groups(self, split: str) -> list[np.ndarray]:
        """Indices into ``nav[split]`` of each source that has samples there, in first-seen order (computed once)."""
        if split not in self._groups:
            ids = np.asarray(self.nav_source[split], dtype=np.int64)
            self._groups[split] = [np.flatnonzero(ids == g) for g in np.unique(ids)]
        return self._groups[split]

    def source_families(self, split: str) -> list[str]:
        """The family of each of :meth:`source_groups` (a source is one body x task, so one family)."""
        return [self.nav[split][int(g[0])].family for g in self.source_groups(split)]

    def counts(self) -> dict[str, int]:
        return {
            f"{kind}_{split}": len(getattr(self, kind)[split]) for kind in ("nav", "qa") for split in ("train", "val")
        }
