"""Make a clean utterance look typed by a person: case, punctuation, contractions, typos, emoji.

Only the human side of a dialogue gets noise; the robot's replies stay clean. Typos may hit
object words too, because people misspell "scissors" — the action still names the true label,
so the model learns to read through them.
"""

from __future__ import annotations

import random
import re
from dataclasses import dataclass

# Neighbouring keys on a QWERTY keyboard: the substitutions real fat-finger typos make.
_KEY_ROWS = ("qwertyuiop", "asdfghjkl", "zxcvbnm")
_NEIGHBOURS: dict[str, str] = {}
for _r, _row in enumerate(_KEY_ROWS):
    for _c, _ch in enumerate(_row):
        near = [_row[j] for j in (_c - 1, _c + 1) if 0 <= j < len(_row)]
        for _dr in (-1, 1):
            if 0 <= _r + _dr < len(_KEY_ROWS):
                other = _KEY_ROWS[_r + _dr]
                near += [other[j] for j in (_c - 1, _c, _c + 1) if 0 <= j < len(other)]
        _NEIGHBOURS[_ch] = "".join(near)

# Contractions in both directions: people write "I am" and "im" alike.
_CONTRACT = [("I am", "I'm"), ("do not", "don't"), ("can not", "can't"), ("cannot", "can't"),
             ("it is", "it's"), ("that is", "that's"), ("I would", "I'd"), ("I have", "I've"),
             ("you are", "you're"), ("would not", "wouldn't"), ("is not", "isn't"), ("I will", "I'll"),
             ("what is", "what's"), ("there is", "there's"), ("let us", "let's")]
_TEXTSPEAK = [(r"\byou\b", "u"), (r"\bplease\b", "pls"), (r"\bplease\b", "plz"), (r"\bthanks\b", "thx"),
              (r"\bbecause\b", "cuz"), (r"\bokay\b", "ok"), (r"\bgoing to\b", "gonna"),
              (r"\bwant to\b", "wanna"), (r"\bare\b", "r"), (r"\bkind of\b", "kinda")]
_EMOJI = ["🙂", "😊", "🙏", "😅", "👍", "😩", "🥺", "😂", ":)", ":D", ";)", ":(", "😬", "🤔"]
_FILLERS = ["um", "uh", "like", "erm", "hmm", "so", "well", "ok so", "basically"]


@dataclass(frozen=True)
class NoiseConfig:
    """Probabilities (per utterance unless said otherwise) of each kind of noise."""

    lowercase: float = 0.30
    drop_final_punct: float = 0.35
    contraction_flip: float = 0.35
    drop_apostrophes: float = 0.12
    textspeak: float = 0.08
    typo_per_word: float = 0.025  # chance for each word of one typo
    filler: float = 0.08
    emoji: float = 0.05
    shout: float = 0.01
    double_space: float = 0.02


def _typo(word: str, rng: random.Random) -> str:
    """One keyboard-neighbour substitution, dropped, doubled or swapped letter."""
    letters = [i for i, ch in enumerate(word) if ch.isalpha()]
    if len(letters) < 3:
        return word
    i = rng.choice(letters[1:])  # first letters are rarely mistyped, and keep words readable
    kind = rng.random()
    ch = word[i]
    if kind < 0.4 and ch.lower() in _NEIGHBOURS:
        sub = rng.choice(_NEIGHBOURS[ch.lower()])
        return word[:i] + (sub.upper() if ch.isupper() else sub) + word[i + 1:]
    if kind < 0.65:
        return word[:i] + word[i + 1:]
    if kind < 0.85:
        return word[:i] + ch + word[i:]
    if i + 1 < len(word) and word[i + 1].isalpha():
        return word[:i] + word[i + 1] + ch + word[i + 2:]
    return word[:i] + word[i + 1:]


# Contracting these would be wrong where "have" is a main verb ("can I have it" is not "can I've it").
_EXPAND_ONLY = {"I have"}


def _flip_contractions(text: str, rng: random.Random) -> str:
    for long, short in _CONTRACT:
        if rng.random() < 0.5:
            text = re.sub(rf"\b{re.escape(short)}\b", long, text, flags=re.IGNORECASE)
        elif long not in _EXPAND_ONLY:
            # Only before another word: "where it is" must not become "where it's".
            text = re.sub(rf"\b{re.escape(long)}\b(?= [a-z])", short, text, flags=re.IGNORECASE)
    return text


def add_noise(text: str, rng: random.Random, cfg: NoiseConfig = NoiseConfig()) -> str:
    """Return ``text`` as a person might have typed it; deterministic for a given ``rng`` state."""
    if rng.random() < cfg.contraction_flip:
        text = _flip_contractions(text, rng)
    if rng.random() < cfg.textspeak:
        pattern, repl = rng.choice(_TEXTSPEAK)
        text = re.sub(pattern, repl, text, flags=re.IGNORECASE)
    if rng.random() < cfg.filler:
        # At the start or after a comma: where people hesitate, and never inside an object's name.
        words = text.split(" ")
        spots = [0] + [i + 1 for i, w in enumerate(words[:-1]) if w.endswith(",")]
        words.insert(rng.choice(spots), rng.choice(_FILLERS) + ("," if rng.random() < 0.5 else ""))
        text = " ".join(words)
    if cfg.typo_per_word > 0:
        text = " ".join(_typo(w, rng) if rng.random() < cfg.typo_per_word else w for w in text.split(" "))
    if rng.random() < cfg.drop_apostrophes:
        text = text.replace("'", "").replace("’", "")
    if rng.random() < cfg.drop_final_punct:
        text = text.rstrip(".!")
    if rng.random() < cfg.lowercase:
        text = text.lower()
    elif rng.random() < cfg.shout:
        text = text.upper()
    if rng.random() < cfg.double_space:
        text = text.replace(", ", ",  ", 1)
    if rng.random() < cfg.emoji:
        text = f"{text} {rng.choice(_EMOJI)}"
    return text.strip() or text
