"""Registries of components keyed by the config's ``type`` string.

A registry maps a key either to an object (filled by the :meth:`Registry.register` decorator when its module
is imported) or to a lazy ``"module:attr"`` entry point, so heavy backends are imported only when chosen.
Imports nothing of ours.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import Generic, TypeVar

T = TypeVar("T")


class DuplicateKeyError(KeyError):
    """A key was registered twice for different objects."""


class UnknownKeyError(KeyError):
    """No component is registered under a key."""

    def __str__(self) -> str:  # KeyError quotes its argument; we want a plain message
        return str(self.args[0])


class Registry(Generic[T]):
    """A named registry of component factories of one kind (scene, robot, controller, policy, task)."""

    def __init__(self, kind: str) -> None:
        self.kind = kind
        self._objects: dict[str, T] = {}
        self._lazy: dict[str, str] = {}

    def register(self, key: str) -> Callable[[T], T]:
        """Decorator registering ``obj`` under ``key``; a second, different object for a key is an error."""

        def deco(obj: T) -> T:
            if key in self._objects and self._objects[key] is not obj:
                raise DuplicateKeyError(f"{self.kind} '{key}' is already registered")
            if key in self._lazy and not _same_entry(self._lazy[key], obj):
                raise DuplicateKeyError(f"{self.kind} '{key}' is already registered as {self._lazy[key]}")
            self._objects[key] = obj
            return obj

        return deco

    def register_lazy(self, key: str, entry_point: str) -> None:
        """Declare ``key`` to live at ``"package.module:Name"``; imported on first :meth:`get`."""
        if key in self._lazy or key in self._objects:
            raise DuplicateKeyError(f"{self.kind} '{key}' is already registered")
        self._lazy[key] = entry_point

    def get(self, key: str) -> T:
        """The object registered under ``key``, importing its module if it is lazy."""
        if key not in self._objects:
            if key not in self._lazy:
                raise UnknownKeyError(f"unknown {self.kind} type '{key}' (known: {', '.join(self.keys())})")
            module, _, attr = self._lazy[key].partition(":")
            obj = getattr(importlib.import_module(module), attr)
            self._objects.setdefault(key, obj)
        return self._objects[key]

    def keys(self) -> list[str]:
        """All registered keys, sorted."""
        return sorted(set(self._objects) | set(self._lazy))

    def __contains__(self, key: str) -> bool:
        return key in self._objects or key in self._lazy


def _same_entry(entry_point: str, obj: object) -> bool:
    """True when ``obj`` is what the lazy ``"module:attr"`` entry names: same name, defined in that module or in
    a submodule of that package (a package re-exporting the class from its own module)."""
    module, _, attr = entry_point.partition(":")
    mod = getattr(obj, "__module__", "")
    return getattr(obj, "__qualname__", None) == attr and (mod == module or mod.startswith(module + "."))
