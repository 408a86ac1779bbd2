"""The NavFoM model: vision encoding, TVI-organised token sequences, Qwen2 backbone, planning head, QA head.

Navigation token order (paper, Token Organization; ``N`` cameras, history frames as kept by BATS)::

    [<bos>] [instruction tokens]
    for each history frame, oldest first:  for each camera in rig order:  TVI(t, phi), 4 coarse tokens
    for the current frame:                 for each camera in rig order:  TVI(t, phi), 64 fine tokens
    [E_A]                                   (learnable action token; its last hidden state feeds the head)

so ``L = len(instruction ids) + 5 * (history frame-cameras) + 65 * N + 1``. QA order (LLaVA's image-first
convention): ``[<bos>]``, per frame ``TVI`` + visual tokens (image QA: ``E_base`` + 64 fine; video QA:
``E_base + P_time(TimePE(t))`` + 4 coarse), then the question tokens; the answer continues from there.
``<bos>`` is only added when the tokenizer has one (Qwen2's has none).
"""

from __future__ import annotations

import inspect
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import numpy as np
import torch
from torch import nn
from transformers import Qwen2Config, Qwen2ForCausalLM

from lab.navfom.config import NavFoMConfig
from lab.navfom.loss import IGNORE, Batch, NavSample, QASample, co_training_loss, last_positions, position_ids
from lab.navfom.tokenizer import build_tiny_tokenizer, load_tokenizer
from lab.navfom.tvi import TVI, Kind
from lab.navfom.vision import VisionEncoder
from lab.types import VALID_DIMS, Family

if TYPE_CHECKING:
    from transformers import PreTrainedTokenizerBase


@dataclass
class FrameTokens:
    """One camera image of one time step, already encoded and projected.

    Attributes:
        t: frame time index (BATS may keep irregular ones; the current frame has the largest t).
        phi: camera azimuth [rad] on the body (0 forward, counter-clockwise positive).
        tokens: ``(K, C)``: K = 4 coarse (history, video QA) or 64 fine (current frame, image QA).
    """

    t: float
    phi: float
    tokens: torch.Tensor


def _mlp3(c: int, hidden: int, out: int) -> nn.Sequential:
    return nn.Sequential(nn.Linear(c, hidden), nn.GELU(), nn.Linear(hidden, hidden), nn.GELU(), nn.Linear(hidden, out))


def _cache_kwargs(llm: nn.Module, out: object) -> dict[str, object]:
    """The KV cache of ``out`` as the keyword this transformers version expects (``cache`` in 5.x)."""
    cache = getattr(out, "cache", None) or getattr(out, "past_key_values", None)
    key = "cache" if "cache" in inspect.signature(llm.forward).parameters else "past_key_values"
    return {key: cache}


class NavFoM(nn.Module):
    """NavFoM (paper, Method). Build with ``NavFoM(config)``, ``from_preset`` or ``from_pretrained``.

    Args:
        config: the model config; ``*_path`` fields load pretrained sub-models from local directories.
        tokenizer: optional tokenizer; default the one in ``llm_path`` if set, else the tiny word-level one.
    """

    def __init__(self, config: NavFoMConfig, tokenizer: PreTrainedTokenizerBase | None = None) -> None:
        super().__init__()
        self.config = config
        if config.llm_path:
            self.llm = Qwen2ForCausalLM.from_pretrained(config.llm_path, local_files_only=True)
        else:
            self.llm = Qwen2ForCausalLM(Qwen2Config(**config.llm))
        C = self.llm.config.hidden_size
        self.vision = VisionEncoder(config, C)
        self.tvi = TVI(C, config.time_pe_dim, config.angle_pe_dim)
        self.action_token = nn.Parameter(torch.randn(C) * 0.02)  # E_A
        self.head = _mlp3(C, config.head_hidden or C, config.num_waypoints * 4)
        if tokenizer is None:
            tokenizer = load_tokenizer(config.llm_path) if config.llm_path else build_tiny_tokenizer()
        self.tokenizer = tokenizer

    @classmethod
    def from_preset(cls, name: str, seed: int = 0, **overrides: object) -> NavFoM:
        """A randomly initialised model of a named preset; the same seed gives the same weights."""
        with torch.random.fork_rng(devices=[]):  # leave the caller's global RNG untouched
            torch.manual_seed(seed)
            return cls(NavFoMConfig.preset(name, **overrides))  # type: ignore[arg-type]

    @classmethod
    def from_pretrained(cls, path: str | Path) -> NavFoM:
        """Restore a model written by :meth:`save_pretrained` (local files only)."""
        from lab.navfom.checkpoint import load

        return load(path)

    def save_pretrained(self, path: str | Path) -> None:
        """Write config, weights (safetensors) and tokenizer to a directory."""
        from lab.navfom.checkpoint import save

        save(self, path)

    @property
    def hidden_size(self) -> int:
        return self.llm.config.hidden_size

    @property
    def device(self) -> torch.device:
        return self.action_token.device

    # --- sequence building -------------------------------------------------------------------------------

    def encode_images(self, images: np.ndarray | torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """uint8 ``(F, H, W, 3)`` images -> projected ``(F, 64, C)`` fine and ``(F, 4, C)`` coarse tokens."""
        return self.vision(images)

    def text_ids(self, text: str, bos: bool = True) -> list[int]:
        """Token ids of ``text`` (with ``<bos>`` first when asked and the tokenizer has one)."""
        ids = self.tokenizer(text, add_special_tokens=False)["input_ids"]
        bos_id = self.tokenizer.bos_token_id
        return ([bos_id] if bos and bos_id is not None else []) + list(ids)

    def embed_ids(self, ids: Sequence[int]) -> torch.Tensor:
        """``(n,)`` ids -> ``(n, C)`` word embeddings."""
        return self.llm.get_input_embeddings()(torch.tensor(list(ids), dtype=torch.long, device=self.device))

    def _frames(self, frames: Sequence[FrameTokens], kind: Kind, k: int) -> list[torch.Tensor]:
        if not frames:
            return []
        for f in frames:
            if f.tokens.shape != (k, self.hidden_size):
                raise ValueError(
                    f"{kind} frame at t={f.t}: tokens must be ({k}, {self.hidden_size}), got {tuple(f.tokens.shape)}"
                )
        tvi = self.tvi.tokens(kind, [f.t for f in frames], [f.phi for f in frames])
        return [torch.cat([tvi[i : i + 1], f.tokens.to(tvi.dtype)]) for i, f in enumerate(frames)]

    def build_nav_sequence(
        self, instruction: str, history: Sequence[FrameTokens], current: Sequence[FrameTokens]
    ) -> torch.Tensor:
        """The navigation input ``(L, C)`` in the module docstring's order (history in time order, then current).

        Args:
            instruction: the instruction text.
            history: kept history frame-cameras, 4 coarse tokens each (sorted here by t, stable in camera order).
            current: the current frame's cameras in rig order, 64 fine tokens each (at least one).
        """
        if not current:
            raise ValueError("build_nav_sequence: the current frame needs at least one camera")
        history = sorted(history, key=lambda f: f.t)
        parts = [self.embed_ids(self.text_ids(instruction))]
        parts += self._frames(history, "nav", self.config.coarse_tokens)
        parts += self._frames(current, "nav", self.config.fine_tokens)
        parts.append(self.action_token[None])
        return torch.cat(parts)

    def qa_sequence(
        self, question: str, frames: Sequence[FrameTokens], kind: Literal["image", "video"]
    ) -> torch.Tensor:
        """The QA prompt ``(L, C)``: image QA 64 fine tokens per image, video QA 4 coarse per frame (by t)."""
        if kind not in ("image", "video"):
            raise ValueError(f"qa_sequence: kind must be 'image' or 'video', got {kind!r}")
        k = self.config.fine_tokens if kind == "image" else self.config.coarse_tokens
        frames = sorted(frames, key=lambda f: f.t) if kind == "video" else list(frames)
        bos = self.text_ids("", bos=True)
        parts = [self.embed_ids(bos)] if bos else []
        parts += self._frames(frames, kind, k)
        parts.append(self.embed_ids(self.text_ids(question, bos=False)))
        return torch.cat(parts)

    # --- samples for training ----------------------------------------------------------------------------

    def nav_sample(self, embeds: torch.Tensor, waypoints: np.ndarray, family: Family | str) -> NavSample:
        """A :class:`NavSample` from a nav sequence and metric ``(8, 4)`` body-frame waypoints [m, rad]."""
        family = Family(family)
        alpha = torch.tensor(self.config.alpha_task[family.value], dtype=torch.float32)
        target = torch.as_tensor(np.asarray(waypoints, dtype=np.float32)) / alpha
        valid = torch.tensor(VALID_DIMS[family], device=self.device)
        w = self.config.nav_weights.get(family.value)
        weight = torch.tensor(w, dtype=torch.float32, device=self.device) if w is not None else None
        return NavSample(embeds, target.to(self.device), valid, weight)

    def qa_sample(
        self, question: str, frames: Sequence[FrameTokens], kind: Literal["image", "video"], answer: str
    ) -> QASample:
        """A :class:`QASample`: the prompt, then the answer tokens and ``<eos>`` as targets."""
        prompt = self.qa_sequence(question, frames, kind)
        ans = [*self.text_ids(answer, bos=False), self.tokenizer.eos_token_id]
        labels = torch.full((prompt.shape[0] + len(ans),), IGNORE, dtype=torch.long, device=self.device)
        labels[prompt.shape[0] :] = torch.tensor(ans, device=self.device)
        return QASample(torch.cat([prompt, self.embed_ids(ans)]), labels)

    # --- forward -----------------------------------------------------------------------------------------

    def hidden_states(self, embeds: torch.Tensor, attention_mask: torch.Tensor) -> torch.Tensor:
        """Last hidden states ``(B, L, C)`` of the Qwen2 base model; positions count real tokens only."""
        out = self.llm.model(
            inputs_embeds=embeds.to(self.llm.dtype),
            attention_mask=attention_mask,
            position_ids=position_ids(attention_mask),
            use_cache=False,
        )
        return out.last_hidden_state

    def head_out(self, h: torch.Tensor) -> torch.Tensor:
        """Planning head: ``(B, C)`` action hidden states -> ``(B, 8, 4)`` normalised waypoints in [-1, 1]."""
        return torch.tanh(self.head(h.to(self.head[0].weight.dtype))).view(-1, self.config.num_waypoints, 4)

    def plan(self, embeds: torch.Tensor, attention_mask: torch.Tensor) -> torch.Tensor:
        """Normalised trajectories ``(B, 8, 4)`` read at each sample's last real position (the action token).

        Args:
            embeds: ``(B, L, C)`` padded nav sequences (left or right padding).
            attention_mask: ``(B, L)``, 1 on real positions.
        """
        h = self.hidden_states(embeds, attention_mask)
        last = last_positions(attention_mask)
        return self.head_out(h[torch.arange(h.shape[0], device=h.device), last])

    def predict(
        self,
        instruction: str,
        history: Sequence[FrameTokens],
        current: Sequence[FrameTokens],
        family: Family | str,
    ) -> np.ndarray:
        """Metric ``(8, 4)`` body-frame waypoints ``(x, y, z, yaw)`` [m, rad]: ``alpha_task * A(E_A)``, with the
        dims the family does not use set to 0."""
        family = Family(family)
        with torch.inference_mode():
            seq = self.build_nav_sequence(instruction, history, current)[None]
            mask = torch.ones(seq.shape[:2], dtype=torch.long, device=seq.device)
            out = self.plan(seq, mask)[0].double().cpu().numpy()
        out = out * np.asarray(self.config.alpha_task[family.value])
        out[:, ~np.asarray(VALID_DIMS[family])] = 0.0
        return out

    def loss(self, batch: Batch) -> dict[str, torch.Tensor]:
        """Co-training loss of a mixed batch: ``{"loss": beta * nav + qa, "nav_loss": ..., "qa_loss": ...}``."""
        h = self.hidden_states(batch.embeds, batch.attention_mask)
        return co_training_loss(h, batch, self.head_out, self.llm.lm_head, self.config.beta)

    @torch.inference_mode()
    def generate_answer(
        self, question: str, frames: Sequence[FrameTokens], kind: Literal["image", "video"], max_new_tokens: int = 16
    ) -> str:
        """Greedy decoding through the LM head (KV-cached), stopping at ``<eos>`` or ``max_new_tokens``."""
        embeds = self.qa_sequence(question, frames, kind)[None].to(self.llm.dtype)
        out = self.llm(inputs_embeds=embeds, use_cache=True, logits_to_keep=1)
        ids: list[int] = []
        for _ in range(max_new_tokens):
            nxt = int(out.logits[0, -1].argmax())
            if nxt == self.tokenizer.eos_token_id:
                break
            ids.append(nxt)
            if len(ids) == max_new_tokens:
                break
            step = torch.tensor([[nxt]], device=self.device)
            out = self.llm(input_ids=step, use_cache=True, logits_to_keep=1, **_cache_kwargs(self.llm, out))
        return self.tokenizer.decode(ids, skip_special_tokens=True)
