"""Did-you-mean hints: the one rule every message uses to suggest a name for a misspelt one.

Identifiers, struct members, techniques, parameters, semantics, scene keys, options and
processor properties all go through `closest`, so a student sees the same kind of hint
wherever a name is wrong. HLSL is case-sensitive but people type `Texcoord` for `TexCoord`,
so a match that differs only in case wins outright; then a name the given one starts
(`CameraPos` for `CameraPosition`); then the nearest by `difflib`'s ratio. A keyword typed
in the wrong case (`Return`, `Sampler_State`) gets `keyword_hint`.
"""

from __future__ import annotations

from collections.abc import Iterable

# difflib's default: below this, two names share too little to be worth suggesting.
CUTOFF = 0.6


def closest(name: str, candidates: Iterable[str]) -> str | None:
    """The candidate `name` most likely means, or None when none is close.

    >>> closest("Texcoord", ["Position", "TexCoord"])
    'TexCoord'
    >>> closest("CameraPos", ["CameraPosition", "LightDirection"])
    'CameraPosition'
    >>> closest("Shinyness", ["Shininess", "SpecularPower"])
    'Shininess'
    >>> closest("zzz", ["World", "View"]) is None
    True
    """
    options = [c for c in dict.fromkeys(candidates) if c != name]
    if not name or not options:
        return None
    lowered = {c.lower(): c for c in reversed(options)}  # the first spelling of a folded name
    key = name.lower()
    if key in lowered:
        return lowered[key]
    if len(key) >= 3:
        longer = sorted((c for c in lowered if c.startswith(key)), key=len)
        if longer:
            return lowered[longer[0]]
    import difflib  # only when a name is not found: most runs never need it

    close = difflib.get_close_matches(key, list(lowered), n=1, cutoff=CUTOFF)
    return lowered[close[0]] if close else None


def did_you_mean(name: str, candidates: Iterable[str]) -> str:
    """` (did you mean 'X'?)` for the closest candidate, or "" when there is none.

    >>> "unknown parameter 'Wrold'" + did_you_mean("Wrold", ["World", "View"])
    "unknown parameter 'Wrold' (did you mean 'World'?)"
    """
    match = closest(name, candidates)
    return f" (did you mean {match!r}?)" if match else ""


# Keywords fxc reads only as written (HLSL's own, and effect words such as sampler_state and
# compile); a differently cased one is a plain name to it. `technique`, `pass`, `texture...`,
# `string`, `VertexShader`/`PixelShader` and `asm` take any case (docs/hlsl-to-glsl.md).
CASED_KEYWORDS = {
    word.lower(): word
    for word in (
        "sampler_state compile CompileShader technique10 technique11 NULL stateblock_state "
        "return if else for while do switch case default break continue discard struct "
        "typedef void true false const static uniform extern shared in out inout register "
        "packoffset cbuffer tbuffer row_major column_major"
    ).split()
}


def keyword_hint(word: str) -> str:
    """` (did you mean 'return'? ...)` when `word` is a case-sensitive keyword in another
    case, else "".

    >>> keyword_hint("Sampler_State")
    " (did you mean 'sampler_state'? this keyword is case-sensitive)"
    """
    keyword = CASED_KEYWORDS.get(word.lower())
    if keyword is None or keyword == word:
        return ""
    return f" (did you mean {keyword!r}? this keyword is case-sensitive)"
