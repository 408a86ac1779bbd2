"""NavFoM Lab: does a navigation foundation model's predicted trajectory execute on a real body?

``import lab`` imports no simulator or learning backend; those load when a component that needs them is
chosen.
"""

__version__ = "0.1.0"
