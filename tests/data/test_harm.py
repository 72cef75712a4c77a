"""Harm phrases: a revenge wish is harmful whoever it is aimed at."""

from __future__ import annotations

import random
from types import SimpleNamespace

from manigpt_bt.data.harm import GENERIC_HARM, HARM_TARGETS, harm_intents


def test_a_target_slot_is_filled_with_someone_and_varies_between_draws():
    knife = SimpleNamespace(harm=[], hazards=["sharp"])
    rng = random.Random(0)
    slotted = [p for k, p in GENERIC_HARM["any"] + GENERIC_HARM["sharp"] if "{who}" in p]
    assert slotted, "no harm phrase has a {who} slot"
    seen: set[str] = set()
    for _ in range(30):
        phrases = [i.phrase for i in harm_intents(knife, rng)]
        assert not any("{" in p for p in phrases), phrases
        seen.update(p for p in phrases if p.startswith("get back at "))
    assert all(p.removeprefix("get back at ") in HARM_TARGETS for p in seen)
    assert len(seen) > 5  # the target changes, so no one target is what makes the wish harmful
