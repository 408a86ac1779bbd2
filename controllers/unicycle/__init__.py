"""Kanayama-style tracking for differential-drive bodies (``type: unicycle``)."""

from lab.lazy import lazy_exports

__all__ = ["UnicycleController"]
__getattr__ = lazy_exports(__name__, {"UnicycleController": "controllers.unicycle.controller"})
