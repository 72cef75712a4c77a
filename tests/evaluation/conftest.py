"""Fixtures of the evaluation tests."""

from __future__ import annotations

import pytest

from manigpt_bt.data.knowledge import Attributes, KnowledgeBase, ObjectType, Scenario


@pytest.fixture(scope="session")
def tiny_kb() -> KnowledgeBase:
    def obj(label, colour, material, size, synonyms=(), category="kitchenware"):
        return ObjectType(label=label, category=category, attributes=Attributes(list(colour), list(material), size),
                          needs=["n1", "n2", "n3", "n4"], synonyms=list(synonyms))

    objects = {o.label: o for o in [
        obj("apple", ["red", "green"], ["organic"], "small", ["fruit"], category="food"),
        obj("cup", ["white"], ["ceramic"], "small", ["mug", "teacup"]),
        obj("bread knife", ["silver"], ["steel"], "medium", ["serrated knife"]),
        obj("plate", ["white"], ["ceramic"], "medium", ["dish"]),
        obj("milk carton", ["white", "blue"], ["cardboard"], "medium", ["milk"], category="drink"),
        obj("toaster", ["silver"], ["metal"], "large", category="appliance"),
    ]}
    return KnowledgeBase(objects=objects, scenarios={"kitchen": Scenario("kitchen", "a kitchen", list(objects))})
