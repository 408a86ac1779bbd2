"""A report as a list of blocks (headings, text, tables, figures), rendered to HTML and to Markdown.

Studies add their own sections by building blocks and passing them to :func:`lab.report.build.write_report`.
HTML embeds every PNG as base64 (one self-contained file); Markdown links PNGs written to ``figures/``.
"""

from __future__ import annotations

import base64
import html
import re
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Heading:
    text: str
    level: int = 2


@dataclass
class Text:
    text: str  # plain text; paragraphs separated by blank lines


@dataclass
class Table:
    headers: list[str]
    rows: list[list[str]]
    caption: str = ""


@dataclass
class Figure:
    png: bytes
    caption: str
    name: str  # file stem in figures/ ([A-Za-z0-9_-])


Block = Heading | Text | Table | Figure


@dataclass
class Report:
    title: str
    blocks: list[Block] = field(default_factory=list)

    def add(self, *blocks: Block) -> None:
        self.blocks.extend(blocks)

    def figures(self) -> list[Figure]:
        return [b for b in self.blocks if isinstance(b, Figure)]


_CSS = """
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 1200px; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.85em; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: right; }
th { background: #f3f3f3; } td:first-child, td:nth-child(2) { text-align: left; }
caption { caption-side: bottom; font-size: 0.85em; color: #555; padding-top: 4px; }
figure { margin: 1.2em 0; } figure img { max-width: 100%; border: 1px solid #eee; }
figcaption { font-size: 0.85em; color: #555; }
.scroll { overflow-x: auto; }
"""


def to_html(report: Report) -> str:
    """One self-contained HTML page (PNGs inline as base64 data URIs)."""
    esc = html.escape
    parts = [
        "<!DOCTYPE html>",
        f'<html lang="en"><head><meta charset="utf-8"><title>{esc(report.title)}</title>',
        f"<style>{_CSS}</style></head><body>",
        f"<h1>{esc(report.title)}</h1>",
    ]
    for b in report.blocks:
        if isinstance(b, Heading):
            parts.append(f"<h{b.level}>{esc(b.text)}</h{b.level}>")
        elif isinstance(b, Text):
            parts.extend(f"<p>{esc(p)}</p>" for p in b.text.split("\n\n") if p.strip())
        elif isinstance(b, Table):
            head = "".join(f"<th>{esc(h)}</th>" for h in b.headers)
            body = "".join("<tr>" + "".join(f"<td>{esc(c)}</td>" for c in row) + "</tr>" for row in b.rows)
            cap = f"<caption>{esc(b.caption)}</caption>" if b.caption else ""
            parts.append(
                f'<div class="scroll"><table>{cap}<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table></div>'
            )
        elif isinstance(b, Figure):
            data = base64.b64encode(b.png).decode()
            parts.append(
                f'<figure><img src="data:image/png;base64,{data}" alt="{esc(b.caption)}">'
                f"<figcaption>{esc(b.caption)}</figcaption></figure>"
            )
    parts.append("</body></html>")
    return "\n".join(parts)


def _md_cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def to_markdown(report: Report, fig_dir: Path, link_prefix: str = "figures") -> str:
    """Markdown text; writes every figure as ``fig_dir/<name>.png`` and links it as ``link_prefix/<name>.png``."""
    fig_dir.mkdir(parents=True, exist_ok=True)
    lines = [f"# {report.title}", ""]
    for b in report.blocks:
        if isinstance(b, Heading):
            lines += ["#" * b.level + " " + b.text, ""]
        elif isinstance(b, Text):
            lines += [b.text, ""]
        elif isinstance(b, Table):
            lines.append("| " + " | ".join(_md_cell(h) for h in b.headers) + " |")
            lines.append("|" + "|".join("---" for _ in b.headers) + "|")
            lines += ["| " + " | ".join(_md_cell(c) for c in row) + " |" for row in b.rows]
            lines += ["", f"*{b.caption}*", ""] if b.caption else [""]
        elif isinstance(b, Figure):
            name = re.sub(r"[^A-Za-z0-9_-]", "_", b.name)
            (fig_dir / f"{name}.png").write_bytes(b.png)
            lines += [f"![{_md_cell(b.caption)}]({link_prefix}/{name}.png)", "", f"*{b.caption}*", ""]
    return "\n".join(lines)
