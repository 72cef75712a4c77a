"""What a table answers about itself: the questions that keep generated labels unambiguous."""

from __future__ import annotations

from manigpt_bt.data.tables import Table


def table(kb, *labels):
    return Table(kb, [kb.objects[lb] for lb in labels])


def test_needs_are_unique_only_without_look_alikes(kb):
    t = table(kb, "water bottle", "pen", "blanket")
    assert "I'm thirsty" in t.unique_needs(kb.objects["water bottle"])
    # salt and pepper share "my food is bland": neither gets that need, and neither gets any need at all
    t = table(kb, "salt shaker", "pepper grinder", "pen")
    assert t.unique_needs(kb.objects["salt shaker"]) == []
    assert t.substitutes_for(kb.objects["salt shaker"]) == [kb.objects["pepper grinder"]]


def test_attributes_are_offered_only_when_unique(kb):
    t = table(kb, "apple", "scissors", "banana")
    assert t.unique_colours(kb.objects["banana"]) == ["yellow"]
    assert "red" not in t.unique_colours(kb.objects["apple"])  # the scissors are red too
    assert t.unique_materials(kb.objects["scissors"]) == ["metal", "plastic"]
    assert table(kb, "blanket", "pen", "apple").unique_size(kb.objects["blanket"]) == "large"


def test_head_nouns_and_absent_names(kb):
    t = table(kb, "kitchen knife", "coffee mug", "water bottle")
    assert t.head_noun(kb.objects["kitchen knife"]) == "knife"
    assert t.head_noun(kb.objects["water bottle"]) == "bottle"
    assert not t.mentions_nothing_here("knife")  # "the knife" plainly means the kitchen knife
    assert not t.mentions_nothing_here("mug")  # a synonym of the coffee mug
    assert t.mentions_nothing_here("towel")
    assert t.refers_only_to("mug", kb.objects["coffee mug"])
    assert table(kb, "pen", "notebook", "book").head_noun(kb.objects["pen"]) is None  # one word


def test_containers_are_named_by_what_they_hold(tmp_path):
    from data_kb import OBJECTS, SCENARIOS, _obj, write_kb

    from manigpt_bt.data.knowledge import load_knowledge

    extra = [_obj("milk carton", "drink", ["white"], ["cardboard"], "medium",
                  ["something to put in my cereal", "my coffee needs milk", "a glass of milk", "make a milkshake"]),
             _obj("baby bottle", "baby care", ["clear"], ["plastic"], "small",
                  ["feed the baby", "the baby is hungry", "warm some milk for the baby", "night feed"])]
    kb = load_knowledge(write_kb(tmp_path, [*OBJECTS, *extra], SCENARIOS))
    # "the milk" means the carton even beside a baby bottle: only names on the table compete
    assert table(kb, "milk carton", "baby bottle", "apple").content_noun(kb.objects["milk carton"]) == "milk"
    assert table(kb, "baby bottle", "apple").content_noun(kb.objects["baby bottle"]) is None  # not "the baby"
    assert table(kb, "milk carton", "pen").head_noun(kb.objects["milk carton"]) == "carton"
    assert not table(kb, "milk carton", "pen").mentions_nothing_here("milk")  # never an "absent" milk
