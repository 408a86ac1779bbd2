"""The NavFoM policy's config section (``type: navfom``); torch-free."""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import Field, field_validator

from lab.config.fields import NonNegFloat, bounded
from lab.config.strict import Section


class NavFoMPolicyConfig(Section):
    """The NavFoM model as a policy (``lab.navfom.policy``)."""

    type: Literal["navfom"] = "navfom"
    checkpoint: str | None = Field(
        "navfom-tiny",
        description="directory made by NavFoM.save_pretrained, or 'navfom-tiny' (the checkpoint shipped with the "
        "lab, the default), 'navfom-tiny-towers' (the same on the lab-pretrained towers) or 'navfom-multi' (the "
        "multi-body recipe's stage 7, which drives the car); null: the preset with random weights",
    )
    preset: Literal["tiny", "paper"] = Field("tiny", description="architecture when no checkpoint is given")
    dinov2_path: str | None = Field(
        None,
        description="with no checkpoint: DINOv2 tower weights, a transformers save_pretrained directory or "
        "'lab-dinov2' (pretrained on lab renders, shipped); null: the preset's random tower",
    )
    siglip_path: str | None = Field(
        None, description="with no checkpoint: SigLIP vision tower weights, a directory or 'lab-siglip' (shipped)"
    )
    init_seed: int = Field(0, ge=0, description="weight init seed of a preset model")
    budget: int | None = Field(
        None, ge=66, le=1_000_000, description="BATS token budget B; null: the model's (a checkpoint's training budget)"
    )
    stop_distance: bounded(0.0, 5.0) = Field(
        0.15,
        description="a plan whose waypoints all lie this close to the body (and turn less than stop_yaw_deg) "
        "is the STOP action [m]; 0: never",
    )
    stop_yaw_deg: NonNegFloat = Field(10.0, le=180, description="largest waypoint yaw of a STOP plan [deg]")
    eps: float = Field(0.1, gt=0, lt=1, description="BATS probability floor")
    bats_mode: Literal["deterministic", "bernoulli"] = "deterministic"
    threads: int | None = Field(None, ge=1, le=256, description="torch CPU threads; null: torch's default")

    @field_validator("dinov2_path", "siglip_path")
    @classmethod
    def _tower_exists(cls, value: str | None) -> str | None:
        from lab.navfom.shipped import resolve_tower

        if value is not None and not (Path(resolve_tower(value)) / "config.json").is_file():
            raise ValueError(f"no transformers tower (config.json) in {value[:80]!r}")
        return value

    @field_validator("checkpoint")
    @classmethod
    def _checkpoint_exists(cls, value: str | None) -> str | None:
        from lab.navfom.shipped import resolve_checkpoint

        path = resolve_checkpoint(value)  # the config keeps the name, so run hashes do not depend on the install
        if path is not None and not (Path(path) / "navfom_config.json").is_file():
            raise ValueError(f"no NavFoM checkpoint (navfom_config.json) in {value!r}")
        return value
