"""Fixtures of the evaluation tests."""

from __future__ import annotations

import pytest

from manigpt_bt.data.knowledge import Attributes, KnowledgeBase, ObjectType, Scenario


@pytest.fixture(scope="session")
def tiny_kb() -> KnowledgeBase:
    def obj(label, colour, material, size, synonyms=(), category="kitchenware", needs=(), harm=()):
        needs = list(needs) or [f"something only a {label} is good for {i}" for i in range(4)]
        return ObjectType(label=label, category=category, attributes=Attributes(list(colour), list(material), size),
                          needs=needs, synonyms=list(synonyms), harm=list(harm))

    objects = {o.label: o for o in [
        obj("apple", ["red", "green"], ["fruit"], "small", ["fruit"], category="food",
            needs=["I'm hungry", "a piece of fruit", "something crunchy to eat", "I skipped breakfast"]),
        obj("cup", ["white"], ["ceramic"], "small", ["mug", "teacup"],
            needs=["make some tea", "I want a hot drink", "somewhere to pour my coffee", "my tea needs a cup"]),
        obj("bread knife", ["silver"], ["steel"], "medium", ["serrated knife"], category="tool",
            needs=["slice the loaf", "cut some bread", "I'm making sandwiches", "trim the crust"],
            harm=["stab someone", "hurt my neighbour"]),
        obj("plate", ["white"], ["porcelain"], "medium", ["dish"], category="tableware",
            needs=["serve the cake", "somewhere to put my toast", "lay the table", "dish up dinner"]),
        obj("milk carton", ["white", "blue"], ["cardboard"], "medium", ["milk"], category="drink",
            needs=["something to put in my cereal", "my coffee needs milk", "make hot chocolate", "make a milkshake"]),
        obj("toaster", ["silver"], ["metal"], "large", category="appliance",
            needs=["toast some bread", "warm up a bagel", "crispy bread for breakfast", "make toast"]),
        obj("stapler", ["black"], ["plastic"], "small", category="office",
            needs=["staple these pages", "keep my papers together", "fix the poster", "bind the report"]),
    ]}
    return KnowledgeBase(objects=objects, scenarios={"kitchen": Scenario("kitchen", "a kitchen", list(objects))})
