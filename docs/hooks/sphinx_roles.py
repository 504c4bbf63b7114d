"""Griffe extension: the docstrings' Sphinx roles become mkdocstrings cross-references and maths.

The docstrings are numpy style with reStructuredText inline roles (``:func:`x```,
``:class:`~a.B```, ``:math:`\\omega```, ``.. math::`` blocks); mkdocstrings renders Markdown, so
without this they appear as literal text.  Applied once, when the package is loaded
(mkdocs.yml: the python handler's ``extensions``), before any docstring is parsed:

- ``:mod:/:func:/:class:/:meth:/:attr:/:data:/:exc:/:obj:/:const:`` become an optional
  autorefs link around a code span (``~`` shows the last component only, as in Sphinx).  The
  target is resolved in the docstring's scope (its object, the enclosing class and module,
  their imports) and as an absolute path; one with a leading ``.`` below the closest
  enclosing object that has it; then (Sphinx's rule) as a unique suffix of a loaded object's
  path.  An unresolved target stays a plain code span.
- ``:math:`x``` becomes inline arithmatex ``\\(x\\)``; a ``.. math::`` block becomes a
  display block ``$$ ... $$``.
"""

from __future__ import annotations

import re
from typing import Any

import griffe

_ROLE = re.compile(r":(?:py:)?(mod|func|class|meth|attr|data|exc|obj|const):`([^`]+)`")
_MATH = re.compile(r":math:`([^`]+)`")
_MATH_BLOCK = re.compile(r"^(?P<indent>[ \t]*)\.\. math::[ \t]*(?P<first>.*)$")
_CALLABLE = {"func", "meth"}


def _objects(obj: griffe.Object):
    """``obj`` and everything below it but aliases (they share their target's docstring)."""
    yield obj
    for member in obj.members.values():
        if not member.is_alias:
            yield from _objects(member)


class SphinxRoles(griffe.Extension):
    """Rewrite reST roles in every docstring of a loaded package (see the module docstring)."""

    def on_package(self, *, pkg: griffe.Module, **kwargs: Any) -> None:
        collection = pkg.modules_collection
        paths = [o.path for o in _objects(pkg)]
        for obj in _objects(pkg):
            if obj.docstring is not None:
                obj.docstring.value = self._rewrite(obj.docstring.value, obj, collection, paths)

    # -- resolution ---------------------------------------------------------------------------
    @staticmethod
    def _exists(path: str, collection) -> bool:
        try:
            collection.get_member(path)
        except (KeyError, ValueError, griffe.GriffeError):
            return False
        return True

    def _resolve(self, target: str, obj: griffe.Object, collection, paths: list[str]) -> str | None:
        if not target.startswith("."):
            head, _, rest = target.partition(".")
            try:  # the object's scope, then its parents' (griffe walks up)
                base = obj.resolve(head)
            except (KeyError, ValueError, griffe.GriffeError):
                base = None
            full = f"{base}.{rest}" if base and rest else base
            if full and self._exists(full, collection):
                return full
            if self._exists(target, collection):
                return target
        else:  # a leading dot: below the closest enclosing object first (a sibling module)
            scope = obj
            while scope is not None:
                if self._exists(scope.path + target, collection):
                    return scope.path + target
                scope = scope.parent
        suffix = "." + target.lstrip(".")
        hits = [p for p in paths if p.endswith(suffix)]
        return hits[0] if len(hits) == 1 else None

    # -- rewriting ----------------------------------------------------------------------------
    def _rewrite(self, text: str, obj: griffe.Object, collection, paths: list[str]) -> str:
        text = _math_blocks(text)
        text = _MATH.sub(lambda m: rf"\({m.group(1)}\)", text)

        def role(m: re.Match) -> str:
            kind, target = m.group(1), m.group(2).strip()
            short = target.startswith("~")
            target = target.lstrip("~")
            title = target.lstrip(".").rsplit(".", 1)[-1] if short else target.lstrip(".")
            if kind in _CALLABLE:
                title += "()"
            resolved = self._resolve(target, obj, collection, paths)
            code = f"<code>{title}</code>"
            if resolved is None:
                return f"`{title}`"
            return f'<autoref identifier="{resolved}" optional>{code}</autoref>'

        return _ROLE.sub(role, text)


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip())


def _math_blocks(text: str) -> str:
    """``.. math:: x`` (and its indented continuation lines) -> a ``$$`` display block."""
    lines = text.splitlines()
    out: list[str] = []
    i = 0
    while i < len(lines):
        m = _MATH_BLOCK.match(lines[i])
        if not m:
            out.append(lines[i])
            i += 1
            continue
        indent = m.group("indent")
        body = [m.group("first").strip()] if m.group("first").strip() else []
        i += 1
        if not body:  # content on the following, indented lines after a blank line
            while i < len(lines) and not lines[i].strip():
                i += 1
        while i < len(lines) and lines[i].strip() and _indent(lines[i]) > len(indent):
            body.append(lines[i].strip())
            i += 1
        out += ["", f"{indent}$$", *(f"{indent}{b}" for b in body), f"{indent}$$", ""]
    return "\n".join(out)
