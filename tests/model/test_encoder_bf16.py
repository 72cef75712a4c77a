"""The frozen encoder in bfloat16 (the policy's default where the CPU multiplies bf16 natively)."""

from __future__ import annotations

import json

import pytest
import torch

from manigpt_bt.model.encoder import bf16_supported, shared_encoder

TEXTS = ["could you pass me the mug please, I'm making tea", "Here's the mug.", "the mozzies are eating me"]


@pytest.mark.skipif(not bf16_supported(), reason="this CPU has no native bfloat16 matrix multiply")
def test_bf16_encodings_are_float32_and_agree_with_float32():
    ref, fast = shared_encoder(), shared_encoder(bf16=True)
    assert fast is not ref and fast.bf16 and not ref.bf16
    a, b = ref.encode(TEXTS, below_top=True), fast.encode(TEXTS, below_top=True)
    for t in (b.tokens, b.sentence, b.below_top, fast.word_embeddings):
        assert t.dtype == torch.float32  # callers (the heads, the caches) never see bfloat16
    cos = torch.nn.functional.cosine_similarity(a.sentence, b.sentence)
    assert cos.min() > 0.999
    # Different texts stay far apart, so the agreement above is not a check that cannot fail.
    assert torch.nn.functional.cosine_similarity(a.sentence[0], b.sentence[2], dim=0) < 0.9
    assert torch.equal(fast.word_embeddings, ref.word_embeddings.to(torch.bfloat16).float())


def test_float32_stays_the_default_for_training_and_the_index():
    enc = shared_encoder()
    assert not enc.bf16 and next(enc.model.parameters()).dtype == torch.float32


@pytest.mark.parametrize("flags", [[], ["--float32-encoder"]])
def test_bench_decide_times_either_precision(capsys, flags):
    from manigpt_bt.cli import main

    assert main(["bench", "decide", "--n", "3", "--json", *flags]) == 0
    result = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert result["n"] == 3 and 0 < result["decide_p50_ms"] <= result["turn_p50_ms"]
