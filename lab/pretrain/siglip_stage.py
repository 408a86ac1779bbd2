"""The SigLIP stage of tower pretraining: the SigLIP-shaped vision tower, a linear image projection and a small
transformers ``SiglipTextModel``, trained with SigLIP's sigmoid loss on (view, caption) pairs
(``lab.pretrain.objectives``); the loop, checkpoints and export are ``lab.pretrain.train``'s."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import torch
from torch import nn

from lab.pretrain.augment import crop_flip, draw, jitter, normalise, to_float
from lab.pretrain.config import PretrainConfig
from lab.pretrain.objectives import (
    SiglipHeads,
    caption_targets,
    image_embeddings,
    sigmoid_loss,
    text_embeddings,
)
from lab.pretrain.train import (
    HEADS_FILE,
    SIGLIP_MEAN,
    SIGLIP_STD,
    STREAM,
    Stage,
    _chunks,
    _save_tower,
    batch_rng,
    draw_indices,
    load_split,
)


class SiglipPair(nn.Module):
    """The SigLIP stage's trained modules: vision tower, text tower, projection / temperature / bias."""

    def __init__(self, cfg: PretrainConfig, vocab: dict[str, Any]) -> None:
        from transformers import SiglipTextConfig, SiglipTextModel, SiglipVisionConfig, SiglipVisionModel

        super().__init__()
        sec = cfg.siglip
        self.vision = SiglipVisionModel(SiglipVisionConfig(**sec.tower))
        text = {**sec.text, **vocab, "projection_size": sec.embed_dim}
        self.text = SiglipTextModel(SiglipTextConfig(**text))
        self.heads = SiglipHeads(
            self.vision.config.hidden_size, sec.embed_dim, sec.init_logit_scale, sec.init_logit_bias
        )

    def image(self, pixels: torch.Tensor) -> torch.Tensor:
        return image_embeddings(self.vision, self.heads.image_proj, pixels)

    def caption(self, ids: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        return text_embeddings(self.text, ids, mask)


def siglip_stage(cfg: PretrainConfig, out: Path) -> Stage:
    """The SigLIP stage (module docstring)."""
    from lab.pretrain.text import WordTokenizer, swap_sides

    sec = cfg.siglip
    tok = WordTokenizer(max_length=int(sec.text.get("max_position_embeddings", 64)))
    torch.manual_seed(cfg.seed + STREAM["siglip"])
    pair = SiglipPair(cfg, tok.text_config())
    train = load_split(cfg, out, "train", ("rgb", "caption"))
    held = load_split(cfg, out, "eval", ("rgb", "caption"), limit=cfg.eval_views)
    rgb, captions = train["rgb"], [str(c) for c in train["caption"]]
    flipped = [swap_sides(c) for c in captions]
    ids, mask = (torch.from_numpy(a) for a in tok(captions))
    ids_f, mask_f = (torch.from_numpy(a) for a in tok(flipped))

    def loss(step: int) -> dict[str, torch.Tensor | float]:
        rng = batch_rng(cfg.seed, "siglip", step)
        idx = draw_indices(rng, len(rgb), sec.batch_size)
        d = draw(rng, len(idx), sec.augment)
        x = jitter(crop_flip(to_float(rgb[idx]), d), d)
        flip, ti = torch.from_numpy(d.flip)[:, None], torch.from_numpy(idx)
        t_ids = torch.where(flip, ids_f[ti], ids[ti])
        t_mask = torch.where(flip, mask_f[ti], mask[ti])
        caps = [flipped[i] if f else captions[i] for i, f in zip(idx, d.flip, strict=True)]
        targets = caption_targets(caps)
        img = pair.image(normalise(x, SIGLIP_MEAN, SIGLIP_STD))
        txt = pair.caption(t_ids, t_mask)
        value = sigmoid_loss(img, txt, pair.heads.logit_scale, pair.heads.logit_bias, targets)
        return {
            "loss": value,
            "temperature": float(pair.heads.logit_scale.detach().exp()),
            "bias": float(pair.heads.logit_bias.detach()),
            "positives": float((targets > 0).float().mean()),
        }

    held_caps = [str(c) for c in held["caption"]]
    unique = sorted(set(held_caps))
    u_ids, u_mask = (torch.from_numpy(a) for a in tok(unique))
    truth = torch.tensor([unique.index(c) for c in held_caps])
    majority = max(held_caps.count(c) for c in unique) / len(held_caps)

    def evaluate() -> dict[str, float]:
        img = torch.cat(
            [pair.image(normalise(to_float(held["rgb"][s]), SIGLIP_MEAN, SIGLIP_STD)) for s in _chunks(len(truth), 64)]
        )
        txt = pair.caption(u_ids, u_mask)
        logits = pair.heads.logit_scale.exp() * img @ txt.T + pair.heads.logit_bias
        # the loss over the eval views' (image, caption) pairs, as in training (same-caption pairs positive)
        targets = (truth[:, None] == truth[None, :]).float() * 2 - 1
        pair_logits = logits[:, truth]
        top = logits.topk(min(5, len(unique)), dim=1).indices
        return {
            "loss": float(-torch.nn.functional.logsigmoid(targets * pair_logits).mean()),
            "i2t_top1": float((top[:, 0] == truth).float().mean()),
            "i2t_top5": float((top == truth[:, None]).any(1).float().mean()),
        }

    def export() -> dict[str, str]:
        from safetensors.torch import save_file

        towers = out / "towers"
        vision_dir = _save_tower(pair.vision, towers / "siglip")
        text_dir = towers / "siglip_text"
        _save_tower(pair.text, text_dir)
        tok.save(text_dir)
        heads = {k: v.detach().contiguous() for k, v in pair.heads.state_dict().items()}
        save_file(heads, str(text_dir / HEADS_FILE), metadata={"image_embedding": "mean last_hidden_state"})
        return {"siglip": vision_dir, "siglip_text": str(text_dir)}

    extra = {
        "train_views": len(rgb),
        "eval_views": len(truth),
        "eval_unique_captions": len(unique),
        "eval_majority_caption": majority,
    }
    return Stage("siglip", pair, pair, loss, evaluate, export, extra=extra)


def load_siglip_text(directory: str | Path) -> tuple[Any, Any, SiglipHeads]:
    """The retrieval probe's side of the SigLIP stage: ``(SiglipTextModel, WordTokenizer, SiglipHeads)`` from
    ``OUT/towers/siglip_text`` (image embedding: ``objectives.image_embeddings(vision, heads.image_proj, x)``)."""
    from safetensors.torch import load_file
    from transformers import SiglipTextModel

    from lab.pretrain.text import WordTokenizer

    directory = Path(directory)
    text = SiglipTextModel.from_pretrained(str(directory), local_files_only=True)
    state = load_file(str(directory / HEADS_FILE))
    heads = SiglipHeads(state["image_proj.weight"].shape[1], state["image_proj.weight"].shape[0])
    heads.load_state_dict(state)
    return text.eval(), WordTokenizer.load(directory), heads.eval()
