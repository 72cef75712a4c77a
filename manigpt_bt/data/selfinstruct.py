"""Self-instruct with a local causal language model, as the paper did with ChatGPT.

The model is shown a few seed dialogues written in a plain line format and the header of a new
table; it writes the turns. Every output is parsed back and checked like any dialogue record
(actions that parse, labels from the table, known situations, the action a situation calls for);
only outputs that pass are kept, and every rejection is counted by its reason.

The line format, one block per dialogue::

    Scene: You are in a kitchen. You can see an apple, a cup and a plate.
    Human: I'm peckish
    Action: confirm(apple)
    Robot: Would you like the apple?
    Situation: need
    ###
"""

from __future__ import annotations

import json
import random
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

from manigpt_bt.actions import parse_action
from manigpt_bt.data.build import DEFAULT_SEED_FILE, GenerateConfig, load_seeds, seed_usage
from manigpt_bt.data.knowledge import KnowledgeBase
from manigpt_bt.data.records import SITUATIONS, Dialogue, dialogue_from_json, make_instruction
from manigpt_bt.data.splits import choose_hold_out, train_world
from manigpt_bt.errors import DataError, ModelError, UsageError

END = "###"

#: The action each situation calls for; a model output that disagrees is rejected.
SITUATION_ACTION: dict[str, str] = {
    **{s: "grasp" for s in SITUATIONS if s.startswith("direct_")},
    "need": "confirm", "need_pair": "confirm", "need_shared": "confirm", "confirm_no_need": "confirm",
    "harmful": "refuse",
    **{s: "respond" for s in ("absent_object", "absent_substitute", "absent_need", "smalltalk", "knowledge",
                              "incapable", "thanks", "confirm_no", "confirm_question", "substitute_no", "cancel",
                              "scene_question", "object_question", "object_task")},
    **{s: "grasp" for s in ("confirm_yes", "confirm_yes_more", "confirm_yes_need", "repeat", "confirm_alternative", "confirm_partial", "substitute_yes",
                            "correction", "retry", "topic_jump", "refer_back")},
}


@dataclass(frozen=True)
class SelfInstructConfig:
    """Sampling settings. ``attempts`` is how many dialogues the model is asked for."""

    attempts: int = 200
    seed: int = 0
    shots: int = 3  # seed dialogues shown per prompt
    max_new_tokens: int = 200
    temperature: float = 0.9
    top_p: float = 0.95


def format_block(d: Dialogue) -> str:
    lines = [f"Scene: {d.instruction}"]
    for t in d.dialogue:
        lines += [f"Human: {t.human}", f"Action: {t.action}", f"Robot: {t.ai}", f"Situation: {t.situation}"]
    return "\n".join(lines + [END])


def build_prompt(shots: list[Dialogue], instruction: str) -> str:
    head = ("Dialogues between a person and a robot arm that hands over objects from a table. "
            "Actions: grasp(objects) for an object asked for, confirm(object) to offer something for a need, "
            "respond() to talk, refuse() for harmful requests. Labels come only from the scene.\n\n")
    return head + "\n".join(format_block(s) for s in shots) + f"\nScene: {instruction}\nHuman:"


def parse_completion(text: str, *, rid: str, scenario: str, instruction: str, objects: list[str]) -> Dialogue:
    """Turn the model's continuation (after ``Human:``) into a checked dialogue, or raise DataError."""
    body = "Human:" + text.split(END, 1)[0]
    turns: list[dict] = []
    current: dict = {}
    keys = {"Human": "human", "Action": "action", "Robot": "ai", "Situation": "situation"}
    for line in body.splitlines():
        if ":" not in line:
            continue
        key, value = line.split(":", 1)
        field = keys.get(key.strip())
        if field is None:
            continue
        if field == "human" and current:
            turns.append(current)
            current = {}
        current[field] = value.strip()
    if current:
        turns.append(current)
    complete = [t for t in turns if set(t) == set(keys.values())]
    if not complete or len(complete) != len(turns):
        raise DataError("incomplete turn (needs Human, Action, Robot and Situation lines)")
    record = {"id": rid, "scenario": scenario, "instruction": instruction, "objects": objects, "dialogue": complete}
    d = dialogue_from_json(record, where=rid)
    for t in d.dialogue:
        name = parse_action(t.action).name
        if SITUATION_ACTION.get(t.situation) != name:
            raise DataError(f"situation {t.situation!r} calls for {SITUATION_ACTION.get(t.situation)}, not {name}")
    return d


def _reason(exc: DataError) -> str:
    """A short rejection category for the counts."""
    msg = str(exc)
    for key, words in (("incomplete", "incomplete turn"), ("label_not_in_view", "not in view"),
                       ("malformed_action", "malformed action"), ("unknown_action", "unknown action"),
                       ("unknown_situation", "unknown situation"), ("policy_mismatch", "calls for"),
                       ("empty_field", "non-empty")):
        if words in msg:
            return key
    return "invalid"


def load_model(model_dir: Path):
    """Tokenizer and model from a local folder; never downloads."""
    if not Path(model_dir).is_dir():
        raise UsageError(f"--self-instruct: model folder not found: {model_dir}")
    try:
        from transformers import AutoModelForCausalLM, AutoTokenizer

        tok = AutoTokenizer.from_pretrained(str(model_dir), local_files_only=True)
        model = AutoModelForCausalLM.from_pretrained(str(model_dir), local_files_only=True)
    except (OSError, ValueError, KeyError) as exc:
        raise ModelError(f"cannot load a causal language model from {model_dir}: {exc}") from None
    model.eval()
    return tok, model


def run_self_instruct(model_dir: str | Path, kb: KnowledgeBase, out_dir: str | Path,
                      cfg: SelfInstructConfig = SelfInstructConfig(), seed_file: Path | None = DEFAULT_SEED_FILE,
                      gen_cfg: GenerateConfig | None = None) -> dict:
    """Prompt the model ``cfg.attempts`` times; append accepted dialogues to ``train.jsonl``.

    Tables come from the training world of the same hold-out as ``gen_cfg`` (so nothing held out
    for the test split leaks in). Writes ``self_instruct.jsonl`` with the accepted dialogues and
    returns ``{"attempts", "accepted", "rejected": {reason: count}}``.
    """
    import torch

    from manigpt_bt.data.generator import Writer
    from manigpt_bt.data.wording import held_out_candidates

    gen_cfg = gen_cfg or GenerateConfig(seed=cfg.seed)
    seeds = load_seeds(seed_file)
    if not seeds:
        raise UsageError("self-instruct needs seed dialogues to prompt with; give --seed-file")
    tok, model = load_model(Path(model_dir))
    hold = choose_hold_out(kb, held_out_candidates(gen_cfg.writer.template_sets), gen_cfg.hold_out, gen_cfg.seed,
                           **seed_usage(load_seeds(gen_cfg.seed_file), kb))
    writer = Writer(train_world(kb, hold), gen_cfg.writer)
    rng = random.Random(f"self-instruct:{cfg.seed}")
    torch.manual_seed(cfg.seed)
    limit = getattr(model.config, "max_position_embeddings", 2048) - cfg.max_new_tokens
    accepted: list[Dialogue] = []
    rejected: Counter[str] = Counter()
    seen: set[str] = set()
    for i in range(cfg.attempts):
        scene = writer.tables.draw(random.Random(f"self-instruct:{cfg.seed}:{i}"))
        table = scene.table
        instruction = make_instruction(scene.scenario.description, table.labels)
        prompt = build_prompt(rng.sample(seeds, min(cfg.shots, len(seeds))), instruction)
        ids = tok(prompt, return_tensors="pt").input_ids[:, -limit:]  # keep the new scene when too long
        with torch.no_grad():
            out = model.generate(ids, attention_mask=torch.ones_like(ids), do_sample=True,
                                 temperature=cfg.temperature, top_p=cfg.top_p, max_new_tokens=cfg.max_new_tokens,
                                 pad_token_id=tok.pad_token_id if tok.pad_token_id is not None else tok.eos_token_id)
        text = tok.decode(out[0, ids.shape[1]:], skip_special_tokens=True)
        try:
            d = parse_completion(text, rid=f"selfinstruct-{i:05d}", scenario=scene.scenario.name,
                                 instruction=instruction, objects=table.labels)
        except DataError as exc:
            rejected[_reason(exc)] += 1
            continue
        key = json.dumps([t.human.lower() for t in d.dialogue])
        if key in seen:
            rejected["duplicate"] += 1
            continue
        seen.add(key)
        accepted.append(d)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    with (out_dir / "self_instruct.jsonl").open("w", encoding="utf-8") as fh:
        for d in accepted:
            fh.write(json.dumps(d.to_json(), ensure_ascii=False) + "\n")
    if accepted and (out_dir / "train.jsonl").exists():
        with (out_dir / "train.jsonl").open("a", encoding="utf-8") as fh:
            for d in accepted:
                fh.write(json.dumps(d.to_json(), ensure_ascii=False) + "\n")
    return {"model": str(model_dir), "attempts": cfg.attempts, "accepted": len(accepted),
            "rejected": dict(rejected.most_common())}


__all__ = ["SelfInstructConfig", "build_prompt", "format_block", "parse_completion",
           "run_self_instruct"]
