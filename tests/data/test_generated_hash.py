"""The generator's output for fixed seeds and writer options, byte for byte.

The expected hashes were computed from the generator before its templates moved into
``manigpt_bt/data/phrasing/*.yaml`` and ``Writer`` was split (issue 32, point 4): a change to the
template files, their loader or the writer's pieces that changes one character or one draw of the
random generator fails here. A deliberate change to the data updates these hashes in the same
commit, and says why.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

from manigpt_bt import cli
from manigpt_bt.data import wording
from manigpt_bt.data.build import DEFAULT_SEED_FILE, GenerateConfig, generate_dataset
from manigpt_bt.data.generator import WriterConfig
from manigpt_bt.data.knowledge import load_knowledge

FILES = ("train.jsonl", "validation.jsonl", "test.jsonl", "manifest.json")

#: name -> the run; "joint" is the writer ``manigpt_bt.model.train_joint.build_cases`` uses.
CONFIGS = {
    "default": GenerateConfig(n=2000, seed=0),
    "more_mention_exclusion": GenerateConfig(
        n=2000, seed=1, seed_file=None,
        writer=WriterConfig(more_templates=True, p_mention=0.3, p_exclusion=0.2)),
    "joint": GenerateConfig(
        n=2000, seed=7, seed_file=DEFAULT_SEED_FILE,
        writer=WriterConfig(more_templates=True, extra_templates=True,
                            weights={**WriterConfig().weights, "harmful": 0.2})),
}

EXPECTED = {
    "default": {
        "train.jsonl": "46e77c58cc0a1ec1140b709c8c5f0ebebcb92a54f46a62140332a270355233f5",
        "validation.jsonl": "f51cd365aae10dd2038023f5d9cabc86ee9019ca94d295eb67f3549a517d8b64",
        "test.jsonl": "e7d17706b8ab4af53996055bae7facaf9bea0c11ea2644a702f9f230059a3e9c",
        "manifest.json": "180df5f3c90e0add93fa9fc9d209b02e1f48575cc4c482bcc0fdda30d717dc32",
    },
    "more_mention_exclusion": {
        "train.jsonl": "4e5aec42529ceab5fe1cf86b9d0550813073af95155693f404210c77aac65a89",
        "validation.jsonl": "9392344810a3175adf621f59c47f2b764bd9e3913ad6ad92bd92ca83a385a3f6",
        "test.jsonl": "1397cc119a1b13da4c32f5092d8932654afb1abccce36cd1b420f14001b3f589",
        "manifest.json": "b78b5cb68525b14140f0bf0cba8f1868ed10532076808da7d9f350cfb8db8b44",
    },
    "joint": {
        "train.jsonl": "cecec143d18088faf292499ad02b6081b6797e30626eb3333ca4b531febb991f",
        "validation.jsonl": "8641dfbf1fb0f7fa6cf932d4563f5678a4951ed233a47dece0139089ad6b9d18",
        "test.jsonl": "78f675e97c566a57ecd60c7a45b99ae2e58607b0072df3009c45f0509b88208f",
        "manifest.json": "ebf1f0ca9cf2a5665dd343134298893348a56b939d9dbd6914d8f7c9caf7e9a8",
    },
    "cli": {
        "train.jsonl": "bfed959dc458752783fe55b527463578a9b5fa6cef1995811b4436f3ea2fdf7d",
        "validation.jsonl": "e0bae34922d66fd1163d6f57086e9bfaae45ad4d5f0a0304fa9be0cc811809b6",
        "test.jsonl": "48e8a590057ce4e87ddcefbf34f9bd46cf9c7e6e78bfedf0484012a1ddee7cb0",
        "manifest.json": "bfc8fb0349f5f301f6a9dfccb15b17a2ee3670da6d1ee581535d75f76c6efd41",
    },
}
#: sha256 of every template and composition list (``test_every_template_is_where_it_was``).
INVENTORY = "1e4814a96d5196a2d96e94833f4801dc1fb261ae88453e0706d0721bdb40f11a"


def digests(folder: Path) -> dict[str, str]:
    """sha256 of each written file; the manifest's seed-file path (the checkout's, or the
    installed package's) is replaced by a fixed string first."""
    out = {}
    for name in FILES:
        data = (folder / name).read_bytes()
        if name == "manifest.json":
            data = data.replace(json.dumps(str(DEFAULT_SEED_FILE)).encode(), b'"<seed file>"')
        out[name] = hashlib.sha256(data).hexdigest()
    return out


@pytest.fixture(scope="module")
def shipped_kb():
    return load_knowledge()


@pytest.mark.parametrize("name", sorted(CONFIGS))
def test_generated_data_is_byte_identical(shipped_kb, tmp_path, name):
    generate_dataset(shipped_kb, CONFIGS[name], tmp_path)
    assert digests(tmp_path) == EXPECTED[name]


def test_the_command_line_writes_the_same_bytes(tmp_path):
    assert cli.main(["data", "generate", "--n", "300", "--seed", "0", "--out", str(tmp_path), "--quiet"]) == 0
    assert digests(tmp_path) == EXPECTED["cli"]


def test_every_template_is_where_it_was():
    """Every template of every bank (id, group, text, in order) and the composition lists, hashed:
    a moved template that lost a character, or changed its place, fails here even when no draw above
    uses it."""
    inventory = {
        "banks": [[[t.id, t.group, t.text] for ts in bank.groups.values() for t in ts]
                  + [bank.ids()] + [bank.later_ids(k) for k in range(2)] for bank in wording.BANKS],
        "compose": [wording.OPENERS, wording.CLOSERS, wording.CONTEXT, wording.TRAILERS],
        "held_out_candidates": [wording.held_out_candidates(k) for k in range(3)],
    }
    data = json.dumps(inventory, ensure_ascii=False, sort_keys=True).encode()
    assert hashlib.sha256(data).hexdigest() == INVENTORY
