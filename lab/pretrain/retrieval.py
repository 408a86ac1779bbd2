"""Image-to-caption retrieval for the SigLIP tower (``navlab bench probe``): its trained text tower and word
vocabulary (``towers/siglip_text``), image and text embeddings in one space, top-1 over the distinct captions of
held-out views. The probe reads ``tokenizer.json`` itself, so it scores exported towers, not training code."""

from __future__ import annotations

import json
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np
import torch
from torch import nn

if TYPE_CHECKING:
    pass


@runtime_checkable
class RetrievalModel(Protocol):
    """An image-text model: both encoders return L2-normalised ``(N, D)`` float arrays in one space."""

    def encode_images(self, images: np.ndarray) -> np.ndarray: ...

    def encode_texts(self, texts: list[str]) -> np.ndarray: ...


@dataclass(frozen=True)
class WordTokenizer:
    """The text tower's word vocabulary (``tokenizer.json``: ``{"vocab": [...], "max_length", "pad", "unk",
    "eos"}``). A word's id is its index in ``vocab`` (the entries at ``pad`` / ``unk`` / ``eos`` are those tokens'
    placeholders). A caption is lower-cased and split on spaces and commas; unknown words are ``unk``; the ids
    are cut to ``max_length - 1``, ``eos`` is appended, and the row is right-padded with ``pad`` to exactly
    ``max_length`` (SigLIP's text pooler reads the last position); the attention mask is 1 on words and eos."""

    vocab: tuple[str, ...]
    max_length: int
    pad: int = 0
    unk: int = 1
    eos: int = 2
    index: dict[str, int] = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self) -> None:
        specials = {self.pad, self.unk, self.eos}
        self.index.update({w: i for i, w in enumerate(self.vocab) if i not in specials})

    @classmethod
    def from_file(cls, path: str | Path) -> WordTokenizer:
        d = json.loads(Path(path).read_text())
        return cls(
            tuple(d["vocab"]), int(d["max_length"]), int(d.get("pad", 0)), int(d.get("unk", 1)), int(d.get("eos", 2))
        )

    @staticmethod
    def words(text: str) -> list[str]:
        return [w for w in re.split(r"[ ,]+", text.lower()) if w]

    def encode(self, texts: Sequence[str]) -> tuple[torch.Tensor, torch.Tensor]:
        """``input_ids`` and ``attention_mask``, int64 ``(M, max_length)``."""
        ids = torch.full((len(texts), self.max_length), self.pad, dtype=torch.long)
        mask = torch.zeros((len(texts), self.max_length), dtype=torch.long)
        for r, text in enumerate(texts):
            row = [*[self.index.get(w, self.unk) for w in self.words(text)][: self.max_length - 1], self.eos]
            ids[r, : len(row)] = torch.tensor(row)
            mask[r, : len(row)] = 1
        return ids, mask


@dataclass
class SiglipRetrieval:
    """The SigLIP vision tower with its trained text tower (:func:`load_retrieval`).

    Image embedding: uint8 images resized to the vision tower's ``image_size`` (NavFoM's ``to_pixels``),
    normalised to [-1, 1], ``last_hidden_state`` averaged over all tokens, ``image_proj``, L2 norm. Text
    embedding: ``SiglipTextModel(input_ids, attention_mask).pooler_output``, L2 norm. Scores (SigLIP's):
    ``exp(logit_scale) * cos + logit_bias``; top-1 only needs the cosine.
    """

    vision: Any  # SiglipVisionModel
    text: Any  # SiglipTextModel
    tokenizer: WordTokenizer
    image_proj: nn.Linear
    logit_scale: float = 0.0
    logit_bias: float = 0.0
    batch_size: int = 64

    def encode_images(self, images: np.ndarray) -> np.ndarray:
        from lab.navfom.vision import SIGLIP_MEAN, SIGLIP_STD, to_pixels

        mean = torch.tensor(SIGLIP_MEAN).view(1, 3, 1, 1)
        std = torch.tensor(SIGLIP_STD).view(1, 3, 1, 1)
        out = []
        with torch.no_grad():
            for s in range(0, len(images), self.batch_size):
                x = to_pixels(
                    np.ascontiguousarray(images[s : s + self.batch_size]), self.vision.config.image_size, "cpu"
                )
                h = self.vision(pixel_values=(x - mean) / std).last_hidden_state.mean(1)
                out.append(nn.functional.normalize(self.image_proj(h), dim=-1).numpy())
        return np.concatenate(out) if out else np.zeros((0, self.image_proj.out_features), np.float32)

    def encode_texts(self, texts: list[str]) -> np.ndarray:
        out = []
        with torch.no_grad():
            for s in range(0, len(texts), self.batch_size):
                ids, mask = self.tokenizer.encode(texts[s : s + self.batch_size])
                pooled = self.text(input_ids=ids, attention_mask=mask).pooler_output
                out.append(nn.functional.normalize(pooled, dim=-1).numpy())
        return np.concatenate(out) if out else np.zeros((0, self.image_proj.out_features), np.float32)

    def scores(self, image_emb: np.ndarray, text_emb: np.ndarray) -> np.ndarray:
        """SigLIP logits ``(N, M)``."""
        return math.exp(self.logit_scale) * (image_emb @ text_emb.T) + self.logit_bias


TEXT_FILES = ("config.json", "tokenizer.json", "heads.safetensors")


def has_text_tower(text_dir: str | Path | None) -> bool:
    return text_dir is not None and all((Path(text_dir) / f).is_file() for f in TEXT_FILES)


def load_retrieval(text_dir: str | Path, siglip_dir: str | Path) -> SiglipRetrieval:
    """The retrieval model of ``text_dir`` (a ``SiglipTextModel`` ``save_pretrained`` directory plus
    ``tokenizer.json`` and ``heads.safetensors`` with ``image_proj.weight`` ``(D, C_siglip)``, ``image_proj.bias``
    ``(D,)``, ``logit_scale`` and ``logit_bias`` (scalars or one-element; the scale is a log, as SigLIP's)) and
    the SigLIP vision tower of ``siglip_dir``. Local files only."""
    from safetensors.torch import load_file
    from transformers import SiglipTextModel, SiglipVisionModel

    text_dir = Path(text_dir)
    text = SiglipTextModel.from_pretrained(str(text_dir), local_files_only=True).eval()
    vision = SiglipVisionModel.from_pretrained(str(siglip_dir), local_files_only=True).eval()
    heads = load_file(str(text_dir / "heads.safetensors"))
    w = heads["image_proj.weight"].float()
    proj = nn.Linear(w.shape[1], w.shape[0])
    with torch.no_grad():
        proj.weight.copy_(w)
        proj.bias.copy_(heads["image_proj.bias"].float())
    return SiglipRetrieval(
        vision,
        text,
        WordTokenizer.from_file(text_dir / "tokenizer.json"),
        proj.eval(),
        float(heads["logit_scale"].float().reshape(-1)[0]),
        float(heads["logit_bias"].float().reshape(-1)[0]),
    )


def retrieval_top1(image_emb: np.ndarray, text_emb: np.ndarray, targets: np.ndarray) -> float:
    """Share of images whose highest-scoring text (cosine; the first on ties) is ``targets[i]``."""
    if len(image_emb) == 0:
        return math.nan
    return float(np.mean((np.asarray(image_emb) @ np.asarray(text_emb).T).argmax(1) == np.asarray(targets)))


def caption_retrieval(model: RetrievalModel, images: np.ndarray, captions: Sequence[str]) -> dict[str, float]:
    """Image-to-caption top-1 over the distinct ``captions``: ``{"top1", "chance", "n_images", "n_captions"}``."""
    distinct, targets = np.unique(np.asarray(captions, dtype=str), return_inverse=True)
    top1 = retrieval_top1(model.encode_images(images), model.encode_texts(list(distinct)), targets)
    return {"top1": top1, "chance": 1.0 / max(len(distinct), 1), "n_images": len(images), "n_captions": len(distinct)}
