"""NavFoM: the navigation foundation model of the paper, in torch + transformers.

Heavy: this package imports torch and transformers, so ``import lab`` never imports it. The names below are
loaded lazily, so ``import lab.navfom.config`` stays torch-free.

Public API: :class:`NavFoM`, :class:`FrameTokens`, :class:`NavFoMConfig`, and the training types
:class:`NavSample`, :class:`QASample`, :class:`Batch`, :func:`collate`.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from lab.navfom.config import NavFoMConfig
    from lab.navfom.loss import Batch, NavSample, QASample, collate
    from lab.navfom.model import FrameTokens, NavFoM

_EXPORTS = {
    "NavFoMConfig": "lab.navfom.config",
    "NavFoM": "lab.navfom.model",
    "FrameTokens": "lab.navfom.model",
    "NavSample": "lab.navfom.loss",
    "QASample": "lab.navfom.loss",
    "Batch": "lab.navfom.loss",
    "collate": "lab.navfom.loss",
}

__all__ = ["Batch", "FrameTokens", "NavFoM", "NavFoMConfig", "NavSample", "QASample", "collate"]


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'lab.navfom' has no attribute {name!r}")
