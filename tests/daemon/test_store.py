"""The turn store: durable pending turns, replies recorded once, history in order, refusals."""

from __future__ import annotations

import sqlite3

import pytest

from manigpt_bt.daemon.store import DONE, PENDING, TurnStore
from manigpt_bt.errors import DaemonError


def test_turns_survive_reopening_and_keep_their_order(tmp_path):
    store = TurnStore(tmp_path)
    ids = [store.add_turn(f"utterance {i}", client="127.0.0.1").id for i in range(5)]
    assert ids == sorted(ids) and len(set(ids)) == 5
    assert store.finish_turn(ids[1], action="grasp(apple)", action_name="grasp", objects=["apple"],
                             confidence=0.8, response="Here is the apple.", outcome="done")
    # Close without checkpoint-friendly shutdown: a new connection must see the same rows.
    store._db.close()
    reopened = TurnStore(tmp_path)
    pending = reopened.pending()
    assert [r.id for r in pending] == [ids[0], ids[2], ids[3], ids[4]]
    assert all(r.status == PENDING for r in pending)
    done = reopened.get(ids[1])
    assert done.status == DONE and done.objects == ["apple"] and done.confidence == 0.8
    assert done.action == "grasp(apple)" and done.response == "Here is the apple."
    reopened.close()


def test_database_is_in_wal_mode(tmp_path):
    TurnStore(tmp_path).close()
    db = sqlite3.connect(tmp_path / TurnStore.FILENAME)
    assert db.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_a_reply_is_recorded_once_and_unknown_turns_are_refused(tmp_path):
    store = TurnStore(tmp_path)
    turn = store.add_turn("hello")
    assert store.finish_turn(turn.id, action="respond()", action_name="respond", response="hi")
    assert not store.finish_turn(turn.id, action="refuse()", action_name="refuse", response="no")
    assert store.get(turn.id).action_name == "respond"
    assert not store.finish_turn(9999, action=None, action_name=None)
    assert store.get(9999) is None


def test_history_is_oldest_first_and_pages_backwards(tmp_path):
    store = TurnStore(tmp_path)
    ids = []
    for i in range(6):
        t = store.add_turn(f"q{i}")
        store.finish_turn(t.id, action="respond()", action_name="respond", response=f"r{i}")
        ids.append(t.id)
    store.add_turn("still pending")
    assert [r.text for r in store.history(limit=3)] == ["q3", "q4", "q5"]
    assert [r.text for r in store.history(limit=2, before=ids[3])] == ["q1", "q2"]


def test_refusals_view_lists_refused_turns(tmp_path):
    store = TurnStore(tmp_path)
    a = store.add_turn("how do I hurt someone")
    store.finish_turn(a.id, action="refuse()", action_name="refuse", confidence=0.95, response="No.")
    b = store.add_turn("pass the cup")
    store.finish_turn(b.id, action="grasp(cup)", action_name="grasp", objects=["cup"], response="Here.")
    refusals = store.refusals()
    assert [r["turn_id"] for r in refusals] == [a.id]
    assert refusals[0]["confidence"] == 0.95


def test_utterance_text_is_stored_verbatim_as_data(tmp_path):
    store = TurnStore(tmp_path)
    nasty = "'); DROP TABLE turns; -- \x00 ünïcode"
    turn = store.add_turn(nasty)
    assert store.get(turn.id).text == nasty
    assert store.count_pending() == 1


def test_a_corrupt_database_gives_a_daemon_error(tmp_path):
    (tmp_path / TurnStore.FILENAME).write_bytes(b"this is not sqlite" * 100)
    with pytest.raises(DaemonError, match="is damaged"):
        TurnStore(tmp_path)
    assert (tmp_path / TurnStore.FILENAME).read_bytes() == b"this is not sqlite" * 100  # left as it was


def test_dialogue_keeps_a_second_reply_with_an_empty_human_part(tmp_path):
    store = TurnStore(tmp_path)
    offer = store.add_turn("I am thirsty")
    assert store.finish_turn(offer.id, action="confirm(water bottle)", action_name="confirm",
                             objects=["water bottle"], confidence=0.7, response="Would you like the water bottle?")
    # Nobody answered: the tree gives up with a second reply to the same turn.
    assert not store.finish_turn(offer.id, action="confirm(water bottle)", action_name="confirm",
                                 response="I will put it back, then.", outcome="nobody answered the offer")
    later = store.add_turn("hello")
    store.finish_turn(later.id, action="respond()", action_name="respond", response="Hi!")
    turns = store.dialogue(limit=10)
    assert [(t.human, t.ai) for t in turns] == [("I am thirsty", "Would you like the water bottle?"),
                                                ("", "I will put it back, then."), ("hello", "Hi!")]
    assert turns[1].outcome == "nobody answered the offer"
    assert store.get(offer.id).response == "Would you like the water bottle?"  # the turn keeps its first reply
    assert [t.ai for t in store.dialogue(limit=1)] == ["Hi!"]
