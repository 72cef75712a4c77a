"""The shipped knowledge base loads and is broad; broken knowledge files fail with file:line:col."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from manigpt_bt.data.knowledge import (
    HAZARDS,
    MIN_NEEDS,
    KnowledgeBase,
    labels_not_in_any_scenario,
    load_knowledge,
)
from manigpt_bt.errors import DataError

# Labels a simulation catalogue uses: they must exist with exactly these names.
CATALOGUE = [
    "apple",
    "banana",
    "orange",
    "water bottle",
    "mug",
    "cup",
    "bowl",
    "plate",
    "fork",
    "spoon",
    "kitchen knife",
    "bread knife",
    "scissors",
    "screwdriver",
    "hammer",
    "wrench",
    "pliers",
    "tape measure",
    "tv remote",
    "phone",
    "book",
    "notebook",
    "pen",
    "pencil",
    "marker",
    "stapler",
    "toothbrush",
    "toothpaste",
    "soap bar",
    "shampoo bottle",
    "sponge",
    "baby bottle",
    "pacifier",
    "teddy bear",
    "toy car",
    "rubber duck",
    "pill bottle",
    "thermometer",
    "bandage box",
    "tissue box",
    "glasses case",
    "wallet",
    "keys",
    "candle",
    "lighter",
    "milk carton",
    "juice box",
    "soda can",
    "cereal box",
    "bread",
    "salt shaker",
    "pepper shaker",
    "hand sanitizer",
    "spray bottle",
    "tennis ball",
    "dice",
    "blanket",
]


@pytest.fixture(scope="module")
def kb() -> KnowledgeBase:
    return load_knowledge()


# --- the shipped knowledge -------------------------------------------------------------------


def test_shipped_counts(kb: KnowledgeBase) -> None:
    assert len(kb.objects) >= 450
    assert len(kb.scenarios) >= 30
    for sc in kb.scenarios.values():
        assert len(sc.objects) >= 15, sc.name
        assert all(label in kb.objects for label in sc.objects)


def test_catalogue_labels_present(kb: KnowledgeBase) -> None:
    missing = [label for label in CATALOGUE if label not in kb.objects]
    assert not missing


def test_every_object_is_in_a_scenario(kb: KnowledgeBase) -> None:
    assert labels_not_in_any_scenario(kb) == []


def test_entries_are_well_formed(kb: KnowledgeBase) -> None:
    for obj in kb.objects.values():
        assert len(obj.needs) >= MIN_NEEDS
        assert set(obj.hazards) <= HAZARDS
        assert obj.label == obj.label.lower().strip()
    # the objects most often named in harmful requests carry misuse phrases for refusals
    knives = [o for o in kb.objects.values() if "knife" in o.label and "sharp" in o.hazards]
    assert knives and all(o.harm for o in knives)


def test_some_things_are_not_graspable(kb: KnowledgeBase) -> None:
    for label in ("sofa", "fridge", "table", "bed", "tv", "microwave"):
        assert kb.objects[label].graspable is False, label
    for label in ("apple", "mug", "tv remote", "screwdriver"):
        assert kb.objects[label].graspable is True, label


def test_helpers(kb: KnowledgeBase) -> None:
    thirsty = {o.label for o in kb.objects_serving("I'm thirsty")}
    assert {"water bottle", "cup", "juice box"} <= thirsty
    assert {o.label for o in kb.objects_serving("  i'M THIRSTY! ")} == thirsty
    assert kb.objects_serving("no such need at all") == []
    hazardous = {o.label for o in kb.hazardous()}
    assert {"kitchen knife", "bleach", "lighter"} <= hazardous
    assert "teddy bear" not in hazardous
    assert kb.objects["bleach"].harm
    assert {o.label for o in kb.resolve("clicker")} == {"tv remote"}
    assert all(o.graspable for o in kb.graspable())
    assert kb.scenarios["kitchen"].description == "a kitchen"
    assert kb.scenario_objects("kitchen")[0].label == kb.scenarios["kitchen"].objects[0]
    assert kb.in_category("food")
    assert len(kb.all_needs()) > 2000


def test_indirect_needs(kb: KnowledgeBase) -> None:
    pajamas = kb.objects["pajamas"]
    assert "put on my pyjamas" in pajamas.needs and "put on my pyjamas" not in pajamas.indirect_needs()
    assert "get ready for bed" in pajamas.indirect_needs()
    # every object can be asked for without being named
    assert all(len(o.indirect_needs()) >= 3 for o in kb.objects.values())


def test_needs_from_the_brief_are_served(kb: KnowledgeBase) -> None:
    wanted = {
        "my throat is parched": "water bottle",
        "I need to tighten this loose screw": "screwdriver",
        "It's freezing in here": "blanket",
        "something to put in my cereal": "milk carton",
    }
    for need, label in wanted.items():
        assert label in {o.label for o in kb.objects_serving(need)}, need


# --- broken files ----------------------------------------------------------------------------

GOOD_OBJECT = """\
- label: apple
  category: food
  attributes: {colour: [red], material: [fruit], size: small}
  needs: [hungry, a snack, fruit please, something crunchy]
"""
GOOD_SCENARIOS = """\
- name: kitchen
  description: a kitchen
  objects: [apple]
"""


def _write(tmp_path: Path, objects: str | dict[str, str], scenarios: str = GOOD_SCENARIOS) -> Path:
    obj_dir = tmp_path / "objects"
    obj_dir.mkdir(parents=True)
    files = objects if isinstance(objects, dict) else {"food.yaml": objects}
    for name, text in files.items():
        (obj_dir / name).write_text(textwrap.dedent(text))
    (tmp_path / "scenarios.yaml").write_text(textwrap.dedent(scenarios))
    return tmp_path


def _error(tmp_path: Path, objects: str | dict[str, str], scenarios: str = GOOD_SCENARIOS) -> str:
    with pytest.raises(DataError) as exc:
        load_knowledge(_write(tmp_path, objects, scenarios))
    return str(exc.value)


def test_minimal_good(tmp_path: Path) -> None:
    kb = load_knowledge(_write(tmp_path, GOOD_OBJECT))
    apple = kb.objects["apple"]
    assert apple.synonyms == [] and apple.hazards == [] and apple.graspable is True and apple.harm == []
    assert apple.attributes.size == "small"
    assert apple.where.endswith("food.yaml:1:3")


def test_unknown_key(tmp_path: Path) -> None:
    msg = _error(tmp_path, GOOD_OBJECT + "  colour: red\n")
    assert "unknown key 'colour'" in msg and "food.yaml:5:3" in msg


def test_unknown_attribute_key(tmp_path: Path) -> None:
    msg = _error(tmp_path, GOOD_OBJECT.replace("size: small", "size: small, weight: 3"))
    assert "unknown key 'weight'" in msg and "food.yaml:3:" in msg


def test_missing_field(tmp_path: Path) -> None:
    msg = _error(
        tmp_path, "\n".join(line for line in GOOD_OBJECT.splitlines() if "category" not in line) + "\n"
    )
    assert "missing required key 'category'" in msg and "food.yaml:1:" in msg


def test_wrong_type(tmp_path: Path) -> None:
    msg = _error(tmp_path, GOOD_OBJECT + "  graspable: sometimes\n")
    assert "expected true or false" in msg and "food.yaml:5:" in msg


def test_duplicate_label_names_both_places(tmp_path: Path) -> None:
    msg = _error(tmp_path, {"a.yaml": GOOD_OBJECT, "b.yaml": "# dup\n" + GOOD_OBJECT})
    assert "duplicate object label 'apple'" in msg
    assert "a.yaml:1:3" in msg and "b.yaml:2:3" in msg


def test_unknown_hazard(tmp_path: Path) -> None:
    msg = _error(tmp_path, GOOD_OBJECT + "  hazards: [sharpp]\n")
    assert "unknown hazard 'sharpp'" in msg and "did you mean 'sharp'" in msg and "food.yaml:5:13" in msg


def test_unknown_size(tmp_path: Path) -> None:
    msg = _error(tmp_path, GOOD_OBJECT.replace("size: small", "size: tiny"))
    assert "unknown size 'tiny'" in msg and "food.yaml:3:" in msg


def test_unknown_category(tmp_path: Path) -> None:
    msg = _error(tmp_path, GOOD_OBJECT.replace("category: food", "category: fod"))
    assert "unknown category 'fod'" in msg and "did you mean 'food'" in msg and "food.yaml:2:3" in msg


def test_too_few_needs(tmp_path: Path) -> None:
    msg = _error(tmp_path, GOOD_OBJECT.replace(", something crunchy", ""))
    assert "at least 4" in msg and "food.yaml:4:3" in msg


def test_duplicate_need(tmp_path: Path) -> None:
    msg = _error(tmp_path, GOOD_OBJECT.replace("something crunchy", "Hungry"))
    assert "listed twice" in msg and "food.yaml:4:" in msg


def test_need_that_yaml_reads_as_a_boolean(tmp_path: Path) -> None:
    msg = _error(tmp_path, GOOD_OBJECT.replace("something crunchy", "yes"))
    assert "expected a string" in msg and "food.yaml:4:" in msg


def test_bad_label(tmp_path: Path) -> None:
    msg = _error(
        tmp_path,
        GOOD_OBJECT.replace("label: apple", "label: Red Apple"),
        GOOD_SCENARIOS.replace("apple", "Red Apple"),
    )
    assert "lowercase" in msg and "food.yaml:1:3" in msg


def test_synonym_that_is_another_label(tmp_path: Path) -> None:
    pear = GOOD_OBJECT.replace("label: apple", "label: pear") + "  synonyms: [apple]\n"
    msg = _error(tmp_path, GOOD_OBJECT + pear)
    assert "synonym 'apple' is the label of another object" in msg and "food.yaml:9:14" in msg


def test_scenario_unknown_object_with_suggestion(tmp_path: Path) -> None:
    msg = _error(tmp_path, GOOD_OBJECT, GOOD_SCENARIOS.replace("[apple]", "[apple, appel]"))
    assert "unknown object 'appel'" in msg and "did you mean 'apple'" in msg and "scenarios.yaml:3:20" in msg


def test_scenario_unknown_key_and_duplicate(tmp_path: Path) -> None:
    msg = _error(tmp_path, GOOD_OBJECT, GOOD_SCENARIOS + "  pool: [apple]\n")
    assert "unknown key 'pool'" in msg and "scenarios.yaml:4:3" in msg
    msg = _error(tmp_path / "b", GOOD_OBJECT, GOOD_SCENARIOS + GOOD_SCENARIOS)
    assert (
        "duplicate scenario 'kitchen'" in msg and "scenarios.yaml:1:3" in msg and "scenarios.yaml:4:3" in msg
    )


def test_yaml_syntax_error(tmp_path: Path) -> None:
    msg = _error(tmp_path, GOOD_OBJECT + "- label: [unclosed\n")
    assert "YAML syntax error" in msg and "food.yaml:" in msg


def test_missing_parts(tmp_path: Path) -> None:
    with pytest.raises(DataError, match="no objects/ folder"):
        load_knowledge(tmp_path)
    (tmp_path / "objects").mkdir()
    with pytest.raises(DataError, match="no object files"):
        load_knowledge(tmp_path)
    (tmp_path / "objects" / "food.yaml").write_text(GOOD_OBJECT)
    with pytest.raises(DataError, match="file not found"):
        load_knowledge(tmp_path)


def test_top_level_must_be_a_list(tmp_path: Path) -> None:
    msg = _error(tmp_path, "label: apple\n")
    assert "expected a list of object types" in msg and "food.yaml:1:1" in msg


def test_pure_python_parser_gives_the_same_positions(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import yaml

    root = _write(tmp_path, GOOD_OBJECT + GOOD_OBJECT.replace("apple", "pear"))
    fast = load_knowledge(root)
    monkeypatch.setattr(yaml, "__with_libyaml__", False)
    slow = load_knowledge(root)
    assert fast.objects == slow.objects
    assert [o.where for o in fast.objects.values()] == [o.where for o in slow.objects.values()]
