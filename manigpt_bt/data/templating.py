"""A tiny template language: ``[a|b|]`` alternations and ``{slot}`` fields.

``"[could|can] you [pass|hand] me {obj}[ please|]?"`` gives 8 surface forms of one template.
Each template has an id (``direct.017``); the splits hold out whole ids, so test-split phrasings
are new *constructions*, not just new words in old frames.
"""

from __future__ import annotations

import random
import re
from dataclasses import dataclass

from manigpt_bt.errors import DataError

_ALT = re.compile(r"\[([^\[\]]*)\]")
_SLOT = re.compile(r"\{([A-Za-z_0-9]+)\}")


@dataclass(frozen=True)
class Template:
    """One phrasing: ``id`` is ``<group>.<nnn>``, unique across the bank."""

    id: str
    group: str
    text: str

    def slots(self) -> set[str]:
        return set(_SLOT.findall(self.text))

    def render(self, rng: random.Random, **slots: str) -> str:
        """Choose one branch of every alternation, then fill the slots."""
        text = _ALT.sub(lambda m: rng.choice(m.group(1).split("|")), self.text)
        try:
            text = _SLOT.sub(lambda m: slots[m.group(1)], text)
        except KeyError as exc:
            raise DataError(f"template {self.id} needs slot {exc.args[0]!r}; given {sorted(slots)}") from None
        return tidy(text)


def tidy(text: str) -> str:
    """Collapse the double spaces and stray spaces that empty alternations leave behind."""
    text = re.sub(r"\s+", " ", text).strip()
    text = re.sub(r"\s+([,.!?;:])", r"\1", text)
    text = re.sub(r",([.!?])", r"\1", text)
    text = re.sub(r"^[,;]\s*", "", text)
    return text


def capitalise(text: str) -> str:
    return text[:1].upper() + text[1:] if text else text


class TemplateBank:
    """Templates by group; ``allowed`` filters ids (the train split never sees held-out ids).

    ``added`` holds templates written after ``groups`` (``phrasing_more.py``); ``pick`` chooses
    among them only when asked (``added=True``). Their ids read ``<group>.b.<nnn>``, so the
    hold-out draws them as groups of their own, after every first-set group: the held-out
    first-set ids, and therefore the test splits made without them, stay exactly as they were.
    """

    def __init__(self, groups: dict[str, list[str]], added: dict[str, list[str]] | None = None):
        #: The first set by group, and every template by group (first set, then added).
        self.first: dict[str, list[Template]] = {}
        for group, texts in groups.items():
            if not texts:
                raise DataError(f"template group {group!r} is empty")
            self.first[group] = [Template(f"{group}.{i:03d}", group, t) for i, t in enumerate(texts)]
        self.groups = dict(self.first)
        self._added: list[Template] = []  # in order of ``added``
        for group, texts in (added or {}).items():
            if group not in self.groups:
                raise DataError(f"added templates for unknown group {group!r}")
            more = [Template(f"{group}.b.{i:03d}", group, t) for i, t in enumerate(texts)]
            self.groups[group] = self.groups[group] + more
            self._added += more

    def ids(self) -> list[str]:
        """The first set's ids, group by group (the order the hold-out draw relies on)."""
        return [t.id for ts in self.first.values() for t in ts]

    def added_ids(self) -> list[str]:
        return [t.id for t in self._added]

    def get(self, group: str, added: bool = True) -> list[Template]:
        """The templates of ``group``: all of them, or the first set's only."""
        try:
            return self.groups[group] if added else self.first[group]
        except KeyError:
            raise DataError(f"no template group {group!r}") from None

    def pick(self, group: str, rng: random.Random, held_out: frozenset[str] = frozenset(),
             prefer_held_out: float = 0.0, added: bool = False) -> Template:
        """A template of ``group`` (of the first set only, unless ``added``).

        With ``prefer_held_out == 0`` held-out ids are never chosen (training). With a positive value
        (the test split) a held-out template is chosen with that probability, when the group has one.
        """
        templates = self.get(group, added)
        inside = [t for t in templates if t.id in held_out]
        outside = [t for t in templates if t.id not in held_out] or templates
        if inside and prefer_held_out > 0 and rng.random() < prefer_held_out:
            return rng.choice(inside)
        if prefer_held_out > 0:
            return rng.choice(templates)
        return rng.choice(outside)
