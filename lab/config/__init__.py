"""Experiment configuration: schema and loading."""

from lab.config.loader import (
    ConfigError,
    apply_override,
    config_hash,
    dump_resolved,
    load_experiment,
    load_raw,
    set_path,
    validate,
)
from lab.config.schema import ExperimentConfig

__all__ = [
    "ConfigError",
    "ExperimentConfig",
    "apply_override",
    "config_hash",
    "dump_resolved",
    "load_experiment",
    "load_raw",
    "set_path",
    "validate",
]
