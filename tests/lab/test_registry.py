"""Registries: lazy entry points, duplicate keys, unknown keys; `import lab` stays light."""

from __future__ import annotations

import subprocess
import sys

import pytest

from lab.registry import DuplicateKeyError, Registry, UnknownKeyError


def test_lazy_entry_imports_on_first_get():
    reg: Registry = Registry("thing")
    reg.register_lazy("od", "collections:OrderedDict")
    import collections

    assert reg.get("od") is collections.OrderedDict
    assert reg.keys() == ["od"]


def test_duplicate_key_is_an_error():
    reg: Registry = Registry("thing")

    @reg.register("a")
    class A:
        pass

    with pytest.raises(DuplicateKeyError):

        @reg.register("a")
        class B:
            pass

    with pytest.raises(DuplicateKeyError):
        reg.register_lazy("a", "x:y")


def test_unknown_key_lists_known_ones():
    reg: Registry = Registry("robot")
    reg.register_lazy("wheeled", "robots.wheeled:WheeledRobot")
    with pytest.raises(UnknownKeyError, match="unknown robot type 'tank' \\(known: wheeled\\)"):
        reg.get("tank")


def test_every_registered_component_resolves():
    import controllers
    import robots
    import scenes
    from lab import policies, tasks

    for reg in (scenes.SCENES, robots.ROBOTS, controllers.CONTROLLERS, policies.POLICIES, tasks.TASKS):
        for key in reg.keys():  # noqa: SIM118 (a Registry, not a dict)
            assert callable(reg.get(key)), (reg.kind, key)


def test_import_lab_imports_no_heavy_backend():
    code = (
        "import sys, lab, lab.types, lab.config, lab.protocols, scenes, robots, controllers, lab.policies, lab.tasks\n"
        "heavy = [m for m in ('pybullet', 'pydrake', 'torch', 'transformers', 'highway_env', 'open3d', 'toppra')"
        " if m in sys.modules]\n"
        "print(','.join(heavy))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == ""
