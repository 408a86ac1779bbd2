"""What the studies share: the study file, its ``quick`` size, tables written as markdown and CSV, the report."""

from __future__ import annotations

import copy
import csv
import html
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any


@dataclass
class Table:
    """A titled table: column names and rows of plain values (floats are formatted when written)."""

    name: str  # file stem: <name>.md, <name>.csv
    title: str
    columns: list[str]
    rows: list[list[Any]] = field(default_factory=list)
    note: str = ""


def deep_merge(base: dict[str, Any], extra: dict[str, Any]) -> dict[str, Any]:
    """``base`` with ``extra`` merged in, mappings recursively, anything else replaced (copies, no aliasing)."""
    out = copy.deepcopy(base)
    for k, v in extra.items():
        out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else copy.deepcopy(v)
    return out


def load_study(path: str | Path, quick: bool = False, overrides: list[str] | tuple[str, ...] = ()) -> dict[str, Any]:
    """The study tree of ``path`` as ``navlab study`` runs it: with ``quick`` its ``quick:`` block merged over it,
    then ``overrides`` (``--set PATH=VALUE``) applied; validated whole first (:mod:`lab.studies.schema`).

    Raises:
        ConfigError: one line: a missing or malformed file, an unknown ``study:``, a bad field or a bad cell.
    """
    from lab.studies.schema import check_study

    tree, _ = check_study(path, overrides, quick)
    return tree


def fmt(value: Any) -> str:
    """Table text of a value: floats to 4 significant digits, NaN as a dash."""
    if isinstance(value, float):
        if math.isnan(value):
            return "-"
        return f"{value:.4g}"
    return str(value)


def write_table(table: Table, out_dir: Path) -> tuple[Path, Path]:
    """``<name>.md`` and ``<name>.csv`` in ``out_dir``; returns both paths."""
    out_dir.mkdir(parents=True, exist_ok=True)
    md = out_dir / f"{table.name}.md"
    md.write_text(to_markdown(table) + "\n")
    path = out_dir / f"{table.name}.csv"
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(table.columns)
        w.writerows([[v if not isinstance(v, float) else f"{v:.6g}" for v in r] for r in table.rows])
    return md, path


def to_markdown(table: Table) -> str:
    lines = [f"### {table.title}", ""]
    if table.note:
        lines += [table.note, ""]
    lines.append("| " + " | ".join(table.columns) + " |")
    lines.append("|" + "---|" * len(table.columns))
    lines += ["| " + " | ".join(fmt(v) for v in r) + " |" for r in table.rows]
    return "\n".join(lines)


def to_html(table: Table) -> str:
    head = "".join(f"<th>{html.escape(c)}</th>" for c in table.columns)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(fmt(v))}</td>" for v in r) + "</tr>" for r in table.rows)
    note = f"<p>{html.escape(table.note)}</p>" if table.note else ""
    return f"<h3>{html.escape(table.title)}</h3>{note}<table><tr>{head}</tr>{body}</table>"


def write_report(run_dir: Path, title: str, intro: str, tables: list[Table], figures: list[str]) -> tuple[Path, Path]:
    """``study_report.md`` and ``study_report.html`` in ``run_dir`` (tables also as md + csv, figures by name),
    plus the generic sweep report (``navlab report``) when ``lab.report`` is installed."""
    for t in tables:
        write_table(t, run_dir)
    md = [f"# {title}", "", intro, ""]
    for t in tables:
        md += [to_markdown(t), ""]
    md += [f"![{f}]({f})" for f in figures]
    md_path = run_dir / "study_report.md"
    md_path.write_text("\n".join(md) + "\n")
    style = "body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}"
    style += "td,th{border:1px solid #ccc;padding:2px 6px;font-size:13px}img{max-width:100%}"
    parts = [f"<html><head><meta charset='utf-8'><title>{html.escape(title)}</title><style>{style}</style></head>"]
    parts.append(f"<body><h1>{html.escape(title)}</h1><p>{html.escape(intro)}</p>")
    parts += [to_html(t) for t in tables]
    parts += [f"<h3>{html.escape(f)}</h3><img src='{html.escape(f)}'>" for f in figures]
    parts.append("</body></html>")
    html_path = run_dir / "study_report.html"
    html_path.write_text("".join(parts))
    try:  # the generic part: per-cell tables with CIs, maps, metric against each swept variable
        from lab.report.build import write_report as generic_report
    except ImportError:
        return md_path, html_path
    generic_report(run_dir, None)
    return md_path, html_path
