"""Fan-out of daemon events (replies, turn and status changes) to server-sent-event streams.

Each event gets a sequence number, so a client that reconnects with ``Last-Event-ID`` gets
what it missed from a ring buffer. A slow subscriber never slows the tree: its queue is
bounded, and when it overflows the subscriber is told so and dropped.
"""

from __future__ import annotations

import collections
import json
import queue
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass


@dataclass(frozen=True)
class Event:
    """One event: ``id`` increases by one per event over the daemon's life."""

    id: int
    type: str
    data: dict

    def to_sse(self) -> bytes:
        """The event as a ``text/event-stream`` frame."""
        return f"id: {self.id}\nevent: {self.type}\ndata: {json.dumps(self.data)}\n\n".encode()


#: Put into a subscriber's queue to end its stream (daemon stopping, or the subscriber overflowed).
_CLOSE = object()


class Subscription:
    """A stream of events for one client; iterate it, or call :meth:`get`."""

    def __init__(self, hub: EventHub, maxsize: int, notify=None):
        self._hub = hub
        self._q: queue.Queue = queue.Queue(maxsize=maxsize)
        # Called (from the publishing thread) after each event or the end is put: how an asyncio
        # stream wakes without a thread blocked in get() per client.
        self._notify = notify
        self.overflowed = False
        self.closed = False  # no more events will be put
        self._ended = False  # the reader has seen the end

    def _offer(self, event: Event) -> bool:
        try:
            self._q.put_nowait(event)
        except queue.Full:
            self.overflowed = True
            return False
        self._wake()
        return True

    def _wake(self) -> None:
        if self._notify is not None:
            try:
                self._notify()
            except RuntimeError:  # the stream's event loop has closed
                pass

    def _close(self) -> None:
        self.closed = True
        # Make room for the sentinel: the subscriber is being dropped, its backlog is moot.
        while True:
            try:
                self._q.put_nowait(_CLOSE)
                self._wake()
                return
            except queue.Full:
                try:
                    self._q.get_nowait()
                except queue.Empty:
                    pass

    def get(self, timeout_s: float) -> Event | None:
        """The next event, or None after ``timeout_s``; raises StopIteration once closed."""
        if self._ended:
            raise StopIteration
        try:
            item = self._q.get(timeout=timeout_s)
        except queue.Empty:
            return None
        if item is _CLOSE:
            self._ended = True
            raise StopIteration
        return item

    def cancel(self) -> None:
        self._hub.unsubscribe(self)

    def __iter__(self) -> Iterator[Event]:
        while True:
            try:
                event = self.get(1.0)
            except StopIteration:
                return
            if event is not None:
                yield event


class EventHub:
    """Publishes events to every subscriber and keeps the last ``replay`` for reconnects."""

    def __init__(self, replay: int = 256, subscriber_queue: int = 1024):
        self._lock = threading.Lock()
        self._next_id = 1
        self._recent: collections.deque[Event] = collections.deque(maxlen=replay)
        self._subscribers: list[Subscription] = []
        self._subscriber_queue = subscriber_queue
        self._closed = False

    def publish(self, type_: str, data: dict) -> Event:
        with self._lock:
            event = Event(self._next_id, type_, {"type": type_, "ts": time.time(), **data})
            self._next_id += 1
            self._recent.append(event)
            dropped = [s for s in self._subscribers if not s._offer(event)]
            for sub in dropped:
                self._subscribers.remove(sub)
                sub._close()
        return event

    def subscribe(self, last_event_id: int | None = None, notify=None) -> Subscription:
        """A new stream; with ``last_event_id`` it starts with the buffered events after that one.

        ``notify`` is called whenever the stream has something new (see :class:`Subscription`).
        """
        sub = Subscription(self, self._subscriber_queue, notify)
        with self._lock:
            if self._closed:
                sub._close()
                return sub
            if last_event_id is not None:
                for event in self._recent:
                    if event.id > last_event_id:
                        sub._offer(event)
            self._subscribers.append(sub)
        return sub

    def unsubscribe(self, sub: Subscription) -> None:
        with self._lock:
            if sub in self._subscribers:
                self._subscribers.remove(sub)

    @property
    def subscriber_count(self) -> int:
        with self._lock:
            return len(self._subscribers)

    def close(self) -> None:
        """End every stream (the daemon is stopping); later subscribers get a closed stream."""
        with self._lock:
            self._closed = True
            subs, self._subscribers = self._subscribers, []
        for sub in subs:
            sub._close()
