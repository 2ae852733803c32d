"""`record`: a class decorator that makes the same classes as `dataclasses.dataclass`, at a
fraction of the cost of creating them.

Why: the standard decorator writes each class's `__init__`, `__repr__`, `__eq__`, `__hash__`
and frozen `__setattr__` as Python source and compiles it, class by class, at every start of
the process: 190 classes cost ~190 ms of a 0.8 s `fxcompat translate` (`bench/records.py`
measures it beside attrs, msgspec, hand-written classes and lazy creation). `record` writes the
same methods as source too, but compiles each text once per installation: the code objects are
kept in `__pycache__/records.<tag>.methods` beside the `.pyc` files (by the text they were
compiled from, so a changed class compiles anew) and later processes only unmarshal them.

The classes are dataclasses to the standard library: `dataclasses.fields`, `replace`,
`asdict` and `is_dataclass` work on them, and type checkers read `record` as `dataclass`
(PEP 681). What it supports is what fxcompat uses: `init`, `repr`, `eq`, `frozen` and `slots`;
fields with a default, a `default_factory`, `kw_only`, `compare`, `repr` and `init=False`
(all through `dataclasses.field`); `ClassVar` annotations (not fields); `__post_init__`. No
inheritance between records, no `order`, `InitVar` or `KW_ONLY` (each raises TypeError).
"""

from __future__ import annotations

import atexit
import dataclasses
import inspect  # already loaded: dataclasses imports it
import marshal
import os
import sys
from collections.abc import Callable
from types import CodeType, SimpleNamespace
from typing import Any, TypeVar, dataclass_transform, overload

T = TypeVar("T")

_CODE_FILE = "<fxcompat.records>"
_UNSUPPORTED = ("InitVar", "KW_ONLY")


@overload
def record(cls: type[T], /) -> type[T]: ...


@overload
def record(
    *,
    init: bool = True,
    repr: bool = True,
    eq: bool = True,
    frozen: bool = False,
    slots: bool = False,
) -> Callable[[type[T]], type[T]]: ...


@dataclass_transform(field_specifiers=(dataclasses.field, dataclasses.Field))
def record(
    cls: type[T] | None = None,
    /,
    *,
    init: bool = True,
    repr: bool = True,
    eq: bool = True,
    frozen: bool = False,
    slots: bool = False,
) -> type[T] | Callable[[type[T]], type[T]]:
    """`@record` / `@record(frozen=True, slots=True, ...)`: as `@dataclass` with those options."""
    options = _Options(init=init, repr=repr, eq=eq, frozen=frozen, slots=slots)

    def wrap(cls: type[T]) -> type[T]:
        return _make(cls, options)

    return wrap if cls is None else wrap(cls)


class _Options:
    """The decorator's arguments (a plain class: a dataclass here would cost what this module
    saves)."""

    __slots__ = ("eq", "frozen", "init", "repr", "slots")

    def __init__(self, *, init: bool, repr: bool, eq: bool, frozen: bool, slots: bool) -> None:
        self.init, self.repr, self.eq, self.frozen, self.slots = init, repr, eq, frozen, slots


# ---- fields


def _fields_of(cls: type) -> list[dataclasses.Field[Any]]:
    """The class's fields in annotation order, as `dataclasses.Field`s filled in as the standard
    decorator fills them (so `dataclasses.fields` and `replace` read them)."""
    for base in cls.__mro__[1:]:
        if hasattr(base, "__dataclass_fields__"):
            raise TypeError(f"{cls.__qualname__}: a record cannot inherit from a dataclass")
    found: list[dataclasses.Field[Any]] = []
    for name, annotation in inspect.get_annotations(cls).items():
        text = annotation if isinstance(annotation, str) else getattr(annotation, "__name__", "")
        if _is_class_var(text):
            continue
        if any(word in text for word in _UNSUPPORTED):
            raise TypeError(f"{cls.__qualname__}.{name}: records do not support {text}")
        found.append(_field(cls, name, annotation))
    _check_default_order(cls, found)
    return found


def _is_class_var(annotation: str) -> bool:
    return annotation.startswith(("ClassVar", "typing.ClassVar"))


def _field(cls: type, name: str, annotation: Any) -> dataclasses.Field[Any]:
    default = cls.__dict__.get(name, dataclasses.MISSING)
    if isinstance(default, dataclasses.Field):
        f = default
    else:
        if isinstance(default, list | dict | set):
            raise ValueError(
                f"mutable default {type(default)} for field {name} is not allowed: "
                "use default_factory"
            )
        f = dataclasses.field(default=default)
    f.name = name
    f.type = annotation
    f._field_type = dataclasses._FIELD  # type: ignore[attr-defined]  # what fields() keeps
    if f.kw_only is dataclasses.MISSING:
        f.kw_only = False
    return f


def _has_default(f: dataclasses.Field[Any]) -> bool:
    return f.default is not dataclasses.MISSING or f.default_factory is not dataclasses.MISSING


def _check_default_order(cls: type, fields: list[dataclasses.Field[Any]]) -> None:
    seen_default = False
    for f in fields:
        if not f.init or f.kw_only:
            continue
        if _has_default(f):
            seen_default = True
        elif seen_default:
            raise TypeError(f"non-default argument {f.name!r} follows default argument")


# ---- the methods, as source


class _Source:
    """The text of one class's methods: a function `__create__(__cls, __defaults,
    __factories, ...)` returning them by name. The text depends only on the class's shape
    (see `_shape`), never on default values, so classes of one shape share one compiled code."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.methods: list[str] = []

    def method(self, name: str, params: str) -> None:
        self.methods.append(name)
        self.lines.append(f"def {name}({params}):")

    def text(self) -> str:
        body = "\n".join(f"    {line}" for line in self.lines)
        made = ", ".join(f"{name!r}: {name}" for name in self.methods)
        return f"def __create__({_CREATE_PARAMS}):\n{body}\n    return {{{made}}}\n"


_CREATE_PARAMS = "__cls, __defaults, __factories, __setattr, __sentinel, __frozen_error"


def _init(source: _Source, fields: list[dataclasses.Field[Any]], options: _Options) -> None:
    positional: list[str] = []
    keyword: list[str] = []
    body: list[str] = []
    for f in fields:
        if f.default_factory is not dataclasses.MISSING:
            # a local of __create__: one lookup when the class is made, none per call
            source.lines.append(f"__factory_{f.name} = __factories[{f.name!r}]")
        if f.init:
            param = f.name
            if f.default_factory is not dataclasses.MISSING:
                param += "=__sentinel"
            elif f.default is not dataclasses.MISSING:
                param += f"=__defaults[{f.name!r}]"
            (keyword if f.kw_only else positional).append(param)
        value = _init_value(f, options)
        if value is None:
            continue
        if options.frozen:
            body.append(f"__setattr(self, {f.name!r}, {value})")
        else:
            body.append(f"self.{f.name} = {value}")
    if not body:
        body.append("pass")
    params = ["self", *positional]
    if keyword:
        params += ["*", *keyword]
    source.method("__init__", ", ".join(params))
    source.lines += [f"    {line}" for line in body]


def _init_value(f: dataclasses.Field[Any], options: _Options) -> str | None:
    """The expression `__init__` stores in `f`, or None where it stores nothing."""
    has_factory = f.default_factory is not dataclasses.MISSING
    if f.init:
        if not has_factory:
            return f.name
        return f"__factory_{f.name}() if {f.name} is __sentinel else {f.name}"
    if has_factory:
        return f"__factory_{f.name}()"
    if f.default is not dataclasses.MISSING and options.slots:
        return f"__defaults[{f.name!r}]"
    return None  # the class attribute holds the default


def _post_init(source: _Source) -> None:
    source.lines.append("    self.__post_init__()")


def _repr(source: _Source, fields: list[dataclasses.Field[Any]]) -> None:
    parts = ", ".join(f"{f.name}={{self.{f.name}!r}}" for f in fields if f.repr)
    source.method("__repr__", "self")
    source.lines.append(f"    return f'{{self.__class__.__qualname__}}({parts})'")


def _compared(fields: list[dataclasses.Field[Any]], owner: str) -> str:
    names = [f"{owner}.{f.name}" for f in fields if f.compare]
    return f"({', '.join(names)}{',' if len(names) == 1 else ''})"


def _eq(source: _Source, fields: list[dataclasses.Field[Any]]) -> None:
    source.method("__eq__", "self, other")
    source.lines.append("    if other.__class__ is self.__class__:")
    source.lines.append(
        f"        return {_compared(fields, 'self')} == {_compared(fields, 'other')}"
    )
    source.lines.append("    return NotImplemented")


def _hash(source: _Source, fields: list[dataclasses.Field[Any]]) -> None:
    hashed = [f for f in fields if _hashed(f)]
    source.method("__hash__", "self")
    source.lines.append(f"    return hash({_compared(hashed, 'self')})")


def _hashed(f: dataclasses.Field[Any]) -> bool:
    return bool(f.compare if f.hash is None else f.hash)


def _frozen(source: _Source, fields: list[dataclasses.Field[Any]]) -> None:
    names = _names(fields)
    for method, args in (("__setattr__", "self, name, value"), ("__delattr__", "self, name")):
        source.method(method, args)
        source.lines.append(f"    if type(self) is __cls or name in {names}:")
        source.lines.append("        raise __frozen_error(f'cannot assign to field {name!r}')")
        call = f"super(__cls, self).{method}({args.removeprefix('self, ')})"
        source.lines.append(f"    {call}")


def _pickling(source: _Source, fields: list[dataclasses.Field[Any]]) -> None:
    # Frozen slotted instances pickle through these, as the standard decorator's do: the
    # default `__setstate__` would assign through the frozen `__setattr__`.
    names = _names(fields)
    source.method("__getstate__", "self")
    source.lines.append(f"    return [getattr(self, name) for name in {names}]")
    source.method("__setstate__", "self, state")
    source.lines.append(f"    for name, value in zip({names}, state):")
    source.lines.append("        __setattr(self, name, value)")


def _names(fields: list[dataclasses.Field[Any]]) -> str:
    """The fields' names as the source of a tuple."""
    return "(" + "".join(f"{f.name!r}, " for f in fields) + ")"


# ---- making the class


class _FactorySentinel:
    def __repr__(self) -> str:
        return "<factory>"


_FACTORY_SENTINEL = _FactorySentinel()


def _make(cls: type[T], options: _Options) -> type[T]:
    fields = _fields_of(cls)
    if options.slots:
        cls = _with_slots(cls, fields)
    owned = cls.__dict__
    post_init = options.init and "__post_init__" in owned
    own = tuple(name in owned for name in ("__repr__", "__eq__"))
    hash_action = _hash_action(options, "__hash__" in owned and owned["__hash__"] is not None)
    shape = _shape(fields, options, post_init, own, hash_action)
    methods = _compiled(
        shape, cls.__module__, lambda: _source(fields, options, post_init, own, hash_action)
    )(
        cls,
        {f.name: f.default for f in fields if f.default is not dataclasses.MISSING},
        {f.name: f.default_factory for f in fields if f.default_factory is not dataclasses.MISSING},
        object.__setattr__,
        _FACTORY_SENTINEL,
        dataclasses.FrozenInstanceError,
    )
    for name, method in methods.items():
        method.__qualname__ = f"{cls.__qualname__}.{name}"
        setattr(cls, name, method)
    if hash_action == "none":
        cls.__hash__ = None  # type: ignore[assignment]  # eq without frozen: unhashable
    cls.__dataclass_fields__ = {f.name: f for f in fields}  # type: ignore[attr-defined]
    cls.__dataclass_params__ = SimpleNamespace(  # type: ignore[attr-defined]
        init=options.init,
        repr=options.repr,
        eq=options.eq,
        order=False,
        unsafe_hash=False,
        frozen=options.frozen,
    )
    match_args = tuple(f.name for f in fields if f.init and not f.kw_only)
    setattr(cls, "__match_args__", match_args)  # noqa: B010  # mypy refuses the attribute
    return cls


Shape = tuple[Any, ...]


def _shape(
    fields: list[dataclasses.Field[Any]],
    options: _Options,
    post_init: bool,
    own: tuple[bool, ...],
    hash_action: str,
) -> Shape:
    """All that a class's method text depends on (the cache's key: no text is made on a hit)."""
    per_field = tuple(
        (
            f.name,
            f.init,
            bool(f.kw_only),
            f.default_factory is not dataclasses.MISSING,
            f.default is not dataclasses.MISSING,
            f.repr,
            f.compare,
            _hashed(f),
        )
        for f in fields
    )
    flags = (options.init, options.repr, options.eq, options.frozen, options.slots)
    return (_SHAPE_VERSION, flags, post_init, own, hash_action, per_field)


# Bump when the text `_source` writes changes: caches keyed by the old shapes are not read.
_SHAPE_VERSION = 1


def _source(
    fields: list[dataclasses.Field[Any]],
    options: _Options,
    post_init: bool,
    own: tuple[bool, ...],
    hash_action: str,
) -> str:
    source = _Source()
    if options.init:
        _init(source, fields, options)
        if post_init:
            _post_init(source)
    own_repr, own_eq = own
    if options.repr and not own_repr:
        _repr(source, fields)
    if options.eq and not own_eq:
        _eq(source, fields)
    if hash_action == "add":
        _hash(source, fields)
    if options.frozen:
        _frozen(source, fields)
        if options.slots:
            _pickling(source, fields)
    return source.text()


def _hash_action(options: _Options, explicit_hash: bool) -> str:
    """What happens to `__hash__`, as the standard decorator's table decides without
    `unsafe_hash`: 'add' (eq and frozen), 'none' (eq, not frozen) or 'keep'."""
    if not options.eq or explicit_hash:
        return "keep"
    return "add" if options.frozen else "none"


def _with_slots(cls: type[T], fields: list[dataclasses.Field[Any]]) -> type[T]:
    """The class made again with `__slots__` for its fields (slots must exist when a class is
    made), without the class attributes that held the fields' defaults."""
    body = dict(cls.__dict__)
    names = tuple(f.name for f in fields)
    body["__slots__"] = names
    for name in (*names, "__dict__", "__weakref__"):
        body.pop(name, None)
    metaclass: Any = type(cls)
    made = metaclass(cls.__name__, cls.__bases__, body)
    made.__qualname__ = cls.__qualname__
    return made  # type: ignore[no-any-return]


# ---- compiled once per installation


class _CodeCache:
    """Code objects by the shape of class they make (`_shape`), read from and written to one
    file beside this module's `.pyc` (when Python writes bytecode and the folder is writable)."""

    def __init__(self) -> None:
        self.path = _cache_path()
        self.codes: dict[Shape, CodeType] = self._read()
        self.added = False

    def _read(self) -> dict[Shape, CodeType]:
        if self.path is None:
            return {}
        try:
            with open(self.path, "rb") as handle:
                data = handle.read()
            if not data.startswith(_MAGIC):
                return {}
            # loads of the bytes read at once: marshal.load reads a file object piecemeal,
            # ten times slower
            loaded = marshal.loads(memoryview(data)[len(_MAGIC) :])
        except (OSError, ValueError, EOFError, TypeError):
            return {}  # no cache yet, or a damaged one: compile again
        if not isinstance(loaded, dict):
            return {}
        return {k: v for k, v in loaded.items() if isinstance(k, tuple) and isinstance(v, CodeType)}

    def code(self, shape: Shape, text: Callable[[], str]) -> CodeType:
        code = self.codes.get(shape)
        if code is None:
            code = compile(text(), _CODE_FILE, "exec")
            self.codes[shape] = code
            if not self.added and self.path is not None:
                atexit.register(self.write)
            self.added = True
        return code

    def write(self) -> None:
        """Keep the cache for the next process: written whole to a temporary file, renamed
        over the old one (a process reading it meanwhile sees one or the other)."""
        if self.path is None or sys.dont_write_bytecode:
            return
        import tempfile  # here, at exit: most processes find the cache complete

        folder = os.path.dirname(self.path)
        try:
            os.makedirs(folder, exist_ok=True)
            handle, temporary = tempfile.mkstemp(dir=folder, prefix=".records-")
            with os.fdopen(handle, "wb") as out:
                out.write(_MAGIC)
                marshal.dump(self.codes, out)
            os.chmod(temporary, 0o644)  # as readable as the .pyc files beside it
            os.replace(temporary, self.path)
        except OSError:
            return  # a read-only installation compiles at each start: slower, not wrong


def _cache_path() -> str | None:
    tag = sys.implementation.cache_tag
    if tag is None:
        return None
    folder = os.path.join(os.path.dirname(os.path.abspath(__file__)), "__pycache__")
    if sys.pycache_prefix:
        folder = os.path.join(sys.pycache_prefix, folder.lstrip(os.sep))
    return os.path.join(folder, f"records.{tag}.methods")


def _magic() -> bytes:
    # The interpreter's bytecode version, as `.pyc` files start with it: a cache written by
    # another Python version is not read.
    from importlib.util import MAGIC_NUMBER

    return MAGIC_NUMBER


_MAGIC = _magic()
_CACHE: _CodeCache | None = None


def _compiled(shape: Shape, module: str, text: Callable[[], str]) -> Callable[..., dict[str, Any]]:
    """The `__create__` function of `shape` (its text made by `text` on a cache miss)."""
    global _CACHE
    if _CACHE is None:
        _CACHE = _CodeCache()
    namespace: dict[str, Any] = {}
    exec(_CACHE.code(shape, text), {"__builtins__": __builtins__, "__name__": module}, namespace)
    create: Callable[..., dict[str, Any]] = namespace["__create__"]
    return create
