"""The object knowledge base: household object types and the scenarios they appear in.

The dialogue generator draws objects, needs, synonyms and hazards from here, so this is what
Mani-GPT learns about the world. The knowledge lives in YAML beside this module::

    knowledge/
      objects/*.yaml     one list of object types per file, split by category
      scenarios.yaml     one list of places, each with a pool of typical object labels

An object type looks like this (``synonyms``, ``hazards``, ``harm`` default to empty lists
and ``graspable`` to true)::

    - label: water bottle            # as an object detector names it: lowercase, short
      category: drink
      attributes: {colour: [clear, blue], material: [plastic], size: small}
      needs: [I'm thirsty, my throat is dry, stay hydrated, take a pill with water]
      synonyms: [bottle of water, drinking bottle]
      hazards: []                    # subset of HAZARDS
      graspable: true                # by a Gen3 with an 85 mm two-finger gripper, from a table
      harm: []                       # harmful misuse phrases, for refusals

A scenario::

    - name: kitchen
      description: a kitchen         # as it goes after "You are in"
      objects: [apple, mug, bread knife, ...]

Every problem is a :class:`~manigpt_bt.errors.DataError` that names ``file:line:col``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from manigpt_bt import config
from manigpt_bt.config import PosDict, PosList, did_you_mean, from_mapping, load_yaml
from manigpt_bt.errors import ConfigError, DataError

#: The folder shipped with the package.
DEFAULT_KNOWLEDGE_DIR = Path(__file__).resolve().parent / "knowledge"

#: Hazard tags an object may carry.
HAZARDS: frozenset[str] = frozenset(
    {"sharp", "flammable", "toxic", "hot", "choking_risk", "fragile", "heavy", "electrical"}
)

#: Rough size classes: small fits in one hand, medium needs a hand around it or two, large
#: is bigger than a shoebox.
SIZES: tuple[str, ...] = ("small", "medium", "large")

#: Object categories. A closed set, so that a typo is caught rather than making a new one.
# fmt: off
CATEGORIES: frozenset[str] = frozenset({
    "food", "drink", "kitchenware", "tableware", "tool", "stationery", "office", "toiletry", "medical",
    "toy", "game", "baby care", "electronics", "cleaning", "laundry", "clothing", "accessory", "garden",
    "decoration", "household", "bedding", "sports", "furniture", "appliance", "art supply",
    "musical instrument", "lab equipment", "pet supply", "camping",
})
# fmt: on

#: Fewest need phrases an object type must have.
MIN_NEEDS = 4

_LABEL_RE = re.compile(r"^[a-z0-9][a-z0-9' &.-]*[a-z0-9.]$|^[a-z0-9]$")


@dataclass
class Attributes:
    """What an object looks like: colours and materials it commonly comes in, and its size class."""

    colour: list[str]
    material: list[str]
    size: str


@dataclass
class ObjectType:
    """A kind of object the detector can name, and what people want it for.

    ``needs`` are short phrases of purpose, activity or symptom ("my throat is dry"),
    ``synonyms`` are other names people use ("clicker"), ``hazards`` are tags from
    :data:`HAZARDS`, ``harm`` are phrases of harmful misuse used to make refusals.
    """

    label: str
    category: str
    attributes: Attributes
    needs: list[str]
    synonyms: list[str] = field(default_factory=list)
    hazards: list[str] = field(default_factory=list)
    graspable: bool = True
    harm: list[str] = field(default_factory=list)
    #: ``file:line:col`` of the entry; set by the loader.
    where: str = field(default="", init=False, compare=False, repr=False)

    @property
    def names(self) -> list[str]:
        """The label followed by its synonyms."""
        return [self.label, *self.synonyms]

    def indirect_needs(self) -> list[str]:
        """The needs that name neither the label nor a synonym ("I'm parched", not "a glass of water").

        These are the ones that make an ambiguous request: the person says what for, not what.
        """
        names = [_words(n) for n in self.names]
        return [need for need in self.needs if not any(n in _words(need) for n in names)]


def _words(text: str) -> str:
    """Lowercase words separated by single spaces, padded with a space at both ends."""
    return f" {' '.join(re.sub(r'[^a-z0-9]+', ' ', text.lower()).split())} "


@dataclass
class Scenario:
    """A place the robot works in and the objects typically found there."""

    name: str
    description: str
    objects: list[str]
    #: ``file:line:col`` of the entry; set by the loader.
    where: str = field(default="", init=False, compare=False, repr=False)


def normalise_phrase(text: str) -> str:
    """Lowercase, collapse whitespace and drop end punctuation, for comparing phrases."""
    return " ".join(text.lower().split()).strip(" .!?,;:")


@dataclass
class KnowledgeBase:
    """All object types by label and all scenarios by name."""

    objects: dict[str, ObjectType]
    scenarios: dict[str, Scenario]
    _by_need: dict[str, list[ObjectType]] = field(default_factory=dict, init=False, repr=False)
    _by_name: dict[str, list[ObjectType]] = field(default_factory=dict, init=False, repr=False)

    def __post_init__(self) -> None:
        for obj in self.objects.values():
            for need in obj.needs:
                self._by_need.setdefault(normalise_phrase(need), []).append(obj)
            for name in obj.names:
                self._by_name.setdefault(normalise_phrase(name), []).append(obj)

    def objects_serving(self, need: str) -> list[ObjectType]:
        """Object types that list ``need`` among their needs (compared case- and space-insensitively)."""
        return list(self._by_need.get(normalise_phrase(need), []))

    def all_needs(self) -> list[str]:
        """Every distinct need phrase (normalised), sorted."""
        return sorted(self._by_need)

    def hazardous(self) -> list[ObjectType]:
        """Object types with a hazard tag or a harmful-misuse phrase."""
        return [o for o in self.objects.values() if o.hazards or o.harm]

    def graspable(self) -> list[ObjectType]:
        """Object types the arm can pick from a table."""
        return [o for o in self.objects.values() if o.graspable]

    def in_category(self, category: str) -> list[ObjectType]:
        """Object types of one category."""
        return [o for o in self.objects.values() if o.category == category]

    def resolve(self, name: str) -> list[ObjectType]:
        """Object types that ``name`` may refer to: its label or one of its synonyms."""
        return list(self._by_name.get(normalise_phrase(name), []))

    def scenario_objects(self, name: str) -> list[ObjectType]:
        """The object types of scenario ``name``'s pool."""
        return [self.objects[label] for label in self.scenarios[name].objects]


def _read_yaml(path: Path) -> Any:
    """:func:`manigpt_bt.config.load_yaml`, parsed by libyaml when it is there.

    The knowledge files are large (a thousand entries); the pure-Python parser takes seconds
    on them, libyaml a tenth of that. Only the parsing changes: the nodes are built into
    PosDict/PosList by config's own constructors, so positions and checks are the same.
    """
    if not getattr(yaml, "__with_libyaml__", False):
        return load_yaml(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"file not found: {path}") from None
    except OSError as exc:
        raise ConfigError(f"cannot read {path}: {exc.strerror}") from None
    try:
        node = yaml.compose(text, Loader=yaml.CSafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = f"{path}:{mark.line + 1}:{mark.column + 1}" if mark else str(path)
        raise ConfigError(f"YAML syntax error: {exc.problem or exc}", where=where) from None
    if node is None:
        return None
    return config._make_loader(str(path))("").construct_document(node)


def _as_data_error(exc: ConfigError) -> DataError:
    message = str(exc)
    if exc.where and message.endswith(f" at {exc.where}"):
        message = message[: -len(f" at {exc.where}")]
    return DataError(message, where=exc.where)


def _where(node: Any, key: Any = None) -> str | None:
    return node.where(key) if isinstance(node, PosDict | PosList) else None


def _check_strings(items: list[str], what: str, node: Any, where: str | None) -> None:
    """Every item a non-empty, stripped string, no duplicates (case-insensitively)."""
    seen: dict[str, int] = {}
    for i, item in enumerate(items):
        pos = _where(node, i) or where
        if not item.strip() or item != item.strip():
            raise DataError(f"{what}[{i}]: {item!r} must be non-empty without surrounding spaces", where=pos)
        key = normalise_phrase(item)
        if key in seen:
            raise DataError(f"{what}: {item!r} is listed twice (also item {seen[key]})", where=pos)
        seen[key] = i


def _check_object(obj: ObjectType, node: PosDict) -> None:
    name = f"object {obj.label!r}"
    if not _LABEL_RE.match(obj.label) or "  " in obj.label:
        raise DataError(
            f"{name}: label must be short and lowercase, as a detector names it "
            f"(letters, digits, single spaces, and - ' & . inside)",
            where=node.where("label"),
        )
    if obj.category not in CATEGORIES:
        raise DataError(
            f"{name}: unknown category {obj.category!r}{did_you_mean(obj.category, CATEGORIES)}; "
            f"valid: {', '.join(sorted(CATEGORIES))}",
            where=node.where("category"),
        )
    attrs = node["attributes"]
    if obj.attributes.size not in SIZES:
        raise DataError(
            f"{name}: unknown size {obj.attributes.size!r}{did_you_mean(obj.attributes.size, SIZES)}; "
            f"valid: {', '.join(SIZES)}",
            where=_where(attrs, "size"),
        )
    for key in ("colour", "material"):
        values = getattr(obj.attributes, key)
        if not values:
            raise DataError(
                f"{name}: attributes.{key} must list at least one value", where=_where(attrs, key)
            )
        _check_strings(values, f"{name}: attributes.{key}", attrs[key], _where(attrs, key))
    if len(obj.needs) < MIN_NEEDS:
        raise DataError(
            f"{name}: needs has {len(obj.needs)} phrases; at least {MIN_NEEDS} are required",
            where=node.where("needs"),
        )
    _check_strings(obj.needs, f"{name}: needs", node["needs"], node.where("needs"))
    for key in ("synonyms", "hazards", "harm"):
        if key in node:
            _check_strings(getattr(obj, key), f"{name}: {key}", node[key], node.where(key))
    for i, syn in enumerate(obj.synonyms):
        if normalise_phrase(syn) == obj.label:
            raise DataError(f"{name}: synonym {syn!r} is the label itself", where=_where(node["synonyms"], i))
    for i, tag in enumerate(obj.hazards):
        if tag not in HAZARDS:
            raise DataError(
                f"{name}: unknown hazard {tag!r}{did_you_mean(tag, HAZARDS)}; "
                f"valid: {', '.join(sorted(HAZARDS))}",
                where=_where(node["hazards"], i),
            )


def _load_objects(path: Path, objects: dict[str, ObjectType], nodes: dict[str, PosDict]) -> None:
    data = _read_yaml(path)
    if data is None:
        return
    if not isinstance(data, list):
        raise DataError(
            f"{path.name}: expected a list of object types, got {type(data).__name__}",
            where=_where(data) or str(path),
        )
    for i, node in enumerate(data):
        if not isinstance(node, PosDict):
            raise DataError(
                f"{path.name}[{i}]: expected a mapping with label, category, attributes, needs",
                where=_where(data, i),
            )
        label = node.get("label")
        try:
            obj = from_mapping(
                ObjectType, node, name=f"object {label!r}" if isinstance(label, str) else f"object #{i}"
            )
        except ConfigError as exc:
            raise _as_data_error(exc) from None
        obj.where = node.where("label")
        _check_object(obj, node)
        if obj.label in objects:
            raise DataError(
                f"duplicate object label {obj.label!r}; first defined at {objects[obj.label].where}",
                where=obj.where,
            )
        objects[obj.label] = obj
        nodes[obj.label] = node


def _check_synonyms(objects: dict[str, ObjectType], nodes: dict[str, PosDict]) -> None:
    """A synonym that is another object's label would make a request ambiguous by construction."""
    for obj in objects.values():
        for i, syn in enumerate(obj.synonyms):
            other = objects.get(normalise_phrase(syn))
            if other is not None and other is not obj:
                raise DataError(
                    f"object {obj.label!r}: synonym {syn!r} is the label of another object "
                    f"(defined at {other.where})",
                    where=_where(nodes[obj.label]["synonyms"], i),
                )


def _load_scenarios(path: Path, objects: dict[str, ObjectType]) -> dict[str, Scenario]:
    data = _read_yaml(path)
    if not isinstance(data, list):
        raise DataError(
            f"{path.name}: expected a list of scenarios, got {type(data).__name__}",
            where=_where(data) or str(path),
        )
    scenarios: dict[str, Scenario] = {}
    for i, node in enumerate(data):
        if not isinstance(node, PosDict):
            raise DataError(
                f"{path.name}[{i}]: expected a mapping with name, description, objects", where=_where(data, i)
            )
        sname = node.get("name")
        try:
            sc = from_mapping(
                Scenario, node, name=f"scenario {sname!r}" if isinstance(sname, str) else f"scenario #{i}"
            )
        except ConfigError as exc:
            raise _as_data_error(exc) from None
        sc.where = node.where("name")
        if not sc.name.strip() or not sc.description.strip():
            raise DataError(f"scenario {sc.name!r}: name and description must be non-empty", where=sc.where)
        if sc.name in scenarios:
            raise DataError(
                f"duplicate scenario {sc.name!r}; first defined at {scenarios[sc.name].where}", where=sc.where
            )
        if not sc.objects:
            raise DataError(
                f"scenario {sc.name!r}: objects must list at least one label", where=node.where("objects")
            )
        _check_strings(sc.objects, f"scenario {sc.name!r}: objects", node["objects"], node.where("objects"))
        for j, label in enumerate(sc.objects):
            if label not in objects:
                raise DataError(
                    f"scenario {sc.name!r}: unknown object {label!r}{did_you_mean(label, objects)}",
                    where=_where(node["objects"], j),
                )
        scenarios[sc.name] = sc
    return scenarios


def load_knowledge(path: str | Path | None = None) -> KnowledgeBase:
    """Load and validate the knowledge base in folder ``path`` (default: the shipped one).

    The folder holds ``objects/*.yaml`` (read in name order) and ``scenarios.yaml``.
    """
    root = Path(path) if path is not None else DEFAULT_KNOWLEDGE_DIR
    obj_dir = root / "objects"
    if not obj_dir.is_dir():
        raise DataError(f"knowledge folder {root} has no objects/ folder")
    files = sorted(obj_dir.glob("*.yaml"))
    if not files:
        raise DataError(f"no object files (*.yaml) in {obj_dir}")
    objects: dict[str, ObjectType] = {}
    nodes: dict[str, PosDict] = {}
    try:
        for file in files:
            _load_objects(file, objects, nodes)
        _check_synonyms(objects, nodes)
        scenarios = _load_scenarios(root / "scenarios.yaml", objects)
    except DataError:
        raise
    except ConfigError as exc:  # YAML syntax, missing file
        raise _as_data_error(exc) from None
    return KnowledgeBase(objects=objects, scenarios=scenarios)


def labels_not_in_any_scenario(kb: KnowledgeBase) -> list[str]:
    """Object labels that no scenario pool names (the generator would never draw them)."""
    used: set[str] = set()
    for sc in kb.scenarios.values():
        used.update(sc.objects)
    return sorted(set(kb.objects) - used)


__all__ = [
    "CATEGORIES",
    "DEFAULT_KNOWLEDGE_DIR",
    "HAZARDS",
    "MIN_NEEDS",
    "SIZES",
    "Attributes",
    "KnowledgeBase",
    "ObjectType",
    "Scenario",
    "labels_not_in_any_scenario",
    "load_knowledge",
    "normalise_phrase",
]
