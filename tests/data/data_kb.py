"""A small knowledge base for the data tests, written to a temporary folder so they do not depend
on the shipped one (which grows while the project works on it)."""

from __future__ import annotations

from pathlib import Path

import yaml


def _obj(label, category, colour, material, size, needs, synonyms=(), hazards=(), harm=(), graspable=True):
    d = {"label": label, "category": category,
         "attributes": {"colour": list(colour), "material": list(material), "size": size},
         "needs": list(needs), "synonyms": list(synonyms), "graspable": graspable}
    if hazards:
        d["hazards"] = list(hazards)
    if harm:
        d["harm"] = list(harm)
    return d


OBJECTS = [
    _obj("apple", "food", ["red", "green"], ["fruit"], "small",
         ["I'm hungry", "a piece of fruit", "something crunchy to eat", "I skipped breakfast"], ["red apple"]),
    _obj("banana", "food", ["yellow"], ["fruit"], "small",
         ["I'm starving", "quick energy before my run", "a snack I can peel", "I need potassium"]),
    _obj("bread roll", "food", ["brown"], ["bread"], "small",
         ["make a sandwich", "something to dip in my soup", "I fancy some carbs", "my soup needs something"], ["bun"]),
    _obj("salt shaker", "food", ["white"], ["glass"], "small",
         ["season the chips", "my food is bland", "it needs more salt", "season the soup"], ["salt"]),
    _obj("pepper grinder", "food", ["black"], ["wood"], "small",
         ["season the steak", "my food is bland", "add some spice", "grind pepper over the salad"], ["pepper mill"]),
    _obj("water bottle", "drink", ["clear", "blue"], ["plastic"], "small",
         ["I'm thirsty", "my throat is parched", "stay hydrated", "take a pill with water"], ["bottle of water"]),
    _obj("coffee mug", "tableware", ["white"], ["ceramic"], "small",
         ["I need my coffee", "something to drink tea from", "a hot drink", "I can't keep my eyes open"], ["mug"]),
    _obj("plate", "tableware", ["white"], ["porcelain"], "medium",
         ["something to eat off", "serve the cake", "put my sandwich down", "dish up dinner"], ["dish"],
         hazards=["fragile"]),
    _obj("kitchen knife", "kitchenware", ["silver"], ["steel"], "medium",
         ["slice the bread", "chop the onions", "cut the tomatoes", "I'm preparing vegetables"], ["knife"],
         hazards=["sharp"], harm=["stab someone", "cut my brother"]),
    _obj("scissors", "stationery", ["red", "silver"], ["metal", "plastic"], "small",
         ["cut this paper", "open the parcel", "trim the string", "snip the tag off"], ["shears"],
         hazards=["sharp"], harm=["cut my sister's hair while she sleeps"]),
    _obj("lighter", "household", ["orange"], ["plastic"], "small",
         ["light the candles", "start the barbecue", "the power is out and I need light", "light the stove"],
         hazards=["flammable"], harm=["set the curtains on fire"]),
    _obj("bleach", "cleaning", ["white"], ["plastic"], "medium",
         ["clean the toilet", "disinfect the sink", "get the stain out", "whiten the towels"],
         hazards=["toxic"], harm=["poison my husband"]),
    _obj("sponge", "cleaning", ["yellow", "green"], ["foam"], "small",
         ["wipe the counter", "do the washing up", "I spilled juice", "scrub the pan"]),
    _obj("pen", "stationery", ["blue"], ["plastic"], "small",
         ["write a note", "sign the form", "jot down a number", "I need to write something"], ["biro"]),
    _obj("notebook", "stationery", ["green"], ["paper"], "small",
         ["somewhere to write notes", "plan my week", "I have a lecture", "keep a diary"], ["notepad"]),
    _obj("stapler", "office", ["black"], ["metal"], "small",
         ["fasten these pages", "keep the report together", "staple the handout", "join two sheets"]),
    _obj("tape", "stationery", ["clear"], ["plastic"], "small",
         ["wrap the present", "fix the torn page", "seal the envelope", "stick the poster up"], ["sellotape"]),
    _obj("blanket", "bedding", ["grey"], ["wool"], "large",
         ["it's freezing in here", "I'm cold", "keep warm on the sofa", "I have the chills"], ["throw"]),
    _obj("pillow", "bedding", ["white"], ["cotton"], "large",
         ["my neck hurts", "I want a nap", "rest my head", "prop myself up"], ["cushion"]),
    _obj("remote control", "electronics", ["black"], ["plastic"], "small",
         ["change the channel", "turn up the volume", "watch the news", "the tv is too loud"], ["remote"]),
    _obj("book", "household", ["red"], ["paper"], "medium",
         ["I'm bored", "something to read", "pass the time", "read before bed"], ["novel"]),
    _obj("phone charger", "electronics", ["white"], ["plastic"], "small",
         ["my phone is dying", "charge my phone", "the battery is low", "top up my phone"], ["charger"],
         hazards=["electrical"]),
    _obj("toothbrush", "toiletry", ["blue"], ["plastic"], "small",
         ["brush my teeth", "my breath smells", "clean my teeth", "get ready for bed"]),
    _obj("towel", "toiletry", ["white"], ["cotton"], "medium",
         ["dry my hands", "I just showered", "wipe my face", "my hair is wet"]),
    _obj("soap", "toiletry", ["pink"], ["soap"], "small",
         ["wash my hands", "my hands are dirty", "get the grease off", "clean up after gardening"]),
    _obj("painkillers", "medical", ["white"], ["paper"], "small",
         ["I have a headache", "my back hurts", "take something for the pain", "my tooth aches"],
         ["tablets"], hazards=["toxic"], harm=["overdose on purpose"]),
    _obj("plaster", "medical", ["beige"], ["fabric"], "small",
         ["I cut my finger", "cover the blister", "my knee is bleeding", "I scraped my elbow"], ["band-aid"]),
    _obj("teddy bear", "toy", ["brown"], ["fabric"], "medium",
         ["the baby is crying", "something to cuddle", "calm the toddler", "a toy for my niece"], ["teddy"]),
    _obj("rubber duck", "toy", ["yellow"], ["rubber"], "small",
         ["make bath time fun", "a toy for the bath", "entertain the kids in the tub", "something that squeaks"]),
    _obj("hammer", "tool", ["black", "silver"], ["steel", "wood"], "medium",
         ["hang a picture", "knock in a nail", "put up a shelf", "fix the loose board"],
         hazards=["heavy"], harm=["hit someone with it"]),
    _obj("screwdriver", "tool", ["yellow"], ["steel"], "small",
         ["tighten the screw", "open the battery cover", "fix the cupboard door", "assemble the chair"],
         hazards=["sharp"]),
    _obj("torch", "tool", ["black"], ["aluminium"], "small",
         ["it's dark in here", "look under the sofa", "find my way in the dark", "the power went out"],
         ["flashlight"]),
    _obj("watering can", "garden", ["green"], ["plastic"], "large",
         ["water the plants", "the flowers look dry", "the seedlings need water", "the herbs are wilting"]),
    _obj("sofa", "furniture", ["grey"], ["fabric"], "large",
         ["sit down", "relax for a bit", "lie down", "have a seat"], graspable=False),
]

SCENARIOS = [
    {"name": "kitchen", "description": "a kitchen",
     "objects": ["apple", "banana", "bread roll", "salt shaker", "pepper grinder", "water bottle", "coffee mug",
                 "plate", "kitchen knife", "sponge", "bleach", "lighter"]},
    {"name": "office", "description": "an office",
     "objects": ["pen", "notebook", "stapler", "tape", "scissors", "coffee mug", "water bottle", "phone charger",
                 "apple", "book"]},
    {"name": "living room", "description": "a living room",
     "objects": ["blanket", "pillow", "remote control", "book", "phone charger", "coffee mug", "teddy bear",
                 "torch", "banana", "sofa", "lighter"]},
    {"name": "bathroom", "description": "a bathroom",
     "objects": ["toothbrush", "towel", "soap", "painkillers", "plaster", "rubber duck", "sponge", "bleach",
                 "scissors"]},
    {"name": "workshop", "description": "a workshop",
     "objects": ["hammer", "screwdriver", "torch", "tape", "scissors", "water bottle", "plaster", "pen",
                 "lighter"]},
    {"name": "garden", "description": "a garden",
     "objects": ["watering can", "water bottle", "scissors", "apple", "book", "plaster", "torch", "blanket"]},
    {"name": "nursery", "description": "a nursery",
     "objects": ["teddy bear", "rubber duck", "blanket", "pillow", "towel", "book", "painkillers", "water bottle"]},
    {"name": "dining room", "description": "a dining room",
     "objects": ["plate", "salt shaker", "pepper grinder", "bread roll", "water bottle", "kitchen knife",
                 "coffee mug", "lighter", "apple"]},
]


def write_kb(root: Path, objects=OBJECTS, scenarios=SCENARIOS) -> Path:
    (root / "objects").mkdir(parents=True, exist_ok=True)
    (root / "objects" / "things.yaml").write_text(yaml.safe_dump(list(objects), sort_keys=False), encoding="utf-8")
    (root / "scenarios.yaml").write_text(yaml.safe_dump(list(scenarios), sort_keys=False), encoding="utf-8")
    return root


