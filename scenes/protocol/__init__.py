"""The paper's real-world test space in the lab: a walled 5 x 5 m room whose furniture, robot start and targets
come from fixed case files (``experiments/protocol/cases``), one case per episode.

Modules: ``cases`` (the case-file schema and reader), ``config`` (the scene section), ``scene`` (building a case
in PyBullet), ``generate`` (how the shipped case files were drawn, with the lab's own task samplers).
"""
