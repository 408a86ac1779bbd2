"""Reports of run directories (single runs and sweeps): tables with confidence intervals and plots.

``navlab report RUN_DIR`` writes ``report.html`` (self-contained, PNGs embedded) and ``report.md`` (PNGs in
``figures/``). Heavy imports (matplotlib, scipy) happen inside the functions that need them.
"""
