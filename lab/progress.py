"""The lab's one progress bar (rich): description, bar, done/total, a free text field, elapsed, ETA."""

from __future__ import annotations

from typing import Any


def progress_bar(console: Any, quiet: bool = False, field: str = "last") -> Any:
    """A ``rich.progress.Progress`` whose tasks show ``task.fields[field]`` next to the bar.

    Args:
        console: the ``rich.console.Console`` to draw on.
        quiet: disable drawing.
        field: name of the free text field (set with ``progress.update(task, **{field: text})``).
    """
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )

    columns = (
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[" + field + "]}"),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
    )
    return Progress(*columns, console=console, disable=quiet)
