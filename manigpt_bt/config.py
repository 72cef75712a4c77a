"""YAML loading with positions, and typed config dataclasses built from it.

All YAML in the project (trees, robot settings, scenes, knowledge, training configs) is read
through :func:`load_yaml`, so every error can say ``file:line:col``. Mappings come back as
:class:`PosDict` (a dict that remembers where each key was), sequences as :class:`PosList`.
"""

from __future__ import annotations

import dataclasses
import difflib
import re
import types
import typing
from pathlib import Path
from typing import Any, TypeVar

import yaml

from manigpt_bt.errors import ConfigError

_EXPONENT_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)[eE][-+]?\d+")

T = TypeVar("T")


class PosDict(dict):
    """A dict from YAML that remembers the file and the ``(line, col)`` (1-based) of each key."""

    file: str = "<string>"
    line: int = 0
    col: int = 0
    key_pos: dict[str, tuple[int, int]]

    def where(self, key: str | None = None) -> str:
        """``file:line:col`` of ``key`` (or of the mapping itself)."""
        line, col = self.key_pos.get(key, (self.line, self.col)) if key is not None else (self.line, self.col)
        return f"{self.file}:{line}:{col}"


class PosList(list):
    """A list from YAML that remembers where it and each item started."""

    file: str = "<string>"
    line: int = 0
    col: int = 0
    item_pos: list[tuple[int, int]]

    def where(self, index: int | None = None) -> str:
        line, col = self.item_pos[index] if index is not None and index < len(self.item_pos) else (self.line, self.col)
        return f"{self.file}:{line}:{col}"


def _make_loader(file: str) -> type[yaml.SafeLoader]:
    class Loader(yaml.SafeLoader):
        pass

    def construct_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode) -> PosDict:
        loader.flatten_mapping(node)
        out = PosDict()
        out.file, out.line, out.col = file, node.start_mark.line + 1, node.start_mark.column + 1
        out.key_pos = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if not isinstance(key, str | int | float | bool) or key is None:
                raise ConfigError("mapping keys must be plain scalars",
                                  where=f"{file}:{key_node.start_mark.line + 1}:{key_node.start_mark.column + 1}")
            if key in out:
                raise ConfigError(f"duplicate key {key!r}",
                                  where=f"{file}:{key_node.start_mark.line + 1}:{key_node.start_mark.column + 1}")
            out[key] = loader.construct_object(value_node, deep=True)
            out.key_pos[key] = (key_node.start_mark.line + 1, key_node.start_mark.column + 1)
        return out

    def construct_sequence(loader: yaml.SafeLoader, node: yaml.SequenceNode) -> PosList:
        out = PosList(loader.construct_object(child, deep=True) for child in node.value)
        out.file, out.line, out.col = file, node.start_mark.line + 1, node.start_mark.column + 1
        out.item_pos = [(c.start_mark.line + 1, c.start_mark.column + 1) for c in node.value]
        return out

    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, construct_mapping)
    Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, construct_sequence)
    return Loader


def load_yaml_text(text: str, file: str = "<string>") -> Any:
    """Parse YAML text; syntax errors become :class:`ConfigError` with ``file:line:col``."""
    try:
        return yaml.load(text, Loader=_make_loader(file))  # noqa: S506 - SafeLoader subclass
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"{file}:{mark.line + 1}:{mark.column + 1}" if mark else file
        raise ConfigError(f"YAML syntax error: {exc.problem or exc}", where=where) from None
    except yaml.reader.ReaderError as exc:  # control or non-UTF-8 characters in the file
        line = text.count("\n", 0, exc.position) + 1
        col = exc.position - (text.rfind("\n", 0, exc.position) + 1) + 1
        raise ConfigError(f"unreadable character {chr(exc.character)!r} in YAML", where=f"{file}:{line}:{col}") from None


def load_yaml(path: str | Path) -> Any:
    """Read a YAML file; a missing file or bad syntax is a :class:`ConfigError`."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"file not found: {path}") from None
    except OSError as exc:
        raise ConfigError(f"cannot read {path}: {exc.strerror}") from None
    return load_yaml_text(text, str(path))


def did_you_mean(word: str, choices: typing.Iterable[str]) -> str:
    """``"; did you mean 'x'?"`` for the closest choice, or ``""``."""
    close = difflib.get_close_matches(word, list(choices), n=1, cutoff=0.6)
    return f"; did you mean {close[0]!r}?" if close else ""


def _where(data: Any, key: str | None = None) -> str | None:
    return data.where(key) if isinstance(data, PosDict | PosList) else None


def _coerce(value: Any, hint: Any, name: str, where: str | None) -> Any:
    origin = typing.get_origin(hint)
    args = typing.get_args(hint)
    if hint is Any:
        return value
    if origin in (typing.Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        errors = []
        for arg in args:
            if arg is type(None):
                continue
            try:
                return _coerce(value, arg, name, where)
            except ConfigError as exc:
                errors.append(str(exc))
        raise ConfigError(f"{name}: {value!r} is not a valid {hint}", where=where)
    if dataclasses.is_dataclass(hint):
        return from_mapping(hint, value, name=name)
    if origin in (list, tuple):
        if not isinstance(value, list):
            raise ConfigError(f"{name}: expected a list, got {type(value).__name__}", where=where)
        if origin is tuple and args and args[-1] is not Ellipsis:
            if len(value) != len(args):
                raise ConfigError(f"{name}: expected {len(args)} items, got {len(value)}", where=where)
            return tuple(_coerce(v, a, f"{name}[{i}]", _where(value, i) or where) for i, (v, a) in enumerate(zip(value, args, strict=True)))
        item = args[0] if args else Any
        items = [_coerce(v, item, f"{name}[{i}]", _where(value, i) or where) for i, v in enumerate(value)]
        return tuple(items) if origin is tuple else items
    if origin is dict:
        if not isinstance(value, dict):
            raise ConfigError(f"{name}: expected a mapping, got {type(value).__name__}", where=where)
        kt, vt = args or (Any, Any)
        return {_coerce(k, kt, name, where): _coerce(v, vt, f"{name}.{k}", _where(value, k) or where) for k, v in value.items()}
    if hint is float:
        if isinstance(value, str) and _EXPONENT_NUMBER.fullmatch(value.strip()):
            # YAML 1.1 reads "3e-5" (no dot) as a string; it is the way people write small rates.
            return float(value)
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ConfigError(f"{name}: expected a number, got {value!r}", where=where)
        return float(value)
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{name}: expected an integer, got {value!r}", where=where)
        return value
    if hint is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{name}: expected true or false, got {value!r}", where=where)
        return value
    if hint is str:
        if not isinstance(value, str):
            raise ConfigError(f"{name}: expected a string, got {value!r}", where=where)
        return value
    if hint is Path:
        if not isinstance(value, str):
            raise ConfigError(f"{name}: expected a path, got {value!r}", where=where)
        return Path(value)
    return value


def from_mapping(cls: type[T], data: Any, *, name: str | None = None) -> T:
    """Build dataclass ``cls`` from a YAML mapping, rejecting unknown keys and wrong types.

    Missing keys take the field's default; a missing key without default is an error.
    """
    label = name or cls.__name__
    if not isinstance(data, dict):
        raise ConfigError(f"{label}: expected a mapping, got {type(data).__name__}", where=_where(data))
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls) if f.init}
    for key in data:
        if key not in fields:
            raise ConfigError(f"{label}: unknown key {key!r}{did_you_mean(str(key), fields)}; "
                              f"valid keys: {', '.join(fields)}", where=_where(data, key))
    kwargs = {}
    for fname, f in fields.items():
        if fname in data:
            kwargs[fname] = _coerce(data[fname], hints[fname], f"{label}.{fname}", _where(data, fname))
        elif f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING:
            raise ConfigError(f"{label}: missing required key {fname!r}", where=_where(data))
    return cls(**kwargs)


def load_config(cls: type[T], path: str | Path) -> T:
    """Load a YAML file into dataclass ``cls``."""
    return from_mapping(cls, load_yaml(path), name=Path(path).name)


# --------------------------------------------------------------------------- nested training recipes
# A recipe is a dataclass whose top level holds a few options and sections (dataclass-typed fields);
# every option carries its meaning as ``metadata["doc"]`` (made with :func:`opt`).


def opt(default: Any, doc: str) -> Any:
    """A config field whose meaning is ``doc`` (printed by ``manigpt-bt train --help-config``)."""
    if isinstance(default, list | dict):
        return dataclasses.field(default_factory=lambda: type(default)(default), metadata={"doc": doc})
    return dataclasses.field(default=default, metadata={"doc": doc})


def section(cls: type) -> Any:
    """A recipe field holding section ``cls`` (its docstring is the section's meaning)."""
    return dataclasses.field(default_factory=cls, metadata={"doc": cls.__doc__})


def recipe_sections(cls: type) -> dict[str, type]:
    """Section name → section dataclass of recipe ``cls``, in field order."""
    hints = typing.get_type_hints(cls)
    return {f.name: hints[f.name] for f in dataclasses.fields(cls) if dataclasses.is_dataclass(hints[f.name])}


def section_homes(cls: type) -> dict[str, str]:
    """Option name → the section of recipe ``cls`` it lives in."""
    return {f.name: sec for sec, scls in recipe_sections(cls).items() for f in dataclasses.fields(scls)}


def recipe_from_mapping(cls: type[T], data: Any, name: str = "config") -> T:
    """Recipe ``cls`` of a YAML mapping; a key in the wrong section (or an old flat key) is an error
    that names its file:line and the section it belongs in."""
    if isinstance(data, dict):
        sections = recipe_sections(cls)
        home = section_homes(cls)
        top = {f.name for f in dataclasses.fields(cls)}
        for key in data:
            if key not in top and key in home:
                raise ConfigError(f"{name}: {key!r} belongs in the {home[key]!r} section "
                                  f"(as {home[key]}.{key})", where=_where(data, key))
        for sec in sections:
            part = data.get(sec)
            if not isinstance(part, dict):
                continue
            for key in part:
                if key in home and home[key] != sec:
                    raise ConfigError(f"{name}: {sec}.{key} belongs in the {home[key]!r} section",
                                      where=_where(part, key))
                if key in top:
                    raise ConfigError(f"{name}: {sec}.{key} belongs at the top level", where=_where(part, key))
    return from_mapping(cls, data, name=name)


def nest_flat(cls: type, flat: dict, renames: dict[str, str] | None = None) -> dict:
    """The nested mapping of a flat one (an older flat config's keys, each put in its section;
    ``renames`` maps an old flat key to its section's name for it, e.g. ``{"data": "folder"}``)."""
    renames = renames or {}
    home = section_homes(cls)
    nested: dict = {}
    for key, value in flat.items():
        key = renames.get(key, key)
        if key in home:
            nested.setdefault(home[key], {})[key] = value
        else:
            nested[key] = value
    return nested


def recipe_yaml(cfg: Any, title: str, help_cmd: str = "manigpt-bt train --help-config") -> str:
    """The recipe as nested YAML, each option with its meaning as a comment; read back by
    :func:`recipe_from_mapping` (``manigpt-bt train --config`` this file rebuilds the model)."""

    def scalar(value: Any) -> str:
        value = list(value) if isinstance(value, tuple) else value
        return yaml.safe_dump([value], default_flow_style=True, width=10_000).strip()[1:-1]

    lines = [f"# {title}, resolved (every option written out).",
             f"#   manigpt-bt train --config <this file>     (meanings: {help_cmd})"]
    for f in dataclasses.fields(cfg):
        value = getattr(cfg, f.name)
        if dataclasses.is_dataclass(value):
            lines.append(f"{f.name}:  # {' '.join(f.metadata['doc'].split())}")
            for g in dataclasses.fields(value):
                lines.append(f"  {g.name}: {scalar(getattr(value, g.name))}  # {g.metadata['doc']}")
        else:
            lines.append(f"{f.name}: {scalar(value)}  # {f.metadata['doc']}")
    return "\n".join(lines) + "\n"


def config_help(cls: type, indent: str = "") -> str:
    """Every option of ``cls`` with its type, default and meaning (``--help-config``)."""
    hints = typing.get_type_hints(cls)
    out = []
    for f in dataclasses.fields(cls):
        doc = " ".join((f.metadata.get("doc") or "").split())
        if dataclasses.is_dataclass(hints[f.name]):
            out.append(f"{indent}{f.name}:  {doc}")
            out.append(config_help(hints[f.name], indent + "  "))
        else:
            default = f.default if f.default is not dataclasses.MISSING else f.default_factory()
            tname = getattr(hints[f.name], "__name__", str(hints[f.name]))
            out.append(f"{indent}{f.name} ({tname}, default {default!r}): {doc}")
    return "\n".join(out)
