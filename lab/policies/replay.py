"""Replaying recorded plans: the same waypoint predictions, executed by any body.

The recording format (``.npz``, written by :func:`write_replay`):

- ``plans`` float ``(K, 8, 4)``: every plan, ``(x, y, z, yaw)`` [m, rad] in the body frame of its observation;
- ``t`` float ``(K,)``: observation time of each plan [s];
- ``valid`` bool ``(4,)``: the columns the source body used;
- ``family`` str: the source's embodiment family (``indoor``, ``uav``, ``car``);
- ``source`` str: free text naming where the plans came from.

:class:`ReplayPolicy` answers its ``k``-th call with plan ``k`` (one per planning tick, whatever the time: a
body that falls behind gets the next plan from where it is), then the stop plan. Columns the body does not use
are dropped (a UAV replaying a ground recording holds its altitude: ``z = 0`` in the body frame). With
``scale: alpha`` each column is rescaled by ``alpha_task(body) / alpha_task(source)``, what NavFoM's normalised
output would mean on the other body; ``metric`` (the default) plays the metres as recorded. With ``on_end:
finish`` the body first finishes the last plan (its waypoints still ahead, re-expressed from where the body
is at each tick) until its final waypoint is within ``finish_tolerance``, so the time to complete differs by
body; ``stop`` ends at the last tick.

Two ways to record: :class:`ReplayRecorder` wraps a policy during an episode (``run_episode(...,
wrap_policy=ReplayRecorder.wrap)``) and keeps its body-frame plans exactly; :func:`recording_from_episode` turns a
finished run's per-episode npz (world-frame ``plans``, ``lab.results.artifacts``) back into body frames with the
executed pose at each observation time. ``python -m lab.policies.replay EPISODE.npz OUT.npz`` does the latter.
"""

from __future__ import annotations

import argparse
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from lab.policies.config import ReplayPolicyConfig
from lab.policies.wrapper import PolicyWrapper
from lab.protocols import Policy
from lab.types import ALPHA_TASK, NUM_WAYPOINTS, VALID_DIMS, Family, Observation, Pose, Rig, Waypoints


@dataclass(frozen=True)
class Recording:
    """A recorded sequence of plans (module docstring)."""

    plans: np.ndarray  # (K, 8, 4) body frame [m, rad]
    t: np.ndarray  # (K,) [s]
    valid: tuple[bool, bool, bool, bool]
    family: Family
    source: str = ""

    def __post_init__(self) -> None:
        plans = np.asarray(self.plans, dtype=float)
        if plans.ndim != 3 or plans.shape[1:] != (NUM_WAYPOINTS, 4):
            raise ValueError(f"plans must have shape (K, {NUM_WAYPOINTS}, 4), got {plans.shape}")
        if len(self.t) != len(plans):
            raise ValueError(f"{len(plans)} plans but {len(self.t)} times")


def write_replay(path: str | Path, rec: Recording) -> Path:
    """Write ``rec`` as a replay file; returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("wb") as fh:  # a file object: numpy would otherwise append .npz to a name without it
        np.savez_compressed(
            fh,
            plans=np.asarray(rec.plans, dtype=float),
            t=np.asarray(rec.t, dtype=float),
            valid=np.asarray(rec.valid, dtype=bool),
            family=np.asarray(str(rec.family.value)),
            source=np.asarray(rec.source),
        )
    return path


MAX_REPLAY_BYTES = 64 * 2**20  # a replay of an hour at 2 Hz is ~0.3 MB: anything this large is not one


def read_replay(path: str | Path) -> Recording:
    """Read a replay file.

    Raises:
        ValueError: one line saying why ``path`` is not a replay file (not an ``.npz``, arrays missing or of
            the wrong shape, non-finite plans or times, times not increasing, an unknown family).
    """
    path = Path(path)
    if path.stat().st_size > MAX_REPLAY_BYTES:
        raise ValueError(f"{path.name}: {path.stat().st_size} bytes is too large for a replay file")
    try:
        with np.load(path, allow_pickle=False) as z:
            arrays = {k: z[k] for k in ("plans", "t", "valid", "family", "source") if k in z.files}
    except (OSError, EOFError, ValueError, zipfile.BadZipFile, KeyError, TypeError) as exc:
        raise ValueError(f"{path.name}: not a replay file (not an .npz of arrays: {type(exc).__name__})") from None
    missing = [k for k in ("plans", "t", "valid", "family") if k not in arrays]
    if missing:
        raise ValueError(f"{path.name}: not a replay file (no {missing[0]!r} array)")
    try:
        plans, t = np.asarray(arrays["plans"], dtype=float), np.asarray(arrays["t"], dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{path.name}: plans and t must be numeric arrays") from None
    valid, family, source = arrays["valid"], str(arrays["family"]), str(arrays.get("source", ""))
    if t.ndim != 1 or valid.shape != (4,):
        raise ValueError(f"{path.name}: not a replay file (t must be (K,), valid (4,))")
    if not (np.isfinite(plans).all() and np.isfinite(t).all()):
        raise ValueError(f"{path.name}: plans and times must be finite")
    if len(t) > 1 and not (np.diff(t) > 0).all():
        raise ValueError(f"{path.name}: plan times must increase")
    if family not in {f.value for f in Family}:
        raise ValueError(f"{path.name}: unknown family {family[:40]!r}")
    return Recording(plans, t, tuple(bool(v) for v in valid), Family(family), source)


def recording_from_episode(npz: str | Path, family: Family | str | None = None) -> Recording:
    """The body-frame plans of a finished episode's npz (``lab.results.artifacts.save_trajectories``).

    Each world-frame plan goes back into the body frame of the executed pose at its observation time (the
    requests that were answered, in order). ``family`` defaults to the run's ``config.yaml`` robot, else indoor.
    """
    npz = Path(npz)
    with np.load(npz) as z:
        plans, t, executed = z["plans"], z["t"], z["executed"]
        t_obs = z["request_t_obs"] if "request_t_obs" in z else t[:: max(len(t) // max(len(plans), 1), 1)]
        if "request_arrival_t" in z:
            answered = np.isfinite(z["request_arrival_t"]) & ~z["request_lost"].astype(bool)
            t_obs = t_obs[answered]
    t_obs = np.asarray(t_obs[: len(plans)], dtype=float)
    body = np.empty_like(plans)
    for k, (plan, tk) in enumerate(zip(plans, t_obs, strict=True)):
        x, y, zz, yaw = executed[int(np.argmin(np.abs(t - tk)))]
        body[k] = Pose(x, y, zz, yaw).to_body(plan)
    fam = Family(family) if family is not None else _family_of_run(npz)
    return Recording(body, t_obs, VALID_DIMS[fam], fam, f"episode {npz}")


def _family_of_run(npz: Path) -> Family:
    """The family of the run an episode npz belongs to (``<run>/episodes/N.npz`` next to ``<run>/config.yaml``)."""
    import yaml

    for cfg in (npz.parent.parent / "config.yaml", npz.parent / "config.yaml"):
        if cfg.is_file():
            kind = (yaml.safe_load(cfg.read_text()) or {}).get("robot", {}).get("type", "wheeled")
            return {"uav": Family.UAV, "car": Family.CAR}.get(kind, Family.INDOOR)
    return Family.INDOOR


class ReplayRecorder(PolicyWrapper):
    """Wraps a policy for one episode and keeps every plan it returns, body frame, exactly.

    Use ``run_episode(cfg, i, wrap_policy=recorder.wrap)``, then :meth:`recording`.
    """

    def __init__(self, source: str = "") -> None:
        super().__init__(None)
        self.source = source
        self.family = Family.INDOOR
        self._plans: list[np.ndarray] = []
        self._t: list[float] = []
        self._valid: tuple[bool, bool, bool, bool] = VALID_DIMS[Family.INDOOR]

    def wrap(self, policy: Any, *, robot: Any, **_: Any) -> ReplayRecorder:
        """The ``wrap_policy`` hook of ``run_episode``."""
        self.policy, self.family, self._valid = policy, robot.family, VALID_DIMS[robot.family]
        return self

    def reset(self, *args: Any, **kwargs: Any) -> None:
        self._plans, self._t = [], []
        self.policy.reset(*args, **kwargs)

    def act(self, observation: Observation) -> Waypoints:
        plan = self.policy.act(observation)
        self._plans.append(np.array(plan.points))
        self._t.append(plan.t_obs)
        return plan

    def recording(self) -> Recording:
        """What was recorded, the final stop plan (the episode's end) left out."""
        plans, t = list(self._plans), list(self._t)
        if plans and not np.any(np.abs(plans[-1][:, np.asarray(self._valid)]) >= 1e-3):
            plans, t = plans[:-1], t[:-1]
        arr = np.asarray(plans, dtype=float).reshape(-1, NUM_WAYPOINTS, 4)
        return Recording(arr, np.asarray(t, dtype=float), self._valid, self.family, self.source)


class ReplayPolicy(Policy):
    """Plays a recording back, one plan per call (module docstring)."""

    def __init__(self, cfg: ReplayPolicyConfig, family: Family, seed: int) -> None:
        self.family = family
        self.recording = read_replay(cfg.file)
        plans = self.recording.plans
        if cfg.scale == "alpha":
            ratio = np.asarray(ALPHA_TASK[family]) / np.asarray(ALPHA_TASK[self.recording.family])
            plans = plans * ratio
        self.plans = plans
        self.cfg = cfg
        self.index = 0
        self._last: np.ndarray | None = None  # the last plan in the odometry frame, (8, 4), for on_end: finish

    def reset(self, instruction: str, rig: Rig, oracle: Any = None) -> None:
        """Start from the first plan."""
        self.index, self._last = 0, None

    def act(self, observation: Observation) -> Waypoints:
        valid = VALID_DIMS[self.family]
        k, self.index = self.index, self.index + 1
        if k < len(self.plans):
            plan = Waypoints(self.plans[k], valid, observation.pose, observation.t)
            self._last = plan.world()
            return plan
        if self.cfg.on_end == "finish" and self._last is not None and k < len(self.plans) + self.cfg.finish_ticks:
            ahead = self._ahead(observation.pose)
            if ahead is not None:
                return Waypoints(ahead, valid, observation.pose, observation.t)
        return Waypoints.stop(valid, observation.pose, observation.t)

    def _ahead(self, pose: Pose) -> np.ndarray | None:
        """The last plan's waypoints beyond the nearest one, body frame, padded with the final one; None once the
        final waypoint is within ``finish_tolerance``."""
        body = pose.to_body(self._last)
        dims = 3 if VALID_DIMS[self.family][2] else 2
        dist = np.linalg.norm(body[:, :dims], axis=1)
        if dist[-1] < self.cfg.finish_tolerance:
            return None
        first = min(int(np.argmin(dist)) + 1, NUM_WAYPOINTS - 1)
        rows = body[first:]
        return np.vstack([rows, np.repeat(rows[-1:], NUM_WAYPOINTS - len(rows), axis=0)])


def main(argv: list[str] | None = None) -> int:
    """``python -m lab.policies.replay EPISODE.npz OUT.npz [--family F]``: a replay file from a run's episode."""
    ap = argparse.ArgumentParser(description=main.__doc__)
    ap.add_argument("episode", help="a run's episodes/NNNNN.npz")
    ap.add_argument("out", help="replay file to write (.npz)")
    ap.add_argument("--family", choices=[f.value for f in Family], default=None, help="default: the run's robot")
    args = ap.parse_args(argv)
    rec = recording_from_episode(args.episode, args.family)
    print(f"{write_replay(args.out, rec)}: {len(rec.plans)} plans, family {rec.family.value}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
