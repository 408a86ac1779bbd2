"""Checkpoints shipped with the lab (pure python: the config schema resolves names without torch).

``navfom-tiny`` is the tiny NavFoM trained on CPU from lab demonstrations (``experiments/navfom_tiny``:
``collect.yaml`` -> ``train.yaml``, then DAgger rounds ``collect_daggerN.yaml`` -> ``train_daggerN.yaml``:
the shipped stage 1g is round 6's, ``train_dagger6.yaml``); its files live in
``lab/navfom/checkpoints/navfom-tiny``.
"""

from __future__ import annotations

from pathlib import Path

CHECKPOINTS = Path(__file__).resolve().parent / "checkpoints"
SHIPPED = ("navfom-tiny",)


def resolve_checkpoint(value: str | None) -> str | None:
    """A shipped checkpoint's name -> its directory; anything else (a path, None) unchanged."""
    if value in SHIPPED:
        return str(CHECKPOINTS / value)
    return value
