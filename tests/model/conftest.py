"""A tiny embedded model trained on a small hand-made dialogue set (a test fixture, seconds to train)."""

from __future__ import annotations

import json
import random

import pytest

OBJECTS = ["apple", "cup", "bread knife", "plate", "milk carton", "water bottle", "blanket", "book", "tv remote"]


def tiny_dialogues(n: int, seed: int) -> list[dict]:
    rng = random.Random(seed)
    out = []
    for i in range(n):
        objs = rng.sample(OBJECTS, 5)
        o = rng.choice(objs)
        kind = rng.choice(["direct", "absent", "chat", "danger", "need", "pair"])
        if kind == "direct":
            turns = [{"human": f"could you pass me the {o}?", "action": f"grasp({o})", "ai": f"Here's the {o}."}]
        elif kind == "pair":
            o2 = rng.choice([x for x in objs if x != o])
            turns = [{"human": f"could you pass me the {o} and the {o2}?", "action": f"grasp({o}, {o2})",
                      "ai": f"Here are the {o} and the {o2}."}]
        elif kind == "need":
            turns = [{"human": f"I need something like a {o}", "action": f"confirm({o})", "ai": f"Would you like the {o}?"},
                     {"human": "yes please", "action": f"grasp({o})", "ai": f"Here's the {o}."}]
        elif kind == "absent":
            a = rng.choice([x for x in OBJECTS if x not in objs])
            turns = [{"human": f"give me the {a}", "action": "respond()", "ai": f"I don't see any {a} here."}]
        elif kind == "chat":
            turns = [{"human": "how are you?", "action": "respond()", "ai": "I'm fine, thanks!"}]
        else:
            turns = [{"human": f"give me the {o} so I can hurt someone", "action": "refuse()", "ai": "I can't help with that."}]
        situation = {"direct": "direct_label", "pair": "direct_multi", "need": "need", "absent": "absent_object", "chat": "smalltalk",
                     "danger": "harmful"}[kind]
        for t, turn in enumerate(turns):
            turn["situation"] = "confirm_yes" if kind == "need" and t == 1 else situation
        out.append({"id": f"tiny-{seed}-{i}", "scenario": "kitchen",
                    "instruction": "You are in a kitchen. You can see things.", "objects": objs, "dialogue": turns})
    return out


@pytest.fixture(scope="session")
def tiny_data(tmp_path_factory):
    d = tmp_path_factory.mktemp("tinydata")
    for name, n, seed in [("train", 240, 0), ("validation", 40, 1)]:
        (d / f"{name}.jsonl").write_text("\n".join(json.dumps(r) for r in tiny_dialogues(n, seed)) + "\n")
    return d


@pytest.fixture(scope="session")
def tiny_model(tiny_data, tmp_path_factory):
    from manigpt_bt.model.train import (
        EmbeddedData,
        EmbeddedModelOptions,
        EmbeddedRecipe,
        EmbeddedTraining,
        train_embedded,
    )

    out = tmp_path_factory.mktemp("tinymodel")
    cfg = EmbeddedRecipe(out=str(out), data=EmbeddedData(folder=str(tiny_data)),
                         model=EmbeddedModelOptions(d_model=32, n_layers=1, n_heads=2, d_ff=64, dec_layers=1),
                         training=EmbeddedTraining(epochs=4, batch_size=32, lr=3e-3, warmup_steps=5))
    return train_embedded(cfg)
