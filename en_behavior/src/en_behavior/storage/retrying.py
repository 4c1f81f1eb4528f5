"""Writes that outlast a store refusing them: a full disk, a read-only or locked file.

The brain must not die because one ``add`` failed: that would crash-loop for as long as
the disk stays full, and lose the attempt each time. :class:`RetryingStore` wraps the
brain's store. An ``add`` is tried at once (so in the normal case it is in the database
when ``add`` returns); if the store refuses it, the experience is kept in order in the
process, the fault is reported, and a background thread tries again after ``first_delay``
seconds, doubling up to ``max_delay``, until the store accepts every kept experience.
Meanwhile later experiences queue behind, so the store's order stays the attempts' order.
A store deleted or replaced under the brain (``StoreReplacedError``) is retried the same
way: the experiences are kept, and nothing is written into a file nobody reads.
"""

from __future__ import annotations

import collections
import threading
from collections.abc import Callable
from typing import Any

import sqlalchemy as sa

from en_behavior.experience import Experience, ExperienceStore
from en_behavior.storage.errors import StoreError

REFUSALS = (sa.exc.SQLAlchemyError, StoreError, OSError)
"""What a store raises when it cannot write now (the write may succeed later)."""

Report = Callable[[str, bool], None]
"""``report(text, speak)``: log ``text``; ``speak``: also say it (a new kind of fault, or
the store working again), so the robot does not repeat itself at every retry."""


def refusal_text(error: BaseException) -> str:
    """What the store said, without SQLAlchemy's statement and parameters."""
    return str(getattr(error, "orig", None) or error).strip().splitlines()[0]


class RetryingStore(ExperienceStore):
    """``store``, whose refused writes are kept and retried with a growing delay."""

    def __init__(
        self,
        store: ExperienceStore,
        report: Report,
        first_delay: float = 1.0,
        max_delay: float = 30.0,
    ) -> None:
        if not 0 < first_delay <= max_delay:
            raise ValueError(
                f"store retry delays must satisfy 0 < first <= max, got {first_delay}, {max_delay}"
            )
        self.store = store
        self.report = report
        self.first_delay, self.max_delay = first_delay, max_delay
        self._lock = threading.RLock()
        self._kept: collections.deque[tuple[Experience, dict[str, Any]]] = collections.deque()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._fault = ""
        self.delay = first_delay

    @property
    def waiting(self) -> int:
        """Experiences kept in the process until the store accepts them."""
        with self._lock:
            return len(self._kept)

    def add(self, experience: Experience, **options: Any) -> None:
        """Store ``experience`` now, or keep it and retry (never raises a store's refusal)."""
        with self._lock:
            self._kept.append((experience, options))
            if len(self._kept) == 1 and self._write_kept():
                return
            if self._thread is None:
                self._thread = threading.Thread(target=self._retry, name="store-retry", daemon=True)
                self._thread.start()

    def experiences(self, behaviour: str | None = None) -> list[Experience]:
        """The stored experiences, then the kept ones."""
        with self._lock:
            kept = [e for e, _ in self._kept if behaviour is None or e.behaviour == behaviour]
        return self.store.experiences(behaviour) + kept

    def __len__(self) -> int:
        return len(self.store) + self.waiting

    def __getattr__(self, name: str) -> Any:  # last_attempt, records, ...: the store's own
        if name == "store":
            raise AttributeError(name)
        return getattr(self.store, name)

    def close(self) -> None:
        """A last try; then what is still kept is reported lost, and the store closed."""
        self._stop.set()
        with self._lock:
            if self._kept and not self._write_kept():
                self.report(
                    f"{len(self._kept)} experiences were never stored ({self._fault}); "
                    "they are lost",
                    True,
                )
            self._kept.clear()
        close = getattr(self.store, "close", None)
        if close is not None:
            close()

    # -- the retries ---------------------------------------------------------------------
    def _write_kept(self) -> bool:
        """Write the kept experiences in order; False at the first refusal (reported)."""
        stored = 0
        while self._kept:
            experience, options = self._kept[0]
            try:
                self.store.add(experience, **options)
            except REFUSALS as error:
                self._refused(experience, error)
                return False
            self._kept.popleft()
            stored += 1
        if self._fault:
            self.report(
                f"the experience store accepts writes again; stored the {stored} "
                "experiences kept meanwhile",
                True,
            )
            self._fault, self.delay = "", self.first_delay
        return True

    def _refused(self, experience: Experience, error: BaseException) -> None:
        fault = refusal_text(error)
        new = fault != self._fault
        self._fault = fault
        self.report(
            f"cannot store attempt {experience.attempt}: {fault}; keeping "
            f"{len(self._kept)} experiences in memory and trying again in {self.delay:g} s",
            new,
        )

    def _retry(self) -> None:
        while not self._stop.wait(self.delay):
            with self._lock:
                self.delay = min(2 * self.delay, self.max_delay)  # if this try fails too
                if self._write_kept():
                    self._thread = None
                    return
