"""One live brain per robot name and store: the claim a brain holds while it writes.

Two brains writing under one robot name would both number their attempts 1, 2, ...,
duplicating the key that ``experience import`` and the replay rely on. So a brain claims
its robot name on the store before it writes, and a second claim is refused with who
holds the first. The claim dies with its holder (a crashed or killed brain leaves no
stale claim), because the operating system or the database server drops it:

* SQLite: an exclusive ``flock`` on ``<database>.robot-<name>.lock`` beside the file,
  which holds the holder's host, pid and start time;
* PostgreSQL: a session advisory lock keyed by the schema and robot name, on a connection
  kept open for the claim's life; the holder is found in ``pg_stat_activity``.

The SQLite claim files stay after their holders, so they also tell that a store was
there: :func:`refuse_gone_store` refuses to start a new, empty store where one is missing.
"""

from __future__ import annotations

import datetime
import fcntl
import glob
import os
import re
import socket
import zlib
from pathlib import Path

import sqlalchemy as sa
from sqlalchemy.pool import NullPool

from en_behavior.storage.errors import RobotBusyError, StoreGoneError
from en_behavior.storage.location import Backend, Location

CLAIM_NAMESPACE = 0x7273  # "rs": the first key of the advisory lock; the second: the name's
APPLICATION = "rs_stack brain"


def holder_text() -> str:
    """Who claims: host, pid and since when (UTC)."""
    started = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
    return f"pid {os.getpid()} on {socket.gethostname()} since {started}"


def lock_file(database: Path, robot: str) -> Path:
    """The claim's file beside ``database``: the name made safe, plus its checksum."""
    safe = re.sub(r"[^A-Za-z0-9_.-]", "_", robot)[:40]
    return database.with_name(f"{database.name}.robot-{safe}-{zlib.crc32(robot.encode()):08x}.lock")


def claim_files(database: Path) -> list[Path]:
    """The claim files of every robot that wrote to ``database``, sorted."""
    return sorted(database.parent.glob(f"{glob.escape(database.name)}.robot-*.lock"))


def refuse_gone_store(location: Location, evidence: list[Path] | None = None) -> None:
    """``StoreGoneError`` if the SQLite store at ``location`` is missing although claim
    files (or the files in ``evidence``, such as a journal) beside it show it was there."""
    database = location.path
    if database is None or database.exists():
        return
    found = claim_files(database) + [path for path in evidence or () if path.exists()]
    if found:
        raise StoreGoneError(
            f"the experience store {database} is gone, but {found[0]} shows that it was "
            f"there: put the file back, or start a new store on purpose with "
            f"'experience --db {database} init' (or the brain's ~new_store: true)"
        )


class RobotClaim:
    """Holds ``robot``'s claim on the store at ``location`` until :meth:`release`."""

    def __init__(self, location: Location, robot: str) -> None:
        self.location, self.robot = location, robot
        self._file: int | None = None
        self._connection: sa.engine.Connection | None = None
        self._engine: sa.engine.Engine | None = None
        if location.backend is Backend.POSTGRESQL:
            self._claim_postgresql()
        elif location.path is not None:
            self._claim_sqlite(location.path)

    def _claim_sqlite(self, database: Path) -> None:
        path = lock_file(database, self.robot)
        descriptor = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(descriptor, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(descriptor, 200, 0).decode(errors="replace").strip() or "unknown"
            os.close(descriptor)
            raise self._busy(f"{holder}; its claim is {path}") from None
        os.ftruncate(descriptor, 0)
        os.pwrite(descriptor, (holder_text() + "\n").encode(), 0)
        self._file = descriptor

    def _claim_postgresql(self) -> None:
        engine = sa.create_engine(
            self.location.url,
            future=True,
            poolclass=NullPool,
            connect_args={"application_name": f"{APPLICATION} {self.robot}"[:63]},
        )
        connection = engine.connect()
        try:
            schema = connection.execute(sa.text("SELECT current_schema()")).scalar_one()
            name = zlib.crc32(f"{schema}/{self.robot}".encode())  # a store: a schema
            key = {"space": CLAIM_NAMESPACE, "name": _signed(name)}
            got = connection.execute(
                sa.text("SELECT pg_try_advisory_lock(:space, :name)"), key
            ).scalar_one()
            connection.commit()
            if not got:
                row = connection.execute(
                    sa.text(
                        "SELECT a.pid, a.client_addr, a.backend_start FROM pg_locks l "
                        "JOIN pg_stat_activity a ON a.pid = l.pid WHERE l.locktype = "
                        "'advisory' AND l.granted AND l.objsubid = 2 "
                        "AND l.classid::bigint = :space AND l.objid::bigint = :name"
                    ),
                    {"space": CLAIM_NAMESPACE, "name": name},
                ).first()
                holder = (
                    "unknown"
                    if row is None
                    else (
                        f"server pid {row.pid} of client {row.client_addr or 'local'} "
                        f"since {row.backend_start:%Y-%m-%dT%H:%M:%S%z}"
                    )
                )
                raise self._busy(holder)
        except BaseException:
            connection.close()
            engine.dispose()
            raise
        self._connection, self._engine = connection, engine

    def _busy(self, holder: str) -> RobotBusyError:
        return RobotBusyError(
            f"robot {self.robot!r} already writes to the experience store {self.location} "
            f"({holder}); give this brain another ~robot_name (or RS_ROBOT_NAME), or stop "
            "the other one"
        )

    def release(self) -> None:
        """Give the claim up (a second release does nothing)."""
        if self._file is not None:
            os.close(self._file)  # the lock file stays: removing it would race a new claim
            self._file = None
        if self._connection is not None:
            self._connection.close()
            self._connection = None
        if self._engine is not None:
            self._engine.dispose()
            self._engine = None


def _signed(value: int) -> int:
    """An unsigned 32-bit number as PostgreSQL's int4."""
    return value - 2**32 if value >= 2**31 else value
