"""Registries: one registration (key, config, factory), lazy entry points, duplicate and unknown keys, every
``type`` literal tied to its key; `import lab` stays light."""

from __future__ import annotations

import subprocess
import sys
from typing import Literal

import pytest

from lab.config.strict import Section
from lab.registry import DuplicateKeyError, RegistrationError, Registry, UnknownKeyError


class _ThingConfig(Section):
    type: Literal["od"] = "od"


def test_lazy_entries_import_on_first_use():
    reg: Registry = Registry("thing", default="od")
    reg.add("od", factory="collections:OrderedDict", config=_ThingConfig)
    import collections

    assert reg.get("od") is collections.OrderedDict
    assert reg.config("od") is _ThingConfig
    assert reg.configs() == [_ThingConfig]
    assert reg.keys() == ["od"] and "od" in reg and reg.default == "od"


def test_duplicate_key_is_an_error():
    reg: Registry = Registry("thing")
    reg.add("od", factory=dict, config=_ThingConfig)
    with pytest.raises(DuplicateKeyError):
        reg.add("od", factory="x:y", config="x:Z")


def test_config_must_declare_its_key():
    reg: Registry = Registry("thing")
    reg.add("other", factory=dict, config=_ThingConfig)
    with pytest.raises(RegistrationError, match="must declare type: Literal\\['other'\\]"):
        reg.config("other")


def test_unknown_key_lists_known_ones():
    reg: Registry = Registry("robot")
    reg.add("wheeled", factory="robots.wheeled.robot:WheeledRobot", config="robots.wheeled.config:WheeledRobotConfig")
    with pytest.raises(UnknownKeyError, match="unknown robot type 'tank' \\(known: wheeled\\)"):
        reg.get("tank")


def _registries():
    import controllers
    import robots
    import scenes
    from lab import policies, tasks

    return (scenes.SCENES, robots.ROBOTS, controllers.CONTROLLERS, policies.POLICIES, tasks.TASKS)


def test_every_registered_component_resolves_and_its_type_literal_is_its_key():
    for reg in _registries():
        assert reg.default in reg, reg.kind
        for key in reg.keys():  # noqa: SIM118 (a Registry, not a dict)
            assert callable(reg.get(key)), (reg.kind, key)
            cls = reg.config(key)
            assert cls.model_fields["type"].default == key, (reg.kind, key)
            assert typing_literal(cls) == (key,), (reg.kind, key)


def typing_literal(cls) -> tuple:
    import typing

    return typing.get_args(cls.model_fields["type"].annotation)


def test_schema_unions_are_the_registries(tmp_path):
    """Every registered config is a member of its ExperimentConfig union."""
    from lab.config.schema import ExperimentConfig

    fields = ("scene", "robot", "controller", "policy", "task")
    for field, reg in zip(fields, _registries(), strict=True):
        for key in reg.keys():  # noqa: SIM118
            section = ExperimentConfig.model_validate({field: {"type": key, **_required(field, key, tmp_path)}})
            assert type(getattr(section, field)) is reg.config(key)


def _required(field: str, key: str, tmp_path) -> dict:
    from tests.test_conformance import replay_file

    return {"file": str(replay_file(tmp_path))} if (field, key) == ("policy", "replay") else {}


def test_import_lab_imports_no_heavy_backend():
    code = (
        "import sys, lab, lab.types, lab.config, lab.protocols, scenes, robots, controllers, lab.policies, lab.tasks\n"
        "import lab.config.schema\n"
        "heavy = [m for m in ('pybullet', 'pydrake', 'torch', 'transformers', 'highway_env', 'open3d', 'toppra')"
        " if m in sys.modules]\n"
        "print(','.join(heavy))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == ""
