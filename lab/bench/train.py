"""``navlab bench train``: NavFoM training throughput (samples/s) with and without the feature cache.

Both runs train the same tiny model on the same batches of the same dataset, one after the other in this
process (same threads, same machine load window), so their ratio is what the cache buys: without it every
step decodes each frame and runs the frozen DINOv2 + SigLIP towers; with it a step only reads pooled
features and runs the projector. The dataset is ``--data DIR`` or, by default, a small one collected here.
"""

from __future__ import annotations

import tempfile
from pathlib import Path


def main(data: str | None = None, steps: int = 20, batch_size: int = 16) -> dict[str, float]:
    """Print and return samples/s of both runs and their ratio."""
    from rich.console import Console
    from rich.table import Table

    from lab.data.features import build_cache
    from lab.testing.datasets import collect_tiny
    from lab.training.config import TrainConfig
    from lab.training.loop import build_model, train

    console = Console()
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(data) if data else collect_tiny(Path(tmp) / "demo", episodes=6)
        common = dict(data=[str(root)], steps=steps, batch_size=batch_size, warmup_steps=1, val_fraction=0.0)
        common.update(val_every=10**6, ckpt_every=10**6, log_every=steps)
        build_cache(root, build_model(TrainConfig(**common)), quiet=True)  # built once, outside the timing
        out = {}
        for mode in ("off", "auto"):
            cfg = TrainConfig(**common, out=str(Path(tmp) / f"run-{mode}"), feature_cache=mode)
            out[mode] = train(cfg, quiet=True)["samples_per_s"]
    table = Table(title=f"NavFoM training throughput ({steps} steps x {batch_size} samples, {root})")
    for col in ("feature cache", "samples/s", "ratio"):
        table.add_column(col)
    table.add_row("off (encode every frame)", f"{out['off']:.1f}", "1.00x")
    table.add_row("on (pooled features)", f"{out['auto']:.1f}", f"{out['auto'] / out['off']:.2f}x")
    console.print(table)
    return {"no_cache": out["off"], "cache": out["auto"], "ratio": out["auto"] / out["off"]}
