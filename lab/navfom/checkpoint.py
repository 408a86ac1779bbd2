"""Saving and restoring NavFoM checkpoints (local directories only; nothing is downloaded).

A checkpoint directory holds:

- ``navfom_config.json``: the :class:`NavFoMConfig`, with the *resolved* sub-model configs (``dinov2``,
  ``siglip``, ``llm`` as the loaded transformers configs' non-default fields) and the ``*_path`` fields cleared,
  so the checkpoint is self-contained and does not need the directories the weights first came from;
- ``model.safetensors``: every weight (frozen encoders included), written with ``safetensors.torch.save_model``,
  which stores a tied tensor (Qwen2's LM head = word embeddings when tied) once and re-ties it on load;
- the tokenizer's files (``tokenizer.json``, ``tokenizer_config.json``, ...).

Weights are restored into a float32 model (a bfloat16 checkpoint is up-cast); call ``.to(dtype)`` after loading.
Pretrained DINOv2 / SigLIP / Qwen2 weights are loaded by :class:`NavFoM` itself when ``*_path`` is set.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

from safetensors.torch import load_model, save_model

from lab.navfom.config import NavFoMConfig
from lab.navfom.tokenizer import load_tokenizer

if TYPE_CHECKING:
    from transformers import PretrainedConfig

    from lab.navfom.model import NavFoM

CONFIG_FILE = "navfom_config.json"
WEIGHTS_FILE = "model.safetensors"
# bookkeeping keys of a transformers config that are not constructor arguments of the architecture
_DROP_KEYS = ("transformers_version", "architectures", "_name_or_path", "model_type", "dtype", "torch_dtype")


def hf_config_dict(cfg: PretrainedConfig) -> dict[str, Any]:
    """A transformers config as kwargs that rebuild the same architecture (non-default fields only)."""
    d = cfg.to_diff_dict()
    return {k: v for k, v in d.items() if k not in _DROP_KEYS}


def resolved_config(model: NavFoM) -> NavFoMConfig:
    """The model's config with the sub-model configs read from the built modules and the paths cleared."""
    return model.config.model_copy(
        update={
            "dinov2": hf_config_dict(model.vision.dino.config),
            "siglip": hf_config_dict(model.vision.siglip.config),
            "llm": hf_config_dict(model.llm.config),
            "dinov2_path": None,
            "siglip_path": None,
            "llm_path": None,
        }
    )


def save(model: NavFoM, path: str | Path) -> None:
    """Write ``model`` to the directory ``path`` (created if missing)."""
    out = Path(path)
    out.mkdir(parents=True, exist_ok=True)
    cfg = resolved_config(model)
    (out / CONFIG_FILE).write_text(json.dumps(cfg.model_dump(mode="json"), indent=2) + "\n")
    save_model(model, str(out / WEIGHTS_FILE))
    model.tokenizer.save_pretrained(str(out))


def load(path: str | Path) -> NavFoM:
    """Restore a model written by :func:`save`; raises if any weight is missing or unexpected."""
    from lab.navfom.model import NavFoM

    src = Path(path)
    if not (src / CONFIG_FILE).is_file():
        raise FileNotFoundError(f"{src}: no {CONFIG_FILE}; not a NavFoM checkpoint")
    cfg = NavFoMConfig.model_validate_json((src / CONFIG_FILE).read_text())
    model = NavFoM(cfg, tokenizer=load_tokenizer(src))
    missing, unexpected = load_model(model, str(src / WEIGHTS_FILE), strict=False)
    if missing or unexpected:
        raise ValueError(f"{src / WEIGHTS_FILE}: missing weights {missing}, unexpected weights {unexpected}")
    return model.eval()
