"""Building a run's report: tables of mean and 95 % CI per cell, outcomes, per-body comparison, plots.

Sections, in order: per-cell task and execution tables, outcome counts, per-body comparison (when the body
varies), one figure of metrics against each swept variable, trajectories over maps, tracking error against
time, then any ``extra`` blocks a study adds, then the warnings reading the run gave (a config or episode file
the report had to do without, a figure it could not draw), which also go to ``warn`` (default: stderr).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from pathlib import Path

from lab.report import figures
from lab.report.document import Block, Figure, Heading, Report, Table, Text, to_html, to_markdown
from lab.report.load import CellData, RunData, Warn, load_run, warn_stderr
from lab.report.stats import BOOTSTRAP_RESAMPLES, MIN_EPISODES_FOR_INTERVAL, format_interval, interval

# (metric key, column title, scale, digits)
TASK_METRICS = (
    ("success", "SR %", 100.0, 0),
    ("oracle_success", "OS %", 100.0, 0),
    ("spl", "SPL", 1.0, 3),
    ("navigation_error", "NE m", 1.0, 2),
    ("ndtw", "nDTW", 1.0, 3),
    ("tracking_rate", "TR %", 100.0, 0),
    ("pdms", "PDMS", 1.0, 3),
)
EXECUTION_METRICS = (
    ("track_rmse_pos", "track RMSE cm", 100.0, 1),
    ("track_max_pos", "track max cm", 100.0, 1),
    ("track_rmse_yaw", "yaw RMSE deg", 57.29577951308232, 1),
    ("collisions", "collisions", 1.0, 2),
    ("collided", "CR %", 100.0, 0),
    ("timing_fallbacks", "timing fallbacks", 1.0, 2),
    ("sim_time", "episode time s", 1.0, 1),
)
PLOT_METRICS = [
    ("success", "SR %", 100.0),
    ("spl", "SPL", 1.0),
    ("track_rmse_pos", "track RMSE [cm]", 100.0),
    ("collisions", "collisions", 1.0),
]
CI_NOTE = (
    "mean [95% CI] over episodes: Wilson score interval for rates (SR, OS, CR); for metrics with a bounded range "
    "(SPL, nDTW, PDMS in [0, 1]; errors, lengths, times, counts >= 0) a seeded percentile bootstrap of the mean "
    f"({BOOTSTRAP_RESAMPLES} resamples), which stays inside the range; Student-t for unbounded metrics; fewer "
    f"than {MIN_EPISODES_FOR_INTERVAL} episodes show the mean alone"
)
# what a figure function may raise on odd data (a label matplotlib cannot typeset, an odd array): the figure
# is left out with a warning rather than the whole report lost
FIGURE_ERRORS = (ValueError, TypeError, IndexError, KeyError, ArithmeticError)


def _figure(run: RunData, warn: Warn, name: str, draw: Callable[..., bytes | None], *args) -> bytes | None:
    """``draw(*args)``, or None after a warning when it fails on the run's data."""
    try:
        return draw(*args)
    except FIGURE_ERRORS as exc:
        figures.close_all()
        reason = (str(exc).splitlines() or [""])[0][:120]
        warn(f"{run.run_dir}: figure {name} left out ({type(exc).__name__}: {reason})")
        return None


def _metric_table(cells: list[CellData], spec: tuple, caption: str, key_cols: tuple[str, ...]) -> Table | None:
    shown = [m for m in spec if any(c.metric(m[0]) for c in cells)]
    if not shown:
        return None
    rows = []
    for c in cells:
        ran = sum(1 for r in c.rows if r["metrics"])
        head = [str(c.index), c.label, f"{ran}/{len(c.rows)}"] if "cell" in key_cols else [c.label, str(ran)]
        rows.append(head + [format_interval(interval(k, c.metric(k)), s, d) for k, _, s, d in shown])
    return Table([*key_cols, *(name for _, name, _, _ in shown)], rows, caption)


def _pooled(run: RunData) -> list[CellData]:
    """Cells pooled by body: one pseudo-cell per body holding every row of its cells."""
    out: dict[str, CellData] = {}
    for c in run.cells:
        pooled = out.setdefault(c.body, CellData(len(out), c.body, {}, c.config, c.episodes_dir))
        pooled.rows.extend(c.rows)
    return list(out.values())


def build_report(
    run_dir: str | Path, extra: list[Block] | None = None, title: str | None = None, warn: Warn | None = None
) -> Report:
    """The report of ``run_dir`` (a sweep or a single run) as blocks; ``extra`` blocks are appended.

    Raises:
        ResultsDatabaseError: ``results.db`` is not a results database (``lab.report.load.load_run``).
        ConfigError: ``cells.json`` is not a list of cells.
    """
    run = load_run(run_dir, warn)

    def note(message: str) -> None:
        run.warnings.append(message)
        (warn or warn_stderr)(message)

    cells = run.cells
    total = sum(len(c.rows) for c in cells)
    rep = Report(title or f"{run.name}: {'sweep' if run.is_sweep else 'run'} report")
    swept = run.swept_paths()
    rep.add(
        Text(
            f"Run directory {run.run_dir}: {len(cells)} cell(s), {total} stored episode(s)."
            + (f" Swept: {', '.join(swept)}." if swept else "")
            + " Cells use common random numbers: episode i of every cell has the same seed, so the same scene,"
            " start and goal; differences between cells come from the swept settings."
        ),
        Heading("Results per cell"),
    )
    _cell_tables(rep, cells)
    _body_section(rep, run, note)
    _swept_section(rep, run, note, swept)
    _trajectory_section(rep, run, note)
    if extra:
        rep.add(*extra)
    if run.warnings:
        rep.add(Heading("Warnings", 3), Text("\n\n".join(run.warnings)))
    return rep


def _cell_tables(rep: Report, cells: list[CellData]) -> None:
    """Task and execution metrics per cell, and the outcome counts."""
    cols = ("cell", "overrides", "ran")
    for spec, caption in ((TASK_METRICS, "task metrics"), (EXECUTION_METRICS, "execution metrics")):
        table = _metric_table(cells, spec, f"{caption}; {CI_NOTE}", cols)
        if table is not None:
            rep.add(table)
    outcomes = sorted({r["outcome"] for c in cells for r in c.rows})
    if outcomes:
        counts = [Counter(r["outcome"] for r in c.rows) for c in cells]
        rep.add(
            Heading("Outcomes", 3),
            Table(
                ["cell", "overrides", *outcomes],
                [[str(c.index), c.label, *(str(n[o]) for o in outcomes)] for c, n in zip(cells, counts, strict=True)],
                "episodes per outcome",
            ),
        )


def _body_section(rep: Report, run: RunData, note: Warn) -> None:
    """Cells pooled by body, when the run has more than one."""
    if len(run.bodies()) <= 1:
        return
    pooled = _pooled(run)
    rep.add(Heading("Per body"))
    for spec in (TASK_METRICS, EXECUTION_METRICS):
        table = _metric_table(pooled, spec, f"cells pooled by body; {CI_NOTE}", ("body", "episodes"))
        if table is not None:
            rep.add(table)
    png = _figure(run, note, "per_body", figures.body_bars, run.cells, PLOT_METRICS)
    if png:
        rep.add(Figure(png, "metrics per body (cells pooled by robot.type), mean and 95% CI", "per_body"))


def _swept_section(rep: Report, run: RunData, note: Warn, swept: list[str]) -> None:
    """Metrics against each swept variable."""
    if not swept:
        return
    rep.add(Heading("Metrics against each swept variable"))
    for i, path in enumerate(swept):
        png = _figure(run, note, f"vs_{path}", figures.metric_vs_variable, run.cells, path, PLOT_METRICS)
        if png:
            caption = f"metrics against {path}: mean and 95% CI, pooled over the other swept variables"
            rep.add(Figure(png, caption, f"vs_{i}_{path}"))


def _trajectory_section(rep: Report, run: RunData, note: Warn) -> None:
    """Paths over the maps and tracking error against time."""
    cells = run.cells
    blocks = []
    png = _figure(run, note, "trajectories", figures.trajectory_grid, cells)
    if png:
        shown = min(len(cells), figures.MAX_PANELS)
        caption = (
            f"executed (solid) and reference (dashed) paths over the occupancy map, first episode of {shown} cell(s)"
        )
        blocks.append(Figure(png, caption, "trajectories"))
    png = _figure(run, note, "trajectories_overlay", figures.trajectory_overlay, cells)
    if png:
        blocks.append(Figure(png, "episode 0 of every cell on its shared map", "trajectories_overlay"))
    if blocks:
        rep.add(Heading("Trajectories over maps"), *blocks)
    png = _figure(run, note, "tracking", figures.tracking_error_plot, cells)
    if png:
        rep.add(
            Heading("Tracking error against time"),
            Figure(png, "position tracking error |executed - reference| per episode and its mean per cell", "tracking"),
        )


def write_report(
    run_dir: str | Path,
    out: str | Path | None = None,
    extra: list[Block] | None = None,
    title: str | None = None,
    warn: Warn | None = None,
) -> tuple[Path, Path]:
    """Write ``report.html`` (self-contained) and ``report.md`` (+ ``figures/``) to ``out`` (default: the run
    directory); returns both paths. Warnings go to ``warn`` (default: stderr) and the report's last section."""
    rep = build_report(run_dir, extra, title, warn)
    out_dir = Path(out) if out else Path(run_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    html_path, md_path = out_dir / "report.html", out_dir / "report.md"
    html_path.write_text(to_html(rep))
    md_path.write_text(to_markdown(rep, out_dir / "figures"))
    return html_path, md_path
