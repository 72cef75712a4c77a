"""The exclusion column: the query names a label to rule it out ("the mug, not the fork"); and how
``init_from`` gives a head trained before an input existed (this column, the clause columns) its weights."""

from __future__ import annotations

import pytest
import torch

from manigpt_bt.dialogue import DialogueContext
from manigpt_bt.model.configuration_manigpt import ManiGptConfig
from manigpt_bt.model.encoder import shared_encoder
from manigpt_bt.model.features import Embedder, excluded, featurize
from manigpt_bt.model.modeling_manigpt import ManiGptModel


@pytest.mark.parametrize("label, query, want", [
    ("fork", "pass me the mug, not the fork", 1.0),
    ("mug", "pass me the mug, not the fork", 0.0),
    ("plant mister", "stick the labels in my hand. leave the plant mister.", 1.0),
    ("plant labels", "stick the labels in my hand. leave the plant mister.", 0.0),  # a shared word is not a name
    ("toy bucket", "that coconut water real quick, rather than the toy bucket.", 1.0),
    ("glasses case", "give me stamps - no, not the glasses case? ;)", 1.0),
    ("peach", "a bread knife here, forget the peach?", 1.0),
    ("trowel", "pass me the bird seed, not the trowl", 1.0),  # a typo
    ("hand fork", "the rake, not the fork", 1.0),  # the label's head noun
    ("mug", "anything but... not the blue mug", 1.0),  # one adjective
    ("kite", "the crayons, not my kite, that's mine", 1.0),
    ("keys", "don't forget the keys", 0.0),  # a cue undone
    ("mug", "leave the fork, pass me the mug", 0.0),
    ("bread", "i'm not sure the bread is fresh", 0.0),  # "not" does not rule out the bread
    ("mug", "i want the mug", 0.0),
    ("apple", "I don't want the apple, give me the banana", 1.0),
    ("spoon", "I've already got the spoon, I just need a fork", 1.0),
    ("hammer", "anything but the hammer", 1.0),
    ("kettle", "the kettle's fine where it is; can you pass the teabags", 1.0),  # the name first
    ("fork", "pass the mug, the fork can stay put", 1.0),
    ("mug", "pass the mug, the fork can stay put", 0.0),
    ("mug", "the mug is good, thanks", 0.0),
    ("teddy bear", "I'll take a teddy bear - that blanket is ok where it is", 0.0),  # the name just before
    ("blanket", "I'll take a teddy bear - that blanket is ok where it is", 1.0),
])
def test_excluded_marks_a_label_named_after_a_cue_that_rules_it_out(label, query, want):
    assert excluded(label, query) == want


def _batch(query: str, labels: list[str]):
    return Embedder(shared_encoder()).collate([featurize(DialogueContext(scene="a kitchen", query=query,
                                                                         objects=labels))])


def test_the_column_comes_last_and_a_head_without_it_does_not_read_it():
    b = _batch("pass me the mug, not the fork", ["mug", "fork"])
    assert b.label_feats[0, :, -1].tolist() == [0.0, 1.0]
    torch.manual_seed(0)
    old = ManiGptModel(ManiGptConfig(d_model=16, n_heads=2, n_layers=1, d_ff=32, dec_layers=1,
                                     label_features=b.label_feats.shape[-1] - 1)).eval()
    with torch.no_grad():
        before = old.decide_logits(b)
        old.add_input("exclusion_feature")
        assert old.config.exclusion_feature
        after = old.decide_logits(b)  # the column is read through a zero vector: nothing changes yet
        assert torch.equal(before.h, after.h) and torch.equal(before.obj, after.obj)
        old.excluded_emb.fill_(1.0)  # and the check can fail: a weight on it changes the states
        moved = old.decide_logits(b)
    assert not torch.allclose(before.h, moved.h)


OBJECTS = ["apple", "cup", "bread knife", "plate", "milk carton", "water bottle", "blanket", "book", "tv remote"]


def _with_exclusions(tiny_data, out):
    """The tiny task plus requests that rule a second object out, which only the column can tell."""
    import json
    import random

    rng = random.Random(7)
    out.mkdir()
    for name in ("train", "validation"):
        rows = (tiny_data / f"{name}.jsonl").read_text().splitlines()
        for i in range(60 if name == "train" else 10):
            want, other = rng.sample(OBJECTS, 2)
            objs = [want, other, *rng.sample([o for o in OBJECTS if o not in (want, other)], 3)]
            rows.append(json.dumps({"id": f"excl-{name}-{i}", "scenario": "kitchen", "instruction": "A kitchen.",
                                    "objects": objs, "dialogue": [{
                                        "human": f"pass me the {want}, not the {other}", "action": f"grasp({want})",
                                        "ai": f"Here's the {want}.", "situation": "direct_label"}]}))
        (out / f"{name}.jsonl").write_text("\n".join(rows) + "\n")
    return out


@pytest.mark.parametrize("name, rate, added", [
    ("exclusion_feature", "exclusion_lr", {"excluded_emb"}),
    ("clause_feature", "clause_lr", {"in_clause.weight", "in_clause.bias"}),  # test_clauses.py
])
def test_init_from_gives_a_head_without_an_input_zero_weights_with_their_own_rate(tiny_data, tmp_path, name, rate,
                                                                                  added):
    from safetensors.torch import load_file

    from manigpt_bt.model.train import recipe_from_flat, train_embedded

    data = _with_exclusions(tiny_data, tmp_path / "data")
    kw = dict(data=str(data), epochs=1, batch_size=64, warmup_steps=2, d_model=16, n_layers=1, n_heads=2,
              d_ff=32, dec_layers=1)
    old = train_embedded(recipe_from_flat(dict(**kw, out=str(tmp_path / "old"), **{name: False})))
    # lr 0 for every weight but the new ones: the old weights come back unchanged, the new ones move
    new = train_embedded(recipe_from_flat(dict(**kw, out=str(tmp_path / "new"), init_from=str(old), lr=0.0,
                                                       **{rate: 1e-2})))
    w_old, w_new = load_file(old / "model.safetensors"), load_file(new / "model.safetensors")
    assert set(w_new) - set(w_old) == added
    assert all(torch.equal(w_old[k], w_new[k]) for k in w_old)
    assert max(w_new[k].abs().max() for k in added) > 1e-3
    assert getattr(ManiGptModel.from_pretrained(str(new)).config, name)
