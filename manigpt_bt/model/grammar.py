"""Constrained decoding of the action: only the four actions on labels in view can come out.

The grammar of one context is the finite set of action strings the robot may take there:
``respond()``, ``refuse()``, ``grasp(l)`` and ``confirm(l)`` for every visible label ``l``, and
``grasp(a, b, …)`` for every set of up to ``max_objects`` visible labels. Each string, written as
the model sees it after ``Action:`` (``" grasp(apple)\\n"``), is tokenised and put into a token
trie. Decoding follows the trie: at every step the logits are masked to the trie's children of the
prefix so far and renormalised, so an invalid action or an object that is not on the table has
probability zero by construction, whatever the model prefers.

Two modes:

- ``exact`` (the default): every complete candidate is scored by the sum of its masked
  log-probabilities, ``log P(c) = Σ_j log softmax(mask(z_j))[c_j]``. Because each candidate ends in
  ``"\\n"``, which appears nowhere else, no candidate is a prefix of another: the trie's leaves are
  the candidates and their probabilities sum to 1. The best candidate is the exact argmax, its
  probability is the decision's confidence. Cost: one forward of the prompt, then the candidates'
  tokens in batches of ``score_batch`` over a copy of the prompt's key/value cache.
- ``greedy``: follow the masked argmax from the root to a leaf, one token per forward. Cheaper
  for a huge grammar, may miss the best candidate; the probability is that of the path.
"""

from __future__ import annotations

import copy
import functools
import inspect
import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import torch

from manigpt_bt.actions import Action
from manigpt_bt.errors import ModelError
from manigpt_bt.model.prompt import clean_utterance

DECODING_MODES = ("exact", "greedy")


def visible_labels(objects: Sequence[str]) -> list[str]:
    """The labels a grammar can name: non-empty, first spelling kept of case-insensitive duplicates."""
    seen: set[str] = set()
    out = []
    for label in objects:
        key = clean_utterance(str(label), max_chars=200).lower()
        if key and key not in seen:
            seen.add(key)
            out.append(label)
    return out


def candidate_actions(objects: Sequence[str], max_objects: int = 2) -> list[Action]:
    """Every action allowed with ``objects`` in view, in a fixed order.

    ``grasp`` takes sets of 1 to ``max_objects`` labels (in the order they are in view);
    ``confirm`` names one object, the guess to offer.
    """
    if max_objects < 1:
        raise ModelError(f"max_objects must be at least 1, got {max_objects}")
    labels = visible_labels(objects)
    out = [Action("respond"), Action("refuse")]
    for label in labels:
        out.append(Action("grasp", (label,)))
        out.append(Action("confirm", (label,)))
    for k in range(2, min(max_objects, len(labels)) + 1):
        out.extend(Action("grasp", combo) for combo in itertools.combinations(labels, k))
    return out


def action_text(action: Action) -> str:
    """The action as the model reads and writes it after ``Action:`` (one space, newline-terminated)."""
    labels = ", ".join(clean_utterance(o, max_chars=200) for o in action.objects)
    return f" {action.name}({labels})\n"


def forward_step(model, input_ids: torch.Tensor, cache=None) -> tuple[torch.Tensor, object]:
    """``(logits (B, T, V), cache)`` of one causal-LM call continuing ``cache``.

    transformers 5 renamed ``past_key_values`` to ``cache`` (kwarg and output); both are accepted.
    """
    kwargs = {_cache_kwarg(type(model)): cache} if cache is not None else {}
    out = model(input_ids=input_ids, use_cache=True, **kwargs)
    new_cache = out["cache"] if "cache" in out else out.get("past_key_values")
    return out["logits"], new_cache


@functools.cache
def _cache_kwarg(model_class: type) -> str:
    params = inspect.signature(model_class.forward).parameters
    return "past_key_values" if "past_key_values" in params and "cache" not in params else "cache"


@dataclass
class TrieNode:
    children: dict[int, TrieNode] = field(default_factory=dict)
    leaf: int | None = None  # index of the candidate that ends here


class TokenTrie:
    """A trie of token sequences; every sequence must end at a leaf with no children."""

    def __init__(self, sequences: Sequence[Sequence[int]]):
        self.root = TrieNode()
        for index, seq in enumerate(sequences):
            if not seq:
                raise ModelError("an action tokenised to no tokens; the tokenizer cannot encode the grammar")
            node = self.root
            for tok in seq:
                if node.leaf is not None:
                    raise ModelError(f"candidate {index} extends candidate {node.leaf}: the grammar is ambiguous")
                node = node.children.setdefault(int(tok), TrieNode())
            if node.children or node.leaf is not None:
                raise ModelError(f"candidate {index} is a prefix of another one: the grammar is ambiguous")
            node.leaf = index

    def node(self, prefix: Sequence[int]) -> TrieNode:
        node = self.root
        for tok in prefix:
            node = node.children[int(tok)]
        return node

    def allowed(self, prefix: Sequence[int]) -> list[int]:
        """Token ids that may follow ``prefix``."""
        return list(self.node(prefix).children)


def masked_logprob(logits: torch.Tensor, allowed: Sequence[int], token: int) -> float:
    """``log softmax(logits restricted to allowed)[token]``; ``logits`` is (V,)."""
    sub = logits[list(allowed)].float()  # (A,)
    return float(sub[list(allowed).index(token)] - torch.logsumexp(sub, dim=0))


@dataclass
class ActionChoice:
    """The decoded action, its probability under the constrained distribution and all scores."""

    action: Action
    probability: float
    candidates: list[Action]
    probabilities: list[float]  # one per candidate (exact) or only the chosen path (greedy: others 0)

    def ranked(self, k: int | None = None) -> list[tuple[Action, float]]:
        pairs = sorted(zip(self.candidates, self.probabilities, strict=True), key=lambda p: -p[1])
        return pairs[:k] if k is not None else pairs


@dataclass
class Grammar:
    """The candidates of one set of labels, tokenised, with the trie and the masks of every step.

    For N candidates of at most L tokens and at most K choices per step: ``allowed`` (N, L, K)
    holds the token ids the trie allows at each step (``valid`` marks the real ones), ``chosen``
    (N, L) the index of the candidate's own token among them, ``steps`` (N, L) its real steps.
    """

    candidates: list[Action]
    token_ids: list[list[int]]
    trie: TokenTrie
    allowed: torch.Tensor
    valid: torch.Tensor
    chosen: torch.Tensor
    steps: torch.Tensor

    @classmethod
    def build(cls, candidates: list[Action], token_ids: list[list[int]]) -> Grammar:
        trie = TokenTrie(token_ids)
        per_step = []  # per candidate: (options, index of its token) at each step
        for seq in token_ids:
            node, steps = trie.root, []
            for tok in seq:
                options = list(node.children)
                steps.append((options, options.index(tok)))
                node = node.children[tok]
            per_step.append(steps)
        n, width = len(token_ids), max(len(s) for s in token_ids)
        k = max(len(options) for steps in per_step for options, _ in steps)
        allowed = torch.zeros((n, width, k), dtype=torch.long)
        valid = torch.zeros((n, width, k), dtype=torch.bool)
        chosen = torch.zeros((n, width), dtype=torch.long)
        steps_mask = torch.zeros((n, width), dtype=torch.bool)
        for i, steps in enumerate(per_step):
            for j, (options, index) in enumerate(steps):
                allowed[i, j, :len(options)] = torch.tensor(options)
                valid[i, j, :len(options)] = True
                chosen[i, j] = index
                steps_mask[i, j] = True
        return cls(candidates, token_ids, trie, allowed, valid, chosen, steps_mask)

    @property
    def longest(self) -> int:
        return self.allowed.shape[1]


class ConstrainedActionDecoder:
    """Decodes the action of a prompt with any Hugging Face causal LM under the action grammar.

    The model is called through :func:`forward_step` (logits (B, T, V) and a key/value cache);
    ``tokenizer(text, add_special_tokens=False)["input_ids"]`` gives the ids.
    """

    def __init__(self, model, tokenizer, *, mode: str = "exact", max_objects: int = 2, score_batch: int = 32):
        if mode not in DECODING_MODES:
            raise ModelError(f"unknown decoding mode {mode!r}; expected one of {', '.join(DECODING_MODES)}")
        self.model, self.tokenizer = model, tokenizer
        self.mode, self.max_objects, self.score_batch = mode, max_objects, max(1, score_batch)
        self._grammars: dict[tuple[str, ...], Grammar] = {}  # the scene rarely changes between turns

    def encode(self, text: str) -> list[int]:
        return list(self.tokenizer(text, add_special_tokens=False, verbose=False)["input_ids"])

    def grammar(self, objects: Sequence[str]) -> Grammar:
        """The grammar of the labels in view (cached for the last few label sets).

        Candidates that read the same (a label ``"a, b"`` beside labels ``a`` and ``b``) keep the
        first. A tokenizer that drops the newline (WordPiece) can make one candidate a prefix of
        another; then every candidate ends with the end-of-text (or separator) token instead.
        """
        key = tuple(objects)
        if key in self._grammars:
            return self._grammars[key]
        candidates, token_ids, seen = [], [], set()
        for action in candidate_actions(objects, self.max_objects):
            text = action_text(action)
            if text not in seen:
                seen.add(text)
                candidates.append(action)
                token_ids.append(self.encode(text))
        try:
            grammar = Grammar.build(candidates, token_ids)
        except ModelError:
            end = next((t for t in (getattr(self.tokenizer, name, None) for name in
                                    ("eos_token_id", "sep_token_id", "pad_token_id")) if t is not None), None)
            if end is None:
                raise
            grammar = Grammar.build(candidates, [ids + [end] for ids in token_ids])
        if len(self._grammars) >= 32:
            self._grammars.pop(next(iter(self._grammars)))
        self._grammars[key] = grammar
        return grammar

    def longest_candidate(self, objects: Sequence[str]) -> int:
        """Tokens of the longest action string (the room the prompt must leave)."""
        return self.grammar(objects).longest

    @torch.inference_mode()
    def decode(self, prompt_ids: Sequence[int], objects: Sequence[str]) -> ActionChoice:
        """The action after ``prompt_ids`` (which end with ``Action:``)."""
        if not prompt_ids:
            raise ModelError("constrained decoding needs a non-empty prompt")
        grammar = self.grammar(objects)
        device = next(self.model.parameters()).device
        prompt = torch.tensor([list(prompt_ids)], device=device)  # (1, T)
        logits, cache = forward_step(self.model, prompt)
        last = logits[0, -1]  # (V,) distribution of the first action token
        if self.mode == "greedy":
            return self._greedy(grammar, cache, last, device)
        logps: list[float] = []
        for start in range(0, len(grammar.token_ids), self.score_batch):
            rows = range(start, min(start + self.score_batch, len(grammar.token_ids)))
            logps.extend(self._score_chunk(grammar, rows, cache, last, prompt))
        probs = [math.exp(lp) for lp in logps]
        best = max(range(len(probs)), key=lambda i: logps[i])
        return ActionChoice(grammar.candidates[best], probs[best], grammar.candidates, probs)

    def _score_chunk(self, grammar: Grammar, rows: range, cache, last, prompt) -> list[float]:
        """Summed masked log-probs of the candidates ``rows``, all steps at once."""
        seqs = [grammar.token_ids[i] for i in rows]
        b, width = len(seqs), max(len(s) for s in seqs)
        # Step j of a candidate reads the prompt's last logits (j = 0) or those after its token j-1.
        z = last.expand(b, 1, -1)  # (b, 1, V)
        if width > 1:
            z = torch.cat([z, self._suffix_logits([s[:-1] for s in seqs], width - 1, cache, prompt)], dim=1)
        device, sel = z.device, slice(rows.start, rows.stop)
        allowed = grammar.allowed[sel, :width].to(device)  # (b, L, K)
        valid = grammar.valid[sel, :width].to(device)  # (b, L, K)
        sub = z.float().gather(2, allowed).masked_fill(~valid, float("-inf"))  # (b, L, K)
        chosen = grammar.chosen[sel, :width].to(device)[..., None]  # (b, L, 1)
        logp = sub.gather(2, chosen)[..., 0] - torch.logsumexp(sub, dim=2)  # (b, L)
        return logp.masked_fill(~grammar.steps[sel, :width].to(device), 0.0).sum(dim=1).tolist()

    def _suffix_logits(self, inputs: list[list[int]], width: int, cache, prompt) -> torch.Tensor:
        """Logits after each token of each candidate prefix, continuing the prompt: (b, width, V)."""
        pad = prompt[0, -1].item()  # right padding: padded positions come after the real ones, never read
        suffix = torch.tensor([s + [pad] * (width - len(s)) for s in inputs], device=prompt.device)  # (b, L-1)
        b = len(inputs)
        if cache is not None and hasattr(cache, "batch_repeat_interleave"):
            past = copy.deepcopy(cache)
            past.batch_repeat_interleave(b)
            return forward_step(self.model, suffix, past)[0]
        # A model without a repeatable cache: run prompt and suffix together.
        full = torch.cat([prompt.expand(b, -1), suffix], dim=1)  # (b, T + L-1)
        return forward_step(self.model, full)[0][:, prompt.shape[1]:]

    def _greedy(self, grammar: Grammar, cache, last, device) -> ActionChoice:
        node, logp, z = grammar.trie.root, 0.0, last
        while node.leaf is None:
            allowed = list(node.children)
            tok = max(allowed, key=lambda t: float(z[t]))
            logp += masked_logprob(z, allowed, tok)
            node = node.children[tok]
            if node.leaf is None:
                logits, cache = forward_step(self.model, torch.tensor([[tok]], device=device), cache)
                z = logits[0, -1]
        probs = [0.0] * len(grammar.candidates)
        probs[node.leaf] = math.exp(logp)
        return ActionChoice(grammar.candidates[node.leaf], probs[node.leaf], grammar.candidates, probs)
