"""A head with its own copy of the encoder's top layer (``tune_top_layer``)."""

from __future__ import annotations

import shutil

import torch
from safetensors.torch import load_file

from manigpt_bt.dialogue import DialogueContext
from manigpt_bt.model.encoder import shared_encoder
from manigpt_bt.model.features import Embedder, featurize


def _batch(queries: list[str]):
    embedder = Embedder(shared_encoder())
    embedder.keep_below_top = True
    feats = [featurize(DialogueContext(scene="a kitchen", query=q, objects=["mug", "fork"])) for q in queries]
    return embedder.collate(feats)


def test_the_copy_started_from_minilm_reads_what_the_frozen_encoder_gives():
    from manigpt_bt.model.configuration_manigpt import ManiGptConfig
    from manigpt_bt.model.modeling_manigpt import ManiGptModel

    model = ManiGptModel(ManiGptConfig(d_model=16, n_heads=2, n_layers=1, d_ff=32, dec_layers=1,
                                       tune_top_layer=True)).eval()
    b = _batch(["stick the mug in my hand", "hi"])
    assert b.q_below is not None and b.q_below.shape == b.q_tokens.shape
    with torch.no_grad():
        fresh_tokens, _ = model.query_states(b)
        model.top_layer.load_state_dict(shared_encoder().top_layer_state())
        tokens, sent = model.query_states(b)
    m = b.q_mask
    # The cache holds fp16 states, so agreement is to fp16 precision.
    assert (tokens - b.q_tokens)[m].abs().max() < 0.02
    assert (sent - b.q_sent).abs().max() < 0.01
    assert (fresh_tokens - b.q_tokens)[m].abs().max() > 0.5  # and the check can fail: an untrained layer differs


def test_a_batch_runs_the_layer_in_length_groups_and_gets_what_it_gets_at_once():
    from manigpt_bt.model.configuration_manigpt import ManiGptConfig
    from manigpt_bt.model.modeling_manigpt import ManiGptModel

    model = ManiGptModel(ManiGptConfig(d_model=16, n_heads=2, n_layers=1, d_ff=32, dec_layers=1,
                                       tune_top_layer=True)).eval()
    queries = [" ".join(["the mug"] * (1 + i % 9)) + " please" for i in range(70)]  # three groups
    b = _batch(queries)
    with torch.no_grad():
        tokens, sent = model.query_states(b)
        # The reference: the whole batch through the layer at once, padded to its longest query.
        additive = torch.zeros(b.q_mask.shape).masked_fill(~b.q_mask, -1e4)[:, None, None, :]
        whole = model.top_layer(b.q_below, attention_mask=additive)
    m = b.q_mask
    assert m.sum(1).unique().numel() == 9
    assert torch.allclose(tokens[m], whole[m], atol=1e-5)


def test_a_decision_encodes_its_new_texts_in_one_pass_and_keeps_below_top_states_for_the_query_only():
    calls = []

    class CountingEncoder:  # test double: the shared encoder, counting its calls
        tokenizer = shared_encoder().tokenizer

        def encode(self, texts, **kw):
            calls.append((list(texts), kw.get("below_top")))
            return shared_encoder().encode(texts, **kw)

    embedder = Embedder(CountingEncoder())
    embedder.keep_below_top = True
    ctx = DialogueContext(scene="a kitchen", query="the mug please", objects=["mug", "fork"])
    embedder.collate([featurize(ctx)])
    assert len(calls) == 1 and calls[0][1] is True
    assert set(embedder.below) == {"the mug please"}
    assert {"the mug please", "a kitchen", "mug", "fork"} <= set(embedder.cache)
    embedder.collate([featurize(ctx)])
    assert len(calls) == 1, "everything was cached"


def test_training_tunes_the_copy_and_an_ensemble_can_mix_it_with_a_plain_head(tiny_data, tiny_model, tmp_path):
    from manigpt_bt.model import load_policy
    from manigpt_bt.model.train import (
        EmbeddedData,
        EmbeddedModelOptions,
        EmbeddedRecipe,
        EmbeddedTraining,
        train_embedded,
    )

    cfg = EmbeddedRecipe(out=str(tmp_path / "m"),
                         data=EmbeddedData(folder=str(tiny_data), encoding_cache=str(tmp_path / "enc.pt")),
                         model=EmbeddedModelOptions(d_model=16, n_layers=1, n_heads=2, d_ff=32, dec_layers=1,
                                                    tune_top_layer=True),
                         training=EmbeddedTraining(epochs=1, batch_size=64, warmup_steps=2, top_layer_lr=1e-3))
    out = train_embedded(cfg)
    assert (tmp_path / "enc-below-top.pt").is_file()
    policy = load_policy(out)
    assert policy.model.config.tune_top_layer and policy.embedder.keep_below_top
    start = shared_encoder().top_layer_state()
    tuned = policy.model.top_layer.state_dict()
    assert any(not torch.equal(tuned[k], start[k]) for k in start), "training moved the layer"
    # The finished model stores the layer in float16 (half the bytes) and loads it as float32,
    # to float16 precision of the trained weights; the checkpoint keeps float32 for resuming.
    stored = load_file(str(out / "model.safetensors"))
    assert {stored[f"top_layer.{k}"].dtype for k in start} == {torch.float16}
    assert {v.dtype for v in tuned.values()} == {torch.float32}
    assert stored["act_head.weight"].dtype == torch.float32
    exact = load_file(str(out / "checkpoint" / "model.safetensors"))
    assert {exact[f"top_layer.{k}"].dtype for k in start} == {torch.float32}
    for k in start:
        assert torch.allclose(tuned[k], exact[f"top_layer.{k}"], rtol=1e-3, atol=1e-4)

    # The plain tiny model as main head, the tuned one as member: the batch carries what it reads.
    mixed = tmp_path / "mixed"
    shutil.copytree(tiny_model, mixed, ignore=shutil.ignore_patterns("checkpoint"))
    shutil.copytree(out, mixed / "members" / "tuned", ignore=shutil.ignore_patterns("checkpoint", "knowledge_index*"))
    ensemble = load_policy(mixed)
    assert not ensemble.model.config.tune_top_layer and ensemble.embedder.keep_below_top
    decision = ensemble.decide(DialogueContext(scene="a kitchen", query="could you pass me the cup?",
                                               objects=["cup", "apple"]))
    assert decision.action.name in {"grasp", "confirm", "respond", "refuse"}
    assert set(decision.action.objects) <= {"cup", "apple"}


def test_a_long_running_cache_never_evicts_what_the_turn_needs():
    # The scene and the labels are encoded once and read every turn; a bounded cache that
    # dropped the oldest entries dropped them first, in the very call that needed them.
    embedder = Embedder(shared_encoder(), cache_size=4)
    embedder.keep_below_top = True
    for i in range(4):
        ctx = DialogueContext(scene="a kitchen", query=f"pass me the mug number {i}", objects=["mug", "fork"])
        batch = embedder.collate([featurize(ctx)])
        assert batch.q_below is not None
    assert len(embedder.cache) <= 6  # bounded: at most the limit plus what one turn needs
