"""Where a store lives: a path or URL, read into a backend and an SQLAlchemy URL.

Accepted (``open_store`` and ``--db``):

* ``memory``: nothing durable, the experiences live as long as the process;
* a file path, or ``sqlite:///relative/path``, ``sqlite:////absolute/path``: an SQLite
  file (created if missing); ``sqlite://`` alone is an in-memory SQLite database;
* ``postgresql://user@host:port/db`` (or ``postgresql+psycopg2://...``): a PostgreSQL
  database that several robots share. Leave the password out of the URL: libpq reads
  ``PGPASSWORD`` or ``~/.pgpass``.

A text that looks like a URL but is none of these (a mistyped scheme such as
``postgresql//...`` or ``postgre-sql://...``, or any ``user:password@`` part outside a URL)
is refused, never taken for a file name; no message shows a password (``user:***@host``).
"""

from __future__ import annotations

import dataclasses
import enum
import os
import re
from pathlib import Path

import sqlalchemy as sa
from sqlalchemy.engine import URL, make_url

from en_behavior.storage.errors import StoreError
from rs_util.secrets import has_secret, mask_secrets

MEMORY = "memory"
_URL_LIKE = re.compile(r"^[A-Za-z][\w+.-]*(:|//)|@")
"""A scheme at the start (``postgresql:``, ``postgresql//``) or a ``user@host`` part:
what a file path does not have, and a mistyped URL does."""
FORMS = "a path, sqlite:///path, postgresql://user@host:port/db or memory"


class Backend(enum.Enum):
    """What keeps the experiences."""

    MEMORY = "memory"
    """A list in the process (``InMemoryExperienceStore``)."""
    SQLITE = "sqlite"
    """An SQLite file (or SQLite in memory, for tests)."""
    POSTGRESQL = "postgresql"
    """A PostgreSQL database, shared by a fleet of robots."""


@dataclasses.dataclass(frozen=True)
class Location:
    backend: Backend
    url: URL | None = None
    """The SQLAlchemy URL (None for ``memory``)."""

    @property
    def path(self) -> Path | None:
        """The SQLite file, if there is one (None in memory and on PostgreSQL)."""
        if self.backend is not Backend.SQLITE or self.url is None:
            return None
        database = self.url.database
        return None if database in (None, "", ":memory:") else Path(database)

    def __str__(self) -> str:
        if self.url is None:
            return MEMORY
        return self.url.render_as_string(hide_password=True)


def parse_location(url_or_path: str | os.PathLike | URL) -> Location:
    """The :class:`Location` that ``url_or_path`` names; ``StoreError`` if unsupported."""
    if isinstance(url_or_path, URL):
        url = url_or_path
    else:
        text = os.fspath(url_or_path).strip()
        if text == MEMORY:
            return Location(Backend.MEMORY)
        if "://" not in text:
            if _URL_LIKE.search(text) or has_secret(text):
                raise StoreError(
                    f"{mask_secrets(text)!r} looks like a URL but is none this store knows; "
                    f"use {FORMS}"
                )
            return Location(Backend.SQLITE, URL.create("sqlite", database=_file(text)))
        try:
            url = make_url(text)
        except (sa.exc.ArgumentError, ValueError):  # ValueError: a port that is no number
            raise StoreError(
                f"cannot read the store URL {mask_secrets(text)!r}: use {FORMS}"
            ) from None
    backend = url.get_backend_name()
    if backend == "sqlite":
        if url.database not in (None, "", ":memory:"):
            url = url.set(database=_file(url.database))
        return Location(Backend.SQLITE, url.set(drivername="sqlite+pysqlite"))
    if backend == "postgresql":
        if url.drivername == "postgresql":
            url = url.set(drivername="postgresql+psycopg2")
        return Location(Backend.POSTGRESQL, url)
    raise StoreError(f"unsupported store {url.render_as_string(hide_password=True)}: use {FORMS}")


def _file(path: str) -> str:
    """The absolute path of an SQLite file; `StoreError` for one no file can have."""
    if "\0" in path:
        raise StoreError(f"store path {mask_secrets(path)!r}: a path cannot hold a NUL character")
    try:
        return str(Path(path).expanduser().resolve())
    except RuntimeError as error:  # "~name" of no user: no home folder to expand
        raise StoreError(f"store path {mask_secrets(path)!r}: {error}") from None
