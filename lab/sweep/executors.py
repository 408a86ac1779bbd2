"""Where episodes run: in this process, a local process pool, or Ray. Each yields results as they finish.

Every episode the lab runs goes through here: a single run (``navlab run``: the serial executor), a sweep
and a study (any executor), and a data collection (serial or pool, in job order: :func:`map_jobs`). Every
executor takes the same task list ``[(cfg, cell, episode), ...]`` and yields one
:class:`~lab.sweep.task.EpisodeResult` per task in completion order; the caller (the driver) writes each one
before asking for the next, which is what makes a killed sweep resumable without duplicates.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from typing import Any, Literal, TypeVar

from lab.config import ExperimentConfig
from lab.sweep.task import EpisodeResult, init_worker, run_task

Task = tuple[ExperimentConfig, int, int]  # (cell config, cell index, episode index)
ExecutorName = Literal["serial", "pool", "ray"]
J = TypeVar("J")
R = TypeVar("R")


class SweepTaskError(RuntimeError):
    """A task raised instead of returning an outcome (a bug: episodes turn failures into outcomes)."""


def default_workers() -> int:
    """Worker processes of the pool (and CPUs of a local Ray): every core of this machine."""
    return os.cpu_count() or 1


def stream(
    tasks: list[Task], executor: ExecutorName = "pool", workers: int | None = None, address: str | None = None
) -> Iterator[EpisodeResult]:
    """Run ``tasks`` on ``executor`` and yield their results as they finish.

    Args:
        tasks: ``(cfg, cell, episode)`` triples.
        executor: ``serial`` (this process, in order), ``pool`` (``workers`` spawned processes) or ``ray`` (one
            Ray task per episode on the cluster at ``address``, or on a local Ray with ``workers`` CPUs).
        workers: pool size / local Ray CPUs (default: every core).
        address: Ray cluster address (``host:port`` of a cluster this machine belongs to, or ``ray://host:port``
            for Ray Client); ``None`` starts a local Ray unless one is already initialised in this process.
    """
    if not tasks:
        return iter(())
    if executor == "ray":
        return _ray(tasks, workers or default_workers(), address)
    if executor not in ("serial", "pool"):
        raise ValueError(f"unknown executor {executor!r} (expected serial, pool or ray)")
    return map_jobs(_run_task, tasks, executor, workers, label=lambda t: f"cell {t[1]} episode {t[2]}")


def _run_task(task: Task) -> EpisodeResult:
    """:func:`run_task` of one ``(cfg, cell, episode)`` triple (a picklable top-level function)."""
    return run_task(*task)


def map_jobs(
    fn: Callable[[J], R],
    jobs: list[J],
    executor: Literal["serial", "pool"] = "pool",
    workers: int | None = None,
    ordered: bool = False,
    label: Callable[[J], str] = str,
) -> Iterator[R]:
    """``fn(job)`` for every job, in this process (``serial``) or on ``workers`` spawned processes (``pool``).

    Results come in completion order, or in job order with ``ordered`` (a dataset's shards must not depend on
    which worker finished first). ``fn`` must be a top-level function and the jobs picklable.

    Raises:
        SweepTaskError: a job raised (named by ``label(job)``).
    """
    if executor == "serial" or (workers or default_workers()) <= 1 or len(jobs) <= 1:
        return (fn(job) for job in jobs)
    return _pool(fn, jobs, workers or default_workers(), ordered, label)


def _pool(fn: Callable[[Any], Any], jobs: list[Any], workers: int, ordered: bool, label) -> Iterator[Any]:
    import multiprocessing as mp
    from collections import deque
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    # spawn, not fork: PyBullet, Drake and torch hold threads and GPU/GL state that a forked child inherits
    # broken; each worker imports them afresh.
    n = min(workers, len(jobs))
    pool = ProcessPoolExecutor(max_workers=n, mp_context=mp.get_context("spawn"), initializer=init_worker)
    try:
        # Submit a bounded window (2 per worker): results are written as they come and the queue stays short,
        # so an interrupted run has few jobs in flight.
        window = 2 * n
        queue = deque(enumerate(jobs))
        pending: dict = {}
        finished: dict[int, Any] = {}
        next_out = 0
        while queue or pending:
            while queue and len(pending) < window:
                i, job = queue.popleft()
                pending[pool.submit(fn, job)] = (i, job)
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for fut in done:
                i, job = pending.pop(fut)
                exc = fut.exception()
                if exc is not None:
                    raise SweepTaskError(f"{label(job)}: {type(exc).__name__}: {exc}") from exc
                if not ordered:
                    yield fut.result()
                else:
                    finished[i] = fut.result()
            while next_out in finished:
                yield finished.pop(next_out)
                next_out += 1
    finally:
        pool.shutdown(wait=False, cancel_futures=True)


def _ray(tasks: list[Task], workers: int, address: str | None) -> Iterator[EpisodeResult]:
    import ray

    started = not ray.is_initialized()
    if started:
        common = {"logging_level": "ERROR", "log_to_driver": False, "configure_logging": True}
        if address and address.startswith("ray://"):  # Ray Client forwards extra kwargs to the server's init
            ray.init(address=address)
        elif address:
            ray.init(address=address, **common)
        else:
            ray.init(num_cpus=workers, include_dashboard=False, **common)
    try:
        # Episodes are deterministic, so re-running one whose worker or node died (a system failure; task
        # exceptions are not retried) stores the same row.
        remote = ray.remote(num_cpus=1, max_retries=2)(run_task)
        configs: dict[int, object] = {}  # one object-store copy of each cell's config, not one per episode
        refs = {}
        for cfg, cell, episode in tasks:
            if cell not in configs:
                configs[cell] = ray.put(cfg)
            refs[remote.remote(configs[cell], cell, episode)] = (cell, episode)
        while refs:
            done, _ = ray.wait(list(refs), num_returns=1)
            for ref in done:
                cell, episode = refs.pop(ref)
                try:
                    result = ray.get(ref)
                except ray.exceptions.RayError as exc:
                    raise SweepTaskError(f"cell {cell} episode {episode}: {exc}") from exc
                yield result
    finally:
        if started:
            ray.shutdown()
