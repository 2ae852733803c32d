"""Where keys are in a TOML text: the line, column and width of each key and table header,
by key path, so a scene file's mistakes are located at the key (`tomllib` gives values, not
places). Only what scene files use is read: `key = ...` lines, dotted and quoted keys,
`[table]` and `[[array]]` headers; values are skipped over, brackets and strings included.
"""

from __future__ import annotations

import re

from fxcompat.source import split_lines

Key = tuple[str | int, ...]  # a key's path: ("model", 1, "scale") is the 2nd [[model]]'s scale

_KEY_PART = r"""[A-Za-z0-9_-]+|"(?:[^"\\]|\\.)*"|'[^']*'"""
_HEADER = re.compile(
    rf"\s*(\[\[?)\s*((?:{_KEY_PART})(?:\s*\.\s*(?:{_KEY_PART}))*)\s*\]\]?\s*(#.*)?$"
)
_KEY_LINE = re.compile(rf"\s*((?:{_KEY_PART})(?:\s*\.\s*(?:{_KEY_PART}))*)\s*=")


class KeyLocator:
    """Line, column and width of each key and table header of a TOML text, by key path.

    A best-effort scan, line by line: `[table]` and `[[array]]` headers (counted, so the second
    `[[model]]` is ("model", 1)), `key = value` lines, skipping the continuation lines of
    multi-line arrays and strings. A key inside an inline table is found on its parent's line.
    A path not found falls back to its nearest found parent, then to the first line.
    """

    def __init__(self, text: str):
        self.lines = split_lines(text)
        self.places: dict[Key, tuple[int, int, int]] = {}
        self._scan()

    def _scan(self) -> None:
        table: Key = ()
        counts: dict[Key, int] = {}
        depth, quote = 0, ""
        for number, line in enumerate(self.lines, 1):
            if quote:
                quote = "" if line.count(quote) % 2 else quote
                continue
            if depth > 0:
                depth += _bracket_change(line)
                continue
            header = _HEADER.match(line)
            if header:
                table = self._table(header.group(1), _key_parts(header.group(2)), counts)
                self.places.setdefault(table, (number, header.start(2) + 1, len(header.group(2))))
                continue
            key = _KEY_LINE.match(line)
            if key:
                path = (*table, *_key_parts(key.group(1)))
                self.places.setdefault(path, (number, key.start(1) + 1, len(key.group(1))))
                rest = line[key.end() :]
                depth = max(0, _bracket_change(rest))
                quote = next((q for q in ('"""', "'''") if rest.count(q) % 2), "")

    @staticmethod
    def _table(bracket: str, parts: list[str], counts: dict[Key, int]) -> Key:
        """The path of a header; array-of-tables names resolve to their latest element."""
        path: list[str | int] = []
        for part in parts[:-1] if bracket == "[[" else parts:
            path.append(part)
            if tuple(path) in counts:
                path.append(counts[tuple(path)])
        if bracket != "[[":
            return tuple(path)
        array = (*path, parts[-1])
        counts[array] = counts.get(array, -1) + 1
        return (*array, counts[array])

    def find(self, path: Key) -> tuple[int, int, int]:
        for end in range(len(path), 0, -1):
            place = self.places.get(path[:end])
            if place is None:
                continue
            if end < len(path) and isinstance(path[end], str):
                inline = self._inline(place, str(path[end]))
                if inline is not None:
                    return inline
            return place
        return (1, 1, 1)

    def _inline(self, place: tuple[int, int, int], key: str) -> tuple[int, int, int] | None:
        """`key = ` after the parent key on its own line (an inline table)."""
        line_number, col, _ = place
        pattern = re.compile(rf"(?<![\w-])({re.escape(key)}|\"{re.escape(key)}\")\s*=")
        match = pattern.search(self.lines[line_number - 1], col)
        if match is None:
            return None
        return (line_number, match.start(1) + 1, len(match.group(1)))


def _key_parts(dotted: str) -> list[str]:
    return [part.strip("\"'") for part in re.findall(_KEY_PART, dotted)]


def _bracket_change(text: str) -> int:
    """Opened minus closed brackets and braces in `text`, outside strings and comments."""
    change, quote, escaped = 0, "", False
    for char in text:
        if quote:
            escaped = char == "\\" and not escaped and quote == '"'
            if char == quote and not escaped:
                quote = ""
        elif char in "\"'":
            quote = char
        elif char == "#":
            break
        elif char in "[{":
            change += 1
        elif char in "]}":
            change -= 1
    return change
