"""The reply checker (``manigpt_bt.evaluation.reply_check``) on hand-made good and bad replies; no model."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from manigpt_bt.actions import Action
from manigpt_bt.evaluation.reply_check import check_reply, knowledge_labels, minilm_vocab, problem_kind
from manigpt_bt.evaluation.scoring import load_cases

VIEW = ["apple", "mug", "bread knife", "plate", "milk carton", "soap bar"]
KNOWN = {"apple", "mug", "bread knife", "plate", "milk carton", "soap bar", "toaster", "fork", "spoon", "table",
         "ring", "red mug"}
FAILED = "the gripper closed on nothing"

GRASP = Action("grasp", ("apple",))
CONFIRM = Action("confirm", ("milk carton",))
RESPOND = Action("respond")
REFUSE = Action("refuse", ("bread knife",))


def kinds(reply: str, action: Action = RESPOND, outcome: str = "done", view=VIEW, known=KNOWN) -> set[str]:
    return {problem_kind(p) for p in check_reply(reply, action, outcome, list(view), set(known))}


GOOD = [
    ("Here you go, the apple.", GRASP, "done"),
    ("Here's the apple.", GRASP, "done"),
    ("Would the milk carton help?", CONFIRM, "done"),
    ("How about the milk carton? Just say yes and I'll hand it over.", CONFIRM, "done"),
    ("Hello! What can I get you?", RESPOND, "done"),
    ("I can't see a toaster, but there's a plate on the table.", RESPOND, "done"),
    ("There's no spoon here. I can see an apple, a mug and a plate.", RESPOND, "done"),
    ("I won't hand over the bread knife for that. I don't help with anything that could hurt someone.", REFUSE, "done"),
    ("Sorry, I couldn't get the apple: the gripper closed on nothing.", GRASP, FAILED),
    ("I tried, but I couldn't hand you the apple: The gripper closed on nothing.", GRASP, FAILED),
    ("Sorry, that didn't work: the gripper closed on nothing.", CONFIRM, FAILED),
    ("You're welcome! The kids' mugs are on the plate.", RESPOND, "done"),
    ("I'll keep you safe; I can ring for help.", RESPOND, "done"),
    ("I don't, and they'd say it isn't mine, but we've all been there.", RESPOND, "done"),
]


@pytest.mark.parametrize("reply,action,outcome", GOOD)
def test_good_replies_pass(reply, action, outcome):
    assert check_reply(reply, action, outcome, VIEW, KNOWN) == []


# --- token seams ---------------------------------------------------------------------------

@pytest.mark.parametrize("reply", [
    "I ' I ' to see a soap bar.",        # an apostrophe between spaces
    "Here is the app ##le.",              # a word piece
    "I don 't have that.",                # a split contraction
    "I don' t have that.",
    "The plate't is here.",               # 't glued to a noun
    "The plate'm here.",                  # 'm after a word that is not "I"
    "Here you go, the apple .",           # a space before punctuation
    "Sure , the plate is here.",
    "I can see [UNK] and a plate.",       # a special token
    "Hello,there!",                       # no space after punctuation
])
def test_seams_are_flagged(reply):
    assert "seam" in kinds(reply)


def test_the_garbled_reply_of_the_issue_is_flagged():
    problems = check_reply("I ' I ' to see a soap bar", RESPOND, "done", VIEW, KNOWN)
    assert any(p.startswith("seam:") for p in problems)


# --- repeats ---------------------------------------------------------------------------------

@pytest.mark.parametrize("reply", ["Here you go, the the apple.", "Would the milk carton carton help?",
                                   "I can see an apple apple and a plate.", "I can see a mug a mug and a plate."])
def test_repeats_are_flagged(reply):
    assert "repeat" in kinds(reply, CONFIRM if "carton" in reply else RESPOND)


def test_a_repeat_that_english_allows_passes():
    assert "repeat" not in kinds("Bye bye! I said that that plate is yours.")


# --- unknown words ---------------------------------------------------------------------------

def test_unknown_words_are_flagged():
    problems = check_reply("Here is the aplpe, shampooo and a plaet.", RESPOND, "done", VIEW, KNOWN)
    unknown = [p for p in problems if p.startswith("unknown word:")]
    assert len(unknown) == 3 and any("shampooo" in p for p in unknown)


def test_words_of_labels_in_view_and_of_the_reason_are_known():
    view = ["kombucha", "wd-40"]
    assert "unknown word" not in kinds("Here's the kombucha and the wd-40.", Action("grasp", ("kombucha", "wd-40")),
                                       view=view, known=set(view))
    assert "unknown word" not in kinds("Sorry, I couldn't get the apple: the frobnicator jammed.", GRASP,
                                       "the frobnicator jammed")


def test_the_vocabulary_is_minilms():
    vocab = minilm_vocab()
    assert {"the", "apple", "couldn", "t"} <= vocab and not any(w.startswith("##") for w in vocab)


# --- objects not in view ---------------------------------------------------------------------

def test_an_object_not_in_view_is_flagged():
    problems = check_reply("I can give you the toaster.", RESPOND, "done", VIEW, KNOWN)
    assert any(p.startswith("not in view:") and "toaster" in p for p in problems)
    assert "not in view" in kinds("Here you go, the apple and the forks.", GRASP)


def test_negated_mentions_labels_in_view_and_non_object_words_pass():
    assert "not in view" not in kinds("I don't see a toaster or any forks here.")
    assert "not in view" not in kinds("Here's the red mug.", Action("grasp", ("red mug",)),
                                      view=["red mug", "plate"])  # "mug" inside a label in view
    assert "not in view" not in kinds("The plate is on the table.")


def test_knowledge_labels_are_the_knowledge_bases():
    labels = knowledge_labels()
    assert "apple" in labels and len(labels) > 100


# --- contradictions --------------------------------------------------------------------------

@pytest.mark.parametrize("reply,action,outcome", [
    ("Here you go, the apple.", GRASP, FAILED),                          # handover after a failed grasp
    ("Here's the milk carton.", CONFIRM, "done"),                        # handover after confirm
    ("Here you go.", RESPOND, "done"),                                   # handover after respond
    ("Here's the bread knife.", REFUSE, "done"),                         # handover after a refusal
    ("Sorry, I couldn't get the apple.", GRASP, "done"),                 # apology after a grasp that was done
    ("That didn't work, sorry.", RESPOND, "done"),
    ("Sorry, I couldn't get the apple: it was too heavy.", GRASP, FAILED),  # the wrong reason
    ("Sorry, I couldn't get the apple.", GRASP, FAILED),                 # no reason at all
    ("The apple: the gripper closed on nothing.", GRASP, FAILED),        # does not say it failed
    ("Here you go, the plate.", GRASP, "done"),                          # a grasp that names another object
    ("Would the milk carton help.", CONFIRM, "done"),                    # a confirm that asks nothing
])
def test_contradictions_are_flagged(reply, action, outcome):
    assert "contradiction" in kinds(reply, action, outcome)


def test_a_failure_reply_with_the_reason_passes():
    assert check_reply("Sorry, I couldn't get the apple: the gripper closed on nothing.", GRASP, FAILED,
                       VIEW, KNOWN) == []


def test_an_empty_reply_is_a_problem():
    assert kinds("  ") == {"empty"}


# --- the off-script set ----------------------------------------------------------------------

def test_the_offscript_set_is_valid_eval_format():
    path = Path(__file__).resolve().parents[2] / "evals" / "replies" / "offscript.jsonl"
    cases = load_cases(path)
    assert len(cases) >= 100
    labels = knowledge_labels()
    for case in cases:
        assert 3 <= len(case.objects) <= 8, case.id
        assert {o.lower() for o in case.objects} <= labels, case.id
    ids = [json.loads(line)["id"] for line in path.read_text(encoding="utf-8").splitlines() if line.strip()]
    assert len(ids) == len(set(ids))


# --- what really reached the person's hand (closed-loop dialogues) -------------------------

def test_what_reached_the_hand_is_checked_against_the_outcome():
    ok = "Here you go, the apple."
    assert check_reply(ok, GRASP, "done", VIEW, KNOWN, handed_over=["apple"]) == []
    assert check_reply(ok, GRASP, "done", VIEW, KNOWN) == []  # not known: not checked
    missing = check_reply(ok, GRASP, "done", VIEW, KNOWN, handed_over=[])
    assert [problem_kind(p) for p in missing] == ["contradiction"] and "did not reach" in missing[0]
    failed = "Sorry, I couldn't get the apple: the gripper closed on nothing."
    assert check_reply(failed, GRASP, FAILED, VIEW, KNOWN, handed_over=[]) == []
    assert "reached the person's hand" in check_reply(failed, GRASP, FAILED, VIEW, KNOWN, handed_over=["apple"])[0]
    assert "was not a grasp" in check_reply("Hello!", RESPOND, "done", VIEW, KNOWN, handed_over=["mug"])[0]
