"""Word-level matching of a label in an utterance: exact phrase, overlap, head noun, typo.

Shared by the embedded model's features and its knowledge index (which is why it is a module of
its own: the index must not depend on the features that read it).
"""

from __future__ import annotations

import difflib
import re

_WORD = re.compile(r"[a-z0-9]+")


def words(text: str) -> list[str]:
    return _WORD.findall(text.lower())


def stem(w: str) -> str:
    return w[:-1] if len(w) > 3 and w.endswith("s") and not w.endswith("ss") else w


def mention_score(label: str, text_words: set[str]) -> float:
    """Share of the label's words found in ``text_words`` (plurals folded)."""
    lw = [stem(w) for w in words(label)]
    if not lw:
        return 0.0
    return sum(w in text_words for w in lw) / len(lw)


def lexical_features(label: str, query: str) -> list[float]:
    """[exact phrase, word overlap, head-noun match, fuzzy (typo) match] of ``label`` in ``query``."""
    q_words = words(query)
    q_set = {stem(w) for w in q_words}
    l_words = words(label)
    exact = 1.0 if re.search(r"\b" + re.escape(label.lower()) + r"s?\b", query.lower()) else 0.0
    overlap = mention_score(label, q_set)
    head = 1.0 if l_words and stem(l_words[-1]) in q_set else 0.0
    fuzzy = 0.0
    for lw in l_words:
        if len(lw) < 4:
            continue
        for qw in q_words:
            if abs(len(qw) - len(lw)) <= 2 and qw[:1] == lw[:1]:
                fuzzy = max(fuzzy, difflib.SequenceMatcher(None, lw, qw).ratio())
    return [exact, overlap, head, fuzzy if fuzzy >= 0.75 else 0.0]
