"""The versioned schema: finding the Alembic scripts, checking a database's revision, upgrading.

The scripts are the package's ``migrations`` folder (``rs_util.files``: beside ``src/`` in
the source and devel space, ``share/en_behavior/migrations`` in an install space);
``RS_EXPERIENCE_MIGRATIONS`` overrides it. A store upgrades its database to the newest
revision when it opens it, inside the caller's transaction, so that a crash during an
upgrade leaves the old schema, not half of the new one.
"""

from __future__ import annotations

import functools
import os
import threading
from collections.abc import Collection
from pathlib import Path

import sqlalchemy as sa
from alembic import command
from alembic.config import Config
from alembic.runtime.migration import MigrationContext
from alembic.script import ScriptDirectory

from en_behavior.storage.errors import ForeignDatabaseError, NewerSchemaError, StoreError
from rs_util.files import PackageNotFoundError, package_path

MIGRATIONS_VARIABLE = "RS_EXPERIENCE_MIGRATIONS"
VERSION_TABLE = "alembic_version"
MARKER_TABLE = "experiences"
"""A database with a version table but without this one belongs to another program."""
_UPGRADING = threading.Lock()
"""Alembic's ``context`` and ``op`` are process-wide: one upgrade at a time per process."""


def migrations_directory() -> Path:
    """Where the Alembic environment (``env.py``, ``versions/``) is."""
    candidates = []
    if os.environ.get(MIGRATIONS_VARIABLE):
        candidates.append(Path(os.environ[MIGRATIONS_VARIABLE]))
    try:
        candidates.append(package_path("en_behavior", "migrations"))
    except PackageNotFoundError as error:
        missing = f"; {error}"
    else:
        missing = ""
    for candidate in candidates:
        if (candidate / "env.py").is_file():
            return candidate
    raise StoreError(
        "cannot find the experience store migrations; looked in "
        + ", ".join([str(candidate) for candidate in candidates] or ["no folder"])
        + missing
    )


def _config(directory: Path) -> Config:
    """A new Alembic config each time: it carries the connection of one upgrade."""
    config = Config()
    config.set_main_option("script_location", str(directory))
    return config


@functools.cache
def _scripts(directory: Path) -> ScriptDirectory:
    return ScriptDirectory.from_config(_config(directory))


def script_directory() -> ScriptDirectory:
    return _scripts(migrations_directory())


def known_revisions() -> list[str]:
    """Every revision this code knows, oldest first."""
    return [script.revision for script in reversed(list(script_directory().walk_revisions()))]


def head_revision() -> str:
    head = script_directory().get_current_head()
    if head is None:
        raise StoreError("the experience store migrations have no revision")
    return head


def check_schema(tables: Collection[str], revisions: Collection[str], where: str) -> None:
    """Refuse a database that is not ours, or is of a newer schema.

    ``tables`` are its table names, ``revisions`` the rows of its ``alembic_version``.
    An empty database is fine (it becomes a new store).
    """
    tables = {name for name in tables if not name.startswith("sqlite_")}
    others = sorted(tables - {VERSION_TABLE})
    if VERSION_TABLE not in tables or MARKER_TABLE not in tables:
        if others or VERSION_TABLE in tables:
            raise ForeignDatabaseError(
                f"{where} is not an experience store: it holds tables of another program "
                f"({', '.join(others[:6]) or VERSION_TABLE}) and no experience schema. "
                "It was left untouched; choose another file or database."
            )
        return
    known = known_revisions()
    unknown = [revision for revision in revisions if revision not in known]
    if unknown or len(revisions) != 1:
        raise NewerSchemaError(
            f"{where} has schema revision {', '.join(revisions) or 'none'}, which this code "
            f"does not know (it knows {', '.join(known)}): it was written by a newer version "
            "of en_behavior. It was left untouched; update the code to open it."
        )


def current_revision(connection: sa.engine.Connection) -> str | None:
    return MigrationContext.configure(connection).get_current_revision()


def upgrade(connection: sa.engine.Connection) -> None:
    """Bring the database to the newest revision, inside ``connection``'s transaction."""
    config = _config(migrations_directory())
    config.attributes["connection"] = connection
    with _UPGRADING:
        command.upgrade(config, "head")
