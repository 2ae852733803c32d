"""Source text and positions: `SourceFile`, `Span` and the `LineMap` of preprocessed text.

Every later stage speaks of positions as `Span`s in the original files, never in the
preprocessed text: the preprocessor records, for each line it emits, which file and line it
came from, and the parser turns lark's (line, column) in the expanded text back into a `Span`
through `LineMap.span`.
"""

from __future__ import annotations

from dataclasses import field

from fxcompat.records import record

__all__ = ["LineMap", "LineOrigin", "SourceFile", "Span", "split_lines"]


def split_lines(text: str) -> list[str]:
    """The lines of `text`, split at LF, CR LF and lone CR only, without their line breaks;
    like `str.splitlines` (no empty last line after a final line break) but never splitting
    at the other characters `splitlines` takes for line breaks.

    >>> split_lines("a\\r\\nb\\rc\\x0cd\\u2028e\\n")
    ['a', 'b', 'c\\x0cd\\u2028e']
    """
    # fxc, like a C compiler, ends a line at LF, CR LF or a lone CR only; form feed, vertical
    # tab, NEL (U+0085) and the Unicode line and paragraph separators are characters within a
    # line (whitespace, in a comment or between tokens): they must not shift later lines.
    if "\r" in text:
        text = text.replace("\r\n", "\n").replace("\r", "\n")
    lines = text.split("\n")
    if lines[-1] == "":
        lines.pop()
    return lines


@record(frozen=True, slots=True)
class SourceFile:
    # name: the path as the user should see it in messages; text: the file's full contents.
    name: str
    text: str

    def line(self, number: int) -> str:
        """Return line `number` (1-based) without its newline, or '' past the end."""
        lines = split_lines(self.text)
        return lines[number - 1] if 1 <= number <= len(lines) else ""


@record(frozen=True, slots=True)
class Span:
    # A 1-based, inclusive start and exclusive end position in `file`; `source` (not compared)
    # lets a diagnostic quote the line without a file registry.
    file: str
    line: int
    col: int
    end_line: int
    end_col: int
    source: SourceFile | None = field(default=None, compare=False, repr=False)

    def __str__(self) -> str:
        return f"{self.file}({self.line},{self.col})"

    @staticmethod
    def point(source: SourceFile, line: int, col: int) -> Span:
        """A zero-width span at `line`, `col` of `source`."""
        return Span(source.name, line, col, line, col + 1, source)


@record(frozen=True, slots=True)
class LineOrigin:
    # Where one line of preprocessed text came from: a line of `source`, and whether macro
    # expansion changed it (then columns are only approximate).
    source: SourceFile
    line: int
    expanded: bool = False


@record(frozen=True, slots=True)
class LineMap:
    # origins[i] is the origin of output line i + 1.
    origins: tuple[LineOrigin, ...]

    def origin(self, out_line: int) -> LineOrigin:
        """The origin of 1-based output line `out_line`, clamped to the last line."""
        if not self.origins:
            raise ValueError("empty line map")
        index = min(max(out_line, 1), len(self.origins)) - 1
        return self.origins[index]

    def span(
        self, line: int, col: int, end_line: int | None = None, end_col: int | None = None
    ) -> Span:
        """Map a (line, col)-(end_line, end_col) range of the output back to the original file."""
        origins = self.origins
        end_line = line if end_line is None else end_line
        if 0 < line <= len(origins) and 0 < end_line <= len(origins):
            # One call per AST node while parsing: index directly when no clamping is needed.
            start, end = origins[line - 1], origins[end_line - 1]
        else:
            start, end = self.origin(line), self.origin(end_line)
        if end.source is not start.source:
            end, end_col = start, None
        return Span(
            start.source.name,
            start.line,
            col,
            end.line,
            col + 1 if end_col is None else end_col,
            start.source,
        )
