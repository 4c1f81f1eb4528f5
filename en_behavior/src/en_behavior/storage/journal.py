"""The experience journal: where an experience waits, on disk, while the store refuses it.

A brain keeps what its store refuses (a full disk, a deleted store, a database that does
not answer) and retries (:mod:`en_behavior.storage.retrying`). Kept only in the process,
those experiences die with it when it is killed. So each one is also appended to this
journal and fsynced before ``add`` returns; a restarted brain stores the journal's
experiences before it goes on (:meth:`RetryingStore.recover`), and the journal is removed
only once the store has committed all of them.

The file is append-only, one frame per experience::

    b"RSJ1" | payload length (uint32 LE) | CRC-32 of the payload (uint32 LE) | payload

the payload being the JSON of ``{"seq", "robot", "experience"}``. A kill in the middle
of an append leaves a torn last frame: it is found (too short, or its checksum does not
match) and dropped, never read as an experience; before the next append the file is cut
back to its last whole frame. A damaged frame with whole frames after it is skipped
(reported), and reading goes on at the next frame that checks out.

The journal lives beside the store (an SQLite file's folder; for PostgreSQL, ``ROS_HOME``
or ``~/.ros``), and in a second folder, if one is given, when that disk is full: once an
append has gone to the second place, the following ones go there too, until the journal
is cleared; reading merges both by ``seq``.
"""

from __future__ import annotations

import dataclasses
import json
import os
import re
import struct
import zlib
from collections.abc import Sequence
from pathlib import Path

from en_behavior.experience import Experience
from en_behavior.storage.location import Backend, Location
from en_behavior.storage.records import FIELDS

MAGIC = b"RSJ1"
HEADER = struct.Struct("<4sII")
"""Magic, payload length, CRC-32 of the payload."""
MAX_PAYLOAD = 16 * 1024**2
"""A frame announcing more is damaged (an experience takes some hundred bytes)."""
SUFFIX = ".spool"


@dataclasses.dataclass(frozen=True)
class JournalEntry:
    """One experience as the journal holds it."""

    seq: int
    """Its place in the journal's order (across both places)."""
    robot: str
    experience: Experience


@dataclasses.dataclass(frozen=True)
class JournalContents:
    """What reading a journal found."""

    entries: list[JournalEntry]
    """The whole frames, ordered by ``seq``."""
    problems: list[str]
    """One line per torn tail or damaged stretch that was dropped."""


def encode(entry: JournalEntry) -> bytes:
    """``entry`` as one frame."""
    experience = {name: getattr(entry.experience, name) for name in FIELDS}
    experience["parameters"] = dict(entry.experience.parameters)
    try:
        text = json.dumps(
            {"seq": entry.seq, "robot": entry.robot, "experience": experience},
            separators=(",", ":"),
        )
    except TypeError as error:
        raise ValueError(f"experience parameters must be JSON values: {error}") from None
    payload = text.encode()
    return HEADER.pack(MAGIC, len(payload), zlib.crc32(payload)) + payload


def decode(payload: bytes) -> JournalEntry:
    """The entry of a frame's payload; ``ValueError`` if it is not one."""
    try:
        value = json.loads(payload)
        fields = value["experience"]
        if set(fields) != set(FIELDS) or not isinstance(fields["parameters"], dict):
            raise ValueError(f"the fields are {sorted(fields)}")
        return JournalEntry(int(value["seq"]), str(value["robot"]), Experience(**fields))
    except (KeyError, TypeError, AttributeError, json.JSONDecodeError) as error:
        raise ValueError(f"not a journal entry: {error}") from None


def read_frames(data: bytes, where: str = "journal") -> tuple[list[JournalEntry], list[str], int]:
    """The entries of ``data``, the problems found, and the end of the last whole frame."""
    entries: list[JournalEntry] = []
    problems: list[str] = []
    offset = end = 0
    while offset < len(data):
        entry, after = _frame_at(data, offset)
        if entry is not None:
            entries.append(entry)
            offset = end = after
            continue
        following = _next_frame(data, offset + 1)
        if following is None:
            problems.append(
                f"{where}: dropped a torn last frame ({len(data) - offset} bytes at {offset})"
            )
            break
        problems.append(
            f"{where}: skipped {following - offset} damaged bytes at {offset} "
            "(a frame whose length or checksum does not match)"
        )
        offset = following
    return entries, problems, end


def _frame_at(data: bytes, offset: int) -> tuple[JournalEntry | None, int]:
    """The entry whose frame starts at ``offset`` and where it ends; None if not whole."""
    if len(data) - offset < HEADER.size:
        return None, offset
    magic, length, checksum = HEADER.unpack_from(data, offset)
    start = offset + HEADER.size
    if magic != MAGIC or length > MAX_PAYLOAD or start + length > len(data):
        return None, offset
    payload = data[start : start + length]
    if zlib.crc32(payload) != checksum:
        return None, offset
    try:
        return decode(payload), start + length
    except ValueError:
        return None, offset


def _next_frame(data: bytes, offset: int) -> int | None:
    """The start of the next whole frame at or after ``offset``."""
    while (found := data.find(MAGIC, offset)) >= 0:
        if _frame_at(data, found)[0] is not None:
            return found
        offset = found + 1
    return None


def journal_name(location: Location, robot: str) -> str:
    """The journal's file name: the store's and the robot's, made safe, and a checksum of
    both (two stores of one file name may share a second place)."""
    path = location.path
    stem = path.name if path is not None else location.backend.value
    safe = re.sub(r"[^A-Za-z0-9_.-]", "_", robot)[:40]
    crc = zlib.crc32(f"{location}\0{robot}".encode())
    return f"{stem}.experiences-{safe}-{crc:08x}{SUFFIX}"


def home_folder() -> Path:
    """Where a journal of a database without a folder of its own goes: ``ROS_HOME``."""
    return Path(os.environ.get("ROS_HOME") or Path.home() / ".ros")


class ExperienceJournal:
    """The journal of one robot's experiences waiting for one store.

    ``places``: folders, the first tried first (the store's own, then a second place).
    """

    def __init__(self, places: Sequence[Path], name: str) -> None:
        if not places:
            raise ValueError("a journal needs at least one folder")
        self.files = [Path(place) / name for place in places]
        self._place = 0
        self._next_seq = 0
        self._cut: set[Path] = set()
        self._read_seq = False

    @classmethod
    def for_store(
        cls, location: Location, robot: str, second_place: str | os.PathLike | None = None
    ) -> ExperienceJournal:
        """The journal beside the store at ``location`` (and in ``second_place``, if given)."""
        path = location.path
        first = path.parent if location.backend is Backend.SQLITE and path else home_folder()
        places = [first] + ([Path(second_place).expanduser()] if second_place else [])
        return cls(places, journal_name(location, robot))

    def read(self) -> JournalContents:
        """Every whole entry in both places, by ``seq``; what was dropped, as problems."""
        entries: list[JournalEntry] = []
        problems: list[str] = []
        for file in self.files:
            try:
                data = file.read_bytes()
            except FileNotFoundError:
                continue
            found, dropped, _ = read_frames(data, str(file))
            entries += found
            problems += dropped
        entries.sort(key=lambda entry: entry.seq)
        if entries:
            self._next_seq = max(self._next_seq, entries[-1].seq + 1)
        self._read_seq = True
        return JournalContents(entries, problems)

    def append(self, robot: str, experience: Experience) -> Path:
        """Append ``experience`` and fsync it; returns the file it went to. ``OSError`` (the
        last place's) if no place can take it."""
        if not self._read_seq:
            self.read()
        entry = JournalEntry(self._next_seq, robot, experience)
        frame = encode(entry)
        error: OSError | None = None
        for index in range(self._place, len(self.files)):
            try:
                self._append_to(self.files[index], frame)
            except OSError as refused:
                error = refused
                continue
            self._place = index
            self._next_seq += 1
            return self.files[index]
        assert error is not None
        raise error

    def clear(self) -> None:
        """Remove the journal (once the store has committed every entry)."""
        for file in self.files:
            try:
                file.unlink()
            except FileNotFoundError:
                continue
            _sync_folder(file.parent)
        self._place = 0
        self._cut.clear()

    def exists(self) -> bool:
        return any(file.exists() for file in self.files)

    def __repr__(self) -> str:
        return f"ExperienceJournal({', '.join(str(file) for file in self.files)})"

    def _append_to(self, file: Path, frame: bytes) -> None:
        new = not file.exists()
        if new:
            file.parent.mkdir(parents=True, exist_ok=True)
        descriptor = os.open(file, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            size = os.fstat(descriptor).st_size
            if file not in self._cut and size:  # a torn tail of a killed brain: cut it off
                _, _, size = read_frames(os.pread(descriptor, size, 0))
                os.ftruncate(descriptor, size)
            self._cut.add(file)
            try:
                written = os.pwrite(descriptor, frame, size)
                if written != len(frame):
                    raise OSError(28, f"short write to {file} ({written} of {len(frame)} bytes)")
                os.fsync(descriptor)
            except OSError:
                os.ftruncate(descriptor, size)  # frees what the torn frame took
                raise
        finally:
            os.close(descriptor)
        if new:
            _sync_folder(file.parent)


def _sync_folder(folder: Path) -> None:
    """fsync a folder, so that a file created or removed in it stays so after a power cut."""
    descriptor = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(descriptor)
    finally:
        os.close(descriptor)
