"""Acquisition decoupled from processing: a small bounded queue where the newest frames win.

The acquisition thread reads the FrameSource as fast as the camera delivers and ``put``s every
frame; ``put`` never blocks: when the queue is full the oldest frame is dropped and counted. The
processing loop takes frames in capture order (``pop_oldest``: the oldest frame still held). So
the camera never waits on inference, and processing always works on recent frames.
"""

from __future__ import annotations

import collections
import logging
import threading
import time
from typing import Generic, TypeVar

from runtime.edges.camera import FrameSource
from runtime.errors import BarkscanError
from runtime.records import Frame

log = logging.getLogger(__name__)
T = TypeVar("T")


class DropOldestQueue(Generic[T]):
    """Thread-safe bounded FIFO that keeps the newest ``capacity`` items: ``put`` on a full queue
    drops the oldest item (counted in ``dropped``); ``pop_oldest`` takes the oldest one held."""

    def __init__(self, capacity: int = 2) -> None:
        if capacity < 1:
            raise ValueError(f"DropOldestQueue capacity must be >= 1, got {capacity}")
        self.capacity = capacity
        self._items: collections.deque[T] = collections.deque()
        self._cond = threading.Condition()
        self.put_count = 0
        self.dropped = 0
        self._closed = False

    def put(self, item: T) -> None:
        with self._cond:
            if len(self._items) >= self.capacity:
                self._items.popleft()
                self.dropped += 1
            self._items.append(item)
            self.put_count += 1
            self._cond.notify()

    def pop_oldest(self, timeout_s: float | None = None) -> T | None:
        """The oldest held item, or None after ``timeout_s`` or once closed and empty."""
        deadline = None if timeout_s is None else time.monotonic() + timeout_s
        with self._cond:
            while not self._items:
                if self._closed:
                    return None
                left = None if deadline is None else deadline - time.monotonic()
                if left is not None and left <= 0:
                    return None
                self._cond.wait(left)
            return self._items.popleft()

    def close(self) -> None:
        with self._cond:
            self._closed = True
            self._cond.notify_all()

    def __len__(self) -> int:
        with self._cond:
            return len(self._items)


class AcquisitionThread(threading.Thread):
    """Reads ``source`` until ``stop`` is set and puts frames into ``buffer``.

    The source is opened on this thread (with retries, for a camera that is not up yet); errors of
    one grab are logged and counted, never raised into the processing loop."""

    def __init__(self, source: FrameSource, buffer: DropOldestQueue[Frame], stop: threading.Event,
                 open_retry_s: float = 1.0) -> None:
        super().__init__(name="acquisition", daemon=True)
        self.source = source
        self.buffer = buffer
        self.stop = stop
        self.open_retry_s = open_retry_s
        self.opened = threading.Event()
        self.errors = 0
        self.last_error: str | None = None

    def run(self) -> None:
        while not self.stop.is_set() and not self.opened.is_set():
            try:
                self.source.open()
                self.opened.set()
            except BarkscanError as err:
                self.last_error = str(err)
                log.warning("%s; retrying in %.1f s", err, self.open_retry_s)
                self.stop.wait(self.open_retry_s)
        try:
            while not self.stop.is_set():
                try:
                    frame = self.source.grab()
                except BarkscanError as err:
                    self.errors += 1
                    self.last_error = str(err)
                    log.warning("acquisition: %s", err)
                    self.stop.wait(0.1)
                    continue
                if frame is not None:
                    self.buffer.put(frame)
        finally:
            try:
                self.source.close()
            finally:
                self.buffer.close()
