"""Why a store cannot be opened: each cause its own exception, all :class:`StoreError`.

A store refuses a database it does not understand instead of "repairing" it: the file
of another program, a damaged file and a file written by a newer version of this code
are all left exactly as they were, and the message says which of the three it is.
"""

from __future__ import annotations


class StoreError(RuntimeError):
    """The experience store cannot be opened or used."""


class CorruptStoreError(StoreError):
    """The file is not an SQLite database, or its pages are damaged."""


class ForeignDatabaseError(StoreError):
    """The database holds tables of another program and no experience schema."""


class NewerSchemaError(StoreError):
    """The schema version (Alembic revision) is unknown to this code: written by a newer one."""


class StoreReplacedError(StoreError):
    """The SQLite file was deleted, moved or replaced after the store opened it: writing on
    would go into a file nobody can read again, so nothing is written."""


class RobotBusyError(StoreError):
    """Another live brain writes to this store under the same robot name."""


class StoreGoneError(StoreError):
    """An SQLite store that was there (its robots' claim files, or a journal, are beside
    it) is missing: opening would start an empty store in its place without a word."""
