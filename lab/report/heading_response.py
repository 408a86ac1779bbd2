"""How a driving policy's plans answer the car's heading: the slope of the plan's lateral offset on the heading.

A car whose heading drifts 0.05 rad off its lane must plan back toward it, or it leaves the road within seconds
at highway speed. The expert's plans do (on the highway, about -35 m of lateral offset at the plan's last
waypoint per radian of heading: a car pointing left plans to the right of where it points). A policy whose plans
point straight ahead of the car whatever its heading has a slope near 0. The figure is a least-squares slope over
every plan of every episode of a cell, read from the episode files (``plans``, ``executed``, ``t``,
``request_t_obs``), beside the correlation and the number of plans:

    .venv/bin/python scripts/heading_response.py RUN_DIR [RUN_DIR ...]

The heading is the car's yaw against the road's direction, which is the world x axis on the highway scenes;
on curved roads (the roundabout) the figure mixes the road's turn into the heading and is not meaningful.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lab.report.load import CellData, load_run


@dataclass(frozen=True)
class HeadingResponse:
    """Slope [m/rad] of the last waypoint's lateral offset (body frame, left +) on the heading [rad]."""

    slope: float
    correlation: float
    plans: int


def plan_offsets(data: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Per plan of one episode: the car's heading when the plan's observation was taken [rad], wrapped to
    (-pi, pi], and the lateral offset of the plan's last waypoint in the car's frame then [m]."""
    plans, executed = np.asarray(data["plans"], float), np.asarray(data["executed"], float)
    t, t_obs = np.asarray(data["t"], float), np.asarray(data["request_t_obs"], float)
    n = min(len(plans), len(t_obs))
    if n == 0 or len(executed) == 0:
        return np.zeros(0), np.zeros(0)
    k = np.minimum(np.searchsorted(t, t_obs[:n]), len(executed) - 1)
    x, y, yaw = executed[k, 0], executed[k, 1], executed[k, 3]
    dx, dy = plans[:n, -1, 0] - x, plans[:n, -1, 1] - y
    lateral = -np.sin(yaw) * dx + np.cos(yaw) * dy
    heading = np.angle(np.exp(1j * yaw))
    keep = np.isfinite(lateral) & np.isfinite(heading)
    return heading[keep], lateral[keep]


def heading_response(episodes: list[dict[str, np.ndarray]]) -> HeadingResponse:
    """The slope over every plan of ``episodes`` (NaN with fewer than 3 plans or a heading that never varies)."""
    pairs = [plan_offsets(e) for e in episodes]
    heading = np.concatenate([h for h, _ in pairs]) if pairs else np.zeros(0)
    lateral = np.concatenate([lat for _, lat in pairs]) if pairs else np.zeros(0)
    if len(heading) < 3 or np.ptp(heading) < 1e-9:
        return HeadingResponse(float("nan"), float("nan"), len(heading))
    slope = float(np.polyfit(heading, lateral, 1)[0])
    corr = float(np.corrcoef(heading, lateral)[0, 1]) if np.ptp(lateral) > 0 else 0.0
    return HeadingResponse(slope, corr, len(heading))


def cell_response(cell: CellData) -> HeadingResponse:
    """The heading response of one cell's episodes (episodes without readable arrays are left out)."""
    episodes = [cell.npz(int(r["episode"])) for r in cell.rows]
    return heading_response([e for e in episodes if e is not None and "request_t_obs" in e])


def run_table(run_dir: str | Path) -> list[tuple[str, HeadingResponse]]:
    """(cell label, response) per cell of a run directory."""
    return [(cell.label, cell_response(cell)) for cell in load_run(run_dir).cells]
