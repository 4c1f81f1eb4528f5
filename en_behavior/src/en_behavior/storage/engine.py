"""SQLAlchemy engines for the two backends, with the settings durability needs.

SQLite: the WAL journal (readers never block the writer, a crash never leaves a torn
page) with ``synchronous=FULL``. In WAL mode ``NORMAL`` is safe against a crashed
process but may lose the last commits at a power cut, and a robot's battery does run
out; ``FULL`` syncs the WAL at every commit, so a commit that returned survives both,
for one fsync (about 0.2 ms here) per attempt. pysqlite's own transaction handling is
switched off so that SQLAlchemy's ``begin()`` really is ``BEGIN`` (DDL included: a
migration is atomic) and writers take the lock up front (``BEGIN IMMEDIATE``) instead of
failing on a lock upgrade.
"""

from __future__ import annotations

import enum
import sqlite3

import sqlalchemy as sa
from sqlalchemy import event
from sqlalchemy.engine import URL
from sqlalchemy.pool import QueuePool, StaticPool

WRITE = {"rs_write": True}
"""Execution options of a connection that will write (SQLite: ``BEGIN IMMEDIATE``)."""


class Synchronous(enum.Enum):
    """SQLite's ``PRAGMA synchronous`` in WAL mode."""

    FULL = "FULL"
    """Sync the WAL at every commit: a returned commit survives a power cut (default)."""
    NORMAL = "NORMAL"
    """Sync at checkpoints only: survives a crashed process, may lose commits at power loss."""


def sqlite_engine(
    url: URL, synchronous: Synchronous = Synchronous.FULL, busy_timeout: float = 10.0
) -> sa.engine.Engine:
    """An engine on the SQLite file (or memory) of ``url``."""
    in_memory = url.database in (None, "", ":memory:")
    engine = sa.create_engine(
        url,
        future=True,
        poolclass=StaticPool if in_memory else QueuePool,
        connect_args={"check_same_thread": False, "timeout": busy_timeout},
    )

    @event.listens_for(engine, "connect")
    def _configure(dbapi_connection: sqlite3.Connection, _record: object) -> None:
        dbapi_connection.isolation_level = None  # SQLAlchemy emits BEGIN itself
        cursor = dbapi_connection.cursor()
        try:
            if not in_memory:
                (mode,) = cursor.execute("PRAGMA journal_mode=WAL").fetchone()
                if mode.lower() != "wal":
                    raise sa.exc.OperationalError(
                        "PRAGMA journal_mode=WAL", {}, RuntimeError(f"journal mode is {mode}")
                    )
            cursor.execute(f"PRAGMA synchronous={synchronous.value}")
            cursor.execute("PRAGMA foreign_keys=ON")
            cursor.execute(f"PRAGMA busy_timeout={int(busy_timeout * 1000)}")
        finally:
            cursor.close()

    @event.listens_for(engine, "begin")
    def _begin(connection: sa.engine.Connection) -> None:
        writes = connection.get_execution_options().get("rs_write", False)
        connection.exec_driver_sql("BEGIN IMMEDIATE" if writes else "BEGIN")

    return engine


def postgresql_engine(url: URL) -> sa.engine.Engine:
    """An engine on the PostgreSQL database of ``url`` (password from libpq's environment)."""
    return sa.create_engine(url, future=True, pool_pre_ping=True, pool_size=2, max_overflow=2)
