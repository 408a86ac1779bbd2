"""QA pairs from scene metadata: answers checked against the scene and against PyBullet's segmentation mask."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pybullet as p
import pytest

import scenes
from lab.data.qa import (
    CATEGORY_WORDS,
    NUMBERS,
    QAPair,
    _group,
    category_word,
    image_qa,
    look,
    room_sequence,
    video_qa,
    words,
)
from lab.navfom.tokenizer import vocabulary
from lab.types import Camera, Pose, Rig
from scenes.empty.config import EmptySceneConfig
from scenes.indoor.config import IndoorSceneConfig
from scenes.outdoor.config import OutdoorSceneConfig
from scenes.rendering import camera_eye_and_target

FRONT = Camera(height=0.6, pitch=math.radians(-10.0))
RIG = Rig((FRONT, Camera(phi=2.3, height=1.2, hfov=math.radians(110.0), pitch=math.radians(-15.0))))
WORD_TO_CATEGORY = {v: k for k, v in CATEGORY_WORDS.items()}


@pytest.fixture(scope="module")
def indoor():
    scene = scenes.make(IndoorSceneConfig(seed=3), 0)
    yield scene
    scene.close()


def segmentation(scene, cam: Camera, pose: Pose) -> np.ndarray:
    """The body id seen at each pixel of ``cam``'s image at ``pose`` (same view and projection as the renderer)."""
    eye, target = camera_eye_and_target(cam, pose)
    view = p.computeViewMatrix(eye, target, [0, 0, 1])
    proj = p.computeProjectionMatrixFOV(math.degrees(cam.vfov), cam.width / cam.height_px, cam.near, cam.far)
    img = p.getCameraImage(
        cam.width, cam.height_px, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=scene.client
    )
    return np.asarray(img[4]).reshape(cam.height_px, cam.width) & ((1 << 24) - 1)


def random_poses(scene, rng: np.random.Generator, n: int) -> list[Pose]:
    out = []
    for _ in range(n):
        xy = scene.sample_free_point(rng, 0.25)
        out.append(Pose(float(xy[0]), float(xy[1]), 0.0, float(rng.uniform(-math.pi, math.pi))))
    return out


def category_of(question: str, index: int) -> str:
    w = question.rstrip("?").split()[index]
    return WORD_TO_CATEGORY.get(w, w)


def test_colour_of_object_faced_at_two_metres(indoor) -> None:
    """A body 2 m in front of a piece, facing it: "what colour is the <piece> ...?" answers the piece's colour."""
    checked = 0
    for obj in indoor.objects:
        word = category_word(obj.category)
        same = [o for o in indoor.objects if o.category in _group(obj.category)]
        xy = np.array(obj.position[:2]) + 2.0 * np.array([math.cos(obj.yaw), math.sin(obj.yaw)])  # its front side
        if word is None or len(same) != 1 or not indoor.is_free(xy, 0.2):
            continue
        pose = Pose(float(xy[0]), float(xy[1]), 0.0, obj.yaw + math.pi)
        view = {s.obj.name: s for s in look(indoor, FRONT, pose, 6.0)}
        if not view[obj.name].clear:
            continue  # something stands between (a table in front of a sofa): not this test's case
        colour = [
            q
            for k in range(40)
            for q in image_qa(indoor, pose, Rig((FRONT,)), 7, np.random.default_rng(k), max_pairs=3)
            if q.question.startswith("what colo") and category_of(q.question, 4) == obj.category
        ]
        assert colour, f"no colour question about the {obj.label} 2 m ahead"
        assert {q.answer for q in colour} == {obj.color}
        assert all(q.frames == (7,) and q.camera == 0 and q.kind == "image" for q in colour)
        checked += 1
    assert checked >= 3


def test_object_behind_a_wall_is_not_asked_about(indoor) -> None:
    """An object in range straight ahead but behind a wall (the ray to its centre hits the wall, the rendered
    image shows none of it) is not clear, and a question naming its (unique) category can only answer "no"."""
    rng = np.random.default_rng(0)
    unique = [
        o
        for o in indoor.objects
        if category_word(o.category) and sum(q.category in _group(o.category) for q in indoor.objects) == 1
    ]
    found = 0
    for pose0 in random_poses(indoor, rng, 400):
        for obj in unique:
            d = np.array(obj.position[:2]) - pose0.xy
            if not 2.0 <= np.linalg.norm(d) <= 5.0 or indoor.room_at(pose0.xy).name == obj.room:
                continue
            pose = Pose(pose0.x, pose0.y, 0.0, math.atan2(d[1], d[0]))
            eye = camera_eye_and_target(FRONT, pose)[0]
            hits = p.rayTestBatch([eye] * 9, [list(obj.position)] * 9, physicsClientId=indoor.client)
            if hits[0][0] not in indoor.wall_ids:
                continue
            seg = segmentation(indoor, FRONT, pose)
            if (seg == obj.body_id).any():
                continue  # a piece shows through a doorway: not behind the wall
            seen = {s.obj.name: s for s in look(indoor, FRONT, pose, 6.0)}[obj.name]
            assert not seen.clear
            word = category_word(obj.category)
            for k in range(20):
                for q in image_qa(indoor, pose, Rig((FRONT,)), 0, np.random.default_rng(k), max_pairs=3):
                    if f" {word} " in f" {q.question.rstrip('?')} ":
                        assert q.answer == "no", q
            found += 1
            break
        if found >= 3:
            break
    assert found >= 3


def test_answers_are_true_of_the_rendered_image(indoor) -> None:
    """Over random poses and two cameras, every answer agrees with the segmentation mask: "yes" objects show,
    "no" categories show not a pixel, a colour question's category shows as one object of that colour, and a
    count equals the number of objects of that colour showing."""
    rng = np.random.default_rng(1)
    byid = {o.body_id: o for o in indoor.objects}
    asked = 0
    for k, pose in enumerate(random_poses(indoor, rng, 40)):
        for q in image_qa(indoor, pose, RIG, k, rng, max_pairs=3):
            ids, counts = np.unique(segmentation(indoor, RIG.cameras[q.camera], pose), return_counts=True)
            px = {byid[i]: int(c) for i, c in zip(ids, counts, strict=True) if i in byid}
            if q.question.startswith("is there"):
                cat = category_of(q.question, 3)
                shown = sum(c for o, c in px.items() if o.category in _group(cat))
                assert (shown >= 20) if q.answer == "yes" else (shown == 0), (q, px)
            elif q.question.startswith("what colo"):
                cat = category_of(q.question, 4)
                objs = [o for o in px if o.category in _group(cat)]
                assert [o.color for o in objs] == [q.answer], (q, px)
            else:
                colour = q.question.split()[2]
                assert q.answer == NUMBERS[sum(o.color == colour for o in px)], (q, px)
            asked += 1
    assert asked >= 40


def test_the_protocol_room_gets_image_qa_true_of_its_frames() -> None:
    """The protocol's 5 x 5 m room is asked about like any indoor room, and its answers hold in the image."""
    from scenes.protocol.config import ProtocolSceneConfig

    room = scenes.make(ProtocolSceneConfig(cases="vln", case=4), 0)
    try:
        rng = np.random.default_rng(5)
        byid = {o.body_id: o for o in room.objects}
        pairs = [
            (q, pose) for k, pose in enumerate(random_poses(room, rng, 30)) for q in image_qa(room, pose, RIG, k, rng)
        ]
        assert len(pairs) >= 10
        for q, pose in pairs:
            if q.question.startswith("what colo"):
                ids = np.unique(segmentation(room, RIG.cameras[q.camera], pose))
                objs = [byid[i] for i in ids if i in byid and byid[i].category in _group(category_of(q.question, 4))]
                assert [o.color for o in objs] == [q.answer], q
        assert video_qa(room, [pose for _, pose in pairs[:3]], [0, 1, 2], rng)[0].question == "which room was this?"
    finally:
        room.close()


def test_yes_no_balanced(indoor) -> None:
    rng = np.random.default_rng(2)
    answers = [
        q.answer
        for k, pose in enumerate(random_poses(indoor, rng, 150))
        for q in image_qa(indoor, pose, RIG, k, rng, max_pairs=3)
        if q.answer in ("yes", "no")
    ]
    assert len(answers) >= 80
    assert 0.4 <= answers.count("yes") / len(answers) <= 0.6


def test_deterministic_and_empty_cases(indoor) -> None:
    poses = random_poses(indoor, np.random.default_rng(3), 5)
    run = [image_qa(indoor, pose, RIG, k, np.random.default_rng(k)) for k, pose in enumerate(poses)]
    assert run == [image_qa(indoor, pose, RIG, k, np.random.default_rng(k)) for k, pose in enumerate(poses)]
    assert image_qa(indoor, poses[0], RIG, 0, np.random.default_rng(0), max_pairs=0) == []
    # facing a wall from 0.3 m: nothing is clear, so nothing is asked
    room = indoor.rooms[0]
    x0, y0, _, y1 = room.interior
    assert (
        image_qa(indoor, Pose(x0 + 0.3, (y0 + y1) / 2, 0.0, math.pi), Rig((FRONT,)), 0, np.random.default_rng(0)) == []
    )
    empty = scenes.make(EmptySceneConfig(), 0)
    try:
        assert image_qa(empty, Pose(), RIG, 0, np.random.default_rng(0)) == []
        assert video_qa(empty, [Pose(), Pose(1.0)], [0, 1], np.random.default_rng(0)) == []
    finally:
        empty.close()


def _door_crossing(scene):
    """Poses from the centre of one room of a doorway, through the doorway, to the centre of the other."""
    door = scene.doors[0]
    a, b = (next(r for r in scene.rooms if r.name == n) for n in door.rooms)
    pts = [np.array(a.centre), np.array(door.centre), np.array(b.centre)]
    path = [p0 + (p1 - p0) * t for p0, p1 in itertools.pairwise(pts) for t in np.linspace(0, 1, 8)]
    return a, b, [Pose(float(q[0]), float(q[1]), 0.0, 0.0) for q in path]


def test_video_qa_rooms_in_order(indoor) -> None:
    a, b, poses = _door_crossing(indoor)
    assert room_sequence(indoor, poses) == [(a.name, a.kind), (b.name, b.kind)]
    steps = list(range(10, 10 + len(poses)))
    pairs = [q for k in range(60) for q in video_qa(indoor, poses, steps, np.random.default_rng(k))]
    assert {q.question for q in pairs} >= {"which room was first?", "which room was last?"}
    for q in pairs:
        assert q.kind == "video" and q.frames == tuple(steps)
        if q.question == "which room was first?":
            assert q.answer == a.kind
        elif q.question == "which room was last?":
            assert q.answer == b.kind
        elif q.question.startswith("was the"):
            ws = q.question.rstrip("?").split()
            truth = (a.kind, b.kind) if "before" in ws else (b.kind, a.kind)
            asked = tuple(" ".join(ws[2 : ws.index(r)]) for r in ("before", "after") if r in ws)
            first = asked[0]
            second = " ".join(ws[ws.index("the", 3) + 1 :])
            assert q.answer == ("yes" if (first, second) == truth else "no"), q
    backwards = [q for k in range(20) for q in video_qa(indoor, poses[::-1], steps, np.random.default_rng(k))]
    assert all(q.answer == b.kind for q in backwards if q.question == "which room was first?")
    outdoor = scenes.make(OutdoorSceneConfig(seed=1), 0)
    try:
        assert video_qa(outdoor, poses, steps, np.random.default_rng(0)) == []
    finally:
        outdoor.close()


def test_every_word_is_in_the_tiny_vocabulary(indoor) -> None:
    vocab = set(vocabulary())
    rng = np.random.default_rng(4)
    pairs: list[QAPair] = []
    for k, pose in enumerate(random_poses(indoor, rng, 60)):
        pairs += image_qa(indoor, pose, RIG, k, rng, max_pairs=3)
    _, _, poses = _door_crossing(indoor)
    for k in range(30):
        pairs += video_qa(indoor, poses, list(range(len(poses))), np.random.default_rng(k), max_pairs=4, rig=RIG)
    outdoor = scenes.make(OutdoorSceneConfig(seed=2), 0)
    try:
        up = Rig((Camera(height=0.0, pitch=math.radians(-20.0)),))
        for k in range(40):
            xy = outdoor.sample_free_point(rng, 0.5)
            pose = Pose(float(xy[0]), float(xy[1]), float(rng.uniform(3, 25)), float(rng.uniform(-math.pi, math.pi)))
            pairs += image_qa(outdoor, pose, up, k, rng, max_pairs=3)
    finally:
        outdoor.close()
    kinds = {(q.kind, q.question.split()[0]) for q in pairs}
    assert len(pairs) >= 150
    assert {("image", "what"), ("image", "is"), ("image", "how"), ("video", "which"), ("video", "was")} <= kinds
    for q in pairs:
        assert set(words(q.question)) <= vocab, q.question
        assert set(words(q.answer)) <= vocab and 1 <= len(q.answer.split()) <= 3, q.answer
