"""Looking at an SQLite file before opening it for writing, without changing a byte.

Opening a store switches the file to WAL and may upgrade its schema; neither may happen
to a file that is damaged, of another program or of a newer schema. So the file is first
read through a read-only connection: header, ``PRAGMA quick_check``, tables, schema
revision.
"""

from __future__ import annotations

import sqlite3
import urllib.parse
from pathlib import Path

from en_behavior.storage.errors import CorruptStoreError
from en_behavior.storage.migrations import VERSION_TABLE, check_schema

SQLITE_HEADER = b"SQLite format 3\x00"
HEADER_SIZE = 100
"""Bytes of the database header (sqlite.org/fileformat.html)."""


def inspect_sqlite_file(path: Path) -> None:
    """Raise a :class:`~en_behavior.storage.errors.StoreError` if ``path`` is not ours to open.

    A missing or empty file is fine: it becomes a new store.
    """
    if not path.exists() or path.stat().st_size == 0:
        return
    if path.is_dir():
        raise CorruptStoreError(f"{path} is a directory, not an SQLite database")
    with path.open("rb") as stream:
        header = stream.read(HEADER_SIZE)
    if not header.startswith(SQLITE_HEADER) or len(header) < HEADER_SIZE:
        raise CorruptStoreError(
            f"{path} is not an SQLite database (it does not begin with "
            "the SQLite header). It was left untouched."
        )
    # Without a -wal file nobody has the database open and nothing is pending: read it as
    # immutable, else even a read-only open of a WAL file would create -wal and -shm.
    pending = Path(f"{path}-wal").exists()
    uri = f"file:{urllib.parse.quote(str(path))}?mode=ro" + ("" if pending else "&immutable=1")
    try:
        connection = sqlite3.connect(uri, uri=True)
        try:
            problems = [row[0] for row in connection.execute("PRAGMA quick_check")]
            tables = [
                row[0]
                for row in connection.execute("SELECT name FROM sqlite_master WHERE type = 'table'")
            ]
            revisions = (
                [row[0] for row in connection.execute(f"SELECT version_num FROM {VERSION_TABLE}")]
                if VERSION_TABLE in tables
                else []
            )
        finally:
            connection.close()
    except sqlite3.DatabaseError as error:
        raise CorruptStoreError(
            f"{path} is a damaged SQLite database ({error}). It was left untouched."
        ) from None
    if problems != ["ok"]:
        raise CorruptStoreError(
            f"{path} is a damaged SQLite database (quick_check: "
            f"{'; '.join(problems[:3])}). It was left untouched."
        )
    check_schema(tables, revisions, str(path))
