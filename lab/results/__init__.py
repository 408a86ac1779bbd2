"""Run directories: the SQLite results store, trajectories, plots and videos, and flat-table export."""
