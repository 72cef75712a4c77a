"""The exclusion column: the query names a label to rule it out ("the mug, not the fork")."""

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
        old.add_exclusion_feature()
        assert old.config.exclusion_feature and old.config.label_features == b.label_feats.shape[-1]
        after = old.decide_logits(b)  # the column is read through a zero weight: nothing changes yet
        assert torch.equal(before.h, after.h) and torch.equal(before.obj, after.obj)
        old.in_label_feat.weight[:, -1] = 1.0  # and the check can fail: a weight on it changes the scores
        moved = old.decide_logits(b)
    assert not torch.allclose(before.h, moved.h)


def test_init_from_gives_a_head_trained_without_the_column_a_zero_weight_for_it(tiny_data, tmp_path):
    from safetensors.torch import load_file

    from manigpt_bt.model.train import EmbeddedTrainConfig, train_embedded

    kw = dict(data=str(tiny_data), epochs=1, batch_size=64, warmup_steps=2, d_model=16, n_layers=1, n_heads=2,
              d_ff=32, dec_layers=1)
    old = train_embedded(EmbeddedTrainConfig(**kw, out=str(tmp_path / "old"), exclusion_feature=False))
    new = train_embedded(EmbeddedTrainConfig(**kw, out=str(tmp_path / "new"), init_from=str(old), lr=0.0))
    w_old = load_file(old / "model.safetensors")["in_label_feat.weight"]
    w_new = load_file(new / "model.safetensors")["in_label_feat.weight"]
    assert w_new.shape[1] == w_old.shape[1] + 1
    assert torch.equal(w_new[:, :-1], w_old) and not w_new[:, -1].any()
    loaded = ManiGptModel.from_pretrained(str(new))
    assert loaded.config.exclusion_feature and loaded.config.label_features == w_new.shape[1]
