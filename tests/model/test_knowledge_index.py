"""The knowledge index: which object a label is, what the query says of it, and cosine columns.

Embeddings here are hand-made orthonormal vectors (a test double for the encoder's), so every
cosine is known exactly.
"""

from __future__ import annotations

import random

import pytest
import torch

from manigpt_bt.errors import ModelError
from manigpt_bt.model.knowledge_index import (
    CLAUSE_FEATURES,
    GLOBAL_FEATURES,
    KB_LABEL_FEATURES,
    KnowledgeIndex,
    ObjectEntry,
    forget_some,
)

ENTRIES = [
    ObjectEntry("blanket", ["throw", "rug"], ["red", "grey"], ["woollen"], "large"),
    ObjectEntry("diaper", ["nappy"], ["white"], ["cotton"], "small"),
    ObjectEntry("toaster", [], ["silver"], ["metal"], "medium"),
]
# need phrases: 0,1 → blanket; 2 → diaper; 3 → toaster. Names: one per (label, synonym).
NEED_OWNER = torch.tensor([0, 0, 1, 2])
NAME_OWNER = torch.tensor([0, 0, 0, 1, 1, 2])


def basis(i: int, dim: int = 16) -> torch.Tensor:
    v = torch.zeros(dim)
    v[i] = 1.0
    return v


@pytest.fixture
def index() -> KnowledgeIndex:
    need_emb = torch.stack([basis(i) for i in range(4)])
    name_emb = torch.stack([basis(4 + i) for i in range(6)])
    return KnowledgeIndex(ENTRIES, need_emb, NEED_OWNER, name_emb, NAME_OWNER)


def test_owner_of_label_synonym_and_longer_detector_name(index):
    assert index.owner_of("blanket") == 0
    assert index.owner_of("Nappy") == 1  # a synonym names its object
    assert index.owner_of("wool blanket") == 0  # the known ending of a longer name
    assert index.owner_of("teapot") == -1


def test_string_features_synonym_attributes_and_size(index):
    labels = ["blanket", "diaper"]
    owners = [index.owner_of(x) for x in labels]
    f, named_absent = index.string_features("pass me the nappy please", labels, owners)
    assert f.shape == (2, KB_LABEL_FEATURES)
    assert f[1, 4] == 1.0 and f[0, 4] == 0.0  # "nappy" said exactly
    assert named_absent == 0.0  # the nappy is on the table
    f, _ = index.string_features("the red woollen one, the big one", labels, owners)
    assert list(f[0, 6:9]) == [1.0, 1.0, 1.0]
    assert list(f[1, 6:9]) == [0.0, 0.0, 0.0]
    f, _ = index.string_features("the tiny one", labels, owners)
    assert f[1, 8] == 1.0 and f[0, 8] == 0.0


def test_named_absent_only_for_objects_not_in_view(index):
    labels = ["blanket", "diaper"]
    owners = [index.owner_of(x) for x in labels]
    assert index.string_features("give me the toaster", labels, owners)[1] == 1.0
    assert index.string_features("give me the rug", labels, owners)[1] == 0.0  # the blanket's synonym


def test_unknown_labels_get_zero_columns(index):
    f, _ = index.string_features("the red nappy", ["teapot"], [-1])
    assert not f.any()


def test_embedding_features_are_relative_to_the_labels_in_view(index):
    q = torch.stack([basis(0), basis(3)])  # 1st: a blanket need; 2nd: the toaster's need
    owners = [[0, 1], [0, 1]]  # blanket and diaper in view, toaster not
    per_label, glob = index.embedding_features(q, owners)
    assert glob.shape == (2, GLOBAL_FEATURES)
    soft = per_label[0][:, 0]
    assert soft.sum() == pytest.approx(1.0) and soft[0] > 0.99  # the blanket serves it
    assert per_label[0][0, 1] == pytest.approx(0.0)  # the best label's gap is 0
    assert per_label[0][1, 1] == pytest.approx(-1.0)
    assert glob[0, 0] == pytest.approx(1.0) and glob[0, 1] == pytest.approx(-1.0)
    assert glob[1, 0] == pytest.approx(0.0) and glob[1, 1] == pytest.approx(1.0)  # what serves it is not here


def test_clause_features_let_each_part_of_a_request_pick_its_own_object(index):
    # Two parts: one a blanket need, one the toaster's; the whole request's embedding would sit between them.
    parts = torch.stack([basis(0), basis(3)])
    cols = index.clause_features(parts, [2], [[0, 2, 1]])[0]  # blanket, toaster, diaper in view
    assert cols.shape == (3, CLAUSE_FEATURES)
    assert cols[0, 0] > 0.99 and cols[1, 0] > 0.99  # each part's own best object gets its softmax
    assert cols[2, 0] < 0.01  # the diaper serves neither part
    assert cols[:, 1].tolist() == pytest.approx([1.0, 1.0, 0.0])  # best need cosine over the parts
    assert cols[:, 3].tolist() == [1.0, 1.0, 1.0]  # the request split
    whole, _ = index.embedding_features(((basis(0) + basis(3)) / 2 ** 0.5).unsqueeze(0), [[0, 2]])
    assert whole[0][:, 0].tolist() == pytest.approx([0.5, 0.5])  # the whole request splits its vote


def test_clause_features_of_unknown_labels_or_no_parts_are_zero(index):
    cols = index.clause_features(torch.stack([basis(0), basis(3)]), [2, 0], [[-1, 0], [0, 1]])
    assert not cols[0][0].any() and cols[0][1, 0] > 0.99
    assert not cols[1].any()  # the second request has no parts


def test_embedding_features_with_every_object_type_in_view(index):
    per_label, glob = index.embedding_features(basis(0).unsqueeze(0), [[0, 1, 2]])
    assert per_label[0][0, 0] > 0.99
    assert glob[0, 1] == pytest.approx(-2.0)  # nothing out of view serves it: the floor, -1, less the best, 1


def test_another_name_of_the_object_said_exactly(index):
    f, _ = index.string_features("give me the blanket", ["rug", "diaper"], [0, 1])
    assert f[0, 4] == 1.0  # the detector says "rug", the person says "blanket"
    f, _ = index.string_features("give me the rug", ["rug"], [0])
    assert f[0, 4] == 0.0  # the label itself is not "another name"


def test_hide_closest_hides_the_closest_need_phrase(index):
    q = basis(0).unsqueeze(0)
    per_label, glob = index.embedding_features(q, [[0]], hide_closest=1)
    assert glob[0, 0] == pytest.approx(0.0)  # the other blanket need is orthogonal


def test_unknown_label_rows_stay_zero_in_embedding_features(index):
    per_label, glob = index.embedding_features(basis(0).unsqueeze(0), [[-1, 0]])
    assert per_label[0][0].abs().sum() == 0
    assert per_label[0][1, 0] == pytest.approx(1.0)


def test_save_load_roundtrip_and_without(index, tmp_path):
    index.save(tmp_path)
    loaded = KnowledgeIndex.load(tmp_path)
    assert [e.label for e in loaded.entries] == ["blanket", "diaper", "toaster"]
    assert torch.allclose(loaded.need_emb, index.need_emb)
    smaller = loaded.without({"diaper"})
    assert smaller.owner_of("nappy") == -1
    assert smaller.owner_of("toaster") == 1
    assert smaller.need_emb.shape[0] == 3
    _, glob = smaller.embedding_features(basis(3).unsqueeze(0), [[1]])
    assert glob[0, 0] == pytest.approx(1.0)


def test_load_of_a_folder_without_index_is_a_model_error(tmp_path):
    with pytest.raises(ModelError, match="knowledge index"):
        KnowledgeIndex.load(tmp_path)


def test_forget_some_is_seeded():
    owners = list(range(50))
    a = forget_some(owners, random.Random(3), p_label=0.3, p_all=0.0)
    assert a == forget_some(owners, random.Random(3), p_label=0.3, p_all=0.0)
    assert 0 < a.count(-1) < 50
    assert forget_some(owners, random.Random(0), p_all=1.0) == [-1] * 50
