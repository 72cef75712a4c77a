"""A table in front of the robot: the object types on it, and the questions the generator asks of
it ("is this colour unique here?", "does exactly one object serve this need?").

The answers keep generated labels unambiguous: "the red one" is only said when one object on the
table is red, and a need is only turned into ``confirm(x)`` when nothing else on the table could
serve it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import cached_property

from manigpt_bt.data.knowledge import KnowledgeBase, ObjectType, normalise_phrase

#: Materials people name as adjectives ("the wooden one"); the knowledge base also has materials
#: such as "fruit" that nobody would say that way, and those are left out.
MATERIAL_WORDS: dict[str, str] = {
    "metal": "metal", "steel": "steel", "stainless steel": "steel", "iron": "iron", "cast iron": "cast-iron",
    "aluminium": "aluminium", "aluminum": "aluminium", "copper": "copper", "brass": "brass", "silver": "silver",
    "plastic": "plastic", "glass": "glass", "wood": "wooden", "wooden": "wooden", "bamboo": "bamboo",
    "ceramic": "ceramic", "porcelain": "porcelain", "paper": "paper", "cardboard": "cardboard",
    "fabric": "fabric", "cotton": "cotton", "wool": "woollen", "leather": "leather", "rubber": "rubber",
    "silicone": "silicone", "cork": "cork", "stone": "stone", "marble": "marble", "wicker": "wicker",
    "felt": "felt", "foam": "foam", "denim": "denim", "linen": "linen", "velvet": "velvet", "tin": "tin",
    "clay": "clay", "terracotta": "terracotta", "nylon": "nylon", "polyester": "polyester", "wax": "wax",
}


_CONTAINERS = frozenset({"carton", "jar", "bottle", "tub", "tin", "packet", "sachet", "tube", "bag", "pot", "jug", "flask"})
# First words of container labels that are not what the container holds.
_NOT_CONTENTS = frozenset({
    "baby", "spray", "hot", "pill", "tote", "trash", "lunch", "tool", "flower", "plant", "paper", "plastic", "glass",
    "cotton", "mason", "storage", "gift", "bin", "carrier", "freezer", "sandwich", "shopping", "travel", "squeeze",
    "cool", "ice", "wash", "toilet", "medicine", "drinks", "bean", "stock", "muffin", "cake", "test", "dry", "gym",
    "egg", "zip", "makeup", "changing", "mess", "dropper", "hip"})


@dataclass(frozen=True)
class Signature:
    """What makes two object types interchangeable for a need: shared needs or synonyms, or the same
    category and material (an apple and a pear)."""

    needs: frozenset[str]
    names: frozenset[str]
    kind: frozenset[tuple[str, str]]

    @classmethod
    def of(cls, obj: ObjectType) -> Signature:
        return cls(frozenset(normalise_phrase(n) for n in obj.needs),
                   frozenset(normalise_phrase(s) for s in obj.synonyms) | {normalise_phrase(obj.label)},
                   frozenset((obj.category, m) for m in obj.attributes.material))

    def similar(self, other: Signature) -> bool:
        return bool(self.needs & other.needs or self.names & other.names or self.kind & other.kind)


@dataclass
class Table:
    """The objects in view (``objects`` in a dialogue record), in prompt order."""

    kb: KnowledgeBase
    objects: list[ObjectType]
    _sig: dict[str, Signature] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        self._sig = {o.label: signature(o) for o in self.objects}

    @property
    def labels(self) -> list[str]:
        return [o.label for o in self.objects]

    @cached_property
    def label_set(self) -> frozenset[str]:
        return frozenset(self.labels)

    def others(self, obj: ObjectType) -> list[ObjectType]:
        return [o for o in self.objects if o.label != obj.label]

    def has_similar(self, obj: ObjectType) -> bool:
        """Whether something else on the table could stand in for ``obj``."""
        sig = signature(obj)
        return any(sig.similar(self._sig[o.label]) for o in self.objects if o.label != obj.label)

    def similar_to(self, obj: ObjectType) -> list[ObjectType]:
        sig = signature(obj)
        return [o for o in self.objects if o.label != obj.label and sig.similar(self._sig[o.label])]

    def substitutes_for(self, obj: ObjectType) -> list[ObjectType]:
        """Objects here that could stand in for a missing ``obj``: a shared name, or a shared need
        within the same category.

        Stricter than :meth:`similar_to` (which also counts the same category and material),
        because offering a laptop for a missing flash drive would be a poor suggestion.
        """
        sig = signature(obj)
        # A shared need alone can join odd pairs (honey and a face mask both "soothe" something), so
        # a need counts only within one category; a shared name always counts.
        return [o for o in self.objects if o.label != obj.label
                and (sig.names & self._sig[o.label].names
                     or (o.category == obj.category and sig.needs & self._sig[o.label].needs))]

    def unique_needs(self, obj: ObjectType) -> list[str]:
        """Need phrases of ``obj`` that nothing else on the table serves or could serve."""
        if self.has_similar(obj):
            return []
        return [n for n in obj.needs
                if {o.label for o in self.kb.objects_serving(n)} & self.label_set == {obj.label}]

    def refers_only_to(self, name: str, obj: ObjectType) -> bool:
        """Whether ``name`` (a label or synonym) picks out ``obj`` and nothing else on the table."""
        hits = {o.label for o in self.kb.resolve(name)} & self.label_set
        return hits == {obj.label}

    def mentions_nothing_here(self, name: str) -> bool:
        """Whether ``name`` refers to no object on the table (so asking for it is an absent request).

        Besides labels and synonyms, a name that is the last word of a label here ("knife" with a
        bread knife in view) or whose last word is a label here ("coffee mug" with a mug in view)
        would plainly describe something on the table, so it does not count as absent; nor does what a
        container here holds ("milk" with a milk carton in view).
        """
        low = normalise_phrase(name)
        if {o.label for o in self.kb.resolve(name)} & self.label_set:
            return False
        heads = {lb.split()[-1] for lb in self.labels}
        contents = {lb.split()[0] for lb in self.labels if len(lb.split()) == 2 and lb.split()[1] in _CONTAINERS}
        return low not in heads | contents and low.split()[-1] not in self.label_set if low else True

    def content_noun(self, obj: ObjectType) -> str | None:
        """What a container holds, as people name it: "the milk" for a milk carton, "the jam" for a jam jar.

        Only for two-word labels ending in a container word whose first word the object's own needs
        or synonyms mention (so a baby bottle does not become "the baby"), and only when that word
        names nothing else on the table.
        """
        words = obj.label.split()
        if len(words) != 2 or words[1] not in _CONTAINERS or words[0] in _NOT_CONTENTS or words[0].endswith("ing"):
            return None
        content = words[0]
        text = " ".join([*obj.needs, *obj.synonyms]).lower()
        if not re.search(rf"\b{re.escape(content)}\b", text):
            return None
        for o in self.others(obj):
            if any(re.search(rf"\b{re.escape(content)}\b", n.lower()) for n in [o.label, *o.synonyms]):
                return None
        hits = {o.label for o in self.kb.resolve(content)} & self.label_set
        return content if hits <= {obj.label} else None

    def head_noun(self, obj: ObjectType) -> str | None:
        """The last word of a multi-word label ("knife" for "bread knife") when it picks out ``obj``
        alone: no other label or name on the table ends in it, and it is no other object's name here."""
        words = obj.label.split()
        if len(words) < 2 or len(words[-1]) < 3:
            return None
        head = words[-1]
        for o in self.others(obj):
            names = [o.label, *o.synonyms]
            if any(normalise_phrase(n).split()[-1] == head for n in names if n.strip()):
                return None
        hits = {o.label for o in self.kb.resolve(head)} & self.label_set
        return head if hits <= {obj.label} else None

    def modifier_noun(self, obj: ObjectType) -> str | None:
        """The words before the head of a multi-word label ("charcoal" for a charcoal stick, "pink hair"
        for a pink hair tie), as people say "the charcoal" or "that pink hair thing".

        Only when no other label or name on the table shares one of those words, and they name no
        object type of their own (so a laptop charger never becomes "the laptop").
        """
        words = obj.label.split()
        if len(words) < 2:
            return None
        modifier = " ".join(words[:-1])
        mine = set(words[:-1])
        for o in self.others(obj):
            if any(mine & set(normalise_phrase(n).split()) for n in [o.label, *o.synonyms] if n.strip()):
                return None
        if len(mine) == 1 and any(modifier in {c.lower() for c in o.attributes.colour} or modifier in MATERIAL_WORDS or modifier in MATERIAL_WORDS.values()
                                  for o in self.objects):
            return None  # "the red thing" is an attribute reference, and only unique when the colour is
        return modifier if not self.kb.resolve(modifier) else None

    def unique_colours(self, obj: ObjectType) -> list[str]:
        others = {c.lower() for o in self.others(obj) for c in o.attributes.colour}
        return [c for c in obj.attributes.colour if c.lower() not in others]

    def unique_materials(self, obj: ObjectType) -> list[str]:
        def words(o: ObjectType) -> set[str]:
            return {MATERIAL_WORDS[m.lower()] for m in o.attributes.material if m.lower() in MATERIAL_WORDS}
        others = set().union(*(words(o) for o in self.others(obj))) if self.others(obj) else set()
        return sorted(words(obj) - others)

    def unique_size(self, obj: ObjectType) -> str | None:
        """``"large"`` or ``"small"`` when ``obj`` is the only one of that size here."""
        size = obj.attributes.size
        if size not in ("large", "small"):
            return None
        return size if all(o.attributes.size != size for o in self.others(obj)) else None


_SIGNATURES: dict[int, tuple[ObjectType, Signature]] = {}


def signature(obj: ObjectType) -> Signature:
    """Cached per object instance: tables ask for the same signatures thousands of times.

    The object is kept in the cache with its signature so that its ``id`` cannot be reused.
    """
    hit = _SIGNATURES.get(id(obj))
    if hit is None or hit[0] is not obj:
        hit = _SIGNATURES[id(obj)] = (obj, Signature.of(obj))
    return hit[1]
