"""MkDocs hook: maths rendered at build time to MathML, so the site needs no script or network.

The pages' TeX (arithmatex ``\\(...\\)`` / ``\\[...\\]`` from ``$...$`` / ``$$...$$`` in
docs/*.md and the docstrings, ``$...$`` in the notebooks' markdown cells) is converted with
latex2mathml (pure Python) into ``<math>`` elements, which browsers render natively; no
MathJax/KaTeX is loaded from anywhere.  The notebook template's MathJax stubs (an empty
``<script src="">`` and its configuration) are dropped.  A formula the converter cannot
read, or one with a command it does not know, fails the build (a silently raw formula
would be a broken page).
"""

from __future__ import annotations

import html
import re

from latex2mathml.converter import convert

_ARITHMATEX = re.compile(
    r'<(?P<tag>span|div) class="arithmatex">\s*(?:\\\((?P<inline>.*?)\\\)|\\\[(?P<block>.*?)\\\])'
    r"\s*</(?P=tag)>", re.S)
_NB_MARKDOWN = re.compile(r'(<div class="[^"]*jp-MarkdownOutput[^"]*"[^>]*>)(.*?)(</div>)', re.S)
_NB_CODE = re.compile(r"(<code>.*?</code>|<pre>.*?</pre>)", re.S)
_NB_MATH = re.compile(r"\$\$(?P<block>.+?)\$\$|(?<![\\$])\$(?P<inline>[^$\n]+?)\$", re.S)
_UNKNOWN = re.compile(r"<m[ion][^>]*>(\\[A-Za-z]+)</m[ion]>")
_NB_MATHJAX = re.compile(
    r'<!-- Load mathjax -->\s*<script src="">\s*</script>\s*<!-- MathJax configuration -->\s*'
    r'<script type="text/x-mathjax-config">.*?</script>', re.S)


def mathml(tex: str, *, display: bool) -> str:
    """``tex`` (HTML-escaped, as the pages hold it) as a MathML element."""
    source = html.unescape(tex).strip()
    try:
        out = convert(source, display="block" if display else "inline")
    except Exception as exc:  # the converter's errors have no common base class
        raise ValueError(f"cannot render the formula {source!r} to MathML: {exc}") from None
    unknown = _UNKNOWN.search(out)  # latex2mathml prints a command it lacks as a token
    if unknown:
        raise ValueError(f"cannot render the formula {source!r} to MathML: no "
                         f"{html.unescape(unknown.group(1))} command")
    return out


def _arithmatex(m: re.Match) -> str:
    if m.group("block") is not None:
        return f'<div class="arithmatex">{mathml(m.group("block"), display=True)}</div>'
    return f'<span class="arithmatex">{mathml(m.group("inline"), display=False)}</span>'


def _notebook_cell(m: re.Match) -> str:
    parts = _NB_CODE.split(m.group(2))  # odd entries are code: their dollars stay literal

    def one(k: re.Match) -> str:
        block = k.group("block")
        return mathml(block, display=True) if block is not None else mathml(
            k.group("inline"), display=False)

    body = "".join(p if i % 2 else _NB_MATH.sub(one, p) for i, p in enumerate(parts))
    return m.group(1) + body + m.group(3)


def render_maths(page_html: str) -> str:
    """Every formula of one page's HTML as MathML (see the module docstring)."""
    out = _ARITHMATEX.sub(_arithmatex, page_html)
    if "jp-MarkdownOutput" in out:
        out = _NB_MATHJAX.sub("", out)
        out = _NB_MARKDOWN.sub(_notebook_cell, out)
    return out


def on_page_content(html: str, page, config, files) -> str:
    return render_maths(html)
