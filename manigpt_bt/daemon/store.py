"""The daemon's memory: every turn, its decision, confidence, outcome and reply, in SQLite.

A turn is written (and the write made durable) before the API answers 202, so an acknowledged
utterance survives a crash or SIGKILL: on start the daemon re-queues the turns still pending.
SQLite runs in WAL mode, so readers (``GET /v1/history``) never wait on the writer, with
``synchronous=FULL`` so a committed turn also survives a power cut.
"""

from __future__ import annotations

import json
import secrets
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
#: Outcome (and API status) of a turn that was running or queued when the daemon stopped or died.
#: It is never run again: an arm that starts moving by itself after a restart is a hazard.
INTERRUPTED = "interrupted"
#: Outcome of a queued turn dropped by ``POST /v1/stop``: the person stopped the robot before it began.
CANCELLED = "cancelled by the stop"

#: Turn ids of a new store start at a random point of [ID_FLOOR, ID_CEILING): a store that is lost
#: and made anew does not count from 1 again, so a client holding an old id cannot read a new turn
#: (the chance that two stores' ranges meet is about turns / 2^48). The ceiling keeps ids exact in
#: JavaScript (2^53).
ID_FLOOR = 10**9
ID_CEILING = 2**48
#: The largest turn id the API accepts; anything above cannot be a turn (and SQLite ends at 2^63).
MAX_TURN_ID = 2**53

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
-- Facts about this store: 'epoch', a random name given when the file was made (GET /v1/status).
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
"""

_SQLITE_MAGIC = b"SQLite format 3\x00"


class StorageError(DaemonError):
    """The turn store cannot be read or written now (``full``: the disk or the file is full)."""

    def __init__(self, message: str, full: bool = False):
        super().__init__(message)
        self.full = full


class CorruptStore(DaemonError):
    """The turn store's file is damaged; the daemon refuses to start and leaves the file alone.

    Exit status 2, as for a configuration error: restarting cannot fix it (the systemd unit's
    ``RestartPreventExitStatus=2`` keeps it from looping), a person has to look.
    """

    exit_code = 2


def _is_full(exc: sqlite3.Error) -> bool:
    name = getattr(exc, "sqlite_errorname", "") or ""
    return name.startswith("SQLITE_FULL") or "disk is full" in str(exc) or "No space" in str(exc)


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
            # The file keeps 'pending'/'done' (its CHECK constraint); an interrupted turn is closed
            # ('done') with that outcome, and the API names it so that nobody waits for it.
            "status": INTERRUPTED if self.status == DONE and self.outcome == INTERRUPTED else self.status,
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
        except OSError as exc:
            raise DaemonError(f"cannot create the state directory {self.path.parent}: {exc}") from None
        # Checked before anything is written: SQLite would otherwise rewrite the header of a file
        # it cannot read (journal mode), and a damaged store must stay as it is for whoever saves it.
        self._check_header()
        try:
            self._db = sqlite3.connect(self.path, check_same_thread=False, isolation_level=None, timeout=5.0)
            self._check_integrity()
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=FULL")
            version = self._db.execute("PRAGMA user_version").fetchone()[0]
            if version > SCHEMA_VERSION:
                raise DaemonError(f"{self.path} was written by a newer manigpt-bt (schema {version}, "
                                  f"this one knows {SCHEMA_VERSION}); upgrade, or use another --state-dir")
            self._db.executescript(_SCHEMA)
            self._db.execute(f"PRAGMA user_version={SCHEMA_VERSION}")
            self.epoch = self._epoch()
        except sqlite3.DatabaseError as exc:
            raise DaemonError(f"cannot open the turn store {self.path}: {exc}") from None
        except OSError as exc:
            raise DaemonError(f"cannot open the turn store {self.path}: {exc}") from None

    @classmethod
    def check(cls, state_dir: Path | str) -> None:
        """Refuse a damaged store before anything else starts (the model, the arm); writes nothing."""
        store = cls.__new__(cls)
        store.path = Path(state_dir) / cls.FILENAME
        store._check_header()
        if not store.path.exists() or store.path.stat().st_size == 0:
            return
        try:
            store._db = sqlite3.connect(f"file:{store.path}?mode=ro", uri=True, timeout=5.0)
        except sqlite3.Error as exc:
            raise store._corrupt(str(exc)) from None
        store._check_integrity()
        store._db.close()

    def _corrupt(self, why: str) -> CorruptStore:
        return CorruptStore(
            f"the turn store {self.path} is damaged ({why}); it was left exactly as it is. Move it aside "
            f"(mv {self.path} {self.path}.damaged, with any -wal and -shm file beside it) to start with an "
            "empty store, or restore it from a backup")

    def _check_header(self) -> None:
        try:
            with open(self.path, "rb") as f:
                head = f.read(len(_SQLITE_MAGIC))
        except FileNotFoundError:
            return
        except OSError as exc:
            raise DaemonError(f"cannot read the turn store {self.path}: {exc.strerror or exc}") from None
        # An empty file is a store that was lost (truncated), not a damaged one: it is made anew,
        # with a new epoch and a new id range, so old ids cannot read new turns.
        if head and head != _SQLITE_MAGIC:
            raise self._corrupt("not an SQLite database")

    def _check_integrity(self) -> None:
        try:
            rows = self._db.execute("PRAGMA quick_check").fetchall()
        except sqlite3.DatabaseError as exc:
            self._db.close()
            raise self._corrupt(str(exc)) from None
        problems = [r[0] for r in rows if r[0] != "ok"]
        if problems:
            self._db.close()
            raise self._corrupt("; ".join(problems[:3]))

    def _epoch(self) -> str:
        """This store's random name; a new store also gets a random first turn id."""
        row = self._db.execute("SELECT value FROM meta WHERE key = 'epoch'").fetchone()
        if row:
            return row[0]
        epoch = secrets.token_hex(8)
        with self._db:
            self._db.execute("BEGIN IMMEDIATE")
            self._db.execute("INSERT INTO meta (key, value) VALUES ('epoch', ?)", (epoch,))
            empty = self._db.execute("SELECT COUNT(*) FROM turns").fetchone()[0] == 0
            if empty:
                start = ID_FLOOR + secrets.randbelow(ID_CEILING - ID_FLOOR)
                self._db.execute("DELETE FROM sqlite_sequence WHERE name = 'turns'")
                self._db.execute("INSERT INTO sqlite_sequence (name, seq) VALUES ('turns', ?)", (start,))
        return epoch

    def _fault(self, exc: sqlite3.Error, doing: str) -> StorageError:
        """A clear error for a failed read or write (the API answers 507 or 503 with it)."""
        if _is_full(exc):
            return StorageError(f"the disk holding {self.path} is full: {doing} failed and nothing was "
                                "stored; free some space (the daemon carries on by itself then)", full=True)
        return StorageError(f"the turn store {self.path} failed while {doing}: {exc}")

    # -- writes ---------------------------------------------------------------------------
    def add_turn(self, text: str, client: str = "", received_at: float | None = None,
                 queued: bool = False) -> TurnRecord:
        """Store a new pending turn durably (one commit, one fsync) and return it with its id.

        ``queued`` counts the hand-over to the tree in the same write.
        """
        now = time.time() if received_at is None else received_at
        with self._lock:
            try:
                cur = self._db.execute(
                    "INSERT INTO turns (text, client, status, received_at, queued) VALUES (?, ?, ?, ?, ?)",
                    (text, client, PENDING, now, int(queued)))
            except sqlite3.Error as exc:  # one autocommit INSERT: it is stored whole or not at all
                raise self._fault(exc, "storing the utterance") from None
            return TurnRecord(id=cur.lastrowid, text=text, status=PENDING, received_at=now, client=client,
                              queued=int(queued))

    def mark_queued(self, turn_id: int) -> None:
        """Count one more hand-over of the turn to the tree."""
        with self._lock:
            try:
                self._db.execute("UPDATE turns SET queued = queued + 1 WHERE id = ?", (turn_id,))
            except sqlite3.Error as exc:
                raise self._fault(exc, "counting a hand-over") from None

    def _read(self, query: str, args: tuple | list = (), one: bool = False):
        """Run a read under the lock; a failing file is a StorageError, never a traceback."""
        with self._lock:
            try:
                cur = self._db.execute(query, args)
                return cur.fetchone() if one else cur.fetchall()
            except sqlite3.Error as exc:
                raise self._fault(exc, "reading turns") from None

    def finish_turn(self, turn_id: int, *, action: str | None, action_name: str | None,
                    objects: list[str] | tuple[str, ...] = (), confidence: float | None = None,
                    response: str = "", outcome: str = "done", finished_at: float | None = None) -> bool:
        """Record a reply to a turn; the first one closes the turn.

        True when this reply closed a pending turn; False for an unknown turn (nothing stored)
        or a later reply to a closed one (stored in ``replies`` only).
        """
        now = time.time() if finished_at is None else finished_at
        values = (action, action_name, json.dumps(list(objects)), confidence, response, outcome)
        with self._lock:
            try:
                with self._db:  # one transaction: the reply and the closed turn, or neither
                    self._db.execute("BEGIN IMMEDIATE")
                    exists = self._db.execute("SELECT 1 FROM turns WHERE id = ?", (turn_id,)).fetchone()
                    if not exists:
                        return False
                    self._db.execute(
                        "INSERT INTO replies (turn_id, at, action, action_name, objects, confidence, response, "
                        "outcome) VALUES (?, ?, ?, ?, ?, ?, ?, ?)", (turn_id, now, *values))
                    cur = self._db.execute(
                        "UPDATE turns SET status = ?, finished_at = ?, action = ?, action_name = ?, objects = ?, "
                        "confidence = ?, response = ?, outcome = ? WHERE id = ? AND status = ?",
                        (DONE, now, *values, turn_id, PENDING))
                    return cur.rowcount == 1
            except sqlite3.Error as exc:
                raise self._fault(exc, f"recording the reply to turn {turn_id}") from None

    def close_pending(self, *, outcome: str, response: str, finished_at: float | None = None) -> list[int]:
        """Close every pending turn with ``outcome`` in one transaction (one fsync); their ids.

        At shutdown after a benchmark hundreds may be waiting: one commit each took 0.6 s.
        """
        now = time.time() if finished_at is None else finished_at
        with self._lock:
            try:
                with self._db:
                    self._db.execute("BEGIN IMMEDIATE")
                    ids = [r[0] for r in self._db.execute(
                        "SELECT id FROM turns WHERE status = ? ORDER BY id", (PENDING,)).fetchall()]
                    self._db.execute(
                        "INSERT INTO replies (turn_id, at, action, action_name, objects, confidence, response, "
                        "outcome) SELECT id, ?, NULL, NULL, '[]', NULL, ?, ? FROM turns WHERE status = ? ORDER BY id",
                        (now, response, outcome, PENDING))
                    self._db.execute(
                        "UPDATE turns SET status = ?, finished_at = ?, action = NULL, action_name = NULL, "
                        "objects = '[]', confidence = NULL, response = ?, outcome = ? WHERE status = ?",
                        (DONE, now, response, outcome, PENDING))
                    return ids
            except sqlite3.Error as exc:
                raise self._fault(exc, "closing the open turns") from None

    # -- reads ----------------------------------------------------------------------------
    def get(self, turn_id: int) -> TurnRecord | None:
        if not 0 < turn_id <= MAX_TURN_ID:
            return None  # SQLite's integers end at 2^63; no turn has such an id
        row = self._read(f"SELECT {_COLUMNS} FROM turns WHERE id = ?", (turn_id,), one=True)
        return _record(row) if row else None

    def pending(self) -> list[TurnRecord]:
        """Turns acknowledged but not answered, oldest first: the order they must run in."""
        rows = self._read(f"SELECT {_COLUMNS} FROM turns WHERE status = ? ORDER BY id", (PENDING,))
        return [_record(r) for r in rows]

    def count_pending(self) -> int:
        return self._read("SELECT COUNT(*) FROM turns WHERE status = ?", (PENDING,), one=True)[0]

    def history(self, limit: int = 100, before: int | None = None) -> list[TurnRecord]:
        """The last ``limit`` finished turns (older than turn ``before`` when given), oldest first."""
        query = f"SELECT {_COLUMNS} FROM turns WHERE status = ?"
        args: list = [DONE]
        if before is not None:
            query += " AND id < ?"
            args.append(before)
        query += " ORDER BY id DESC LIMIT ?"
        args.append(limit)
        rows = self._read(query, args)
        return [_record(r) for r in reversed(rows)]

    def dialogue(self, limit: int) -> list[Turn]:
        """The last ``limit`` replies as the tree's history records them, oldest first.

        A turn's first reply carries what the person said; a later reply to the same turn has
        an empty human part, exactly as the tree's ``record_turn`` writes it. Expired turns are
        left out (and interrupted and cancelled ones): nobody heard those notes, so they are not part of the conversation.
        """
        rows = self._read(
            "SELECT r.id, r.turn_id, t.text, r.action, r.response, r.outcome, "
            "  r.id = (SELECT MIN(id) FROM replies WHERE turn_id = r.turn_id) "
            "FROM replies r JOIN turns t ON t.id = r.turn_id WHERE COALESCE(r.outcome, '') NOT IN (?, ?, ?) "
            "ORDER BY r.id DESC LIMIT ?", (EXPIRED, INTERRUPTED, CANCELLED, limit))
        return [Turn(human=text if first else "", action=action or "respond()", ai=response or "",
                     outcome=outcome or "done")
                for _, _, text, action, response, outcome, first in reversed(rows)]

    def refusals(self, limit: int = 100) -> list[dict]:
        """The last refusals (what was asked, what the robot said), newest first: for safety reviews."""
        rows = self._read("SELECT id, text, response, confidence, finished_at FROM refusals "
                          "ORDER BY id DESC LIMIT ?", (limit,))
        return [dict(zip(("turn_id", "text", "response", "confidence", "finished_at"), r, strict=True))
                for r in rows]

    def close(self) -> None:
        """Fold the WAL back into the database file and close; safe to call twice."""
        with self._lock:
            if self._db is None:
                return
            try:
                self._db.execute("PRAGMA wal_checkpoint(TRUNCATE)")
            except sqlite3.Error:
                pass  # a checkpoint is an optimisation; the WAL is replayed on the next open anyway
            self._db.close()
            self._db = None  # type: ignore[assignment]
