"""The lab's studies: multi-run experiments over sweeps, each ending in tables, plots and a report.

A study file (``experiments/studies/*.yaml``) names its runner with ``study:``; ``navlab study FILE`` runs it
(``lab.studies.cli``). ``cross_embodiment`` (``lab.studies.cross_embodiment``): one recorded sequence of
waypoint predictions executed by every body. ``readiness`` (``lab.studies.readiness``): one-factor-at-a-time
perturbation sweeps per body and each body's readiness envelope. A new study is a module with its ``run``
and its file model (``lab/studies/schema.py``), and one ``STUDIES.add`` line below.
"""

from __future__ import annotations

from typing import Any

from lab.registry import Registry

STUDIES: Registry[Any] = Registry("study", tag="study")
STUDIES.add(
    "cross_embodiment", config="lab.studies.schema:CrossEmbodimentStudy", factory="lab.studies.cross_embodiment:run"
)
STUDIES.add("readiness", config="lab.studies.schema:ReadinessStudy", factory="lab.studies.readiness:run")
