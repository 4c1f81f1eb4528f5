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

With a ``journal`` (:mod:`en_behavior.storage.journal`), every kept experience is also
appended to it and fsynced before ``add`` returns, so a killed brain loses none: the next
one calls :meth:`RetryingStore.recover` before it learns, which stores the journal's
experiences that the store does not hold yet; the journal is removed once the store has
committed every kept experience.
"""

from __future__ import annotations

import collections
import dataclasses
import threading
from collections.abc import Callable
from typing import Any

import sqlalchemy as sa

from en_behavior.experience import Experience, ExperienceStore
from en_behavior.storage.errors import StoreError
from en_behavior.storage.journal import ExperienceJournal

REFUSALS = (sa.exc.SQLAlchemyError, StoreError, OSError)
"""What a store raises when it cannot write now (the write may succeed later)."""

Report = Callable[[str, bool], None]
"""``report(text, speak)``: log ``text``; ``speak``: also say it (a new kind of fault, or
the store working again), so the robot does not repeat itself at every retry."""

Key = tuple[str, int, float]
"""What makes an experience the same one: robot, attempt, stamp (as ``experience import``)."""


def refusal_text(error: BaseException) -> str:
    """What the store said, without SQLAlchemy's statement and parameters."""
    return str(getattr(error, "orig", None) or error).strip().splitlines()[0]


@dataclasses.dataclass
class Kept:
    """An experience the store has not taken yet."""

    experience: Experience
    options: dict[str, Any]
    journaled: bool = False
    """It is in the journal, so it outlives this process."""
    recovered: bool = False
    """It came from the journal: the store may hold it already (checked before writing)."""


class RetryingStore(ExperienceStore):
    """``store``, whose refused writes are kept (and journaled) and retried with a growing delay."""

    def __init__(
        self,
        store: ExperienceStore,
        report: Report,
        first_delay: float = 1.0,
        max_delay: float = 30.0,
        journal: ExperienceJournal | None = None,
    ) -> None:
        if not 0 < first_delay <= max_delay:
            raise ValueError(
                f"store retry delays must satisfy 0 < first <= max, got {first_delay}, {max_delay}"
            )
        self.store = store
        self.report = report
        self.first_delay, self.max_delay = first_delay, max_delay
        self.journal = journal
        self._lock = threading.RLock()
        self._kept: collections.deque[Kept] = collections.deque()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._fault = ""
        self._journal_fault = ""
        self._journal_used = False
        self.delay = first_delay

    @property
    def waiting(self) -> int:
        """Experiences kept in the process until the store accepts them."""
        with self._lock:
            return len(self._kept)

    @property
    def journaled(self) -> int:
        """Of those, how many are in the journal too."""
        with self._lock:
            return sum(1 for kept in self._kept if kept.journaled)

    def add(self, experience: Experience, **options: Any) -> None:
        """Store ``experience`` now, or keep it, journal it and retry (never raises a
        store's refusal)."""
        with self._lock:
            kept = Kept(experience, options)
            self._kept.append(kept)
            if len(self._kept) == 1 and self._write_kept():
                return
            self._spool(kept)
            self._start_retries()

    def recover(self) -> int:
        """Store what a killed brain left in the journal; call it before anything is added.

        Entries the store holds already (same robot, attempt and stamp: the brain died
        after the store committed them, before the journal was removed) are not stored
        again. Entries the store refuses now stay kept, and in the journal, and are
        retried. Returns how many entries the journal held.
        """
        if self.journal is None:
            return 0
        with self._lock:
            contents = self.journal.read()
            for problem in contents.problems:
                self.report(problem, True)
            if not contents.entries:
                if self.journal.exists():
                    self.journal.clear()  # only torn or empty files
                return 0
            self._journal_used = True
            recovered = [
                Kept(entry.experience, {}, journaled=True, recovered=True)
                for entry in contents.entries
                if entry.robot == self._robot
            ]
            self._kept.extendleft(reversed(recovered))
            self.report(
                f"the journal {self.journal} holds {len(recovered)} experiences the last "
                "brain kept; storing those the store does not hold",
                False,
            )
            if not self._write_kept():
                self._start_retries()
            return len(recovered)

    def last_attempt(self, robot: str | None = None) -> int:
        """The highest attempt number stored or kept of ``robot`` (default: the store's)."""
        last = getattr(self.store, "last_attempt", None)
        stored = int(last(robot)) if last is not None else 0
        with self._lock:
            mine = robot is None or robot == self._robot
            kept = [kept.experience.attempt for kept in self._kept] if mine else []
        return max([stored, *kept])

    def experiences(self, behaviour: str | None = None) -> list[Experience]:
        """The stored experiences, then the kept ones."""
        with self._lock:
            kept = [
                k.experience
                for k in self._kept
                if (behaviour is None or k.experience.behaviour == behaviour) and not k.recovered
            ]
            recovered = [k.experience for k in self._kept if k.recovered]
        stored = self.store.experiences(behaviour)
        if recovered:  # only those the store does not hold already
            held = {(e.attempt, e.stamp) for e in stored}
            kept = [
                e
                for e in recovered
                if (behaviour is None or e.behaviour == behaviour)
                and (e.attempt, e.stamp) not in held
            ] + kept
        return stored + kept

    def __len__(self) -> int:
        return len(self.store) + self.waiting

    def __getattr__(self, name: str) -> Any:  # records, robots, ...: the store's own
        if name == "store":
            raise AttributeError(name)
        return getattr(self.store, name)

    def close(self) -> None:
        """A last try; then what is still kept is reported (journaled or lost), and the
        store closed."""
        self._stop.set()
        with self._lock:
            if self._kept and not self._write_kept():
                journaled = sum(1 for kept in self._kept if kept.journaled)
                lost = len(self._kept) - journaled
                if journaled:
                    self.report(
                        f"{journaled} experiences not stored yet ({self._fault}) wait in the "
                        f"journal {self.journal}; the next brain stores them",
                        True,
                    )
                if lost:
                    self.report(
                        f"{lost} experiences were never stored ({self._fault}); they are lost",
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
        held: set[Key] | None = None
        while self._kept:
            kept = self._kept[0]
            try:
                if kept.recovered and held is None:
                    held = self._stored_keys()
                if not kept.recovered or self._key(kept.experience) not in (held or set()):
                    self.store.add(kept.experience, **kept.options)
                    stored += 1
            except REFUSALS as error:
                self._refused(kept.experience, error)
                return False
            self._kept.popleft()
        if self._journal_used and self.journal is not None:
            try:
                self.journal.clear()  # the store has committed every entry
                self._journal_used = False
            except OSError as error:
                self.report(f"cannot remove the journal {self.journal}: {error}", False)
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
        where = "in memory" if self.journal is None else "in memory and in the journal"
        self.report(
            f"cannot store attempt {experience.attempt}: {fault}; keeping "
            f"{len(self._kept)} experiences {where} and trying again in {self.delay:g} s",
            new,
        )

    def _spool(self, kept: Kept) -> None:
        """Put a kept experience into the journal too, if there is one that takes it."""
        if self.journal is None:
            return
        if kept.options:
            self._journal_refused(kept.experience, "the journal keeps no observations")
            return
        try:
            place = self.journal.append(self._robot, kept.experience)
        except (OSError, ValueError) as error:
            self._journal_refused(kept.experience, refusal_text(error))
            return
        kept.journaled = self._journal_used = True
        if self._journal_fault:
            self.report(f"the journal takes experiences again, in {place}", True)
            self._journal_fault = ""

    def _journal_refused(self, experience: Experience, why: str) -> None:
        self.report(
            f"cannot journal attempt {experience.attempt} ({why}); it is kept in memory only",
            why != self._journal_fault,
        )
        self._journal_fault = why

    def _stored_keys(self) -> set[Key]:
        records = getattr(self.store, "records", None)
        if records is not None:
            return {(r.robot, r.experience.attempt, r.experience.stamp) for r in records()}
        return {self._key(e) for e in self.store.experiences()}

    def _key(self, experience: Experience) -> Key:
        return self._robot, experience.attempt, experience.stamp

    @property
    def _robot(self) -> str:
        return str(getattr(self.store, "robot", ""))

    def _start_retries(self) -> None:
        if self._thread is None:
            self._thread = threading.Thread(target=self._retry, name="store-retry", daemon=True)
            self._thread.start()

    def _retry(self) -> None:
        while not self._stop.wait(self.delay):
            with self._lock:
                self.delay = min(2 * self.delay, self.max_delay)  # if this try fails too
                if self._write_kept():
                    self._thread = None
                    return
