"""The hand-written seed dialogues: valid, 100 of them, and every situation shown at least once."""

from __future__ import annotations

from collections import Counter

from manigpt_bt.data.build import DEFAULT_SEED_FILE
from manigpt_bt.data.records import SITUATIONS, read_dialogues


def test_seed_set_is_valid_and_covers_every_situation():
    seeds = list(read_dialogues(DEFAULT_SEED_FILE))  # raises DataError with file:line on any bad record
    assert len(seeds) == 100
    assert len({d.id for d in seeds}) == 100
    situations = Counter(t.situation for d in seeds for t in d.dialogue)
    assert set(SITUATIONS) <= set(situations)
    assert sum(len(d.dialogue) >= 2 for d in seeds) >= 50
    # Hand-written, not stamped out: almost every human turn is different.
    humans = [t.human.lower() for d in seeds for t in d.dialogue]
    assert len(set(humans)) >= 0.95 * len(humans)
