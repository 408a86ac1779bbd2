"""Sweeps: a ``sweep:`` block expanded into cells, run on a local pool or Ray, stored resumably.

Light on import: ``lab.sweep.expand`` needs only the config; executors import ray lazily.
"""

from lab.sweep.expand import Cell, cell_config, cell_configs, expand, make_cells

__all__ = ["Cell", "cell_config", "cell_configs", "expand", "make_cells"]
