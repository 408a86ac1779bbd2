"""A flat, empty floor (``type: empty``): the world controller-tracking tests run in."""

from lab.lazy import lazy_exports

__all__ = ["EmptyScene"]
__getattr__ = lazy_exports(__name__, {"EmptyScene": "scenes.empty.scene"})
