"""``open_store``: the one way the brain, the CLI and the tools get an experience store."""

from __future__ import annotations

import os

from sqlalchemy.engine import URL

from en_behavior.experience import ExperienceStore, InMemoryExperienceStore
from en_behavior.storage.location import Backend, parse_location
from en_behavior.storage.sql_store import SqlExperienceStore


def open_store(
    url_or_path: str | os.PathLike | URL,
    robot: str | None = None,
) -> ExperienceStore:
    """The store at ``url_or_path``: ``memory``, an SQLite path or URL, or a PostgreSQL URL.

    See :mod:`en_behavior.storage.location` for the forms, and
    :class:`~en_behavior.storage.sql_store.SqlExperienceStore` for the errors.
    """
    location = parse_location(url_or_path)
    if location.backend is Backend.MEMORY:
        return InMemoryExperienceStore()
    return SqlExperienceStore(location.url, robot=robot)
