"""Registries of components keyed by the config's ``type`` string.

One registration carries everything the lab needs of a component: its key, its config section and its
factory, each as an object or as a lazy ``"module:attr"`` entry point::

    ROBOTS.add("wheeled", config="robots.wheeled.config:WheeledRobotConfig",
               factory="robots.wheeled.robot:WheeledRobot")

The experiment schema builds its tagged unions from :meth:`Registry.configs` (importing only the light config
modules), and the runner builds components with :meth:`Registry.get` (importing the backend when it is
chosen). A config class's ``type`` literal must equal its key. Imports nothing of ours.
"""

from __future__ import annotations

import importlib
import typing
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

T = TypeVar("T")


class DuplicateKeyError(KeyError):
    """A key was registered twice."""


class UnknownKeyError(KeyError):
    """No component is registered under a key."""

    def __str__(self) -> str:  # KeyError quotes its argument; we want a plain message
        return str(self.args[0])


class RegistrationError(TypeError):
    """A registration whose config class does not declare the key it is registered under."""


@dataclass
class _Entry:
    factory: Any  # an object or a "module:attr" entry point
    config: Any


def _load(ref: Any) -> Any:
    if not isinstance(ref, str):
        return ref
    module, _, attr = ref.partition(":")
    return getattr(importlib.import_module(module), attr)


class Registry(Generic[T]):
    """A named registry of the components of one kind (scene, robot, controller, policy, task).

    Args:
        kind: what the registry holds, for messages ("robot").
        default: the key a config section without ``type`` means.
        tag: the config field naming the key (``type``; a study file's ``study``).
    """

    def __init__(self, kind: str, default: str | None = None, tag: str = "type") -> None:
        self.kind = kind
        self.default = default
        self.tag = tag
        self._entries: dict[str, _Entry] = {}
        self._loaded: dict[str, T] = {}
        self._configs: dict[str, type] = {}

    def add(self, key: str, *, factory: str | Callable[..., T], config: str | type) -> None:
        """Register ``key``: ``factory(config_section, ...)`` builds the component from its ``config`` class."""
        if key in self._entries:
            raise DuplicateKeyError(f"{self.kind} '{key}' is already registered")
        self._entries[key] = _Entry(factory, config)

    def _entry(self, key: str) -> _Entry:
        if key not in self._entries:
            raise UnknownKeyError(f"unknown {self.kind} type '{key}' (known: {', '.join(self.keys())})")
        return self._entries[key]

    def get(self, key: str) -> T:
        """The factory registered under ``key``, importing its module if it is lazy."""
        if key not in self._loaded:
            self._loaded[key] = _load(self._entry(key).factory)
        return self._loaded[key]

    def config(self, key: str) -> type:
        """The config class registered under ``key``; its tag field must be ``Literal[key]``."""
        if key not in self._configs:
            cls = _load(self._entry(key).config)
            declared = getattr(cls, "model_fields", {}).get(self.tag)
            if declared is None or typing.get_args(declared.annotation) != (key,):
                name = getattr(cls, "__name__", cls)
                raise RegistrationError(f"{self.kind} '{key}': config {name} must declare {self.tag}: Literal['{key}']")
            self._configs[key] = cls
        return self._configs[key]

    def configs(self) -> list[type]:
        """Every config class, in registration order (the schema's union members)."""
        return [self.config(key) for key in self._entries]

    def keys(self) -> list[str]:
        """All registered keys, sorted."""
        return sorted(self._entries)

    def __contains__(self, key: str) -> bool:
        return key in self._entries
