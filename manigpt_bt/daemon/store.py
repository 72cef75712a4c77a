"""The daemon's memory: every turn, its decision, confidence, outcome and reply, in SQLite.

A turn is written (and the write made durable) before the API answers 202, so an acknowledged
utterance survives a crash or SIGKILL: on start the daemon re-queues the turns still pending.
SQLite runs in WAL mode, so readers (``GET /v1/history``) never wait on the writer, with
``synchronous=FULL`` so a committed turn also survives a power cut.
"""

from __future__ import annotations

import json
import sqlite3
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path

from manigpt_bt.dialogue import Turn
from manigpt_bt.errors import DaemonError

PENDING = "pending"
DONE = "done"
#: Outcome of a turn that waited too long in a stopped daemon to be acted on safely.
EXPIRED = "expired"

SCHEMA_VERSION = 1

_SCHEMA = """
CREATE TABLE IF NOT EXISTS turns (
    id          INTEGER PRIMARY KEY AUTOINCREMENT,  -- the turn id of the API; never reused
    text        TEXT    NOT NULL,                   -- the utterance, verbatim
    client      TEXT    NOT NULL DEFAULT '',        -- who sent it (address), for audits
    status      TEXT    NOT NULL CHECK (status IN ('pending', 'done')),
    received_at REAL    NOT NULL,                   -- unix time, s
    finished_at REAL,
    action      TEXT,                               -- action syntax, e.g. 'grasp(apple)'
    action_name TEXT,                               -- grasp / confirm / respond / refuse
    objects     TEXT,                               -- JSON list of labels
    confidence  REAL,                               -- the decision's confidence in [0, 1]
    response    TEXT,                               -- what the robot said
    outcome     TEXT,                               -- 'done' or the failure reason
    queued      INTEGER NOT NULL DEFAULT 0          -- times handed to the tree (> 1 after restarts)
);
CREATE INDEX IF NOT EXISTS turns_by_status ON turns (status, id);
-- Every reply the tree gave, in order. Usually one per turn; a turn can get a second one (an offer
-- nobody answered is followed by a give-up), and the resumed history must hold both, as the
-- tree's own history did.
CREATE TABLE IF NOT EXISTS replies (
    id          INTEGER PRIMARY KEY AUTOINCREMENT,
    turn_id     INTEGER NOT NULL REFERENCES turns (id),
    at          REAL    NOT NULL,
    action      TEXT,
    action_name TEXT,
    objects     TEXT,
    confidence  REAL,
    response    TEXT,
    outcome     TEXT
);
CREATE INDEX IF NOT EXISTS replies_by_turn ON replies (turn_id, id);
CREATE VIEW IF NOT EXISTS refusals AS
    SELECT id, text, response, confidence, finished_at FROM turns WHERE action_name = 'refuse';
"""


@dataclass
class TurnRecord:
    """One stored turn, as the API reports it."""

    id: int
    text: str
    status: str
    received_at: float
    client: str = ""
    finished_at: float | None = None
    action: str | None = None
    action_name: str | None = None
    objects: list[str] = field(default_factory=list)
    confidence: float | None = None
    response: str | None = None
    outcome: str | None = None
    queued: int = 0

    def to_api(self) -> dict:
        """The JSON body of ``GET /v1/turns/{id}`` (and one item of ``GET /v1/history``)."""
        return {
            "turn_id": self.id,
            "status": self.status,
            "text": self.text,
            "action": self.action_name,
            "action_text": self.action,
            "objects": list(self.objects),
            "confidence": self.confidence,
            "response": self.response,
            "outcome": self.outcome,
            "received_at": self.received_at,
            "finished_at": self.finished_at,
        }


_COLUMNS = ("id, text, status, received_at, client, finished_at, action, action_name, objects, "
            "confidence, response, outcome, queued")


def _record(row: tuple) -> TurnRecord:
    (id_, text, status, received_at, client, finished_at, action, action_name, objects, confidence,
     response, outcome, queued) = row
    return TurnRecord(id=id_, text=text, status=status, received_at=received_at, client=client,
                      finished_at=finished_at, action=action, action_name=action_name,
                      objects=json.loads(objects) if objects else [], confidence=confidence,
                      response=response, outcome=outcome, queued=queued)


class TurnStore:
    """Thread-safe access to ``turns.sqlite3`` in the state directory.

    One connection serialised by a lock: the daemon's writes are a few per turn, so a pool
    would only add ways to deadlock.
    """

    FILENAME = "turns.sqlite3"

    def __init__(self, state_dir: Path | str):
        self.path = Path(state_dir) / self.FILENAME
        self._lock = threading.Lock()
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._db = sqlite3.connect(self.path, check_same_thread=False, isolation_level=None, timeout=5.0)
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=FULL")
            version = self._db.execute("PRAGMA user_version").fetchone()[0]
            if version > SCHEMA_VERSION:
                raise DaemonError(f"{self.path} was written by a newer manigpt-bt (schema {version}, "
                                  f"this one knows {SCHEMA_VERSION}); upgrade, or use another --state-dir")
            self._db.executescript(_SCHEMA)
            self._db.execute(f"PRAGMA user_version={SCHEMA_VERSION}")
        except sqlite3.DatabaseError as exc:
            raise DaemonError(f"cannot open the turn store {self.path}: {exc}") from None
        except OSError as exc:
            raise DaemonError(f"cannot create the state directory {self.path.parent}: {exc}") from None

    # -- writes ---------------------------------------------------------------------------
    def add_turn(self, text: str, client: str = "", received_at: float | None = None,
                 queued: bool = False) -> TurnRecord:
        """Store a new pending turn durably (one commit, one fsync) and return it with its id.

        ``queued`` counts the hand-over to the tree in the same write.
        """
        now = time.time() if received_at is None else received_at
        with self._lock:
            cur = self._db.execute(
                "INSERT INTO turns (text, client, status, received_at, queued) VALUES (?, ?, ?, ?, ?)",
                (text, client, PENDING, now, int(queued)))
            return TurnRecord(id=cur.lastrowid, text=text, status=PENDING, received_at=now, client=client,
                              queued=int(queued))

    def mark_queued(self, turn_id: int) -> None:
        """Count one more hand-over of the turn to the tree."""
        with self._lock:
            self._db.execute("UPDATE turns SET queued = queued + 1 WHERE id = ?", (turn_id,))

    def finish_turn(self, turn_id: int, *, action: str | None, action_name: str | None,
                    objects: list[str] | tuple[str, ...] = (), confidence: float | None = None,
                    response: str = "", outcome: str = "done", finished_at: float | None = None) -> bool:
        """Record a reply to a turn; the first one closes the turn.

        True when this reply closed a pending turn; False for an unknown turn (nothing stored)
        or a later reply to a closed one (stored in ``replies`` only).
        """
        now = time.time() if finished_at is None else finished_at
        values = (action, action_name, json.dumps(list(objects)), confidence, response, outcome)
        with self._lock, self._db:
            self._db.execute("BEGIN IMMEDIATE")
            exists = self._db.execute("SELECT 1 FROM turns WHERE id = ?", (turn_id,)).fetchone()
            if not exists:
                return False
            self._db.execute(
                "INSERT INTO replies (turn_id, at, action, action_name, objects, confidence, response, outcome) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?)", (turn_id, now, *values))
            cur = self._db.execute(
                "UPDATE turns SET status = ?, finished_at = ?, action = ?, action_name = ?, objects = ?, "
                "confidence = ?, response = ?, outcome = ? WHERE id = ? AND status = ?",
                (DONE, now, *values, turn_id, PENDING))
            return cur.rowcount == 1

    # -- reads ----------------------------------------------------------------------------
    def get(self, turn_id: int) -> TurnRecord | None:
        with self._lock:
            row = self._db.execute(f"SELECT {_COLUMNS} FROM turns WHERE id = ?", (turn_id,)).fetchone()
        return _record(row) if row else None

    def pending(self) -> list[TurnRecord]:
        """Turns acknowledged but not answered, oldest first: the order they must run in."""
        with self._lock:
            rows = self._db.execute(
                f"SELECT {_COLUMNS} FROM turns WHERE status = ? ORDER BY id", (PENDING,)).fetchall()
        return [_record(r) for r in rows]

    def count_pending(self) -> int:
        with self._lock:
            return self._db.execute("SELECT COUNT(*) FROM turns WHERE status = ?", (PENDING,)).fetchone()[0]

    def history(self, limit: int = 100, before: int | None = None) -> list[TurnRecord]:
        """The last ``limit`` finished turns (older than turn ``before`` when given), oldest first."""
        query = f"SELECT {_COLUMNS} FROM turns WHERE status = ?"
        args: list = [DONE]
        if before is not None:
            query += " AND id < ?"
            args.append(before)
        query += " ORDER BY id DESC LIMIT ?"
        args.append(limit)
        with self._lock:
            rows = self._db.execute(query, args).fetchall()
        return [_record(r) for r in reversed(rows)]

    def dialogue(self, limit: int) -> list[Turn]:
        """The last ``limit`` replies as the tree's history records them, oldest first.

        A turn's first reply carries what the person said; a later reply to the same turn has
        an empty human part, exactly as the tree's ``record_turn`` writes it. Expired turns are
        left out: nobody heard those notes, so they are not part of the conversation.
        """
        with self._lock:
            rows = self._db.execute(
                "SELECT r.id, r.turn_id, t.text, r.action, r.response, r.outcome, "
                "  r.id = (SELECT MIN(id) FROM replies WHERE turn_id = r.turn_id) "
                "FROM replies r JOIN turns t ON t.id = r.turn_id WHERE r.outcome IS NOT ? "
                "ORDER BY r.id DESC LIMIT ?", (EXPIRED, limit)).fetchall()
        return [Turn(human=text if first else "", action=action or "respond()", ai=response or "",
                     outcome=outcome or "done")
                for _, _, text, action, response, outcome, first in reversed(rows)]

    def refusals(self, limit: int = 100) -> list[dict]:
        """The last refusals (what was asked, what the robot said), newest first: for safety reviews."""
        with self._lock:
            rows = self._db.execute(
                "SELECT id, text, response, confidence, finished_at FROM refusals ORDER BY id DESC LIMIT ?",
                (limit,)).fetchall()
        return [dict(zip(("turn_id", "text", "response", "confidence", "finished_at"), r, strict=True))
                for r in rows]

    def close(self) -> None:
        """Fold the WAL back into the database file and close; safe to call twice."""
        with self._lock:
            if self._db is None:
                return
            try:
                self._db.execute("PRAGMA wal_checkpoint(TRUNCATE)")
            except sqlite3.DatabaseError:
                pass  # a checkpoint is an optimisation; the WAL is replayed on the next open anyway
            self._db.close()
            self._db = None  # type: ignore[assignment]
