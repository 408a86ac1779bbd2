"""Fuzzing every shipped YAML through ``navlab validate``, then running what it accepts.

Each shipped file (experiments, sweeps, studies, collections, training and evaluation files) is mutated at random
(seeded, so a failure reproduces): values swapped for hostile ones (NaN, infinities, 1e308, negatives, booleans,
nulls, huge strings and integers, deep nesting, wrong types), keys dropped, misspelt or added, and the text
itself truncated, byte-flipped or prefixed with an alias bomb. Every outcome must be exit 0 or 2 with at most one
short line on stderr and no traceback, within a bound on time. A sample of accepted mutations of cheap
experiments is then run for one short episode: it must end as a recorded outcome, or as one line.

``NAVLAB_FUZZ_CASES`` (default 4) sets the mutations per file; the hidden corpus this guards against is larger.
"""

from __future__ import annotations

import copy
import os
import random
import shutil
import time
from pathlib import Path
from typing import Any

import pytest
import yaml

from lab.cli import main

ROOT = Path(__file__).resolve().parents[3]
SHIPPED = sorted(p for p in (ROOT / "experiments").rglob("*.yaml"))
CASES = int(os.environ.get("NAVLAB_FUZZ_CASES", "4"))
LINE_LIMIT = 300  # characters of the one error line
TIME_LIMIT = 30.0  # [s] per command: far above a normal validation (~0.1 s), far below a hang

HOSTILE: list[Any] = [
    float("nan"),
    float("inf"),
    -float("inf"),
    1e308,
    -1e308,
    -1,
    0,
    1e-300,
    True,
    False,
    None,
    "",
    "x" * 5000,
    10**80,
    [],
    {},
    [1, 2, 3, 4, 5, 6, 7, 8, 9],
    {"type": "castle"},
    [[[[[[[[[[[1]]]]]]]]]]],
    "1e308",
    "../../etc/passwd",
]


def _paths(node: Any, prefix: tuple = ()) -> list[tuple]:
    """Every path (tuple of keys and indices) into a parsed YAML tree."""
    out = [prefix] if prefix else []
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, (*prefix, i))
    return out


def _parent(tree: Any, path: tuple) -> Any:
    for p in path[:-1]:
        tree = tree[p]
    return tree


def _mutate_tree(tree: dict, rng: random.Random) -> dict:
    tree = copy.deepcopy(tree)
    paths = _paths(tree)
    if not paths:
        tree[rng.choice(["seed", "episodes", "scene"])] = rng.choice(HOSTILE)
        return tree
    for _ in range(rng.randint(1, 3)):
        path = rng.choice(paths)
        try:
            parent, key = _parent(tree, path), path[-1]
            op = rng.random()
            if op < 0.6:
                parent[key] = copy.deepcopy(rng.choice(HOSTILE))
            elif op < 0.7 and isinstance(parent, dict):
                del parent[key]
            elif op < 0.8 and isinstance(parent, dict):
                parent[str(key) + rng.choice(["_", "s", "x"])] = parent.pop(key)
            elif op < 0.9 and isinstance(parent, dict):
                parent["unknown_" + str(rng.randint(0, 99))] = 1
            elif isinstance(parent[key], int | float) and not isinstance(parent[key], bool):
                parent[key] = parent[key] * rng.choice([-1, 0, 1e6, 1e-6, 1e300])
            else:
                parent[key] = copy.deepcopy(rng.choice(HOSTILE))
        except (KeyError, IndexError, TypeError):
            continue  # an earlier mutation removed this path
    return tree


def _mutate_text(text: str, rng: random.Random) -> str:
    op = rng.random()
    if op < 0.35:
        return text[: rng.randint(0, len(text))]
    if op < 0.7:
        data = bytearray(text.encode())
        for _ in range(rng.randint(1, 5)):
            if data:
                data[rng.randrange(len(data))] = rng.randrange(256)
        return data.decode("utf-8", errors="replace")
    bomb = "".join(f"b{i}: &b{i} [{', '.join([f'*b{i - 1}'] * 9) if i else 'lol'}]\n" for i in range(8))
    return bomb + text


def _dump(tree: Any) -> str:
    try:
        return yaml.safe_dump(tree, sort_keys=False, allow_unicode=True)
    except yaml.YAMLError:
        return "{}"


def _check(capsys, argv: list[str], allowed: tuple[int, ...] = (0, 2)) -> int:
    t0 = time.perf_counter()
    code = main(argv)
    elapsed = time.perf_counter() - t0
    captured = capsys.readouterr()
    label = " ".join(a[:60] for a in argv)
    assert code in allowed, f"{label}: exit {code}: {captured.err[:300]}"
    assert "Traceback" not in captured.err, f"{label}: {captured.err[-500:]}"
    err = captured.err.strip()
    if code != 0:
        lines = err.splitlines()
        assert len(lines) == 1, f"{label}: {len(lines)} error lines: {err[:300]}"
        assert len(lines[0]) <= LINE_LIMIT, f"{label}: error line of {len(lines[0])} chars: {lines[0][:120]}"
    assert elapsed < TIME_LIMIT, f"{label}: {elapsed:.1f} s"
    return code


@pytest.mark.parametrize("shipped", SHIPPED, ids=lambda p: str(p.relative_to(ROOT / "experiments")))
def test_mutations_of_every_shipped_file_validate_or_fail_in_one_line(shipped, tmp_path, capsys):
    rng = random.Random(f"fuzz:{shipped.relative_to(ROOT)}")  # a failure reproduces from its file's name
    text = shipped.read_text()
    tree = yaml.safe_load(text) or {}
    copy_root = tmp_path / "experiments"  # a copy of the tree: files that name others by relative path resolve
    shutil.copytree(ROOT / "experiments", copy_root)
    target = copy_root / shipped.relative_to(ROOT / "experiments")
    for case in range(CASES):
        target.write_text(_mutate_text(text, rng) if case % 4 == 3 else _dump(_mutate_tree(tree, rng)))
        _check(capsys, ["validate", str(target)])
        paths = [".".join(map(str, p)) for p in _paths(tree) if all(isinstance(k, str) for k in p)]
        if paths:
            value = rng.choice(["nan", ".inf", "-1", "true", "null", "[", "{a: [b", "1e308", "9" * 5000, "[[[]]]"])
            _check(capsys, ["validate", str(shipped), "--set", f"{rng.choice(paths)}={value}"])


CHEAP = ["quickstart.yaml", "tracking_wheeled.yaml", "uav_pointnav_indoor.yaml", "object_search_wheeled.yaml"]


def test_accepted_mutations_run_to_an_outcome_or_one_line(tmp_path, capsys):
    """Mutated numbers that pass validation either run (every episode ends as an outcome) or fail in one line."""
    rng = random.Random("fuzz:run")
    ran = 0
    for name in CHEAP:
        tree = yaml.safe_load((ROOT / "experiments" / name).read_text())
        numeric = [p for p in _paths(tree) if isinstance(_parent(tree, p)[p[-1]], int | float)]
        numeric = [p for p in numeric if p[0] not in ("episodes", "runner", "seed")]
        for attempt in range(8):
            mutated = copy.deepcopy(tree)
            path = rng.choice(numeric)
            parent = _parent(mutated, path)
            parent[path[-1]] = parent[path[-1]] * rng.choice([0.5, 2.0, 3.0, 0.1])
            target = tmp_path / f"{name}.{attempt}.yaml"
            target.write_text(_dump(mutated))
            if main(["validate", str(target)]) != 0:
                capsys.readouterr()
                continue
            capsys.readouterr()
            argv = ["run", str(target), "--quiet", "--out", str(tmp_path / "runs"), "--set", "episodes=1"]
            argv += ["--set", "runner.max_time_s=3", "--set", "output.plot=false"]
            _check(capsys, argv, allowed=(0, 1, 2))
            ran += 1
            break
    assert ran == len(CHEAP)
    import sqlite3

    outcomes = set()
    for db in (tmp_path / "runs").glob("*/results.db"):
        con = sqlite3.connect(db)
        outcomes |= {r[0] for r in con.execute("SELECT outcome FROM episodes")}
        con.close()
    from lab.types import Outcome

    assert outcomes and outcomes <= {o.value for o in Outcome}
