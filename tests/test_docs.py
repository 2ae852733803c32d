"""The documentation cannot drift from the code.

- docs/features.md is regenerated in memory by docs/make_features.py and must match;
- every relative link in README.md and docs/*.md must name a file that exists (and, for a
  Markdown file, a heading that exists when the link has a `#fragment`);
- every subcommand, option and choice of the `fxcompat` parser must appear in docs/cli.md;
- the Python examples of docs/porting.md and docs/conventions.md must run from the repository
  root (they draw, so they need the GL context).
"""

from __future__ import annotations

import argparse
import difflib
import importlib.util
import os
import re
from collections.abc import Iterator
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

from fxcompat.cli import _parser

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"
MARKDOWN = [ROOT / "README.md", *sorted(DOCS.glob("*.md"))]
EXAMPLES = [DOCS / "porting.md", DOCS / "conventions.md"]

_FENCE = re.compile(r"^```.*?^```", re.MULTILINE | re.DOTALL)
_INLINE_CODE = re.compile(r"`[^`\n]*`")
_LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
_HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$", re.MULTILINE)


def _relative(path: Path) -> str:
    return path.relative_to(ROOT).as_posix()


def _make_features() -> ModuleType:
    spec = importlib.util.spec_from_file_location("make_features", DOCS / "make_features.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_feature_matrix_is_current() -> None:
    expected = _make_features().render()
    actual = (DOCS / "features.md").read_text(encoding="utf-8")
    if actual != expected:
        diff = difflib.unified_diff(
            actual.splitlines(), expected.splitlines(), "docs/features.md", "generated", lineterm=""
        )
        pytest.fail(
            "docs/features.md is stale: run `.venv/bin/python docs/make_features.py` from the "
            "repository root and check the result in\n" + "\n".join(diff)
        )


# ---- links -----------------------------------------------------------------------------------


def _prose(text: str) -> str:
    """Markdown without code blocks and inline code, where `[a](b)` is not a link."""
    return _INLINE_CODE.sub("", _FENCE.sub("", text))


def slug(heading: str) -> str:
    """The fragment GitHub gives a heading: lower case, punctuation dropped, spaces to '-'.

    >>> slug("BasicEffect, the default effect")
    'basiceffect-the-default-effect'
    """
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading).replace("`", "").lower()
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(path: Path) -> set[str]:
    """Every heading fragment of a Markdown file (repeats get -1, -2 ... as on GitHub)."""
    seen: dict[str, int] = {}
    found = set()
    for heading in _HEADING.findall(_FENCE.sub("", path.read_text(encoding="utf-8"))):
        base = slug(heading)
        count = seen.get(base, 0)
        seen[base] = count + 1
        found.add(base if count == 0 else f"{base}-{count}")
    return found


def _links(path: Path) -> Iterator[str]:
    for target in _LINK.findall(_prose(path.read_text(encoding="utf-8"))):
        if not re.match(r"^[a-z][a-z0-9+.-]*:", target):  # http:, https:, mailto: ...
            yield target


@pytest.mark.parametrize("path", MARKDOWN, ids=_relative)
def test_relative_links_resolve(path: Path) -> None:
    broken = []
    for target in _links(path):
        file_part, _, fragment = target.partition("#")
        linked = (path.parent / file_part).resolve() if file_part else path
        if not linked.exists():
            broken.append(f"{target}: no file {os.path.relpath(linked, ROOT)}")
        elif fragment and linked.suffix == ".md" and fragment not in anchors(linked):
            broken.append(f"{target}: no heading #{fragment} in {_relative(linked)}")
    assert not broken, f"{_relative(path)} has broken links:\n" + "\n".join(broken)


# ---- the CLI reference -----------------------------------------------------------------------


def _subcommands(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices)
    return {}


def _section(text: str, command: str) -> str:
    """The part of docs/cli.md under the `## fxcompat <command>` heading."""
    match = re.search(rf"^## `fxcompat {command}\b.*?(?=^## |\Z)", text, re.MULTILINE | re.DOTALL)
    assert match, f"docs/cli.md has no '## `fxcompat {command} ...`' section"
    return match.group(0)


def _mentions(text: str, word: str) -> bool:
    return re.search(rf"(?<![\w-]){re.escape(word)}(?![\w-])", text) is not None


def _undocumented(text: str, parser: argparse.ArgumentParser) -> list[str]:
    missing = []
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            continue
        missing += [o for o in action.option_strings if not _mentions(text, f"`{o}")]
        choices = [str(c) for c in action.choices or ()]
        missing += [f"{action.dest}={c}" for c in choices if not _mentions(text, c)]
    return missing


def test_cli_reference_documents_every_option() -> None:
    text = (DOCS / "cli.md").read_text(encoding="utf-8")
    parser = _parser()
    missing = [f"fxcompat {o}" for o in _undocumented(text.split("\n## ")[0], parser)]
    for name, sub in _subcommands(parser).items():
        missing += [f"fxcompat {name} {o}" for o in _undocumented(_section(text, name), sub)]
    assert not missing, "docs/cli.md does not document:\n" + "\n".join(missing)


# ---- examples --------------------------------------------------------------------------------


def _python_blocks(path: Path) -> list[str]:
    text = path.read_text(encoding="utf-8")
    return re.findall(r"^```python\n(.*?)^```", text, re.MULTILINE | re.DOTALL)


@pytest.mark.parametrize("path", EXAMPLES, ids=_relative)
def test_python_examples_run(path: Path, ctx: Any, monkeypatch: pytest.MonkeyPatch) -> None:
    """Each file's blocks run in order in one namespace, from the repository root, on the
    session's GL context (checked free of GL errors after). They write nothing."""
    blocks = _python_blocks(path)
    assert blocks, f"{_relative(path)} has no Python examples"
    monkeypatch.chdir(ROOT)
    namespace: dict[str, Any] = {"__name__": "__docs__"}
    for number, block in enumerate(blocks, start=1):
        exec(compile(block, f"{_relative(path)}, example {number}", "exec"), namespace)
