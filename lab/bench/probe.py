"""``navlab bench probe``: what random and pretrained vision towers know about a view (``lab.pretrain.probe``).

Linear probes on NavFoM's own coarse pooled features (both towers, and each tower alone) for the main category,
the categories present, the nearest object's colour and side and the median depth bin, trained on train-shard
views and scored on the eval shards (held-out scenes); plus image-to-caption top-1 of the SigLIP tower with its
text tower (random towers: chance). Random and pretrained towers see the same views and the same probe settings.

The corpus is ``--corpus DIR`` (default ``runs/pretrain/lab-towers/corpus``). When it has no eval (or no train)
shards, a small probe corpus (every scene kind, corpus seed ``PROBE_SEED`` = 1000, 1280 train + 640 eval views)
is rendered once into ``runs/pretrain/probe-corpus/`` and reused, so the bench works on a fresh clone. Towers are
``--towers DIR`` with ``dinov2``, ``siglip`` and ``siglip_text`` (default: the shipped ``lab/navfom/towers``);
without them only the random column is filled.

Time (2 shared CPU cores, one torch thread): about 4 min for 4000 train + 960 eval views with random and
pretrained towers and retrieval; about 1.5 min for the probe corpus with random towers only, its rendering
(30 s, once) included.
"""

from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import Any

DEFAULT_CORPUS = "runs/pretrain/lab-towers/corpus"
DEFAULT_CACHE = "runs/pretrain/probe-corpus"


def default_towers() -> Path:
    """The shipped towers directory, ``lab/navfom/towers``."""
    import lab.navfom

    return Path(lab.navfom.__file__).resolve().parent / "towers"


def resolve_corpus(corpus: str | Path, cache: str | Path = DEFAULT_CACHE, log: Any = print) -> tuple[Path, bool]:
    """The corpus directory to probe and whether it is the rendered probe corpus (``corpus`` lacks eval or
    train shards)."""
    from lab.pretrain.corpus import shard_paths
    from lab.pretrain.probe_views import ensure_probe_corpus

    root = Path(corpus)
    if root.is_dir() and shard_paths(root, "eval") and shard_paths(root, "train"):
        return root, False
    log(f"no train + eval shards in {root}: using the probe corpus in {cache} (rendered once, a few minutes)")
    return ensure_probe_corpus(cache, log=log), True


def _pts(a: float | None, b: float | None) -> float | None:
    if a is None or b is None or math.isnan(a) or math.isnan(b):
        return None
    return 100.0 * (b - a)


def rows(result: dict[str, Any]) -> list[dict[str, Any]]:
    """One row a task (and one for retrieval): ``task``, ``metric``, ``n_eval``, ``majority``, ``random``,
    ``pretrained``, ``diff_pts`` and the per-tower ``random_dinov2`` / ``random_siglip`` / ``pretrained_dinov2`` /
    ``pretrained_siglip`` (None where not measured)."""
    from lab.pretrain.probe import TASKS

    def clean(v: Any) -> Any:
        return None if v is None or (isinstance(v, float) and math.isnan(v)) else v

    out = []
    for task in TASKS:
        r = result["random"][task.name]
        p = result["pretrained"][task.name] if result.get("pretrained") else None
        row = {
            "task": task.title,
            "short": task.short,
            "name": task.name,
            "metric": task.metric,
            "n_train": r["n_train"],
            "n_eval": r["n_eval"],
            "majority": clean(r["majority"]),
            "random": clean(r["accuracy"]["both"]),
            "pretrained": clean(p["accuracy"]["both"]) if p else None,
        }
        for tower in ("dinov2", "siglip"):
            row[f"random_{tower}"] = clean(r["accuracy"][tower])
            row[f"pretrained_{tower}"] = clean(p["accuracy"][tower]) if p else None
        row["diff_pts"] = _pts(row["random"], row["pretrained"])
        out.append(row)
    rec = result["retrieval"]
    out.append(
        {
            "task": f"caption retrieval top-1 (SigLIP, {rec['n_captions']} captions)",
            "short": "caption top-1",
            "name": "retrieval",
            "metric": "top-1",
            "n_train": None,
            "n_eval": rec["n_images"],
            "majority": clean(rec["chance"]),
            "random": clean(rec["chance"]),  # no random text tower: chance
            "pretrained": clean(rec["top1"]),
            "random_dinov2": None,
            "random_siglip": None,
            "pretrained_dinov2": None,
            "pretrained_siglip": None,
            "diff_pts": _pts(rec["chance"], rec["top1"]),
        }
    )
    return out


COLUMNS = (  # (key, console header, markdown header)
    ("n_eval", "n", "eval views"),
    ("majority", "maj.", "majority [%]"),
    ("random", "random", "random [%]"),
    ("pretrained", "pre.", "pretrained [%]"),
    ("diff_pts", "Δ pts", "Δ [pts]"),
    ("random_dinov2", "r.DINO", "random DINOv2 [%]"),
    ("random_siglip", "r.SigL", "random SigLIP [%]"),
    ("pretrained_dinov2", "p.DINO", "pretrained DINOv2 [%]"),
    ("pretrained_siglip", "p.SigL", "pretrained SigLIP [%]"),
)
NOTE = (
    "Accuracy [%] on held-out scenes; *present: mean per-category balanced accuracy (chance 50 %); majority: the "
    "most frequent training class; caption top-1: random column is chance (no random text tower); r./p.: random / "
    "pretrained, one tower alone."
)


def _cell(key: str, v: Any) -> str:
    if v is None:
        return "—"
    if key == "diff_pts":
        return f"{v:+.1f}"
    if isinstance(v, float):
        return f"{100 * v:.1f}"
    return str(v)


def markdown(table_rows: list[dict[str, Any]], title: str) -> str:
    head = ["task", *(h for _, _, h in COLUMNS)]
    lines = [f"# {title}", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join([r["task"], *(_cell(k, r[k]) for k, _, _ in COLUMNS)]) + " |" for r in table_rows]
    return "\n".join(lines) + "\n\n" + NOTE + "\n"


def main(
    corpus: str | Path = DEFAULT_CORPUS,
    towers: str | Path | None = None,
    out: str | Path | None = None,
    max_train: int = 4000,
    max_eval: int = 2000,
    cache: str | Path = DEFAULT_CACHE,
    seed: int = 0,
    threads: int | None = 1,
    grid: int | None = None,
    **fit_kwargs: Any,
) -> dict[str, Any]:
    """Print the probe table; write ``probe.json`` and ``probe.md`` into ``out`` when given; return the result
    (``lab.pretrain.probe.evaluate`` plus ``rows``, ``corpus``, ``towers``, ``probe_corpus``, ``seconds``).

    Args:
        corpus: corpus directory (``train-*.npz`` / ``eval-*.npz``); without both splits the probe corpus is
            rendered into ``cache`` and used instead.
        towers: directory with ``dinov2``, ``siglip`` (and ``siglip_text``); default the shipped one.
        out: directory for ``probe.json`` and ``probe.md``.
        max_train / max_eval: views drawn (seeded) from the train / eval shards.
        threads: torch threads for features and probes (``lab.pretrain.probe.torch_threads``; None: leave).
        grid: probe the towers' features pooled to ``grid x grid`` instead of NavFoM's coarse 2 x 2 (4: a
            pooling of the 8 x 8 fine tokens NavFoM reads for the current frame).
        fit_kwargs: :func:`lab.pretrain.probe.fit_probe` settings (``weight_decays``, ``max_iter``).
    """
    from rich import box
    from rich.console import Console
    from rich.table import Table

    from lab.pretrain.corpus import shard_paths
    from lab.pretrain.features import has_towers
    from lab.pretrain.probe import evaluate
    from lab.pretrain.probe_views import load_views
    from lab.pretrain.retrieval import has_text_tower

    console = Console()
    if not console.is_terminal:  # a log file or a pipe: room for the whole table
        console = Console(width=max(console.width, 110))
    log = console.log
    t0 = time.perf_counter()
    towers = Path(towers) if towers is not None else default_towers()
    root, rendered = resolve_corpus(corpus, cache, log)
    train = load_views(shard_paths(root, "train"), max_train, seed)
    held_out = load_views(shard_paths(root, "eval"), max_eval, seed + 1)
    log(f"probe views: {len(train)} train, {len(held_out)} eval from {root}")
    if not has_towers(towers):
        log(f"no pretrained towers in {towers} (dinov2/, siglip/): random towers only")
    elif not has_text_tower(towers / "siglip_text"):
        log(f"no text tower in {towers / 'siglip_text'}: no retrieval for the pretrained towers")
    result = evaluate(train, held_out, towers, seed=seed, threads=threads, log=log, grid=grid, **fit_kwargs)
    result.update(corpus=str(root), towers=str(towers), probe_corpus=rendered, grid=grid)
    result["rows"] = rows(result)
    result["seconds"]["total"] = time.perf_counter() - t0
    which = "coarse tower features" if grid is None else f"tower features pooled to {grid} x {grid}"
    title = f"Linear probes on NavFoM's {which} ({len(train)} train / {len(held_out)} held-out views)"
    table = Table(title=title, box=box.SIMPLE_HEAD, padding=(0, 0, 0, 1), pad_edge=False)
    table.add_column("task", no_wrap=True)
    for _, head, _ in COLUMNS:
        table.add_column(head, justify="right", no_wrap=True)
    for r in result["rows"]:
        table.add_row(r["short"], *(_cell(k, r[k]) for k, _, _ in COLUMNS))
    console.print(table)
    console.print(NOTE)
    console.print(
        f"corpus {root}{' (rendered probe corpus)' if rendered else ''}; towers {towers}; "
        f"{result['seconds']['total']:.0f} s."
    )
    if out is not None:
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "probe.json").write_text(json.dumps(_jsonable(result), indent=2, allow_nan=False))
        (out / "probe.md").write_text(markdown(result["rows"], title))
        log(f"wrote {out / 'probe.json'} and {out / 'probe.md'}")
    return result


def _jsonable(v: Any) -> Any:
    if isinstance(v, dict):
        return {str(k): _jsonable(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_jsonable(x) for x in v]
    if isinstance(v, float):
        return None if math.isnan(v) or math.isinf(v) else v
    if hasattr(v, "item"):
        return _jsonable(v.item())
    return v
