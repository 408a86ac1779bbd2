"""How the shipped protocol case files were drawn: ``python -m scenes.protocol.generate [--out DIR]``.

Each case is a fresh 5 x 5 m room furnished by the apartment's own placement rules (:mod:`scenes.indoor.placement`:
a living room's furniture, every piece reachable), then a task drawn with the lab's own samplers and frozen:

- ``vln``: a landmark and a goal object; the start at least ``VLN_MIN_START`` m (geodesic) from the goal; the
  route passes a point beside the landmark and ends next to the goal; the instruction names both.
- ``search``: a target object and a start from which it is out of the front camera's view
  (:class:`lab.tasks.object_search.ObjectSearchTask`'s sampler), at least ``SEARCH_MIN_START`` m from it.
- ``tracking``: three or four points people walk between, the person and the robot behind them
  (:class:`lab.tasks.tracking.TrackingTask`'s sampler), one or two distractors in other shirts.

A drawn case is kept only when its task builds for the widest ground body (``BODY_RADIUS``), so every case runs
on the wheeled robot and both quadrupeds. Everything follows from ``SEED``: rerunning writes the same files.

Training cases: ``--seed S --count N`` draws N cases of each kind the same way from another seed (the
multi-body recipe's demonstrations use ``TRAINING_SEED``), so a policy learns the protocol's kind of task without
ever seeing the 110 test cases; their ids carry the seed (``vln-s31000-0000``) and their header says what they are.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
import yaml

from lab.tasks.base import BodySpec, TaskSetupError
from scenes.indoor.furniture import PALETTE
from scenes.indoor.layout import generate_layout
from scenes.indoor.occupancy import layout_occupancy
from scenes.indoor.placement import place_furniture
from scenes.protocol.cases import KINDS, SHIPPED_DIR, Case, CaseFile, Kind, Obstacle, Person
from scenes.protocol.config import ProtocolSceneConfig

SEED = 20250  # the shipped test cases
TRAINING_SEED = 31000  # training cases of the multi-body recipe (python -m scenes.protocol.generate --seed 31000)
COUNTS: dict[Kind, int] = {"vln": 50, "search": 30, "tracking": 30}  # the paper's real-world protocol
ROOM = (5.0, 5.0)  # [m]
PIECES = (4, 6)  # furniture per room, inclusive
BODY_RADIUS = 0.45  # [m] every case must build for this body (the quadruped's disc is 0.40 m)
VLN_MIN_START = 2.5  # [m] start to goal object, geodesic
SEARCH_MIN_START = 2.0  # [m]
WALK_GAP = 2.1  # [m] between the points people walk between (a walker's leg is 2 m at least)
BESIDE = (0.55, 0.9)  # [m] from a landmark's footprint, where the route passes it
TRIES = 60
VLN_TEMPLATES = (
    "go past the {via} and stop next to the {goal}",
    "walk by the {via}, then stop at the {goal}",
    "pass the {via} and wait next to the {goal}",
    "go around the {via} and stop beside the {goal}",
    "head past the {via} and stop near the {goal}",
)


def _config() -> ProtocolSceneConfig:
    # not validated: the case file it would name is the one being written
    return ProtocolSceneConfig.model_construct(
        type="protocol", cases="vln", case=None, seed=None, wall_height=2.5, resolution=0.05, renderer="tiny"
    )


def _furnish(rng: np.random.Generator) -> list[Obstacle]:
    layout = generate_layout(rng, ROOM, 1, 1.0)
    walls = layout_occupancy(layout, 0.05)
    placed, _ = place_furniture(rng, layout, walls, int(rng.integers(PIECES[0], PIECES[1] + 1)))
    return [
        Obstacle(
            category=p.category,
            color=p.color,
            centre=(round(p.centre[0], 3), round(p.centre[1], 3)),
            yaw=round(float(p.yaw), 4),
            half=tuple(round(h, 3) for h in p.half),
        )
        for p in placed
    ]


def _scene(case: Case):
    from scenes.protocol.scene import ProtocolScene

    return ProtocolScene(_config(), 0, 0, case_file=CaseFile(kind=case.kind, room=ROOM, cases=[case]))


def _placeholder(kind: Kind, cid: str, seed: int, obstacles: list[Obstacle]) -> Case:
    """A case with only its furniture set (what the samplers need to see the room)."""
    extra: dict = {"target": 0}
    if kind == "vln":
        extra.update(via=0, route=[(0, 0)] * 3)
    if kind == "tracking":
        extra = {"person": Person(start=(0, 0), shirt="red"), "walk_points": [(0, 0)] * 2}
    return Case(id=cid, kind=kind, seed=seed, instruction="-", start=(0, 0, 0), obstacles=obstacles, **extra)


def _free_near(scene, obj, rng: np.random.Generator, band: tuple[float, float]) -> np.ndarray | None:
    """A free point for the body whose distance to ``obj``'s footprint lies in ``band`` [m]."""
    grid = scene.occupancy
    xs, ys = grid.cell_centres()
    d = obj.footprint_distance(np.stack([xs, ys], axis=-1))
    cells = np.argwhere((scene.clearance_map > BODY_RADIUS + 0.05) & (d >= band[0]) & (d <= band[1]))
    if len(cells) == 0:
        return None
    return grid.to_world(cells[int(rng.integers(len(cells)))])


def _vln(scene, case: Case, rng: np.random.Generator) -> Case | None:
    from lab.tasks.targets import object_goal_oracle

    objects = scene.objects
    via, goal = (int(k) for k in rng.choice(len(objects), 2, replace=False))
    oracle = object_goal_oracle(scene, [objects[goal]], BODY_RADIUS, 1.0)
    beside = _free_near(scene, objects[via], rng, BESIDE)
    end = _free_near(scene, objects[goal], rng, (0.45, 0.7))
    if beside is None or end is None or not oracle.in_goal(end) or oracle.in_goal(beside):
        return None
    for _ in range(TRIES):
        xy = scene.sample_free_point(rng, BODY_RADIUS + 0.05)
        d = oracle.distance(xy)
        if math.isfinite(d) and d >= VLN_MIN_START and np.linalg.norm(xy - beside) > 1.0:
            break
    else:
        return None
    yaw = round(float(rng.uniform(-math.pi, math.pi)), 4)
    text = VLN_TEMPLATES[int(rng.integers(len(VLN_TEMPLATES)))]
    instruction = text.format(via=objects[via].label, goal=objects[goal].label)
    route = [tuple(round(float(v), 3) for v in p) for p in (xy, beside, end)]
    return case.model_copy(
        update={"via": via, "target": goal, "route": route, "instruction": instruction, "start": (*route[0], yaw)}
    )


def _search(scene, case: Case, rng: np.random.Generator) -> Case | None:
    from lab.tasks.config import ObjectSearchTaskConfig
    from lab.tasks.object_search import ObjectSearchTask
    from lab.tasks.vocabulary import object_phrase

    objects = scene.objects
    target = int(rng.integers(len(objects)))
    phrase = object_phrase(objects[target], objects, rng, color=True)
    cfg = ObjectSearchTaskConfig(target=phrase, min_distance=SEARCH_MIN_START, view_range=5.0)
    try:
        task = ObjectSearchTask(cfg, scene, BodySpec(BODY_RADIUS + 0.05), rng)
    except TaskSetupError:
        return None
    if [o.name for o in task.targets] != [objects[target].name]:
        return None  # the phrase must name the target alone
    s = task.start
    start = (round(s.x, 3), round(s.y, 3), round(s.yaw, 4))
    return case.model_copy(update={"target": target, "instruction": task.instruction, "start": start})


def _walk_points(scene, rng: np.random.Generator, n: int) -> list[tuple[float, float]] | None:
    points: list[np.ndarray] = []
    for _ in range(TRIES * 4):
        xy = scene.sample_free_point(rng, BODY_RADIUS + 0.1)
        if all(np.linalg.norm(xy - p) >= WALK_GAP for p in points):
            points.append(xy)
            if len(points) == n:
                return [(round(float(p[0]), 3), round(float(p[1]), 3)) for p in points]
    return None


def _tracking(scene, case: Case, rng: np.random.Generator) -> Case | None:
    from lab.tasks.config import TrackingTaskConfig
    from lab.tasks.tracking import TrackingTask

    points = _walk_points(scene, rng, int(rng.integers(3, 5)))
    if points is None:
        return None
    k = int(rng.integers(1, 3))
    try:
        task = TrackingTask(TrackingTaskConfig(distractors=k), scene, BodySpec(BODY_RADIUS), rng)
    except TaskSetupError:
        return None
    others = [c for c in sorted(PALETTE) if c != task.shirt]
    shirts = [others[int(i)] for i in rng.permutation(len(others))[:k]]

    def person(w, shirt: str) -> Person:
        return Person(
            start=(round(float(w.position[0]), 3), round(float(w.position[1]), 3)),
            heading=round(float(w.heading), 4),
            shirt=shirt,
            speed=round(float(w.speed), 3),
        )

    s = task.start
    update = {
        "person": person(task.target, task.shirt),
        "distractors": [person(w, c) for w, c in zip(task.distractors, shirts, strict=True)],
        "walk_points": points,
        "instruction": task.instruction,
        "start": (round(s.x, 3), round(s.y, 3), round(s.yaw, 4)),
        "target": None,
    }
    return case.model_copy(update=update)


SAMPLERS = {"vln": _vln, "search": _search, "tracking": _tracking}


def _builds(case: Case) -> bool:
    """Whether the frozen case's task builds for the widest ground body (a fresh scene, as a run makes it)."""
    from lab import tasks
    from lab.tasks.config import ProtocolTaskConfig

    scene = _scene(case)
    try:
        tasks.make(ProtocolTaskConfig(), scene, BodySpec(BODY_RADIUS), np.random.default_rng(0))
        return True
    except TaskSetupError:
        return False
    finally:
        scene.close()


def draw_case(kind: Kind, index: int, base_seed: int = SEED) -> Case:
    """Case ``index`` of ``kind`` from ``base_seed``: the first draw (furniture, then the task) that builds (module
    docstring)."""
    cid = f"{kind}-{index:03d}" if base_seed == SEED else f"{kind}-s{base_seed}-{index:04d}"
    for attempt in range(TRIES):
        rng = np.random.default_rng([base_seed, KINDS.index(kind), index, attempt])
        seed = int(rng.integers(2**31))
        obstacles = _furnish(rng)
        if len(obstacles) < 3:
            continue
        skeleton = _placeholder(kind, cid, seed, obstacles)
        scene = _scene(skeleton)
        try:
            case = SAMPLERS[kind](scene, skeleton, rng)
        finally:
            scene.close()
        if case is not None and _builds(Case.model_validate(case.model_dump())):
            return Case.model_validate(case.model_dump())
    raise RuntimeError(f"no {kind} case {index} in {TRIES} draws")


HEADER = """# The real-world test protocol's {kind} cases ({n}), in the paper's 5 x 5 m space: every position an episode
# depends on is recorded here (furniture, the robot's start, targets, people, the route). Drawn once by
#   python -m scenes.protocol.generate
# (deterministic: rerunning writes this file again); run them with experiments/protocol/*.yaml.
"""


TRAINING_HEADER = """# Training cases of kind {kind} ({n}), drawn like the test cases but from seed {seed}: the
# same 5 x 5 m room, furniture rules and task samplers, none of the 110 test cases. Drawn by
#   python -m scenes.protocol.generate --seed {seed} --count {n} --kind {kind} --out DIR
"""


def write_cases(kind: Kind, out: Path, n: int | None = None, seed: int = SEED, progress: bool = False) -> Path:
    """Draw and write ``kind``'s case file to ``out/<kind>.yaml`` (``n`` cases; default the protocol's count)
    from ``seed``; returns its path."""
    n = COUNTS[kind] if n is None else n
    indices = range(n)
    if progress:
        from rich.progress import track

        indices = track(indices, description=f"{kind} cases")
    cases = [draw_case(kind, i, seed) for i in indices]
    data = {"kind": kind, "room": list(ROOM)}
    data["cases"] = [c.model_dump(mode="json", exclude_defaults=True) for c in CaseFile(kind=kind, cases=cases).cases]
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{kind}.yaml"
    body = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=120)
    header = HEADER.format(kind=kind, n=n) if seed == SEED else TRAINING_HEADER.format(kind=kind, n=n, seed=seed)
    path.write_text(header + body)
    return path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="draw the protocol case files (deterministic)")
    ap.add_argument("--out", default=str(SHIPPED_DIR), help="directory of the case files")
    ap.add_argument("--kind", choices=KINDS, action="append", help="only these kinds (repeatable)")
    ap.add_argument("--seed", type=int, default=SEED, help=f"draw from this seed (default {SEED}: the test cases)")
    ap.add_argument("--count", type=int, default=None, help="cases per kind (default: the protocol's 50 / 30 / 30)")
    args = ap.parse_args(argv)
    if args.seed != SEED and Path(args.out).resolve() == SHIPPED_DIR.resolve():
        ap.error("--seed draws training cases: give them their own --out (the shipped test cases stay as drawn)")
    if args.count is not None and not 1 <= args.count <= 100_000:
        ap.error("--count must be 1-100000")
    for kind in args.kind or KINDS:
        print(write_cases(kind, Path(args.out), args.count, args.seed, progress=args.seed != SEED))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
