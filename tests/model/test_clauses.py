"""The clause columns: a request that states two needs is compared with the knowledge base part by part."""

from __future__ import annotations

import pytest
import torch

from manigpt_bt.dialogue import DialogueContext
from manigpt_bt.errors import ModelError
from manigpt_bt.model.configuration_manigpt import ManiGptConfig
from manigpt_bt.model.encoder import shared_encoder
from manigpt_bt.model.features import Embedder, annotate, featurize, need_clauses
from manigpt_bt.model.knowledge_index import (
    CLAUSE_FEATURES,
    GLOBAL_FEATURES,
    KB_LABEL_FEATURES,
    KnowledgeIndex,
)
from manigpt_bt.model.modeling_manigpt import ManiGptModel


@pytest.mark.parametrize("query, parts", [
    ("Two things, erm it's cold in this room and the deak is too shiny for the mousw.",
     ["two things", "erm it's cold in this room", "the deak is too shiny for the mousw"]),
    ("I'm about to keep the baby amused and at the same time my throat is dry",
     ["i'm about to keep the baby amused", "my throat is dry"]),
    ("First, I can't see. second, I want to walk in the mud. 🤔", ["i can't see", "i want to walk in the mud"]),
    ("I wanna spritz the seedlings plus I wanna sow the carrots", ["i wanna spritz the seedlings", "i wanna sow the carrots"]),
    ("can I have an apple", []),  # one part: the whole request's columns say it all
    ("salt and pepper please", []),  # one-word pieces are names, not needs
    ("I am so thirsty", []),
])
def test_need_clauses_split_a_request_where_one_need_joins_the_next(query, parts):
    assert need_clauses(query) == parts


def test_need_clauses_are_bounded():
    assert len(need_clauses(", ".join(["i need a thing"] * 50))) == 6


@pytest.fixture(scope="module")
def embedder():
    encoder = shared_encoder()
    e = Embedder(encoder, knowledge=KnowledgeIndex.build(encoder))
    e.with_clauses = True
    return e


def _batch(embedder, query, labels):
    f = annotate(featurize(DialogueContext(scene="an office", query=query, objects=labels)), embedder.knowledge)
    return embedder.collate([f])


def test_each_part_of_a_two_need_request_finds_its_object(embedder):
    labels = ["mouse pad", "paper clips", "blanket", "external hard drive", "earbuds", "electric fan"]
    b = _batch(embedder, "it's cold in this room and the desk is too shiny for the mouse", labels)
    assert b.clause_feats.shape == (1, len(labels), CLAUSE_FEATURES)
    soft = b.clause_feats[0, :, 0]
    assert set(soft.topk(2).indices.tolist()) == {labels.index("blanket"), labels.index("mouse pad")}
    one = _batch(embedder, "can I have the blanket", labels)
    assert not one.clause_feats.any()  # no parts: zeros, so the head reads nothing new


def _head(b):
    torch.manual_seed(0)
    return ManiGptModel(ManiGptConfig(d_model=16, n_heads=2, n_layers=1, d_ff=32, dec_layers=1,
                                      label_features=b.label_feats.shape[-1] - 1,
                                      global_features=GLOBAL_FEATURES)).eval()


def test_a_head_given_the_clause_columns_decides_as_before_until_trained(embedder):
    b = _batch(embedder, "it's cold in this room and the desk is too shiny for the mouse", ["mouse pad", "blanket", "fan"])
    assert b.label_feats.shape[-1] - 1 == 6 + 12 + KB_LABEL_FEATURES
    old = _head(b)
    with torch.no_grad():
        before = old.decide_logits(b)
        old.add_input("clause_feature")
        assert old.config.clause_feature
        after = old.decide_logits(b)
        assert torch.equal(before.h, after.h) and torch.equal(before.obj, after.obj)
        old.in_clause.weight.fill_(1.0)  # and the check can fail: a weight on the columns changes the states
        moved = old.decide_logits(b)
    assert not torch.allclose(before.h, moved.h)


def test_a_head_that_reads_the_columns_says_so_when_the_batch_lacks_them(embedder):
    b = _batch(embedder, "it's cold in here and I'm thirsty", ["blanket", "water bottle"])
    head = _head(b)
    head.add_input("clause_feature")
    b.clause_feats = None
    with pytest.raises(ModelError, match="clause columns"):
        head.decide_logits(b)


# How init_from gives a head without the columns their map, at zero: test_exclusion.py.
