"""Macros for the preprocessor: tokens, `#define` bodies and their expansion.

`fxcompat.preprocess` handles lines, files and directives; this module handles what happens to
tokens: splitting text into preprocessing tokens and writing them back, reading the text of a
`#define` into a `Macro`, and expanding macros with C's rules. Both object-like
(`#define N 4`) and function-like (`#define F(a, b) ...`) macros are supported, with zero
parameters, variadic `...`/`__VA_ARGS__`, argument pre-expansion, `#` stringizing and `##`
pasting (with C99's placemarker rule for empty arguments).

Self-reference follows C's rule (C99 6.10.3.4): while a macro's replacement is rescanned,
including any tokens after it that a call in it reads as arguments, the macro is disabled, and
its name read then is "painted" and never expands, so `#define X X + 1` does not recurse. This
gives the results of Prosser's hide-set algorithm, GCC and Clang (`f(2)(9)` with
`#define f(a) a*g` and `#define g(a) f(a)` is `2*9*g`), but in constant time per token, where
per-token hide sets cost time quadratic in the length of a chain of macros. The rescan runs as a
loop over a stack of pending tokens, where an end marker below each replacement re-enables its
macro when read; only the pre-expansion of arguments recurses, bounded by `MAX_MACRO_NESTING`.

Choices worth knowing:

* A paste that does not make one token (`+ ## -`, or one making a comment marker `//`) keeps
  the two tokens side by side, as MSVC does (and fxc, from the same family), instead of
  failing as GCC does; the renderer keeps them apart with a space.
* `__VA_ARGS__` may be empty (`F(a)` for `F(a, ...)`), as in C++20. GNU's `, ## __VA_ARGS__`
  comma removal, named variadics (`args...`) and `__VA_OPT__` are not supported.
* Work is bounded: every token a replacement produces during one run counts against a budget
  of `MAX_EXPANSION_TOKENS` plus `EXPANSION_TOKENS_PER_LINE` for each source line read (a
  pasted or stringized token counts once more per 16 characters). That stops a doubling macro
  in a fraction of a second while keeping the work for a big legal file linear in its size.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import field

from fxcompat.diagnostics import Code, FxError
from fxcompat.ppexpr import Token, Where
from fxcompat.records import record

__all__ = [
    "EXPANSION_TOKENS_PER_LINE",
    "MAX_EXPANSION_TOKENS",
    "MAX_MACRO_NESTING",
    "Expander",
    "Macro",
    "More",
    "define_body",
    "is_plain",
    "parse_define",
    "render",
    "tokenize",
]

MAX_EXPANSION_TOKENS = 100_000  # tokens all macro expansions of one run may produce, plus:
EXPANSION_TOKENS_PER_LINE = 8  # this many more per source line read, so big files scale
MAX_MACRO_NESTING = 64  # macro calls nested in macro arguments, as in F(F(F(x)))
_CHARS_PER_TOKEN = 16  # how long texts made by '#' and '##' are charged to the budget

# One token and the whitespace before it, each kind in its own group (in this order: lead,
# string, character, number, identifier, operator, other), so `findall` does the work.
_TOKEN_RE = re.compile(
    r"""([ \t\f\v]*)
    (?: ("(?:\\.|[^"\\])*"?)
      | ('(?:\\.|[^'\\])*')
      | (\.?[0-9](?:[eEpP][+-]|[0-9A-Za-z_.])*)
      | ([A-Za-z_][0-9A-Za-z_]*)
      | (<<=|>>=|\.\.\.|->|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||[-+*/%&|^]=|\#\#|::|//|/\*|\*/)
      | ([^ \t\f\v]))""",
    re.VERBOSE | re.ASCII | re.DOTALL,
)
_new_token = tuple.__new__  # builds a Token faster than its constructor, on hot paths
_NAME_AT_RE = re.compile(r"[ \t]*([A-Za-z_][0-9A-Za-z_]*)?", re.ASCII)
_COMMENT_MARKS = frozenset({"//", "/*", "*/"})
_LONE = frozenset("()[]{},;?~")  # tokens that never join with a neighbour into another token
_VA_ARGS = "__VA_ARGS__"

# Asked for the tokens of the next source line when a macro call runs past the tokens in hand:
# with True only if that line starts with '(' (to see whether a macro name is a call), with
# False whatever it holds (to go on reading arguments). None: no more lines may be joined.
More = Callable[[bool], list[Token] | None]


# --- tokens ------------------------------------------------------------------------------------


def tokenize(text: str, offset: int = 0, line: int = 0) -> list[Token]:
    """Split comment-free text into tokens.

    `offset` is the 0-based column where `text` starts and `line` the physical line the tokens
    are given (0: the line of the `Where` in hand).
    """
    tokens: list[Token] = []
    col = offset + 1
    for lead, string, char, number, name, op, other in _TOKEN_RE.findall(text):
        if name:
            kind, spelling = "id", name
        elif other:
            kind, spelling = "other", other
        elif op:
            kind, spelling = "op", op
        elif number:
            kind, spelling = "num", number
        else:
            kind, spelling = ("str", string) if string else ("chr", char)
        col += len(lead)
        tokens.append(_new_token(Token, (kind, spelling, lead, col, False, False, line)))
        col += len(spelling)
    return tokens


def _pastes(left: str, right: str) -> bool:
    """Whether writing token `left` right before token `right` would lex as something else
    (it would exactly when the first token of the joined text is not `left`)."""
    if left in _LONE or right in _LONE:  # quick answer for the most common tokens
        return False
    found = _TOKEN_RE.match(left + right)
    return found is None or found.end() != len(left)


def render(tokens: Sequence[Token], prev: str = "") -> str:
    """Write tokens back as text, adding a space where a macro boundary would paste two tokens.

    `prev` is the text right before the tokens, if it could paste with them: a whole token, or
    just the last character of an operator (every tail of an operator lexes as one, so that
    errs only towards an extra space).
    """
    parts: list[str] = []
    near_macro = False
    for tok in tokens:
        near_macro = near_macro or tok.macro
        if not tok.text:
            parts.append(tok.lead)
            continue
        lead = tok.lead
        if not lead and near_macro and prev and _pastes(prev, tok.text):
            lead = " "
        parts.append(lead + tok.text)
        prev, near_macro = tok.text, tok.macro
    return "".join(parts)


def quote(text: str) -> str:
    """`text` as a string literal."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


# --- definitions -------------------------------------------------------------------------------


@record(frozen=True, slots=True)
class Macro:
    # A macro: its name and replacement tokens, where parameters are tokens of kind 'param'
    # ('raw' next to '##', whose operands are not expanded first), '#param' is one token of
    # kind 'stringize' and '##' is kind 'paste'. `params` is None for an object-like macro; a
    # variadic one's end with '__VA_ARGS__'. `plain`: the body has no parameters and no
    # operators, so it is copied as it is. `dynamic` names a built-in whose body is computed
    # where it is used ('__LINE__' or '__FILE__').
    name: str
    body: tuple[Token, ...]
    params: tuple[str, ...] | None = None
    variadic: bool = False
    plain: bool = True
    dynamic: str | None = None


def _fail(where: Where | None, message: str, col: int) -> FxError:
    """A located error, or an option error for a macro given through the API (no location)."""
    if where is None:
        return FxError.at(Code.OPTION, message)
    return where.error(message, col)


def parse_define(rest: str, offset: int, where: Where) -> Macro:
    """Read the text after `#define` (starting at 0-based column `offset`) into a `Macro`."""
    found = _NAME_AT_RE.match(rest)
    name = found.group(1) if found else None
    if found is None or name is None:
        words = rest.split()
        message = f"a macro name must be an identifier, not {words[0]!r}" if words else ""
        raise where.error(message or "'#define' needs a name", offset)
    if name == "defined":
        raise where.error("'defined' cannot be a macro name", offset + found.start(1) + 1)
    tokens = tokenize(rest[found.end() :], offset + found.end())
    if not rest[found.end() :].startswith("("):  # only '(' right after the name takes params
        body = define_body(tokens, name, None, where)
        return Macro(name, body, plain=is_plain(body))
    end_col = offset + len(rest) + 1
    params, variadic, start = _parameters(tokens, name, where, end_col)
    body = define_body(tokens[start:], name, params, where)
    return Macro(name, body, params, variadic, is_plain(body))


def is_plain(body: Sequence[Token]) -> bool:
    """Whether a body has no parameters and no operators, so it can be copied as it is."""
    return all(tok.kind not in ("param", "raw", "stringize", "paste") for tok in body)


def _parameters(
    tokens: list[Token], name: str, where: Where, end_col: int
) -> tuple[tuple[str, ...], bool, int]:
    """Read `(a, b, ...)` at the start of `tokens`: (names, variadic, index after ')')."""
    if len(tokens) > 1 and tokens[1].text == ")":
        return (), False, 2
    params: list[str] = []
    i = 1
    while True:
        tok = tokens[i] if i < len(tokens) else None
        sep = tokens[i + 1] if i + 1 < len(tokens) else None
        if tok is None or sep is None:
            raise where.error(f"the parameter list of macro {name!r} has no closing ')'", end_col)
        if tok.text == "...":
            params.append(_VA_ARGS)
        elif tok.kind != "id" or tok.text == _VA_ARGS:
            message = f"expected a parameter name in macro {name!r}, found {tok.text!r}"
            raise where.error(message, tok.col)
        elif tok.text in params:
            raise where.error(f"parameter {tok.text!r} appears twice in macro {name!r}", tok.col)
        else:
            params.append(tok.text)
        if sep.text == ")":
            return tuple(params), tok.text == "...", i + 2
        if tok.text == "...":
            message = f"'...' must be the last parameter of macro {name!r}"
            raise where.error(message, sep.col)
        if sep.text != ",":
            message = f"expected ',' or ')' in the parameter list of macro {name!r}, found"
            raise where.error(f"{message} {sep.text!r}", sep.col)
        i += 2


def define_body(
    tokens: Sequence[Token], name: str, params: tuple[str, ...] | None, where: Where | None
) -> tuple[Token, ...]:
    """Replacement tokens: operators and parameters marked, spacing reduced to none or one.

    `params` is None for an object-like macro, where '#' is an ordinary token. `where` is None
    for a macro defined through the API; errors then carry no location.
    """
    body: list[Token] = []
    i = 0
    while i < len(tokens):
        tok = tokens[i]
        lead = " " if tok.lead and body else ""
        if tok.text == "#" and params is not None:
            nxt = tokens[i + 1] if i + 1 < len(tokens) else None
            if nxt is None or nxt.text not in params:
                message = f"'#' in macro {name!r} must be followed by a parameter name"
                raise _fail(where, message, tok.col)
            body.append(Token("stringize", nxt.text, lead, tok.col))
            i += 2
            continue
        if tok.text == _VA_ARGS and _VA_ARGS not in (params or ()):
            message = "'__VA_ARGS__' can only be used in a macro whose parameters end with '...'"
            raise _fail(where, message, tok.col)
        kind = "paste" if tok.text == "##" else tok.kind
        kind = "param" if kind == "id" and tok.text in (params or ()) else kind
        body.append(Token(kind, tok.text, lead, tok.col))
        i += 1
    for k, tok in enumerate(body):  # a parameter next to '##' is pasted as written
        before = body[k - 1].kind if k else ""
        if tok.kind == "param" and "paste" in (before, _kind_at(body, k + 1)):
            body[k] = tok._replace(kind="raw")
    for edge, ends in (("start", body[:1]), ("end", body[-1:])):
        if ends and ends[0].kind == "paste":
            message = f"'##' cannot be at the {edge} of macro {name!r}; it joins two tokens"
            raise _fail(where, message, ends[0].col)
    return tuple(body)


def _kind_at(tokens: Sequence[Token], index: int) -> str:
    return tokens[index].kind if index < len(tokens) else ""


# --- expansion ---------------------------------------------------------------------------------


class Expander:
    """Expands macros in token lists; holds the run's macro table and its expansion budget.

    `macros` is the caller's table, which `#define` and `#undef` change between calls.
    `replacements` counts macro uses replaced so far, so a caller can tell whether a line
    changed; `spent` counts the tokens produced, against `budget`.
    """

    def __init__(self, macros: dict[str, Macro]) -> None:
        self.macros = macros
        self.spent = 0
        self.budget = MAX_EXPANSION_TOKENS
        self.replacements = 0

    def allow_lines(self, count: int) -> None:
        """Raise the budget for `count` more source lines read."""
        self.budget += EXPANSION_TOKENS_PER_LINE * count

    def expand(
        self,
        tokens: list[Token],
        where: Where,
        more: More | None = None,
    ) -> list[Token]:
        """Expand every macro in `tokens`.

        Args:
            tokens: the tokens of one line (or directive).
            where: the line, for errors, `__LINE__` and `__FILE__`.
            more: where a call whose arguments run past `tokens` gets further lines; without
                it the call must end within `tokens`.
        """
        return _Expansion(self, where, more).scan(tokens, 0)


def _end_of(name: str) -> Token:
    """The marker put after a replacement of macro `name`: reading it ends the rescan."""
    return Token("end", name, "", 0)


@record(slots=True)
class _Expansion:
    # One `Expander.expand` call: whose macros, which line, where more lines come from, the
    # outermost macro being expanded (named in the budget error), and how many rescans of each
    # macro's replacement are open (a macro is disabled while that is above zero).
    owner: Expander
    where: Where
    more: More | None
    root: Token | None = None
    open: dict[str, int] = field(default_factory=dict)

    def scan(self, tokens: list[Token], depth: int) -> list[Token]:
        """Expand `tokens`; `depth` counts the argument pre-expansions this one sits in.

        Pending tokens are a stack, the next one last. A replacement is pushed on top of an
        end marker of its macro, so the macro stays disabled until the rescan reads past it.
        """
        out: list[Token] = []
        pending = tokens[::-1]
        macros, opened = self.owner.macros, self.open
        while pending:
            tok = pending.pop()
            if tok.kind == "end":
                opened[tok.text] -= 1
                continue
            macro = macros.get(tok.text) if tok.kind == "id" and not tok.painted else None
            if macro is not None and opened.get(macro.name):
                tok, macro = tok._replace(painted=True), None  # see _read
            if macro is not None:
                if not tok.macro and depth == 0:
                    self.root = tok
                replacement = self._replace(macro, tok, pending, depth)
                if replacement is not None:
                    pending.append(_end_of(macro.name))
                    opened[macro.name] = opened.get(macro.name, 0) + 1
                    pending.extend(reversed(replacement))
                    continue
            out.append(tok)
        return out

    def _read(self, tok: Token) -> Token:
        """Take note of a token read from the pending stack: an end marker re-enables its
        macro, and a macro's name read while it is disabled is painted, never to expand (C's
        rule that stops `#define X X + 1` from recursing)."""
        if tok.kind == "end":
            self.open[tok.text] -= 1
        elif tok.kind == "id" and self.open.get(tok.text) and not tok.painted:
            return tok._replace(painted=True)
        return tok

    def _error(self, message: str, tok: Token) -> FxError:
        return self.where.error(message, tok.col, line=tok.line)

    def _charge(self, count: int) -> None:
        self.owner.spent += count
        if self.owner.spent > self.owner.budget:
            root = self.root or Token("other", "", "", 1)
            message = f"macro expansion at {root.text!r} produces too many tokens (over "
            message += f"{self.owner.budget}); do macros use each other many times over?"
            raise self._error(message, root)

    def _replace(
        self, macro: Macro, tok: Token, pending: list[Token], depth: int
    ) -> list[Token] | None:
        """The replacement of the macro use `tok`, or None when it is not a use after all."""
        if macro.params is None:
            return self._substitute(macro, self._body(macro, tok), tok, [], depth)
        args = self._collect(macro, tok, pending, depth)
        if args is None:
            return None  # a function-like macro's name without '(' is an ordinary name
        return self._substitute(macro, macro.body, tok, args, depth)

    def _body(self, macro: Macro, tok: Token) -> tuple[Token, ...]:
        if macro.dynamic == "__LINE__":
            return (Token("num", str(self.where.presumed(tok.line)), "", 0),)
        if macro.dynamic == "__FILE__":
            return (Token("str", quote(self.where.file_name), "", 0),)
        return macro.body

    # --- arguments ---

    def _next(self, pending: list[Token], name: Token, depth: int) -> Token:
        """Read the next token of an argument list, taking another line when these run out."""
        while not pending:
            line = self.more(False) if self.more is not None and depth == 0 else None
            if line is None:
                message = f"the argument list of macro {name.text!r} is never closed: no ')' "
                if depth:
                    message += "within the macro argument it is part of"
                elif self.more is not None:
                    message += "before the next directive or the end of the file"
                else:
                    message += "on this line"
                raise self._error(message, name)
            pending.extend(reversed(line))
        return self._read(pending.pop())

    def _opens_call(self, tok: Token | None) -> bool:
        """Whether `tok`, before a '(', names a macro call that expanding the arguments makes."""
        if tok is None or tok.kind != "id" or tok.painted or self.open.get(tok.text):
            return False
        macro = self.owner.macros.get(tok.text)
        return macro is not None and macro.params is not None

    def _collect(
        self, macro: Macro, name: Token, pending: list[Token], depth: int
    ) -> list[list[Token]] | None:
        """Read the arguments of a call of `macro` up to its ')', or None if no '(' follows."""
        if not self._open_paren(pending, depth):
            return None
        params, variadic = macro.params or (), macro.variadic
        args: list[list[Token]] = [[]]
        calls: list[bool] = []  # per open '(' inside the arguments: does it start a macro call?
        nested, prev = depth, None
        while True:
            tok = self._next(pending, name, depth)
            if tok.text == "(" and tok.kind == "other":
                calls.append(self._opens_call(prev))
                nested += calls[-1]
                if nested >= MAX_MACRO_NESTING:
                    raise self._nesting_error(name)
            elif tok.text == ")" and tok.kind == "other":
                if not calls:
                    return self._check_count(macro, name, args)
                nested -= calls.pop()
            elif tok.text == "," and not calls and not (variadic and len(args) == len(params)):
                args.append([])
                prev = None
                continue
            if tok.text and tok.kind != "end":
                lead = " " if tok.lead and args[-1] else ""
                args[-1].append(tok if tok.lead == lead else _with_lead(tok, lead))
                prev = tok

    def _open_paren(self, pending: list[Token], depth: int) -> bool:
        """Take the '(' that makes a function-like macro's name a call, if it comes next
        (past the traces of empty macros and the ends of rescans, which it then reads)."""
        i = len(pending) - 1
        while i >= 0 and pending[i].kind in ("empty", "end"):
            i -= 1
        line = None
        if i < 0:  # nothing left in hand: the '(' may start the next line
            line = self.more(True) if self.more is not None and depth == 0 else None
            if line is None:
                return False
            i = 0
        elif pending[i].text != "(":
            return False
        for tok in reversed(pending[i:]):
            self._read(tok)
        del pending[i:]
        if line is not None:
            pending.extend(line[:0:-1])  # all but the '(' the line starts with
        return True

    def _nesting_error(self, name: Token) -> FxError:
        message = f"macro calls are nested more than {MAX_MACRO_NESTING} deep in the arguments"
        return self._error(f"{message} of {name.text!r}", name)

    def _check_count(self, macro: Macro, name: Token, args: list[list[Token]]) -> list[list[Token]]:
        """The arguments of a call, checked against the parameters (an empty `__VA_ARGS__`
        may be left out)."""
        params = macro.params or ()
        if not params and len(args) == 1 and not args[0]:
            return []
        if macro.variadic and len(args) == len(params) - 1:
            return [*args, []]
        if len(args) == len(params):
            return args
        given = 0 if len(args) == 1 and not args[0] else len(args)
        wanted = len(params) - macro.variadic
        least = "at least " if macro.variadic else ""
        plural = "" if wanted == 1 else "s"
        was = "was" if given == 1 else "were"
        message = f"macro {macro.name!r} takes {least}{wanted or 'no'} argument{plural}, but "
        raise self._error(message + f"{given} {was} given", name)

    # --- substitution ---

    def _substitute(
        self,
        macro: Macro,
        body: tuple[Token, ...],
        name: Token,
        args: list[list[Token]],
        depth: int,
    ) -> list[Token]:
        """The body of `macro` with its arguments put in and '#' and '##' applied; never empty
        (an empty result is one 'empty' token keeping the spacing before the name)."""
        self.owner.replacements += 1
        col, line = name.col, name.line
        if macro.plain:
            self._charge(len(body) + 1)
            out = [
                _new_token(Token, (b.kind, b.text, b.lead, col, False, True, line)) for b in body
            ]
        else:
            out = self._operate(macro, name, args, depth)
        if not out:
            return [_new_token(Token, ("empty", "", name.lead, col, False, True, line))]
        out[0] = _with_lead(out[0], name.lead)
        return out

    def _operate(
        self, macro: Macro, name: Token, args: list[list[Token]], depth: int
    ) -> list[Token]:
        """Substitution for a body with parameters or operators. An empty operand of '##' is a
        placemarker: pasting it to anything gives the other side."""
        out: list[Token] = []
        expanded: dict[int, list[Token]] = {}
        paste = left_empty = False
        col, line = name.col, name.line
        for item in macro.body:
            kind = item.kind
            if kind == "paste":
                paste = True
                continue
            if kind in ("param", "raw", "stringize"):
                operand = self._operand(macro, item, name, args, expanded, depth)
                self._charge(len(operand))
            else:
                operand = [_new_token(Token, (kind, item.text, item.lead, col, False, True, line))]
            if paste and not left_empty:
                if operand:
                    self._glue(out, operand, name)
            else:
                out.extend(operand)
                left_empty = not operand
            paste = False
        self._charge(len(macro.body) + 1)
        return out

    def _operand(
        self,
        macro: Macro,
        item: Token,
        name: Token,
        args: list[list[Token]],
        expanded: dict[int, list[Token]],
        depth: int,
    ) -> list[Token]:
        """The tokens a parameter (or '#parameter') in the body stands for."""
        index = (macro.params or ()).index(item.text)
        if item.kind == "stringize":
            text = _stringize(args[index])
            self._charge(len(text) // _CHARS_PER_TOKEN)
            return [_new_token(Token, ("str", text, item.lead, name.col, False, True, name.line))]
        if item.kind == "raw":  # an operand of '##' is not expanded first
            tokens = args[index]
        elif index in expanded:
            tokens = expanded[index]
        else:
            if depth + 1 >= MAX_MACRO_NESTING:
                raise self._nesting_error(name)
            tokens = expanded[index] = self.scan(args[index], depth + 1)
        out = [tok if tok.macro else _in_macro(tok) for tok in tokens]
        if out:
            out[0] = _with_lead(out[0], item.lead)
        return out

    def _glue(self, out: list[Token], operand: list[Token], name: Token) -> None:
        """Paste `operand` onto the end of `out` (`out[-1] ## operand[0]`)."""
        left, right = out[-1], operand[0]
        text = left.text + right.text
        lexed = tokenize(text)
        if len(lexed) == 1 and text not in _COMMENT_MARKS:
            out[-1] = Token(lexed[0].kind, text, left.lead, name.col, False, True, name.line)
            self._charge(len(text) // _CHARS_PER_TOKEN)
        else:  # not one token: keep both, as MSVC does
            out.append(_with_lead(right, ""))
        out.extend(operand[1:])


def _with_lead(tok: Token, lead: str) -> Token:
    """`tok` with other whitespace before it (`_replace`, but several times faster)."""
    return _new_token(Token, (tok.kind, tok.text, lead, tok.col, tok.painted, tok.macro, tok.line))


def _in_macro(tok: Token) -> Token:
    """`tok` marked as part of a macro's replacement (see `render`)."""
    return _new_token(Token, (tok.kind, tok.text, tok.lead, tok.col, tok.painted, True, tok.line))


def _stringize(arg: Sequence[Token]) -> str:
    """`#arg`: the argument's spelling in quotes, spaces between tokens reduced to one, with the
    quotes and backslashes of string and character literals escaped."""
    parts: list[str] = []
    for tok in arg:
        if not tok.text:
            continue
        text = quote(tok.text)[1:-1] if tok.kind in ("str", "chr") else tok.text
        parts.append((" " if tok.lead and parts else "") + text)
    return '"' + "".join(parts) + '"'
