"""Experiment configuration: schema and loading.

The names below load on first use, so a component's ``config`` module (which imports
:mod:`lab.config.fields` and :mod:`lab.config.strict`) never pulls in the schema that is built from it.
"""

from lab.lazy import lazy_exports

_EXPORTS = {
    "ConfigError": "lab.config.loader",
    "apply_override": "lab.config.loader",
    "config_hash": "lab.config.loader",
    "dump_resolved": "lab.config.loader",
    "load_experiment": "lab.config.loader",
    "load_raw": "lab.config.loader",
    "set_path": "lab.config.loader",
    "validate": "lab.config.loader",
    "ExperimentConfig": "lab.config.schema",
}
__all__ = sorted(_EXPORTS)
__getattr__ = lazy_exports(__name__, _EXPORTS)
