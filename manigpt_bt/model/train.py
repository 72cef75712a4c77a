"""Training of the embedded Mani-GPT, top to bottom.

    examples (one per dialogue turn) → features → frozen-encoder embeddings (cached once)
    → for each batch: L = L_a + λ·L_r → AdamW step → checkpoint each epoch → save_pretrained

Run with ``manigpt-bt train --config configs/embedded.yaml``; every option is a field of
:class:`EmbeddedRecipe` (sections data, model, training; ``manigpt-bt train --help-config embedded``
prints them), ``--set SECTION.KEY=VALUE`` overrides one, and the resolved recipe is saved as
``train_config.yaml`` next to the weights (with the older flat ``train_config.json``).
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import logging
import math
import random
import time
from dataclasses import dataclass
from pathlib import Path

import torch
from torch.nn.attention import SDPBackend, sdpa_kernel

from manigpt_bt.actions import ACTION_NAMES
from manigpt_bt.config import nest_flat, opt, section
from manigpt_bt.config import recipe_from_mapping as shared_recipe_from_mapping
from manigpt_bt.config import recipe_yaml as shared_recipe_yaml
from manigpt_bt.dialogue import DONE
from manigpt_bt.errors import ConfigError, DataError
from manigpt_bt.evaluation.scoring import expected_calibration_error
from manigpt_bt.model.configuration_manigpt import ManiGptConfig
from manigpt_bt.model.encoder import shared_encoder
from manigpt_bt.model.examples import Example, read_examples
from manigpt_bt.model.features import LABEL_FEATURES, Embedder, annotate, featurize
from manigpt_bt.model.knowledge_index import GLOBAL_FEATURES, KB_LABEL_FEATURES, KnowledgeIndex
from manigpt_bt.model.modeling_manigpt import LOAD_ERRORS, N_SPECIAL, ManiGptModel
from manigpt_bt.model.reply_text import build_reply_vocab, make_targets, reply_steps

log = logging.getLogger("manigpt_bt.train")


@dataclass
class EmbeddedData:
    """What the run trains and validates on (a folder made by `manigpt-bt data generate`)."""

    folder: str = opt("runs/data", "folder with train.jsonl and validation.jsonl from `manigpt-bt data generate`")
    extra_train: list[str] = opt([], "more dialogue JSONL files to train on (e.g. the seed set)")
    max_train_examples: int = opt(0, "0 = all; otherwise a random subset of this size")
    max_val_examples: int = opt(3000, "validation examples scored after each epoch")
    encoding_cache: str = opt("", "file of cached frozen-encoder outputs (\"\" = <folder>/encodings.pt); reused across runs")


@dataclass
class EmbeddedModelOptions:
    """The head's shape and inputs (saved in its config.json)."""

    d_model: int = opt(128, "head width")
    n_layers: int = opt(2, "head encoder layers")
    n_heads: int = opt(4, "attention heads")
    d_ff: int = opt(256, "feed-forward width")
    dec_layers: int = opt(1, "reply decoder layers")
    dropout: float = opt(0.0, "dropout in head and decoder (costly on CPU; the frozen encoder already regularises)")
    reply_vocab_size: int = opt(6000, "most WordPieces the decoder writes itself (the rest it copies)")
    use_tokens: bool = opt(True, "ablation: feed the query's token states (false = sentence embedding only)")
    use_lexical: bool = opt(True, "ablation: lexical/typo match features of labels in the query")
    use_similarity: bool = opt(True, "ablation: frozen-encoder cosine of query and label")
    exclusion_feature: bool = opt(True, "a label column: the query names it to rule it out (\"not the fork\")")
    clause_feature: bool = opt(True, "label columns from each part of a request that states two needs, compared "
                                     "with the knowledge index (\"it's cold in here and the desk is too shiny for "
                                     "the mouse\"); off without use_knowledge")
    bilinear: bool = opt(True, "learned metric between query and label sentence embeddings in the object score")
    count_head: bool = opt(True, "predict how many objects the action takes (false: a fixed p threshold adds extras)")
    use_knowledge: bool = opt(True, "read the knowledge base's needs, names and attributes (index shipped with the model)")
    tune_top_layer: bool = opt(False, "the head gets its own copy of MiniLM's top layer over the query, trained")
    fallback_threshold: float = opt(0.0, "default confirm-fallback threshold stored with the model")
    init_from: str = opt("", "a trained head's folder: start from its weights and architecture instead of random "
                             "ones, to train a shipped head further on new data (the size and feature options "
                             "above are then its own, but exclusion_feature and clause_feature give a head "
                             "without them their weights, at zero)")


@dataclass
class EmbeddedTraining:
    """The optimiser, the loss and the run's schedule."""

    epochs: int = opt(4, "passes over the training examples (the cosine schedule's length)")
    stop_after_epoch: int = opt(0, "0 = train all epochs; N = stop (and save) after epoch N, on the schedule of `epochs`")
    time_budget_min: float = opt(55.0, "stop training (and save) after this many minutes")
    batch_size: int = opt(64, "examples per step")
    lr: float = opt(1e-3, "peak AdamW learning rate (cosine decay, linear warm-up)")
    warmup_steps: int = opt(200, "linear warm-up steps")
    weight_decay: float = opt(0.01, "AdamW weight decay")
    reply_weight: float = opt(0.5, "λ in L = L_a + λ·L_r")
    exclusion_lr: float = opt(0.0, "peak learning rate of the exclusion column's vector (0 = lr); a head given the "
                                   "column by init_from starts it at zero, and at a fine-tune's small lr one epoch "
                                   "barely moves it")
    clause_lr: float = opt(0.0, "peak learning rate of the map that reads the clause columns (0 = lr); init_from "
                                "starts it at zero")
    top_layer_lr: float = opt(1e-4, "peak learning rate of the top-layer copy (tune_top_layer; it starts from "
                                    "MiniLM's weights)")
    hide_closest_needs: int = opt(2, "need phrases closest to each training request that its features do not see "
                                     "(the request was made from one of them; a stranger's phrasing is in no "
                                     "knowledge base)")
    bf16: bool = opt(False, "run the training forward under bfloat16 autocast (weights, optimiser and validation "
                            "stay float32) and with the matrix-product attention kernel (`attention_kernel`): on "
                            "cores with AVX512-BF16 a step is faster (the model card has the times)")
    threads: int = opt(1, "torch CPU threads (one is faster on a shared two-core machine: no spin-waiting)")
    log_every: int = opt(50, "steps between loss logs")


@dataclass
class EmbeddedRecipe:
    """Everything that rebuilds an embedded head (``family: embedded``)."""

    family: str = opt("embedded", "which model family this config trains")
    out: str = opt("runs/manigpt-embedded", "where checkpoints and the final model go")
    seed: int = opt(0, "shuffling and initialisation seed")
    data: EmbeddedData = section(EmbeddedData)
    model: EmbeddedModelOptions = section(EmbeddedModelOptions)
    training: EmbeddedTraining = section(EmbeddedTraining)


#: The resolved recipe, nested, saved next to the weights (``train --config`` it rebuilds the head).
CONFIG_FILE = "train_config.yaml"
#: The old flat form of the same, also written: provenance reads its ``"data"``.
FLAT_CONFIG_FILE = "train_config.json"
#: The flat key of an option whose name changed when the config was nested.
FLAT_RENAMES = {"data": "folder"}


def recipe_from_mapping(data, name: str = "config") -> EmbeddedRecipe:
    """The recipe of a YAML mapping; a key in the wrong section is a file:line error."""
    return shared_recipe_from_mapping(EmbeddedRecipe, data, name=name)


def recipe_from_flat(flat: dict, name: str = FLAT_CONFIG_FILE) -> EmbeddedRecipe:
    """The recipe of an older flat config (a ``train_config.json``), options added since at their defaults."""
    return recipe_from_mapping(nest_flat(EmbeddedRecipe, flat, FLAT_RENAMES), name)


def flat_config(cfg: EmbeddedRecipe) -> dict:
    """The recipe in the old flat form of ``train_config.json`` (inverse of :func:`recipe_from_flat`)."""
    back = {v: k for k, v in FLAT_RENAMES.items()}
    flat: dict = {}
    for key, value in dataclasses.asdict(cfg).items():
        if isinstance(value, dict):
            flat.update({back.get(k, k): v for k, v in value.items()})
        else:
            flat[key] = value
    return flat


def recipe_yaml(cfg: EmbeddedRecipe) -> str:
    """The recipe as nested YAML, each option with its meaning as a comment (rebuilds the head)."""
    return shared_recipe_yaml(cfg, "The embedded head's training config",
                              "manigpt-bt train --help-config embedded")


def attention_kernel(bf16: bool):
    """The attention kernel of a training step: under bf16, the plain matrix-product one.

    On this machine's CPU the default (flash) kernel's backward took 40 % of a bf16 step, about
    100 ms per attention call for these short sequences; the matrix-product kernel computes the same
    attention and made a plain-head step 1.4-2x faster (the model card, round 14). In float32 it
    was no faster, so float32 training keeps the default.
    """
    return sdpa_kernel([SDPBackend.MATH]) if bf16 else contextlib.nullcontext()


def _targets_of(ex: Example) -> tuple[int, list[bool]]:
    lower = [o.lower() for o in ex.ctx.objects]
    objs = [lab in {o.lower() for o in ex.action.objects} for lab in lower]
    return ACTION_NAMES.index(ex.action.name), objs


def _strict_correct(pred_name: str, pred_objs: tuple[str, ...], ex: Example) -> bool:
    if pred_name != ex.action.name:
        return False
    return pred_name not in ("grasp", "confirm") or {o.lower() for o in pred_objs} == ex.action.object_set()


class Trainer:
    """Holds the data, the model and the optimiser; ``run()`` trains and saves."""

    def __init__(self, cfg: EmbeddedRecipe, resume: bool = False):
        self.cfg = cfg
        self.resume = resume
        torch.set_num_threads(cfg.training.threads)
        random.seed(cfg.seed)
        torch.manual_seed(cfg.seed)
        self.out = Path(cfg.out)
        data = Path(cfg.data.folder)
        train_files = [data / "train.jsonl", *map(Path, cfg.data.extra_train)]
        for f in train_files + [data / "validation.jsonl"]:
            if not f.is_file():
                raise DataError(f"training data not found: {f} (make it with `manigpt-bt data generate --out {data}`)")
        self.train = [ex for f in train_files for ex in read_examples(f)]
        self.val = read_examples(data / "validation.jsonl")
        rng = random.Random(cfg.seed)
        if cfg.data.max_train_examples and len(self.train) > cfg.data.max_train_examples:
            self.train = rng.sample(self.train, cfg.data.max_train_examples)
        if len(self.val) > cfg.data.max_val_examples:
            self.val = rng.sample(self.val, cfg.data.max_val_examples)
        log.info("examples: %d train, %d validation", len(self.train), len(self.val))

        self.encoder = shared_encoder()
        self.embedder = Embedder(self.encoder, cache_size=10**9)
        self.tok = self.encoder.tokenizer
        self.clauses = cfg.model.clause_feature and cfg.model.use_knowledge  # the columns come from the knowledge index
        t0 = time.time()
        self.train_feats = [featurize(ex.ctx) for ex in self.train]
        self.val_feats = [featurize(ex.ctx) for ex in self.val]
        texts = set()
        for f in self.train_feats + self.val_feats:
            texts.update([f.query, f.scene, *f.labels, *f.hist_human, *f.hist_ai])
            if self.clauses:
                texts.update(f.clauses)
        texts.update(ex.outcome for ex in self.train)
        texts.add(DONE)
        log.info("featurised in %.0f s; %d distinct texts to encode", time.time() - t0, len(texts))
        t0 = time.time()
        cache = Path(cfg.data.encoding_cache or data / "encodings.pt")
        if cache.is_file():
            log.info("read %d cached encodings from %s", self.embedder.load(cache), cache)
        missing = [t for t in texts if t not in self.embedder.cache]
        if missing:
            self.embedder.add(sorted(missing), progress=True)
            self.embedder.save(cache)
        log.info("encoded %d new texts in %.0f s", len(missing), time.time() - t0)
        if cfg.model.tune_top_layer:
            self._encode_below_top(cache.with_name(cache.stem + "-below-top.pt"))
        self.knowledge = None
        if cfg.model.use_knowledge:
            t0 = time.time()
            self.knowledge = KnowledgeIndex.build(self.encoder)
            self.embedder.knowledge = self.knowledge
            noise = random.Random(cfg.seed + 1)
            for f in self.train_feats:
                annotate(f, self.knowledge, noise)
            for f in self.val_feats:
                annotate(f, self.knowledge)
            log.info("knowledge index: %d objects, %d need phrases, built in %.0f s", self.knowledge.n_objects,
                     len(self.knowledge.need_owner), time.time() - t0)
        self.train_steps = [reply_steps(ex.reply, list(ex.ctx.objects), self.tok) for ex in self.train]

        if resume and (self.out / "checkpoint" / "config.json").is_file():
            self.model = ManiGptModel.from_pretrained(str(self.out / "checkpoint"))
            log.info("resuming from %s", self.out / "checkpoint")
        elif cfg.model.init_from:
            self.model = self._initial_head(Path(cfg.model.init_from))
        else:
            vocab = build_reply_vocab(self.train_steps, max_size=cfg.model.reply_vocab_size)
            mcfg = ManiGptConfig(d_model=cfg.model.d_model, n_heads=cfg.model.n_heads, n_layers=cfg.model.n_layers, d_ff=cfg.model.d_ff,
                                 dec_layers=cfg.model.dec_layers, dropout=cfg.model.dropout, reply_vocab=vocab,
                                 use_tokens=cfg.model.use_tokens, use_lexical=cfg.model.use_lexical,
                                 use_similarity=cfg.model.use_similarity, fallback_threshold=cfg.model.fallback_threshold,
                                 bilinear=cfg.model.bilinear, count_head=cfg.model.count_head,
                                 tune_top_layer=cfg.model.tune_top_layer,
                                 exclusion_feature=cfg.model.exclusion_feature, clause_feature=self.clauses,
                                 label_features=LABEL_FEATURES + (KB_LABEL_FEATURES if cfg.model.use_knowledge else 0),
                                 global_features=GLOBAL_FEATURES if cfg.model.use_knowledge else 0)
            self.model = ManiGptModel(mcfg)
            if cfg.model.tune_top_layer:
                self.model.top_layer.load_state_dict(self.encoder.top_layer_state())
        self.model.attach_word_embeddings(self.encoder.word_embeddings)
        self.embedder.with_clauses = self.model.config.clause_feature
        self.vocab_index = {wp: N_SPECIAL + i for i, wp in enumerate(self.model.config.reply_vocab)}
        n_params = sum(p.numel() for p in self.model.parameters())
        log.info("model: %.2fM trained parameters, reply vocabulary %d", n_params / 1e6, self.model.vocab_size_reply)

    def _initial_head(self, path: Path) -> ManiGptModel:
        """The head of ``init_from``; it must read what this run feeds it."""
        if not (path / "config.json").is_file():
            raise ConfigError(f"init_from: no trained head at {path} (expected config.json and model.safetensors)")
        try:
            model = ManiGptModel.from_pretrained(str(path), local_files_only=True)
        except LOAD_ERRORS as exc:
            raise ConfigError(f"init_from: cannot load the head at {path}: {exc}") from None
        wanted = {"tune_top_layer": self.cfg.model.tune_top_layer,
                  "global_features": GLOBAL_FEATURES if self.cfg.model.use_knowledge else 0}
        differ = [f"{k} is {getattr(model.config, k)!r} there, {v!r} here" for k, v in wanted.items()
                  if getattr(model.config, k) != v]
        if differ:
            raise ConfigError(f"init_from: the head at {path} does not match this run: {'; '.join(differ)}")
        for name, wanted, what in (("exclusion_feature", self.cfg.model.exclusion_feature, "the exclusion column's vector"),
                                   ("clause_feature", self.clauses, "the clause columns' map")):
            if wanted and not getattr(model.config, name):
                model.add_input(name)
                log.info("the head at %s gets %s, at zero", path, what)
        log.info("starting from the head at %s", path)
        return model

    def _encode_below_top(self, path: Path) -> None:
        """The queries' states below the encoder's top layer, cached beside the other encodings."""
        t0 = time.time()
        self.embedder.keep_below_top = True
        if path.is_file():
            log.info("read %d cached below-top states from %s", self.embedder.load(path), path)
        queries = {f.query for f in self.train_feats + self.val_feats}
        missing = sorted(q for q in queries if q not in self.embedder.below)
        if missing:
            self.embedder.add(missing, progress=True, below_top_for=missing)
            self.embedder.save_below_top(path)
        log.info("below-top states of %d new queries in %.0f s", len(missing), time.time() - t0)

    def _param_groups(self) -> list[dict]:
        own_lr = {"top_layer.": self.cfg.training.top_layer_lr, "excluded_emb": self.cfg.training.exclusion_lr or self.cfg.training.lr,
                  "in_clause.": self.cfg.training.clause_lr or self.cfg.training.lr}
        named = list(self.model.named_parameters())
        groups = [{"params": [p for n, p in named if not n.startswith(tuple(own_lr))], "lr": self.cfg.training.lr}]
        for prefix, lr in own_lr.items():
            params = [p for n, p in named if n.startswith(prefix)]
            if params:
                groups.append({"params": params, "lr": lr})
        return groups

    def batch(self, idx: list[int]):
        exs = [self.train[i] for i in idx]
        b = self.embedder.collate([self.train_feats[i] for i in idx], hide_closest_needs=self.cfg.training.hide_closest_needs)
        gold = [_targets_of(ex) for ex in exs]
        N = b.labels.shape[1]
        gold_action = torch.tensor([g[0] for g in gold])
        gold_objects = torch.zeros(len(idx), N, dtype=torch.bool)
        for r, (_, objs) in enumerate(gold):
            gold_objects[r, : len(objs)] = torch.tensor(objs[:N], dtype=torch.bool)
        targets = make_targets([self.train_steps[i] for i in idx], b.q_ids, b.q_mask, N, self.vocab_index,
                               self.model.vocab_size_reply, self.model.config.max_reply_tokens)
        outcome = torch.stack([self.embedder.sentence(ex.outcome) for ex in exs])
        failed = torch.tensor([0.0 if ex.outcome == DONE else 1.0 for ex in exs])
        return b, gold_action, gold_objects, targets, outcome, failed

    @torch.no_grad()
    def validate(self) -> dict:
        from manigpt_bt.model.embedded import decode_action

        self.model.eval()
        correct = 0
        by_action: dict[str, list[int]] = {}
        confidences: list[float] = []
        hits: list[bool] = []
        for start in range(0, len(self.val), 256):
            feats = self.val_feats[start:start + 256]
            b = self.embedder.collate(feats)
            out = self.model.decide_logits(b)
            for r, f in enumerate(feats):
                ex = self.val[start + r]
                action, conf, _ = decode_action(out.act[r], out.obj[r], f.labels,
                                                None if out.count is None else out.count[r])
                ok = _strict_correct(action.name, action.objects, ex)
                confidences.append(conf)
                hits.append(ok)
                correct += ok
                by_action.setdefault(ex.action.name, [0, 0])
                by_action[ex.action.name][0] += ok
                by_action[ex.action.name][1] += 1
        self.model.train()
        return {"strict": correct / max(len(self.val), 1), "ece": expected_calibration_error(confidences, hits),
                "by_action": {k: v[0] / v[1] for k, v in sorted(by_action.items())}}

    def run(self) -> Path:
        cfg = self.cfg
        self.out.mkdir(parents=True, exist_ok=True)
        (self.out / FLAT_CONFIG_FILE).write_text(json.dumps(flat_config(cfg), indent=2))
        (self.out / CONFIG_FILE).write_text(recipe_yaml(cfg))  # `train --config` this file rebuilds the head
        steps_per_epoch = math.ceil(len(self.train) / cfg.training.batch_size)
        total = steps_per_epoch * cfg.training.epochs
        opt = torch.optim.AdamW(self._param_groups(), lr=cfg.training.lr, weight_decay=cfg.training.weight_decay)
        sched = torch.optim.lr_scheduler.LambdaLR(
            opt, lambda s: min(1.0, (s + 1) / cfg.training.warmup_steps) * 0.5 * (1 + math.cos(math.pi * min(s / total, 1.0))))
        state_path = self.out / "checkpoint" / "training_state.pt"
        step, start_epoch, skip, history, minutes_before = 0, 0, 0, [], 0.0
        if self.resume and state_path.is_file():
            state = torch.load(state_path, weights_only=False)
            opt.load_state_dict(state["optimizer"])
            sched.load_state_dict(state["scheduler"])
            step, start_epoch, history = state["step"], state["epoch"], state.get("history", [])
            minutes_before = state.get("minutes", 0.0)
            # A run stopped by its time budget mid-epoch goes on from the next batch of that epoch (its order
            # is a function of the seed and the epoch), so the schedule still ends where it would have.
            skip = state.get("batches_done", 0)
            log.info("resuming at epoch %d, batch %d, step %d", start_epoch + 1, skip, step)
        from tqdm import tqdm

        t_start = time.time()
        self.model.train()
        stopped_early = False
        for epoch in range(start_epoch, cfg.training.epochs):
            order = list(range(len(self.train)))
            random.Random(cfg.seed + epoch).shuffle(order)
            starts = range(0, len(order), cfg.training.batch_size)[skip:]
            batches_done, skip = skip, 0
            bar = tqdm(starts, desc=f"epoch {epoch + 1}/{cfg.training.epochs}", unit="step")
            for start in bar:
                args = self._loss_args(order[start:start + cfg.training.batch_size])
                with attention_kernel(cfg.training.bf16):
                    with torch.autocast("cpu", dtype=torch.bfloat16, enabled=cfg.training.bf16):
                        losses = self.model.loss(*args)
                    opt.zero_grad(set_to_none=True)
                    losses["loss"].backward()
                torch.nn.utils.clip_grad_norm_(self.model.parameters(), 1.0)
                opt.step()
                sched.step()
                step += 1
                batches_done += 1
                if step % cfg.training.log_every == 0:
                    bar.set_postfix(loss_a=f"{losses['loss_a'].item():.3f}",
                                    loss_r=f"{losses.get('loss_r', torch.tensor(0.0)).item():.3f}")
                if (time.time() - t_start) / 60 > cfg.training.time_budget_min:
                    stopped_early = True
                    break
            metrics = self.validate()
            minutes = minutes_before + (time.time() - t_start) / 60  # a resumed run counts the time before it
            metrics.update(epoch=epoch + 1, step=step, minutes=minutes)
            history.append(metrics)
            log.info("epoch %d: validation strict %.4f, ECE %.4f %s", epoch + 1, metrics["strict"], metrics["ece"],
                     metrics["by_action"])
            if stopped_early and batches_done < steps_per_epoch:
                self._checkpoint(opt, sched, step, epoch, history, minutes, batches_done)
            else:
                self._checkpoint(opt, sched, step, epoch + 1, history, minutes)
            if stopped_early:
                log.info("time budget of %.0f min reached", cfg.training.time_budget_min)
                break
            if cfg.training.stop_after_epoch and epoch + 1 >= cfg.training.stop_after_epoch:
                log.info("stopping after epoch %d of %d (stop_after_epoch)", epoch + 1, cfg.training.epochs)
                break
        self._save(self.out, final=True)
        (self.out / "train_log.json").write_text(json.dumps(
            {"history": history, "train_examples": len(self.train), "minutes": minutes_before + (time.time() - t_start) / 60}, indent=2))
        return self.out

    def _save(self, folder: Path, final: bool = False) -> None:
        self.model.save_pretrained(str(folder), state_dict=self.model.shipped_state_dict() if final else None)
        if self.knowledge is not None:
            self.knowledge.save(folder)

    def _loss_args(self, idx: list[int]):
        b, ga, go, tg, oc, fl = self.batch(idx)
        return b, ga, go, tg, oc, fl, self.cfg.training.reply_weight

    def _checkpoint(self, opt, sched, step: int, epoch: int, history: list, minutes: float,
                    batches_done: int = 0) -> None:
        """Save the model and where training stands: `epoch` epochs complete, then `batches_done` of the next."""
        ck = self.out / "checkpoint"
        self._save(ck)
        torch.save({"optimizer": opt.state_dict(), "scheduler": sched.state_dict(), "step": step, "epoch": epoch,
                    "batches_done": batches_done, "history": history, "minutes": minutes}, ck / "training_state.pt")


def train_embedded(cfg: EmbeddedRecipe, resume: bool = False) -> Path:
    """Train (or resume) and return the folder of the saved model."""
    if cfg.family != "embedded":
        raise ConfigError(f"train_embedded got family {cfg.family!r}")
    return Trainer(cfg, resume).run()
