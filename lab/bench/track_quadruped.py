"""``navlab bench track --robot quadruped``: the legged stack at both fidelities on the same references.

The 50 Hz ``twist_tracker`` drives the template (reduced-order Drake LeafSystem) and the multibody A1 (Drake
MultibodyPlant walked by the trot controller) along:

- a straight walk at 0.5 m/s for 10 s (``lab.testing.line``, 5 m, plus the 2 s speed ramps), whose cruise
  speed error is checked (<= 10 %);
- one lap of a 2 m radius circle at 0.5 m/s (RMSE checked, <= 15 cm on the multibody body);
- ``n`` random indoor-scale plans (normalised points uniform in ``[-1, 1]``, forward, sorted by x, times
  ``ALPHA_TASK[INDOOR]``), each timed by :func:`lab.timing.parameterize` from rest under the body's limits.

Figures per fidelity: position and yaw RMSE, falls, real-time factor; and the template's error against the
multibody body: the distance between the two executed paths on the same reference, and the difference of
their tracking errors (what a sweep on the template misses).
"""

from __future__ import annotations

import math

import numpy as np

from lab.bench.plans import random_plans as plans_for
from lab.testing import circle, line, make_robot, track
from lab.timing import parameterize
from lab.types import Family, Pose, RobotState, Waypoints

FIDELITIES = ("template", "multibody")
LINE_SPEED = 0.5  # [m/s]
RAMP = 2.0  # [s] the references' speed-up and slow-down (lab.testing's default)
TARGETS = {"speed_error": 0.10, "circle_rmse_cm": 15.0, "rtf_multibody": 0.5, "rtf_template": 100.0}


def random_plans(n: int, seed: int = 0) -> list[Waypoints]:
    """``n`` random indoor plans from the origin, like the random policy's (forward, sorted by x)."""
    return plans_for(n, Family.INDOOR, Pose(), seed)


def _tracker():
    import controllers

    return controllers.make(controllers.default_config("twist_tracker"))


def cruise_speed(report) -> float:
    """Mean speed [m/s] of the executed path over the reference's cruise (between the two ramps)."""
    t, ex = report.t, report.executed
    a, b = np.searchsorted(t, RAMP), np.searchsorted(t, t[-1] - RAMP)
    return float(np.linalg.norm(ex[b, :2] - ex[a, :2]) / (t[b] - t[a]))


def _references(n: int, limits) -> dict[str, object]:
    refs: dict[str, object] = {
        "line 0.5 m/s, 10 s": line(LINE_SPEED * 10.0, LINE_SPEED),
        "circle r 2 m, 0.5 m/s": circle(2.0, 0.5),
    }
    rest = RobotState(0.0, Pose(), (0.0, 0.0, 0.0), 0.0)
    for k, plan in enumerate(random_plans(n)):
        refs[f"random {k}"] = parameterize(plan, rest, limits)
    return refs


def run(n: int = 20) -> dict:
    """Track every reference at both fidelities; per-reference reports and the summary rows."""
    reports: dict[str, dict[str, object]] = {f: {} for f in FIDELITIES}
    falls: dict[str, dict[str, bool]] = {f: {} for f in FIDELITIES}
    refs = None
    for fidelity in FIDELITIES:
        robot = make_robot("quadruped", fidelity=fidelity)
        try:
            # Both fidelities declare the same limits (the template's, fitted to the multibody body).
            refs = refs if refs is not None else _references(n, robot.limits)
            for name, ref in refs.items():
                reports[fidelity][name] = track(robot, _tracker(), ref, name=name)
                falls[fidelity][name] = robot.failure() is not None
        finally:
            robot.scene.close()
    return {"reports": reports, "falls": falls, "rows": _rows(reports, falls)}


def _group(name: str) -> str:
    return "random plans (median)" if name.startswith("random") else name


def _rows(reports: dict, falls: dict) -> list[dict]:
    rows = []
    names = list(reports["template"])
    for group in dict.fromkeys(_group(n) for n in names):
        members = [n for n in names if _group(n) == group]
        for fidelity in FIDELITIES:
            reps = [reports[fidelity][n] for n in members]
            row = {
                "fidelity": fidelity,
                "reference": group,
                "runs": len(reps),
                "rmse_cm": 100 * float(np.median([r.metrics.rmse_pos for r in reps])),
                "max_cm": 100 * float(np.max([r.metrics.max_pos for r in reps])),
                "yaw_rmse_deg": math.degrees(float(np.median([r.metrics.rmse_yaw for r in reps]))),
                "falls": sum(falls[fidelity][n] for n in members),
                "rtf": float(np.median([r.real_time_factor for r in reps])),
                "speed_error": float("nan"),
                "gap_cm": float("nan"),
            }
            if group.startswith("line"):
                row["speed_error"] = abs(cruise_speed(reps[0]) - LINE_SPEED) / LINE_SPEED
            if fidelity == "multibody":
                # The template's miss: how far its executed path runs from the multibody body's.
                gaps = []
                for n in members:
                    a, b = reports["template"][n].executed, reports["multibody"][n].executed
                    k = min(len(a), len(b))
                    gaps.append(float(np.sqrt(np.mean(np.sum((a[:k, :2] - b[:k, :2]) ** 2, axis=1)))))
                row["gap_cm"] = 100 * float(np.median(gaps))
            rows.append(row)
    return rows


def checks(rows: list[dict]) -> list[str]:
    """The issue's targets against the measured rows."""
    line_mb = next(r for r in rows if r["fidelity"] == "multibody" and r["reference"].startswith("line"))
    circ_mb = next(r for r in rows if r["fidelity"] == "multibody" and r["reference"].startswith("circle"))
    rtf_mb = min(r["rtf"] for r in rows if r["fidelity"] == "multibody")
    rtf_tp = min(r["rtf"] for r in rows if r["fidelity"] == "template")

    def ok(flag: bool) -> str:
        return "ok" if flag else "MISSED"

    return [
        f"multibody line: {line_mb['falls']} falls, speed error {100 * line_mb['speed_error']:.1f} % <= 10 % "
        f"{ok(line_mb['falls'] == 0 and line_mb['speed_error'] <= TARGETS['speed_error'])}",
        f"multibody circle RMSE {circ_mb['rmse_cm']:.1f} cm <= 15 cm {ok(circ_mb['rmse_cm'] <= 15.0)}",
        f"multibody slowest RTF {rtf_mb:.2f}x >= 0.5x {ok(rtf_mb >= TARGETS['rtf_multibody'])}",
        f"template slowest RTF {rtf_tp:.0f}x >= 100x {ok(rtf_tp >= TARGETS['rtf_template'])}",
    ]


def main(n: int = 20) -> None:
    """Print the table: per fidelity and reference, errors, falls, real-time factor, template gap."""
    from rich.console import Console
    from rich.table import Table

    out = run(n)
    table = Table(title="closed-loop tracking, quadruped (twist_tracker at 50 Hz), template vs multibody")
    cols = ("fidelity", "reference", "runs", "RMSE cm", "max cm", "yaw deg", "falls", "RTF", "speed err", "gap cm")
    for col in cols:
        table.add_column(col, justify="right")
    for r in out["rows"]:
        table.add_row(
            r["fidelity"],
            r["reference"],
            str(r["runs"]),
            f"{r['rmse_cm']:.2f}",
            f"{r['max_cm']:.2f}",
            f"{r['yaw_rmse_deg']:.2f}",
            str(r["falls"]),
            f"{r['rtf']:.2f}x" if r["rtf"] < 10 else f"{r['rtf']:.0f}x",
            "-" if math.isnan(r["speed_error"]) else f"{100 * r['speed_error']:.1f}%",
            "-" if math.isnan(r["gap_cm"]) else f"{r['gap_cm']:.2f}",
        )
    table.caption = (
        "gap: RMS distance between the template's and the multibody's executed paths on the same reference. "
        + "; ".join(checks(out["rows"]))
    )
    console = Console()
    if not console.is_terminal:
        console = Console(width=140)
    console.print(table)
