"""The dialogue generator's words, read from the YAML files in ``phrasing/`` beside this module.

The folder holds, by what they say (``docs/data.md``, "Language"):

- ``requests.yaml``, ``needs.yaml``, ``follow_ups.yaml``, ``in_view.yaml``, ``chitchat.yaml``,
  ``harmful.yaml``: human-side template *groups* (``groups:``), each in up to three sets, ``first``,
  ``added`` (``--more-templates``) and ``extra`` (``--extra-templates``);
- ``banks.yaml``: which groups make each :class:`~manigpt_bt.data.templating.TemplateBank`, in the
  order each set lists them (the order template ids and the held-out draw follow);
- ``composition.yaml``: openers, closers, context, mentions and exclusions put around a template;
- ``replies.yaml``: the robot's replies by situation and the reasons a grasp fails.

Plain ``lists:`` hold lines that are not held out (openers, grasp failures, ...). This module only
reads and checks the files; what is said when is ``manigpt_bt.data.generator``'s job.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib.resources import files
from pathlib import Path
from typing import Any

import yaml

from manigpt_bt.data.templating import TemplateBank
from manigpt_bt.errors import DataError

#: The template sets, in the order they were written; a later set's ids come after the earlier ones'.
SETS = ("first", "added", "extra")
#: The key that holds the template of an entry that carries more than its text (a small-talk line
#: and its replies, a knowledge question and its answer).
_TEXT_KEYS = ("say", "ask")
_SECTIONS = {"groups", "lists", "replies"}

try:  # the C loader when PyYAML has it: the folder is ~3,000 lines
    _Loader = yaml.CSafeLoader
except AttributeError:  # pragma: no cover
    _Loader = yaml.SafeLoader


@dataclass(frozen=True)
class Phrasing:
    """Everything in the folder: ``groups[group][set]`` entries, ``lists[name]``, ``replies[group]``
    and ``banks[bank][set]`` group names."""

    groups: dict[str, dict[str, list[Any]]]
    lists: dict[str, list[Any]]
    replies: dict[str, list[str]]
    banks: dict[str, dict[str, list[str]]]


def _read(name: str, text: str) -> Any:
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"{name}:{mark.line + 1}:{mark.column + 1}" if mark else name
        raise DataError(f"{where}: {getattr(exc, 'problem', None) or exc}") from None


def _folder(path: str | Path | None):
    return Path(path) if path is not None else files("manigpt_bt.data").joinpath("phrasing")


@lru_cache(maxsize=4)
def load_phrasing(path: str | Path | None = None) -> Phrasing:
    """Read and check the folder (default: the one shipped in the package)."""
    folder = _folder(path)
    groups: dict[str, dict[str, list[Any]]] = {}
    lists: dict[str, list[Any]] = {}
    replies: dict[str, list[str]] = {}
    where: dict[tuple[str, str], str] = {}
    banks: dict[str, dict[str, list[str]]] | None = None
    names = sorted(f.name for f in folder.iterdir() if f.name.endswith(".yaml"))
    for name in names:
        data = _read(name, folder.joinpath(name).read_text(encoding="utf-8"))
        if name == "banks.yaml":
            banks = data
            continue
        if not isinstance(data, dict) or not set(data) <= _SECTIONS:
            raise DataError(f"phrasing/{name}: expected a mapping of {sorted(_SECTIONS)} at the top")
        for section, target in (("groups", groups), ("lists", lists), ("replies", replies)):
            for key, value in (data.get(section) or {}).items():
                if not isinstance(key, str):  # YAML 1.1 reads a bare yes/no as a boolean
                    raise DataError(f"phrasing/{name}: the name {key!r} in {section} must be a string (quote it)")
                if (section, key) in where:
                    raise DataError(f"phrasing/{name}: {key!r} of {section} is also in phrasing/{where[section, key]}")
                where[section, key] = name
                if section == "groups" and (not isinstance(value, dict) or not set(value) <= set(SETS)):
                    raise DataError(f"phrasing/{name}: group {key!r} must map some of {list(SETS)} to lists")
                if not isinstance(value, (list, dict)) or not value:
                    raise DataError(f"phrasing/{name}: {key!r} is empty")
                target[key] = value
    if banks is None:
        raise DataError(f"no banks.yaml in {folder}")
    if not isinstance(banks, dict):
        raise DataError("phrasing/banks.yaml: expected a mapping of bank names at the top")
    used: set[tuple[str, str]] = set()
    for bank, sets in banks.items():
        for set_name, members in sets.items():
            for g in members:
                if not isinstance(g, str):
                    raise DataError(f"phrasing/banks.yaml: bank {bank!r} names {g!r}: quote it, it must be a string")
                if g not in groups or set_name not in groups[g]:
                    raise DataError(f"phrasing/banks.yaml: bank {bank!r} takes group {g!r} from set {set_name!r}, "
                                    f"which no file of {folder} has")
                used.add((g, set_name))
    unused = sorted(f"{g}.{s}" for g, sets in groups.items() for s in sets if (g, s) not in used)
    if unused:
        raise DataError(f"phrasing/banks.yaml: no bank takes {', '.join(unused)}")
    return Phrasing(groups, lists, replies, banks)


def _text(entry: Any) -> str:
    if isinstance(entry, str):
        return entry
    for key in _TEXT_KEYS:
        if isinstance(entry, dict) and key in entry:
            return entry[key]
    raise DataError(f"a template entry must be a string or have one of {_TEXT_KEYS}: {entry!r}")


def _texts(p: Phrasing, group: str, set_name: str) -> list[str]:
    return [_text(e) for e in p.groups[group][set_name]]


def bank(name: str, phrasing: Phrasing | None = None) -> TemplateBank:
    """The template bank ``name`` of ``banks.yaml`` (``human``, ``smalltalk``, ``harm``, ...)."""
    p = phrasing or load_phrasing()
    try:
        spec = p.banks[name]
    except KeyError:
        raise DataError(f"no template bank {name!r}; banks.yaml has {sorted(p.banks)}") from None
    by_set = [{g: _texts(p, g, s) for g in spec[s]} if s in spec else None for s in SETS]
    return TemplateBank(by_set[0], by_set[1], by_set[2])


def human_bank() -> TemplateBank:
    """Requests, needs, follow-ups and scene questions: the human side's main bank."""
    return bank("human")


def entries_by_id(bank_name: str, key: str, phrasing: Phrasing | None = None) -> dict[str, Any]:
    """``key`` of every entry of a bank by template id (a small-talk line's ``replies``, a knowledge
    question's ``answer``)."""
    p = phrasing or load_phrasing()
    b = bank(bank_name, p)
    out: dict[str, Any] = {}
    for group in b.groups:
        found = [e for s in SETS if s in p.banks[bank_name] and group in p.banks[bank_name][s]
                 for e in p.groups[group][s]]
        for template, entry in zip(b.get(group), found, strict=True):
            out[template.id] = entry[key]
    return out


def lines(name: str, phrasing: Phrasing | None = None) -> list[Any]:
    """One plain list (``openers``, ``grasp_failures``, ``offer_questions``, ...)."""
    p = phrasing or load_phrasing()
    try:
        return p.lists[name]
    except KeyError:
        raise DataError(f"no phrasing list {name!r}; the folder has {sorted(p.lists)}") from None


def reply_templates(phrasing: Phrasing | None = None) -> dict[str, list[str]]:
    """The robot's reply templates by situation group (``replies.yaml``)."""
    return (phrasing or load_phrasing()).replies
