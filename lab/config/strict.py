"""The strict base of every configuration model the lab reads from a file: experiments, sweeps' cells, studies,
collections, training and evaluation files.

Strict means: unknown keys are errors, numbers are finite (no ``.nan`` or ``.inf`` anywhere), and a YAML boolean
is not a number (``episodes: true`` is an error, not one episode), while lists still validate as tuples and
integers as floats, as a person writing YAML expects.
"""

from __future__ import annotations

import types
import typing
from typing import Any, Union

from pydantic import BaseModel, ConfigDict, ValidationInfo, field_validator


def _admits_bool(annotation: Any) -> bool:
    """Whether a field's type accepts a boolean somewhere (``bool``, ``Any``, ``bool | None``, ``dict[str, Any]``)."""
    if annotation is bool or annotation is Any or annotation is object:
        return True
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        return _admits_bool(typing.get_args(annotation)[0])
    if origin is typing.Literal:
        return any(isinstance(a, bool) for a in typing.get_args(annotation))
    if origin in (Union, types.UnionType) or origin in (list, tuple, dict, set, frozenset):
        return any(_admits_bool(a) for a in typing.get_args(annotation) if a is not Ellipsis)
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return False  # a nested model checks its own fields
    return False


def _holds_bool(value: Any, depth: int = 0) -> bool:
    """A boolean at ``value`` or inside its lists (a nested mapping is validated by its own model)."""
    if isinstance(value, bool):
        return True
    if isinstance(value, list | tuple) and depth < 3:
        return any(_holds_bool(v, depth + 1) for v in value)
    return False


class Strict(BaseModel):
    """Base of file-read configuration models: extra keys forbidden, finite numbers, booleans only where a
    field is a boolean."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

    @field_validator("*", mode="before")
    @classmethod
    def _no_boolean_numbers(cls, value: Any, info: ValidationInfo) -> Any:
        field = cls.model_fields.get(info.field_name or "")
        if field is not None and _holds_bool(value) and not _admits_bool(field.annotation):
            raise ValueError("expected a number or text, got a boolean")
        return value


class Section(Strict):
    """Base of every experiment config section: strict, and immutable once validated."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)
