"""The dataset format: Parquet shards, written incrementally, readable by any Parquet reader.

A dataset directory holds::

    dataset.json               format version, the collection config, the frame encoding
    steps-00000.parquet        one row per recorded planning step (STEP_SCHEMA)
    qa-00000.parquet           one row per QA pair (QA_SCHEMA)
    episodes-00000.parquet     one row per finished episode (EPISODE_SCHEMA): the shard's commit marker
    features/<key>/            the visual feature cache (lab.data.features), optional

A shard is a group of whole episodes. Its three files are written to temporary names and renamed into place,
``episodes-*`` last, so a shard counts only once its episode rows exist: a collection killed at any point
keeps every committed shard, and on resume the orphans of a half-written shard are removed and its
episodes rolled out again (rollouts are deterministic, so the result is the same).

Step rows (one planning step of one episode; history frames of a sample are the earlier steps of its episode):
``episode`` key ``source/index``, ``source``, ``seed`` (episode seed = scene seed), ``step``, ``t`` [s],
``instruction``, ``family``, ``valid`` (4 bools: which of x, y, z, yaw the body uses), ``pose`` (world
``x, y, z, yaw`` [m, rad]), ``waypoints`` (the expert's 8 x 4 body-frame plan, row-major, [m, rad]),
per-camera lists ``cam_phi`` [rad], ``cam_height`` [m], ``cam_pitch`` [rad], ``cam_hfov`` [rad], and
``images`` (one encoded JPEG / PNG per camera, in rig order).
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

FORMAT_VERSION = 1
META_FILE = "dataset.json"


def _schemas():
    import pyarrow as pa

    steps = pa.schema(
        [
            ("episode", pa.string()),
            ("source", pa.string()),
            ("seed", pa.int64()),
            ("step", pa.int32()),
            ("t", pa.float64()),
            ("instruction", pa.string()),
            ("family", pa.string()),
            ("valid", pa.list_(pa.bool_())),
            ("pose", pa.list_(pa.float64())),
            ("waypoints", pa.list_(pa.float32())),
            ("cam_phi", pa.list_(pa.float32())),
            ("cam_height", pa.list_(pa.float32())),
            ("cam_pitch", pa.list_(pa.float32())),
            ("cam_hfov", pa.list_(pa.float32())),
            ("images", pa.list_(pa.binary())),
        ]
    )
    qa = pa.schema(
        [
            ("episode", pa.string()),
            ("kind", pa.string()),
            ("question", pa.string()),
            ("answer", pa.string()),
            ("frames", pa.list_(pa.int32())),
            ("camera", pa.int32()),
        ]
    )
    episodes = pa.schema(
        [
            ("episode", pa.string()),
            ("source", pa.string()),
            ("seed", pa.int64()),
            ("outcome", pa.string()),
            ("steps", pa.int32()),
            ("qa", pa.int32()),
        ]
    )
    return steps, qa, episodes


@dataclass
class EpisodeData:
    """What one rollout contributes: its episode row, step rows and QA rows (plain dicts of the schemas)."""

    episode: dict[str, Any]
    steps: list[dict[str, Any]] = field(default_factory=list)
    qa: list[dict[str, Any]] = field(default_factory=list)


def _shard_files(root: Path, kind: str) -> list[Path]:
    return sorted(root.glob(f"{kind}-[0-9][0-9][0-9][0-9][0-9].parquet"))


def _write_atomic(table, path: Path) -> None:
    import pyarrow.parquet as pq

    tmp = path.with_name(path.name + ".tmp")
    pq.write_table(table, tmp, compression="zstd")
    os.replace(tmp, path)


class DatasetWriter:
    """Appends episodes to a dataset directory in committed shards; resumes an existing one.

    Args:
        root: dataset directory (created).
        meta: what ``dataset.json`` records (the collection config, the frame encoding).
        shard_episodes: episodes per shard.
    """

    def __init__(self, root: str | Path, meta: dict[str, Any], shard_episodes: int = 8) -> None:
        self.root = Path(root)
        self.root.mkdir(parents=True, exist_ok=True)
        self.shard_episodes = shard_episodes
        meta_path = self.root / META_FILE
        if meta_path.is_file():
            old = json.loads(meta_path.read_text())
            if old.get("format_version") != FORMAT_VERSION:
                raise ValueError(f"{self.root}: dataset format {old.get('format_version')}, expected {FORMAT_VERSION}")
        else:
            meta_path.write_text(json.dumps({"format_version": FORMAT_VERSION, **meta}, indent=2) + "\n")
        self._remove_orphans()
        self.finished = finished_episodes(self.root)
        self._next = len(_shard_files(self.root, "episodes"))
        self._buffer: list[EpisodeData] = []

    def _remove_orphans(self) -> None:
        """Delete step / QA files of shards that never got their episodes file, and temporary files."""
        committed = {p.name.split("-")[1] for p in _shard_files(self.root, "episodes")}
        for kind in ("steps", "qa"):
            for p in _shard_files(self.root, kind):
                if p.name.split("-")[1] not in committed:
                    p.unlink()
        for p in self.root.glob("*.parquet.tmp"):
            p.unlink()

    def add(self, data: EpisodeData) -> None:
        """Buffer one episode; write a shard once ``shard_episodes`` are buffered."""
        self._buffer.append(data)
        if len(self._buffer) >= self.shard_episodes:
            self.flush()

    def flush(self) -> None:
        """Write the buffered episodes as one committed shard (nothing when the buffer is empty)."""
        import pyarrow as pa

        if not self._buffer:
            return
        steps_schema, qa_schema, ep_schema = _schemas()
        tag = f"{self._next:05d}"
        steps = [row for d in self._buffer for row in d.steps]
        qa = [row for d in self._buffer for row in d.qa]
        _write_atomic(pa.Table.from_pylist(steps, schema=steps_schema), self.root / f"steps-{tag}.parquet")
        _write_atomic(pa.Table.from_pylist(qa, schema=qa_schema), self.root / f"qa-{tag}.parquet")
        eps = [d.episode for d in self._buffer]
        _write_atomic(pa.Table.from_pylist(eps, schema=ep_schema), self.root / f"episodes-{tag}.parquet")
        self.finished |= {e["episode"] for e in eps}
        self._next += 1
        self._buffer = []


def finished_episodes(root: str | Path) -> set[str]:
    """Keys of the episodes in committed shards."""
    import pyarrow.parquet as pq

    keys: set[str] = set()
    for p in _shard_files(Path(root), "episodes"):
        keys |= set(pq.read_table(p, columns=["episode"]).column("episode").to_pylist())
    return keys


def read_table(root: str | Path, kind: str, columns: Iterable[str] | None = None):
    """All committed shards of ``kind`` (``steps``, ``qa``, ``episodes``) as one pyarrow Table, in shard order."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    root = Path(root)
    committed = {p.name.split("-")[1] for p in _shard_files(root, "episodes")}
    files = [p for p in _shard_files(root, kind) if p.name.split("-")[1] in committed]
    schema = dict(zip(("steps", "qa", "episodes"), _schemas(), strict=True))[kind]
    cols = list(columns) if columns is not None else None
    if not files:
        empty = schema if cols is None else pa.schema([schema.field(c) for c in cols])
        return empty.empty_table()
    return pa.concat_tables([pq.read_table(p, columns=cols) for p in files])


def read_meta(root: str | Path) -> dict[str, Any]:
    """The dataset's ``dataset.json``."""
    path = Path(root) / META_FILE
    if not path.is_file():
        raise FileNotFoundError(f"{root}: no {META_FILE}; not a NavFoM Lab dataset")
    return json.loads(path.read_text())


def encode_image(rgb, fmt: str = "jpeg", quality: int = 90) -> bytes:
    """uint8 ``(H, W, 3)`` -> JPEG / PNG bytes."""
    import io

    from PIL import Image

    buf = io.BytesIO()
    if fmt == "png":
        Image.fromarray(rgb).save(buf, format="PNG")
    else:
        Image.fromarray(rgb).save(buf, format="JPEG", quality=quality)
    return buf.getvalue()


def decode_image(data: bytes):
    """JPEG / PNG bytes -> uint8 ``(H, W, 3)``."""
    import io

    import numpy as np
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"))
