"""The frozen encoder's cache on disk: written whole or not at all, and a broken file said so."""

from __future__ import annotations

import pytest
import torch

from manigpt_bt.dialogue import DialogueContext
from manigpt_bt.errors import DataError
from manigpt_bt.model.encoder import shared_encoder
from manigpt_bt.model.features import Embedder, featurize


def _filled() -> Embedder:
    embedder = Embedder(shared_encoder())
    embedder.keep_below_top = True
    embedder.collate([featurize(DialogueContext(scene="a kitchen", query="the mug please", objects=["mug", "fork"]))])
    return embedder


def test_a_saved_cache_reads_back_the_same_states_and_leaves_no_temporary_file(tmp_path):
    embedder = _filled()
    embedder.save(tmp_path / "enc.pt")
    embedder.save_below_top(tmp_path / "enc-below-top.pt")
    again = Embedder(shared_encoder())
    assert again.load(tmp_path / "enc.pt") == len(embedder.cache)
    assert again.load(tmp_path / "enc-below-top.pt") == 1
    for text, (sent, tokens, ids) in embedder.cache.items():
        assert torch.equal(again.cache[text][0], sent) and torch.equal(again.cache[text][1], tokens)
        assert torch.equal(again.cache[text][2], ids)
    assert torch.equal(again.below["the mug please"], embedder.below["the mug please"])
    assert sorted(p.name for p in tmp_path.iterdir()) == ["enc-below-top.pt", "enc.pt"]


def test_a_truncated_cache_is_a_data_error_naming_the_file(tmp_path):
    path = tmp_path / "enc.pt"
    _filled().save(path)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])  # what a reader saw when another run was mid-write
    with pytest.raises(DataError, match=r"(?s)unreadable encoding cache .* at .*enc\.pt"):
        Embedder(shared_encoder()).load(path)
