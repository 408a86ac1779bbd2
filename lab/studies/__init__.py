"""The lab's studies: multi-run experiments over sweeps, each ending in tables, plots and a report.

A study file (``experiments/studies/*.yaml``) names its runner with ``study:``; ``navlab study FILE`` runs it
(``lab.studies.cli``). ``cross_embodiment`` (``lab.studies.cross_embodiment``): one recorded sequence of
waypoint predictions executed by every body. ``readiness`` (``lab.studies.readiness``): one-factor-at-a-time
perturbation sweeps per body and each body's readiness envelope.
"""

STUDIES = {
    "cross_embodiment": "lab.studies.cross_embodiment:run",
    "readiness": "lab.studies.readiness:run",
}
