"""Self-instruct with a local causal LM: a tiny randomly initialised GPT-Neo drives the pipeline.

Its outputs are noise, so they are all rejected; the test checks that the pipeline runs, that
every attempt is counted, and that the parser accepts a well-formed completion.
"""

from __future__ import annotations

import json

import pytest

from manigpt_bt.data.build import DEFAULT_SEED_FILE, GenerateConfig
from manigpt_bt.data.records import read_dialogues
from manigpt_bt.data.selfinstruct import SelfInstructConfig, build_prompt, parse_completion, run_self_instruct
from manigpt_bt.errors import DataError, UsageError


@pytest.fixture(scope="module")
def tiny_model(tmp_path_factory):
    torch = pytest.importorskip("torch")
    from tokenizers import Tokenizer, models, pre_tokenizers, trainers
    from transformers import GPTNeoConfig, GPTNeoForCausalLM, PreTrainedTokenizerFast

    # One thread: the model is tiny, and on a shared 2-core machine more threads only contend.
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    folder = tmp_path_factory.mktemp("tiny-gpt-neo")
    tok = Tokenizer(models.BPE(unk_token="<unk>"))
    tok.pre_tokenizer = pre_tokenizers.ByteLevel(add_prefix_space=False)
    text = DEFAULT_SEED_FILE.read_text(encoding="utf-8").splitlines()
    tok.train_from_iterator(text, trainers.BpeTrainer(vocab_size=400, special_tokens=["<unk>", "<|endoftext|>"]))
    fast = PreTrainedTokenizerFast(tokenizer_object=tok, eos_token="<|endoftext|>", unk_token="<unk>")
    fast.save_pretrained(folder)
    torch.manual_seed(0)
    cfg = GPTNeoConfig(vocab_size=fast.vocab_size, hidden_size=32, num_layers=2, num_heads=2,
                       attention_types=[[["global", "local"], 1]], max_position_embeddings=512, window_size=64,
                       eos_token_id=fast.eos_token_id, bos_token_id=fast.eos_token_id)
    GPTNeoForCausalLM(cfg).save_pretrained(folder)
    yield folder
    torch.set_num_threads(threads)


def test_random_model_outputs_are_all_rejected_and_counted(tiny_model, kb, tmp_path):
    (tmp_path / "train.jsonl").write_text("", encoding="utf-8")
    report = run_self_instruct(tiny_model, kb, tmp_path, SelfInstructConfig(attempts=4, max_new_tokens=24, shots=1),
                               gen_cfg=GenerateConfig(seed=0))
    assert report["attempts"] == 4
    assert report["accepted"] == 0
    assert sum(report["rejected"].values()) == 4
    assert (tmp_path / "self_instruct.jsonl").read_text() == ""
    assert (tmp_path / "train.jsonl").read_text() == ""


def test_a_well_formed_completion_is_accepted_and_a_bad_one_says_why():
    objects = ["apple", "cup"]
    text = (" I'm peckish\nAction: confirm(apple)\nRobot: Would you like the apple?\nSituation: need\n"
            "Human: yes\nAction: grasp(apple)\nRobot: Here's the apple.\nSituation: confirm_yes\n### Scene: ...")
    d = parse_completion(text, rid="si-1", scenario="kitchen", instruction="You are in a kitchen.", objects=objects)
    assert [t.action for t in d.dialogue] == ["confirm(apple)", "grasp(apple)"]
    with pytest.raises(DataError, match="not in view"):
        parse_completion(text.replace("grasp(apple)", "grasp(pear)"), rid="si-2", scenario="k",
                         instruction="i", objects=objects)
    with pytest.raises(DataError, match="calls for confirm"):
        parse_completion(text.replace("confirm(apple)", "grasp(apple)", 1), rid="si-3", scenario="k",
                         instruction="i", objects=objects)
    with pytest.raises(DataError, match="incomplete turn"):
        parse_completion(" hello\nAction: respond()\n", rid="si-4", scenario="k", instruction="i", objects=objects)


def test_prompt_shows_seed_dialogues_then_the_new_scene():
    seeds = list(read_dialogues(DEFAULT_SEED_FILE))[:2]
    prompt = build_prompt(seeds, "You are in a den. You can see a lamp.")
    assert prompt.count("###") == 2 and prompt.endswith("Scene: You are in a den. You can see a lamp.\nHuman:")
    assert json.dumps(seeds[0].dialogue[0].action)[1:-1] in prompt


def test_missing_model_folder_is_a_usage_error(kb, tmp_path):
    with pytest.raises(UsageError, match="model folder not found"):
        run_self_instruct(tmp_path / "no-model", kb, tmp_path, SelfInstructConfig(attempts=1))


def test_generate_with_self_instruct_records_the_report(tiny_model, kb_dir, tmp_path, capsys):
    from manigpt_bt.cli import main

    out = tmp_path / "d"
    status = main(["data", "generate", "--n", "60", "--out", str(out), "--knowledge", str(kb_dir), "--quiet",
                   "--self-instruct", str(tiny_model), "--self-instruct-n", "1"])
    assert status == 0
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["self_instruct"]["attempts"] == 1
    assert manifest["self_instruct"]["accepted"] + sum(manifest["self_instruct"]["rejected"].values()) == 1
    assert (out / "self_instruct.jsonl").exists()
