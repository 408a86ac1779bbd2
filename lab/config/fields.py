"""Field types and helpers every config section uses, the experiment's own and the components' (pydantic only).

Component sections (``robots/wheeled/config.py``, ``lab/tasks/config.py``, ...) import this module and
:mod:`lab.config.strict`, nothing heavier, so validating a file never imports a simulator.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Union

from pydantic import BaseModel, Discriminator, Field, Tag

# Every number is finite (lab.config.strict); these also cap what no body, scene or gain on this machine can be
# (1e6 of any SI unit), so 1e308 never reaches a simulator. Fields that have a physical range say so themselves.
PositiveFloat = Annotated[float, Field(gt=0, le=1e6, allow_inf_nan=False)]
NonNegFloat = Annotated[float, Field(ge=0, le=1e6, allow_inf_nan=False)]
Seed = Annotated[int, Field(ge=0, le=2**32 - 1)]
MAX_GRID_CELLS = 4_000_000  # a scene's occupancy grid: 2000 x 2000 cells, ~0.1 GB of planning fields
MAX_VOXELS = 1_500_000  # a UAV's voxel graph (default district: 400 k voxels), ~0.6 GB of shortest-path graph


def bounded(lo: float, hi: float, *, open_lo: bool = False) -> Any:
    """A finite float in ``[lo, hi]`` (``(lo, hi]`` with ``open_lo``)."""
    return Annotated[float, Field(gt=lo, le=hi) if open_lo else Field(ge=lo, le=hi)]


def check_grid(size_x: float, size_y: float, resolution: float) -> None:
    """Refuse a scene whose occupancy grid would exceed ``MAX_GRID_CELLS`` cells."""
    cells = math.ceil(size_x / resolution) * math.ceil(size_y / resolution)
    if cells > MAX_GRID_CELLS:
        raise ValueError(
            f"{size_x:g} x {size_y:g} m at {resolution:g} m cells is {cells} grid cells, more than {MAX_GRID_CELLS}; "
            "use a smaller scene or a coarser resolution"
        )


def by_type(default: str) -> Discriminator:
    """Discriminate a component union on ``type``; a section that omits ``type`` gets ``default``.

    So ``--set task.target=chair`` on a file without a task section means the default task, not an error.
    """

    def tag(value: Any) -> str:
        if isinstance(value, dict):
            return value.get("type", default)
        return getattr(value, "type", default)

    return Discriminator(tag)


def tagged(*members: type[BaseModel], default: str) -> Any:
    """``Annotated[Union[...], by_type(default)]`` with each member tagged by its ``type`` literal."""
    union = tuple(Annotated[m, Tag(m.model_fields["type"].default)] for m in members)
    return Annotated[union[0] if len(union) == 1 else Union[union], by_type(default)]  # noqa: UP007
