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

    ``added`` holds templates written after ``groups``, ``extra`` a third set written after those
    (the ``first``/``added``/``extra`` sets of ``manigpt_bt/data/phrasing/*.yaml``); ``pick`` chooses among them only when asked
    (``added=1``: the second set, ``added=2``: the second and the third). Their ids read
    ``<group>.b.<nnn>`` and ``<group>.c.<nnn>``, so the hold-out draws them as groups of their own,
    after every group of the sets before: the held-out ids of the earlier sets, and therefore the
    test splits made without the later ones, stay exactly as they were.
    """

    def __init__(self, groups: dict[str, list[str]], added: dict[str, list[str]] | None = None,
                 extra: dict[str, list[str]] | None = None):
        #: The first set by group; ``self.sets[k]`` every template by group of the first k + 1 sets.
        first: dict[str, list[Template]] = {}
        for group, texts in groups.items():
            if not texts:
                raise DataError(f"template group {group!r} is empty")
            first[group] = [Template(f"{group}.{i:03d}", group, t) for i, t in enumerate(texts)]
        self.first = first
        self.sets = [first]
        self._later: list[list[Template]] = []  # each later set's templates, in order
        for letter, texts_by_group in (("b", added), ("c", extra)):
            grown = dict(self.sets[-1])
            later: list[Template] = []
            for group, texts in (texts_by_group or {}).items():
                if group not in grown:
                    raise DataError(f"added templates for unknown group {group!r}")
                more = [Template(f"{group}.{letter}.{i:03d}", group, t) for i, t in enumerate(texts)]
                grown[group] = grown[group] + more
                later += more
            self.sets.append(grown)
            self._later.append(later)
        self.groups = self.sets[-1]

    def ids(self) -> list[str]:
        """The first set's ids, group by group (the order the hold-out draw relies on)."""
        return [t.id for ts in self.first.values() for t in ts]

    def later_ids(self, k: int) -> list[str]:
        """The ids of later set ``k`` (0: the added set, 1: the extra one), in order."""
        return [t.id for t in self._later[k]]

    def get(self, group: str, added: int = 2) -> list[Template]:
        """The templates of ``group`` in the first set and the ``added`` later ones (default: all)."""
        try:
            return self.sets[int(added)][group]
        except KeyError:
            raise DataError(f"no template group {group!r}") from None

    def pick(self, group: str, rng: random.Random, held_out: frozenset[str] = frozenset(),
             prefer_held_out: float = 0.0, added: int = 0) -> Template:
        """A template of ``group`` (of the first set only, unless ``added``: how many later sets).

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
