"""The embedded Mani-GPT: a small transformer head over frozen MiniLM encodings.

Stage 1 (action, ``P(a_t | p, h, q_t)``): one transformer encoder reads the sequence

    [ACT] [SCENE] [QUERY] (human_k, robot_k) × K  query tokens × L  labels × N

and gives action logits (from [ACT]), one "is it one of the action's objects" logit per label
and, with ``count_head``, logits of how many objects the action takes (also from [ACT]). Labels
are inputs, not vocabulary, so an object that is not in view cannot be chosen.

Stage 2 (reply, ``P(r_t | p, h, q_t, a_t, outcome)``): a transformer decoder attends to the
stage-1 states, with the chosen labels marked and the action and outcome appended, and at
each step picks from one softmax over (reply vocabulary ∪ labels in view ∪ query tokens):
labels are copied whole, words of the query (an absent object's name) copied as tokens.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import torch
import torch.nn.functional as F
from safetensors import SafetensorError
from torch import nn
from transformers import PreTrainedModel

from manigpt_bt.errors import ModelError
from manigpt_bt.model.configuration_manigpt import ManiGptConfig
from manigpt_bt.model.encoder import mean_pool, top_layer
from manigpt_bt.model.features import Batch
from manigpt_bt.model.knowledge_index import CLAUSE_FEATURES

#: What ``ManiGptModel.from_pretrained`` raises for a folder it cannot read (a missing or corrupt file).
LOAD_ERRORS = (OSError, ValueError, SafetensorError)

D_ENC = 384
PAD, BOS, EOS, UNK = 0, 1, 2, 3
N_SPECIAL = 4
# Decoder input kinds
KIND_VOCAB, KIND_LABEL, KIND_QUERY = 0, 1, 2
MAX_OBJECTS = 4  # a hand-over of more than four things at once is not a request we act on


class StageOne(NamedTuple):
    """What stage 1 gives: action logits (B, 4), object logits (B, N) (padding = -inf), object-count
    logits (B, MAX_OBJECTS) for 1..MAX_OBJECTS objects (None without a count head), states (B, S, d)
    and their padding mask (B, S)."""

    act: torch.Tensor
    obj: torch.Tensor
    count: torch.Tensor | None
    h: torch.Tensor
    pad: torch.Tensor


@dataclass
class ReplyTargets:
    """Teacher-forcing data for the reply. T steps.

    in_kind/in_index (B, T): the token fed at each step (BOS first);
    gold (B, T, V + N + L) bool: every output that writes the right next piece.
    """

    in_kind: torch.Tensor
    in_index: torch.Tensor
    gold: torch.Tensor
    mask: torch.Tensor  # (B, T) real steps


def _layer(cfg: ManiGptConfig, decoder: bool = False) -> nn.Module:
    cls = nn.TransformerDecoderLayer if decoder else nn.TransformerEncoderLayer
    return cls(cfg.d_model, cfg.n_heads, cfg.d_ff, cfg.dropout, activation="gelu", batch_first=True, norm_first=True)


class ManiGptModel(PreTrainedModel):
    config_class = ManiGptConfig
    base_model_prefix = "manigpt"
    _no_split_modules: list[str] = []

    def __init__(self, config: ManiGptConfig):
        super().__init__(config)
        d = config.d_model
        K = config.history_turns
        self.in_query = nn.Linear(D_ENC, d)
        self.in_scene = nn.Linear(D_ENC, d)
        self.in_tokens = nn.Linear(D_ENC, d)
        self.in_label = nn.Linear(D_ENC, d)
        self.in_label_feat = nn.Linear(config.label_features, d)
        self.in_human = nn.Linear(D_ENC, d)
        self.in_robot = nn.Linear(D_ENC, d)
        self.act_emb = nn.Embedding(4, d)
        self.fail_emb = nn.Linear(1, d)
        self.turn_pos = nn.Embedding(K, d)
        self.tok_pos = nn.Embedding(config.max_query_tokens, d)
        self.type_emb = nn.Embedding(8, d)
        self.act_token = nn.Parameter(torch.zeros(d))
        if config.exclusion_feature:
            # Added to a label's token when the query rules the label out; zero at first, so a head
            # given it by ``add_exclusion_feature`` decides as before until training moves it.
            self.excluded_emb = nn.Parameter(torch.zeros(d))
        if config.global_features:
            self.in_global = nn.Linear(config.global_features, d)
        if config.tune_top_layer:
            # The head's own copy of MiniLM's top layer, over the query only (training starts it from
            # MiniLM's weights): the frozen encoder's sense of a request shape it never saw in
            # training is what the head reads, and this lets training adjust it.
            self.top_layer = top_layer(config.dropout)
        self.encoder = nn.TransformerEncoder(_layer(config), config.n_layers, enable_nested_tensor=False)
        self.enc_norm = nn.LayerNorm(d)
        self.act_head = nn.Linear(d, 4)
        self.obj_head = nn.Sequential(nn.Linear(d, d), nn.GELU(), nn.Linear(d, 1))
        if config.count_head:
            self.count_head = nn.Linear(d, MAX_OBJECTS)
        if config.bilinear:
            # Starts as a scaled cosine: the frozen encoder's own judgement of relevance.
            self.metric = nn.Linear(D_ENC, D_ENC, bias=False)
        # reply decoder
        V = N_SPECIAL + len(config.reply_vocab)
        self.dec_word = nn.Linear(D_ENC, d)
        self.dec_special = nn.Embedding(N_SPECIAL, d)
        self.dec_label = nn.Linear(D_ENC, d)
        self.dec_pos = nn.Embedding(config.max_reply_tokens + 2, d)
        self.sel_emb = nn.Embedding(2, d)
        self.dec_action = nn.Embedding(4, d)
        self.dec_outcome = nn.Linear(D_ENC + 1, d)
        self.decoder = nn.TransformerDecoder(_layer(config, decoder=True), config.dec_layers)
        self.dec_norm = nn.LayerNorm(d)
        self.out_vocab = nn.Linear(d, V)
        self.copy_label = nn.Linear(d, d)
        self.copy_query = nn.Linear(d, d)
        # WordPiece id of each reply-vocabulary entry (specials map to 0, never embedded as words).
        self.register_buffer("vocab_ids", torch.tensor([0] * N_SPECIAL + list(config.reply_vocab), dtype=torch.long),
                             persistent=False)
        # Frozen MiniLM input embeddings (30522, 384), attached after loading; never saved.
        self.register_buffer("word_embeddings", torch.zeros(1, D_ENC), persistent=False)
        if config.clause_feature:
            # The knowledge columns of the query's parts (``Batch.clause_feats``), added to each label's
            # token; zero at first, like ``excluded_emb``. Made last, so the weights made before it are
            # initialised as in a head without it.
            self.in_clause = nn.Linear(CLAUSE_FEATURES, d)
        self.post_init()
        if config.clause_feature:
            self._zero(self.in_clause)

    @staticmethod
    def _zero(layer: nn.Linear) -> None:
        with torch.no_grad():
            layer.weight.zero_()
            layer.bias.zero_()

    def _init_weights(self, module: nn.Module) -> None:
        super()._init_weights(module)
        if module is getattr(self, "metric", None):
            with torch.no_grad():
                module.weight.copy_(torch.eye(D_ENC) * 5.0)

    @property
    def vocab_size_reply(self) -> int:
        return N_SPECIAL + len(self.config.reply_vocab)

    def attach_word_embeddings(self, weights: torch.Tensor) -> None:
        self.word_embeddings = weights.detach()
        self.vocab_ids = torch.tensor([0] * N_SPECIAL + list(self.config.reply_vocab), dtype=torch.long)

    def shipped_state_dict(self) -> dict[str, torch.Tensor]:
        """The weights as a finished model stores them: the tuned top layer in float16.

        It holds 1.8 M of a tuned head's 3.1 M parameters and was trained under bf16 autocast, so
        float16 (finer than bf16) keeps what training gave it in half the bytes (3.5 MB, not 7.1);
        ``from_pretrained`` casts it back to float32. Checkpoints keep float32, so resuming is exact.
        """
        return {k: v.half() if k.startswith("top_layer.") else v for k, v in self.state_dict().items()}

    # ---- stage 1 -------------------------------------------------------------------------
    def query_states(self, b: Batch) -> tuple[torch.Tensor, torch.Tensor]:
        """The query's token states (B, L, 384) and sentence embedding (B, 384) the head reads:
        the frozen encoder's, or with ``tune_top_layer`` those of the head's own top layer."""
        if not self.config.tune_top_layer:
            return b.q_tokens, b.q_sent
        if b.q_below is None:
            raise ModelError("this model tunes its own top layer and the batch lacks the states below it "
                             "(set Embedder.keep_below_top)")
        # Queries of a training batch run through the layer in groups of similar length, each padded to its
        # own longest: the layer reads one query at a time, so this changes nothing but the padding it
        # computes (a batch is padded to its longest query, about three times the mean).
        lengths = b.q_mask.sum(1)
        tokens = torch.zeros(b.q_below.shape, device=b.q_below.device)
        for rows in lengths.argsort(descending=True).chunk(max(1, len(lengths) // 32)):
            n = max(int(lengths[rows].max()), 1)
            additive = torch.zeros(len(rows), n, device=tokens.device).masked_fill(~b.q_mask[rows, :n], -1e4)
            # bf16 in training only: these cores multiply bf16 matrices about 8× faster than fp32,
            # which is what fits the layer into the training budget; inference stays fp32.
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self.training):
                states = self.top_layer(b.q_below[rows, :n], attention_mask=additive[:, None, None, :])
            tokens[rows, :n] = states.float()
        return tokens, mean_pool(tokens, b.q_mask)

    def encode(self, b: Batch, q_tokens: torch.Tensor, q_sent: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """States (B, S, d) and key-padding mask (B, S) True = padding."""
        cfg = self.config
        B, L, _ = b.q_tokens.shape
        K = b.hist_human.shape[1]
        dev = b.q_sent.device
        t = self.type_emb.weight
        act = (self.act_token + t[0]).expand(B, 1, -1)
        if cfg.global_features:
            act = act + self.in_global(b.global_feats).unsqueeze(1)
        scene = (self.in_scene(b.scene) + t[1]).unsqueeze(1)
        query = (self.in_query(q_sent) + t[2]).unsqueeze(1)
        pos = self.turn_pos.weight[:K]
        human = self.in_human(b.hist_human) + pos + t[3]
        robot = (self.in_robot(b.hist_ai) + self.act_emb(b.hist_action)
                 + self.fail_emb(b.hist_failed.unsqueeze(-1)) + pos + t[4])
        tokens = self.in_tokens(q_tokens) + self.tok_pos.weight[:L] + t[5]
        # The batch's last label column is the exclusion one (``features.excluded``), read through
        # its own vector; a head trained before it existed does not read it.
        feats, excluded = b.label_feats[..., :-1], b.label_feats[..., -1:]
        if not cfg.use_lexical:
            feats = feats.clone()
            feats[..., 1:5] = 0
            excluded = torch.zeros_like(excluded)
        if not cfg.use_similarity:
            feats = feats.clone()
            feats[..., 0] = 0
        labels = self.in_label(b.labels) + self.in_label_feat(feats) + t[6]
        if cfg.exclusion_feature:
            labels = labels + excluded * self.excluded_emb
        if cfg.clause_feature:
            if b.clause_feats is None:
                raise ModelError("this model reads the clause columns and the batch lacks them "
                                 "(set Embedder.with_clauses, with the knowledge index)")
            labels = labels + self.in_clause(b.clause_feats)
        x = torch.cat([act, scene, query, human, robot, tokens, labels], dim=1)
        ones = torch.ones(B, 3, dtype=torch.bool, device=dev)
        q_mask = b.q_mask if cfg.use_tokens else torch.zeros_like(b.q_mask)
        keep = torch.cat([ones, b.hist_mask, b.hist_mask, q_mask, b.label_mask], dim=1)
        h = self.enc_norm(self.encoder(x, src_key_padding_mask=~keep))
        return h, ~keep

    def add_input(self, name: str) -> None:
        """Read one more input from now on, ``exclusion_feature`` (the exclusion column) or
        ``clause_feature`` (the clause columns), through new weights at zero: the head decides
        exactly as before until training moves them (how a head trained before the input existed
        learns it)."""
        if getattr(self.config, name):
            return
        dev = self.act_token.device
        if name == "exclusion_feature":
            self.excluded_emb = nn.Parameter(torch.zeros(self.config.d_model, device=dev))
        elif name == "clause_feature":
            self.in_clause = nn.Linear(CLAUSE_FEATURES, self.config.d_model, device=dev)
            self._zero(self.in_clause)
        else:
            raise ValueError(f"no input called {name!r}")
        setattr(self.config, name, True)

    def slices(self, b: Batch) -> tuple[slice, slice]:
        K = b.hist_human.shape[1]
        L = b.q_tokens.shape[1]
        q0 = 3 + 2 * K
        return slice(q0, q0 + L), slice(q0 + L, q0 + L + b.labels.shape[1])

    def decide_logits(self, b: Batch) -> StageOne:
        q_tokens, q_sent = self.query_states(b)
        h, pad = self.encode(b, q_tokens, q_sent)
        _, ls = self.slices(b)
        act = self.act_head(h[:, 0])
        obj = self.obj_head(h[:, ls]).squeeze(-1)
        if self.config.bilinear:
            obj = obj + torch.einsum("bd,bnd->bn", self.metric(q_sent), b.labels)
        obj = obj.masked_fill(~b.label_mask, float("-inf"))
        count = self.count_head(h[:, 0]) if self.config.count_head else None
        return StageOne(act, obj, count, h, pad)

    # ---- stage 2 -------------------------------------------------------------------------
    def memory(self, b: Batch, h: torch.Tensor, pad: torch.Tensor, action: torch.Tensor, selected: torch.Tensor,
               outcome: torch.Tensor, failed: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Stage-1 states with the chosen labels marked, plus action and outcome tokens."""
        _, ls = self.slices(b)
        h = h.clone()
        h[:, ls] = h[:, ls] + self.sel_emb(selected.long())
        extra = torch.stack([self.dec_action(action),
                             self.dec_outcome(torch.cat([outcome, failed.unsqueeze(-1)], dim=-1))], dim=1)
        mem = torch.cat([h, extra], dim=1)
        mem_pad = torch.cat([pad, torch.zeros(pad.shape[0], 2, dtype=torch.bool, device=pad.device)], dim=1)
        return mem, mem_pad

    def embed_reply_inputs(self, b: Batch, kind: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
        """(B, T, d) embeddings of decoder inputs given as (kind, index) pairs."""
        B, T = kind.shape
        special = index.clamp(max=N_SPECIAL - 1)
        vocab_wp = self.vocab_ids[index.clamp(max=len(self.vocab_ids) - 1)]
        q_wp = torch.gather(b.q_ids, 1, index.clamp(max=b.q_ids.shape[1] - 1))
        wp = torch.where(kind == KIND_QUERY, q_wp, vocab_wp)
        word = self.dec_word(self.word_embeddings[wp])
        lab = self.dec_label(torch.gather(b.labels, 1, index.clamp(max=b.labels.shape[1] - 1)
                                          .unsqueeze(-1).expand(-1, -1, D_ENC)))
        is_special = (kind == KIND_VOCAB) & (index < N_SPECIAL)
        x = torch.where(is_special.unsqueeze(-1), self.dec_special(special), word)
        x = torch.where((kind == KIND_LABEL).unsqueeze(-1), lab, x)
        return x + self.dec_pos.weight[:T]

    def reply_logits(self, b: Batch, mem: torch.Tensor, mem_pad: torch.Tensor, h: torch.Tensor,
                     kind: torch.Tensor, index: torch.Tensor, steps: torch.Tensor | None = None) -> torch.Tensor:
        """(B, T, V + N + L) logits over vocabulary, labels in view and query tokens; with ``steps``
        (B, T) bool, only those steps' rows, (R, V + N + L). Training scores only the real steps: the
        vocabulary rows are the largest tensors of a step, and a shorter reply's padding rows are waste."""
        T = kind.shape[1]
        x = self.embed_reply_inputs(b, kind, index)
        causal = torch.triu(torch.ones(T, T, dtype=torch.bool, device=x.device), diagonal=1)
        y = self.dec_norm(self.decoder(x, mem, tgt_mask=causal, memory_key_padding_mask=mem_pad))
        qs, ls = self.slices(b)
        scale = 1.0 / math.sqrt(self.config.d_model)
        lab = torch.einsum("btd,bnd->btn", y, self.copy_label(h[:, ls])) * scale
        lab = lab.masked_fill(~b.label_mask.unsqueeze(1), float("-inf"))
        qry = torch.einsum("btd,bld->btl", y, self.copy_query(h[:, qs])) * scale
        qry = qry.masked_fill(~b.q_mask.unsqueeze(1), float("-inf"))
        if steps is not None:
            y, lab, qry = y[steps], lab[steps], qry[steps]
        vocab = self.out_vocab(y)
        vocab[..., PAD] = float("-inf")
        vocab[..., BOS] = float("-inf")
        return torch.cat([vocab, lab, qry], dim=-1)

    # ---- training ------------------------------------------------------------------------
    def loss(self, b: Batch, gold_action: torch.Tensor, gold_objects: torch.Tensor, targets: ReplyTargets | None,
             outcome: torch.Tensor, failed: torch.Tensor, reply_weight: float) -> dict[str, torch.Tensor]:
        """``L = L_a + λ·L_r``: cross-entropy on the action, its objects and (with a count head) how
        many they are, plus λ × reply NLL."""
        act, obj, count, h, pad = self.decide_logits(b)
        l_act = F.cross_entropy(act, gold_action)
        takes_objects = gold_action <= 1  # grasp=0, confirm=1
        has_obj = takes_objects.unsqueeze(-1) & b.label_mask
        if has_obj.any():
            l_obj = F.binary_cross_entropy_with_logits(obj.masked_fill(~b.label_mask, 0.0)[has_obj],
                                                       gold_objects[has_obj].float())
        else:
            l_obj = act.new_zeros(())
        out = {"action": l_act, "objects": l_obj, "loss_a": l_act + l_obj}
        n_gold = gold_objects.sum(-1)
        counted = takes_objects & (n_gold >= 1)
        if count is not None and counted.any():
            out["count"] = F.cross_entropy(count[counted], n_gold[counted].clamp(max=MAX_OBJECTS) - 1)
            out["loss_a"] = out["loss_a"] + out["count"]
        if targets is not None and reply_weight > 0:
            mem, mem_pad = self.memory(b, h, pad, gold_action, gold_objects, outcome, failed)
            real = targets.mask > 0
            logits = self.reply_logits(b, mem, mem_pad, h, targets.in_kind, targets.in_index, steps=real)
            # log p(gold), marginal over the ways to write it: logsumexp over the gold outputs − over all
            # (a log_softmax summed over gold, without materialising one more (R, V + N + L) tensor).
            gold_logp = logits.masked_fill(~targets.gold[real], float("-inf")).logsumexp(-1) - logits.logsumexp(-1)
            l_reply = -gold_logp.sum() / real.sum().clamp(min=1)
            out["loss_r"] = l_reply
            out["loss"] = out["loss_a"] + reply_weight * l_reply
        else:
            out["loss"] = out["loss_a"]
        return out
