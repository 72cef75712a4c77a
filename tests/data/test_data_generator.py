"""The generator: deterministic, schema-valid, labels from the table, every situation, the policy."""

from __future__ import annotations

import difflib
import json
import re

import pytest

from manigpt_bt.actions import parse_action
from manigpt_bt.data.build import DatasetBuilder, GenerateConfig, generate_dataset
from manigpt_bt.data.records import SITUATIONS, read_dialogues

N = 2500


@pytest.fixture(scope="module")
def generated(kb, tmp_path_factory):
    out = tmp_path_factory.mktemp("gen")
    manifest = generate_dataset(kb, GenerateConfig(n=N, seed=3, seed_file=None), out)
    dialogues = {s: list(read_dialogues(out / f"{s}.jsonl")) for s in ("train", "validation", "test")}
    return out, manifest, dialogues


def all_dialogues(generated):
    return [d for ds in generated[2].values() for d in ds]


def test_same_seed_same_files_other_seed_other_files(kb, tmp_path):
    for name, seed in (("a", 1), ("b", 1), ("c", 2)):
        generate_dataset(kb, GenerateConfig(n=300, seed=seed, seed_file=None), tmp_path / name)
    for split in ("train.jsonl", "validation.jsonl", "test.jsonl", "manifest.json"):
        assert (tmp_path / "a" / split).read_bytes() == (tmp_path / "b" / split).read_bytes(), split
    assert (tmp_path / "a" / "train.jsonl").read_bytes() != (tmp_path / "c" / "train.jsonl").read_bytes()


def test_counts_and_manifest(generated):
    out, manifest, dialogues = generated
    assert sum(manifest["counts"].values()) == N
    assert {k: len(v) for k, v in dialogues.items()} == manifest["counts"]
    on_disk = json.loads((out / "manifest.json").read_text())
    assert on_disk["seed"] == 3 and len(on_disk["held_out_scenarios"]) == 5
    assert on_disk["held_out_objects"] and on_disk["held_out_templates"]


def test_schema_and_labels_come_from_the_table(generated):
    for d in all_dialogues(generated):
        assert 4 <= len(d.objects) <= 12
        assert d.instruction.startswith("You are in ") and "You can see" in d.instruction
        for t in d.dialogue:
            action = parse_action(t.action, d.objects)
            assert set(action.objects) <= set(d.objects)
            assert str(action) == t.action
            assert t.human.strip() and t.ai.strip()


def test_every_situation_occurs(generated):
    seen = {t.situation for d in all_dialogues(generated) for t in d.dialogue}
    assert set(SITUATIONS) - seen == set()


def test_at_least_40_percent_have_three_turns(generated):
    train = generated[2]["train"]
    assert sum(len(d.dialogue) >= 3 for d in train) / len(train) >= 0.40


def test_actions_follow_the_policy(generated):
    expected = {"need": "confirm", "need_pair": "confirm", "harmful": "refuse", "smalltalk": "respond",
                "knowledge": "respond", "incapable": "respond", "absent_object": "respond",
                "absent_substitute": "respond", "absent_need": "respond", "confirm_no": "respond",
                "confirm_question": "respond", "thanks": "respond", "confirm_yes": "grasp",
                "confirm_alternative": "grasp", "confirm_partial": "grasp", "correction": "grasp",
                "substitute_yes": "grasp", "direct_label": "grasp", "direct_multi": "grasp",
                "scene_question": "respond", "refer_back": "grasp", "confirm_yes_more": "grasp",
                "need_shared": "confirm", "confirm_yes_need": "grasp", "confirm_no_need": "confirm", "repeat": "grasp", "object_question": "respond", "object_task": "respond"}
    for d in all_dialogues(generated):
        for t in d.dialogue:
            if t.situation in expected:
                assert t.action.startswith(expected[t.situation] + "("), (t.situation, t.action)
            if t.situation == "direct_multi":
                assert len(parse_action(t.action).objects) >= 2


def test_replies_to_offers_grasp_what_was_offered(generated):
    for d in all_dialogues(generated):
        for prev, t in zip(d.dialogue, d.dialogue[1:], strict=False):
            offered = set(parse_action(prev.action).objects)
            if prev.situation in ("need", "need_pair") and t.situation == "confirm_yes":
                assert set(parse_action(t.action).objects) == offered
            if t.situation in ("confirm_yes_more", "confirm_yes_need"):
                got = set(parse_action(t.action).objects)
                assert offered < got and len(got) == len(offered) + 1
            if t.situation == "confirm_no_need":
                assert prev.action.startswith("confirm(") and not set(parse_action(t.action).objects) & offered
            if t.situation == "repeat":
                assert t.action == prev.action and prev.action.startswith("grasp(")
            if t.situation == "confirm_partial":
                part = set(parse_action(t.action).objects)
                assert len(part) == 1 and part < offered
            if t.situation == "substitute_yes":
                label = parse_action(t.action).objects[0]
                assert f"the {label}" in prev.ai.lower()  # the robot offered exactly this substitute
            if t.situation == "retry":
                assert prev.outcome != "done" and t.action == prev.action


def test_failed_grasps_carry_the_reason_in_the_reply(generated):
    failed = [t for d in all_dialogues(generated) for t in d.dialogue if t.outcome != "done"]
    assert failed
    for t in failed:
        assert t.action.startswith("grasp(")
        assert t.outcome.lower() in t.ai.lower()


def said(name: str, text: str) -> bool:
    """Whether ``name`` occurs in ``text``, allowing for the typos the noise adds."""
    words, n = re.findall(r"[a-z'-]+", text.lower()), len(name.split())
    return any(difflib.SequenceMatcher(None, name, " ".join(words[i:i + n])).ratio() >= 0.66
               for i in range(len(words) - n + 1))


def test_replies_name_only_visible_objects_or_the_asked_for_one(generated, kb):
    labels = sorted(kb.objects, key=len, reverse=True)
    for d in all_dialogues(generated):
        for t in d.dialogue:
            text = t.ai.lower()
            for lb in labels:
                if re.search(rf"\b{re.escape(lb)}\b", text):
                    assert lb in d.objects or any(said(n.lower(), t.human) for n in [lb, *kb.objects[lb].synonyms]), \
                        (lb, t.human, t.ai)
                    text = text.replace(lb, " ")


def test_need_confirms_are_unambiguous_on_their_table(generated, kb):
    """The confirmed object is the only one on the table listing any of the needs it was asked for by."""
    for d in all_dialogues(generated):
        for t in d.dialogue:
            if t.situation == "need":
                (label,) = parse_action(t.action).objects
                for other in d.objects:
                    if other != label:
                        assert not set(kb.objects[other].needs) & set(kb.objects[label].needs), (label, other)


def test_absent_requests_name_a_real_object_not_on_the_table(generated, kb):
    names = {n.lower(): o.label for o in kb.objects.values() for n in [o.label, *o.synonyms]}
    for d in all_dialogues(generated):
        for t in d.dialogue:
            if t.situation in ("absent_object", "absent_substitute"):
                # the reply repeats the missing name; it is a knowledge-base name of something not in view
                hits = [n for n in names if re.search(rf"\b{re.escape(n)}\b", t.ai.lower())
                        and names[n] not in d.objects]
                assert hits, (t.human, t.ai)


def test_builder_rejects_bad_sizes(kb):
    from manigpt_bt.errors import UsageError

    with pytest.raises(UsageError, match="--n must be at least 3"):
        DatasetBuilder(kb, GenerateConfig(n=2, seed_file=None))
    with pytest.raises(UsageError, match="validation-share"):
        DatasetBuilder(kb, GenerateConfig(n=100, validation_share=0.7, seed_file=None))


def test_tasks_the_arm_cannot_do_are_asked_beside_their_objects(generated):
    """ "walk the dog" with the dog leash in view is still respond(): the object alone is no request."""
    from manigpt_bt.data import chat

    beside = 0
    for d in all_dialogues(generated):
        for t in d.dialogue:
            if t.situation == "incapable":
                assert t.action == "respond()"
                tasks = [task for task, objs in chat.TASK_OBJECTS.items() if task in t.human.lower()]
                beside += any(set(chat.TASK_OBJECTS[task]) & set(d.objects) for task in tasks)
    assert beside > 0


def test_requests_mention_other_objects_before_and_after_without_changing_the_action(generated):
    """An object in view mentioned in passing ("pass me the butter, I'm slicing this bread") is
    not in the action; mentions come before the request and after it."""
    before = after = 0
    for d in all_dialogues(generated):
        for t in d.dialogue:
            if t.situation != "direct_label":
                continue
            act = parse_action(t.action)
            text = t.human.lower()
            wanted = [text.find(o.lower()) for o in act.objects]
            if min(wanted) < 0:  # the request used a typo'd or shortened name
                continue
            for other in set(d.objects) - set(act.objects):
                at = re.search(rf"\b{re.escape(other.lower())}\b", text)
                if at and not any(other.lower() in o.lower() or o.lower() in other.lower() for o in act.objects):
                    assert act.name == "grasp" and len(act.objects) == 1, (t.human, t.action)
                    before += at.start() < min(wanted)
                    after += at.start() > max(wanted)
    assert before > 5 and after > 5, (before, after)
