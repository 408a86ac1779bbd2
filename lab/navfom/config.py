"""Configuration of the NavFoM model (pydantic v2, no torch import).

Sub-models are described either by keyword dicts for the transformers config classes (``dinov2`` ->
``Dinov2Config``, ``siglip`` -> ``SiglipVisionConfig``, ``llm`` -> ``Qwen2Config``), which builds them with
random weights, or by ``*_path``: a local directory written by ``save_pretrained`` (HF config + weights),
loaded with ``local_files_only=True``. A path wins over its dict; the dict then only documents the expected
shape. Nothing here ever downloads.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from lab.types import ALPHA_TASK, NUM_WAYPOINTS

Vec4 = tuple[float, float, float, float]


def _default_alpha() -> dict[str, Vec4]:
    return {family.value: tuple(alpha) for family, alpha in ALPHA_TASK.items()}  # type: ignore[misc]


class NavFoMConfig(BaseModel):
    """Every hyper-parameter of :class:`lab.navfom.model.NavFoM`.

    Attributes:
        dinov2 / siglip / llm: kwargs for ``Dinov2Config`` / ``SiglipVisionConfig`` / ``Qwen2Config``.
        dinov2_path / siglip_path / llm_path: local HF directories with config + weights (win over the dicts).
            With ``llm_path`` the tokenizer is loaded from the same directory.
        image_size: side [px] of the square image fed to both encoders (frames are resized, not cropped, so the
            camera's whole field of view is kept).
        patch_grid: side of the common patch grid both encoders' patch features are resampled to (paper: 24,
            i.e. P = 576 patches).
        fine_grid / coarse_grid: sides of the grid-average-pooled token grids (8 -> 64, 2 -> 4 tokens).
        num_waypoints: M, waypoints per trajectory.
        alpha_task: per-family scale ``(x, y, z, yaw)`` [m, m, m, rad] of the normalised [-1, 1] outputs.
        beta: weight of the navigation loss, ``L = beta * L_nav + L_QA``.
        nav_weights: per-family weights ``(x, y, z, yaw)`` of each dim's normalised squared error in ``L_nav``
            (a family not listed: all 1). A training setting, stored with the checkpoint.
        budget / eps: BATS token budget B and lower-bound probability (used by the sampler, stored here so a
            checkpoint carries the budget it was trained with).
        time_pe_dim / angle_pe_dim: widths of the sinusoidal TimePE / AnglePE (even; AnglePE's halves encode
            cos(phi) and sin(phi)).
        head_hidden: width of the planning head's hidden layers (None: the LLM hidden size).
    """

    model_config = ConfigDict(extra="forbid")

    dinov2: dict[str, Any] | None = None
    siglip: dict[str, Any] | None = None
    llm: dict[str, Any] | None = None
    dinov2_path: str | None = None
    siglip_path: str | None = None
    llm_path: str | None = None
    image_size: int = Field(384, gt=0)
    patch_grid: int = Field(24, gt=0)
    fine_grid: int = Field(8, gt=0)
    coarse_grid: int = Field(2, gt=0)
    num_waypoints: int = Field(NUM_WAYPOINTS, gt=0)
    alpha_task: dict[str, Vec4] = Field(default_factory=_default_alpha)
    beta: float = Field(10.0, ge=0)
    nav_weights: dict[str, Vec4] = Field(default_factory=dict)
    budget: int = Field(2048, gt=0)
    eps: float = Field(0.1, gt=0, lt=1)
    time_pe_dim: int = Field(64, gt=0)
    angle_pe_dim: int = Field(64, gt=0)
    head_hidden: int | None = Field(None, gt=0)

    @model_validator(mode="after")
    def _check(self) -> NavFoMConfig:
        for name in ("dinov2", "siglip", "llm"):
            if getattr(self, name) is None and getattr(self, f"{name}_path") is None:
                raise ValueError(f"{name}: give either a config dict or {name}_path")
        if self.time_pe_dim % 2:
            raise ValueError(f"time_pe_dim: must be even, got {self.time_pe_dim}")
        if self.angle_pe_dim % 4:
            raise ValueError(f"angle_pe_dim: must be a multiple of 4 (two sinusoidal halves), got {self.angle_pe_dim}")
        if self.fine_grid > self.patch_grid or self.coarse_grid > self.fine_grid:
            raise ValueError(
                f"grids: need coarse_grid <= fine_grid <= patch_grid, got {self.coarse_grid}, {self.fine_grid}, "
                f"{self.patch_grid}"
            )
        if self.num_waypoints != NUM_WAYPOINTS:
            raise ValueError(f"num_waypoints: the lab's Waypoints hold {NUM_WAYPOINTS}, got {self.num_waypoints}")
        for fam, alpha in self.alpha_task.items():
            if any(a <= 0 for a in alpha):
                raise ValueError(f"alpha_task.{fam}: scales must be > 0, got {alpha}")
        for fam, weight in self.nav_weights.items():
            if fam not in self.alpha_task or any(not 0 <= w <= 1e3 for w in weight):
                raise ValueError(f"nav_weights.{fam}: a family of alpha_task with weights in [0, 1000], got {weight}")
        return self

    @property
    def fine_tokens(self) -> int:
        """Tokens per fine (current-frame / image-QA) image: ``fine_grid ** 2``."""
        return self.fine_grid**2

    @property
    def coarse_tokens(self) -> int:
        """Tokens per coarse (history / video-QA) frame: ``coarse_grid ** 2``."""
        return self.coarse_grid**2

    @classmethod
    def preset(cls, name: Literal["tiny", "paper"], **overrides: Any) -> NavFoMConfig:
        """A named configuration; ``overrides`` replace top-level fields (e.g. ``llm_path=...``); a dict given
        for a dict field (``llm={"num_hidden_layers": 4}``) updates the preset's dict key by key.

        ``tiny``: random-init, CPU-fast shapes for tests and the lab's smoke runs. ``paper``: DINOv2-L/14,
        SigLIP-so400m/14 @ 384 and Qwen2-7B shapes; real use points the ``*_path`` fields at local weights.
        """
        if name == "tiny":
            base = _tiny()
        elif name == "paper":
            base = _paper()
        else:
            raise ValueError(f"preset: unknown name {name!r}, expected 'tiny' or 'paper'")
        for key, value in overrides.items():
            if isinstance(value, dict) and isinstance(base.get(key), dict):
                base[key] = {**base[key], **value}
            else:
                base[key] = value
        return cls(**base)


def _tiny() -> dict[str, Any]:
    from lab.navfom.tokenizer import tiny_vocab_size  # pure python, no torch

    vision = {"num_hidden_layers": 2, "num_attention_heads": 4, "image_size": 128}
    return {
        # DINOv2 with patch 8 -> 16 x 16 patches; SigLIP with patch 16 -> 8 x 8, upsampled to the 16 x 16 grid.
        "dinov2": {**vision, "hidden_size": 64, "mlp_ratio": 2, "patch_size": 8},
        "siglip": {**vision, "hidden_size": 64, "intermediate_size": 128, "patch_size": 16, "vision_use_head": False},
        "llm": {
            "hidden_size": 128,
            "intermediate_size": 384,
            "num_hidden_layers": 2,
            "num_attention_heads": 4,
            "num_key_value_heads": 2,
            "vocab_size": tiny_vocab_size(),
            "max_position_embeddings": 8192,
            "tie_word_embeddings": True,
        },
        "image_size": 128,
        "patch_grid": 16,
        "time_pe_dim": 32,
        "angle_pe_dim": 32,
    }


def _paper() -> dict[str, Any]:
    return {
        # facebook/dinov2-large: ViT-L/14 (pretrained at 518 px; position embeddings are interpolated to 384).
        "dinov2": {
            "hidden_size": 1024,
            "num_hidden_layers": 24,
            "num_attention_heads": 16,
            "mlp_ratio": 4,
            "patch_size": 14,
            "image_size": 518,
        },
        # google/siglip-so400m-patch14-384 vision tower.
        "siglip": {
            "hidden_size": 1152,
            "intermediate_size": 4304,
            "num_hidden_layers": 27,
            "num_attention_heads": 16,
            "patch_size": 14,
            "image_size": 384,
        },
        # Qwen/Qwen2-7B.
        "llm": {
            "hidden_size": 3584,
            "intermediate_size": 18944,
            "num_hidden_layers": 28,
            "num_attention_heads": 28,
            "num_key_value_heads": 4,
            "vocab_size": 152064,
            "max_position_embeddings": 32768,
            "rms_norm_eps": 1e-6,
            "rope_theta": 1_000_000.0,
            "tie_word_embeddings": False,
        },
        "image_size": 384,
        "patch_grid": 24,
        "time_pe_dim": 256,
        "angle_pe_dim": 256,
    }
