"""Benchmarks: speed and accuracy figures printed as tables (`navlab bench ...`)."""
