"""The report as one list of blocks, written out both as report.md and as report.html, so that
the two carry the same text, tables, figures and replays.

Text in blocks is Markdown of a small kind: `code`, **bold**, [links](target) and, in Text
blocks, paragraphs and "- " lists. Link targets are paths relative to the report folder.
"""
import html
import re
from dataclasses import dataclass, field
from urllib.parse import quote


@dataclass
class Heading:
    level: int
    text: str


@dataclass
class Para:
    text: str


@dataclass
class Text:
    """Markdown of several paragraphs and lists (such as a batch's machine.md)."""
    text: str


@dataclass
class Table:
    header: list
    rows: list = field(default_factory=list)


@dataclass
class Figure:
    title: str
    src: str
    caption: bool = True  # the title above the figure, in bold


@dataclass
class Video:
    title: str
    src: str
    poster: str


def link_target(path):
    """A relative path as a link target: each part percent-encoded, '/' kept."""
    return quote(path, safe="/")


def md_cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def markdown(blocks):
    out = []
    for b in blocks:
        if isinstance(b, Heading):
            out += ["#" * b.level + " " + b.text, ""]
        elif isinstance(b, (Para, Text)):
            out += [b.text.rstrip("\n"), ""]
        elif isinstance(b, Table):
            out.append("| " + " | ".join(md_cell(c) for c in b.header) + " |")
            out.append("|" + "---|" * len(b.header))
            out += ["| " + " | ".join(md_cell(c) for c in r) + " |" for r in b.rows]
            out.append("")
        elif isinstance(b, Figure):
            if b.caption:
                out += [f"**{b.title}**", ""]
            out += [f"![{b.title}]({link_target(b.src)})", ""]
        elif isinstance(b, Video):
            out += [f"[![{b.title}]({link_target(b.poster)})]({link_target(b.src)})", ""]
    return "\n".join(out)


_INLINE = re.compile(r"`([^`]+)`|\*\*(.+?)\*\*|\[([^\]]+)\]\(([^)\s]+)\)")


def inline_html(text):
    """One line or paragraph of the small Markdown, as HTML."""
    out, pos = [], 0
    for m in _INLINE.finditer(text):
        out.append(html.escape(text[pos:m.start()], quote=False))
        if m.group(1) is not None:
            out.append(f"<code>{html.escape(m.group(1), quote=False)}</code>")
        elif m.group(2) is not None:
            out.append(f"<strong>{inline_html(m.group(2))}</strong>")
        else:
            out.append(f"<a href=\"{html.escape(m.group(4))}\">{inline_html(m.group(3))}</a>")
        pos = m.end()
    out.append(html.escape(text[pos:], quote=False))
    return "".join(out)


def text_html(text):
    """Paragraphs (blank-line separated) and "- " lists as HTML."""
    out = []
    for chunk in re.split(r"\n\s*\n", text.strip("\n")):
        lines = chunk.split("\n")
        if all(line.startswith("- ") for line in lines):
            out.append("<ul>" + "".join(f"<li>{inline_html(line[2:])}</li>" for line in lines)
                       + "</ul>")
        else:
            out.append(f"<p>{inline_html(' '.join(lines))}</p>")
    return "\n".join(out)


STYLE = ("body{font-family:sans-serif;max-width:1200px;margin:auto;padding:1em;line-height:1.4}"
         "table{border-collapse:collapse;margin:0.5em 0 1em}"
         "td,th{border:1px solid #ccc;padding:2px 6px;font-size:13px;text-align:left}"
         "th{background:#f3f3f3}img,video{max-width:100%}"
         "figure{margin:0.5em 0 1.5em}figcaption{font-weight:bold;margin-bottom:0.3em}"
         ".replay{display:inline-block;width:48%;margin:0 1% 1em 0;vertical-align:top}"
         "code{background:#f3f3f3;padding:0 2px}")


def html_page(title, blocks):
    parts = ["<!doctype html>", "<html><head><meta charset=\"utf-8\">",
             f"<title>{html.escape(title)}</title>", f"<style>{STYLE}</style></head><body>"]
    for b in blocks:
        if isinstance(b, Heading):
            parts.append(f"<h{b.level}>{inline_html(b.text)}</h{b.level}>")
        elif isinstance(b, Para):
            parts.append(f"<p>{inline_html(b.text)}</p>")
        elif isinstance(b, Text):
            parts.append(text_html(b.text))
        elif isinstance(b, Table):
            rows = ["<tr>" + "".join(f"<th>{inline_html(str(c))}</th>" for c in b.header) + "</tr>"]
            rows += ["<tr>" + "".join(f"<td>{inline_html(str(c))}</td>" for c in r) + "</tr>"
                     for r in b.rows]
            parts.append("<table>\n" + "\n".join(rows) + "\n</table>")
        elif isinstance(b, Figure):
            cap = f"<figcaption>{inline_html(b.title)}</figcaption>" if b.caption else ""
            parts.append(f"<figure>{cap}<img src=\"{html.escape(link_target(b.src))}\" "
                         f"alt=\"{html.escape(b.title)}\"></figure>")
        elif isinstance(b, Video):
            parts.append(f"<figure class=\"replay\"><figcaption>{inline_html(b.title)}</figcaption>"
                         f"<video controls preload=\"none\" "
                         f"poster=\"{html.escape(link_target(b.poster))}\" "
                         f"src=\"{html.escape(link_target(b.src))}\"></video></figure>")
    parts.append("</body></html>")
    return "\n".join(parts) + "\n"
