"""A sweep SIGKILLed mid-run and run again ends with every (cell, episode) stored exactly once."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import psutil
import yaml

from tests.lab.sweep.conftest import fast_raw

NAVLAB = Path(sys.executable).with_name("navlab")


def _count(db: Path) -> int:
    if not db.is_file():
        return 0
    try:
        with sqlite3.connect(db, timeout=1.0) as con:
            return con.execute("SELECT COUNT(*) FROM episodes").fetchone()[0]
    except sqlite3.OperationalError:  # the table is not created yet
        return 0


def test_sigkill_then_resume_has_no_lost_and_no_duplicated_rows(tmp_path):
    exp = tmp_path / "s.yaml"
    exp.write_text(yaml.safe_dump(fast_raw(episodes=3)))  # 2 cells x 3 episodes
    out = tmp_path / "runs"
    cmd = [str(NAVLAB), "sweep", str(exp), "--workers", "2", "--quiet", "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    workers: list[psutil.Process] = []
    try:
        deadline = time.monotonic() + 90
        db = None
        while time.monotonic() < deadline and proc.poll() is None:
            found = list(out.glob("*/results.db"))
            if found and _count(found[0]) >= 1:
                db = found[0]
                break
            time.sleep(0.02)
        assert db is not None, f"no row appeared: {proc.communicate(timeout=5)}"
        workers = psutil.Process(proc.pid).children(recursive=True)
        os.kill(proc.pid, signal.SIGKILL)  # the driver only: its pool workers must notice and exit by themselves
        proc.wait(10)
        at_kill = _count(db)
        assert 1 <= at_kill < 6, at_kill  # killed mid-sweep, not after it
        _, alive = psutil.wait_procs(workers, timeout=15)
        assert not alive, f"orphaned workers: {alive}"
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        for p in workers:  # only if the assertion above failed
            if p.is_running():
                p.kill()
    loud = [c for c in cmd if c != "--quiet"]  # the rerun prints its "resuming" line
    rerun = subprocess.run(loud, capture_output=True, text=True, timeout=120)
    assert rerun.returncode == 0, rerun.stderr
    assert f"resuming: {at_kill} episode(s)" in rerun.stdout
    with sqlite3.connect(db) as con:
        rows = con.execute("SELECT cell, episode FROM episodes ORDER BY cell, episode").fetchall()
    assert rows == [(c, e) for c in (0, 1) for e in range(3)]
    for c in (0, 1):
        assert len(list((db.parent / "cells" / f"{c:04d}" / "episodes").glob("*.npz"))) == 3
