"""A damaged file, another program's database or a newer schema: a clear error, no change."""

import os
import sqlite3

import pytest
from store_fixtures import make_experience

from en_behavior.storage import (
    CorruptStoreError,
    ForeignDatabaseError,
    NewerSchemaError,
    SqlExperienceStore,
    StoreError,
)


def snapshot(folder):
    """Every file of ``folder`` with its bytes and modification time."""
    return {
        path.name: (path.read_bytes(), path.stat().st_mtime_ns) for path in sorted(folder.iterdir())
    }


def refuses(path, error):
    before = snapshot(path.parent)
    with pytest.raises(error) as caught:
        SqlExperienceStore(path)
    assert snapshot(path.parent) == before, "the file was changed"
    assert str(path) in str(caught.value) and "untouched" in str(caught.value)
    return str(caught.value)


@pytest.fixture
def folder(tmp_path):
    path = tmp_path / "store"
    path.mkdir()
    return path


def test_a_text_file_is_refused_as_not_an_sqlite_database(folder):
    path = folder / "experience.db"
    path.write_text("robot: amigo\nexperience: none\n" * 20)
    assert "not an SQLite database" in refuses(path, CorruptStoreError)


def test_a_truncated_database_is_refused_as_corrupt(folder):
    path = folder / "experience.db"
    with SqlExperienceStore(path) as store:
        store.add(make_experience(1))
    path.write_bytes(path.read_bytes()[:60])
    refuses(path, CorruptStoreError)


def test_a_database_with_damaged_pages_is_refused_as_corrupt(folder):
    path = folder / "experience.db"
    with SqlExperienceStore(path) as store:
        for n in range(1, 200):
            store.add(make_experience(n))
    data = bytearray(path.read_bytes())
    page = 4096
    assert len(data) > 4 * page
    data[page : 3 * page] = os.urandom(2 * page)  # the pages after the schema page
    path.write_bytes(bytes(data))
    message = refuses(path, CorruptStoreError)
    assert "damaged" in message


def test_another_programs_database_is_refused_as_foreign(folder):
    path = folder / "contacts.db"
    connection = sqlite3.connect(path)
    connection.execute("CREATE TABLE contacts (name TEXT, phone TEXT)")
    connection.execute("INSERT INTO contacts VALUES ('Alice', '555')")
    connection.commit()
    connection.close()
    message = refuses(path, ForeignDatabaseError)
    assert "another program" in message and "contacts" in message


def test_another_programs_alembic_database_is_refused_as_foreign(folder):
    path = folder / "other.db"
    connection = sqlite3.connect(path)
    connection.execute("CREATE TABLE alembic_version (version_num VARCHAR(32) PRIMARY KEY)")
    connection.execute("INSERT INTO alembic_version VALUES ('a1b2c3')")
    connection.execute("CREATE TABLE orders (id INTEGER)")
    connection.commit()
    connection.close()
    refuses(path, ForeignDatabaseError)


def test_a_database_of_a_newer_schema_is_refused_and_named(folder):
    path = folder / "experience.db"
    with SqlExperienceStore(path) as store:
        store.add(make_experience(1))
    connection = sqlite3.connect(path)
    connection.execute("UPDATE alembic_version SET version_num = '0099_from_the_future'")
    connection.commit()
    connection.close()
    message = refuses(path, NewerSchemaError)
    assert "0099_from_the_future" in message and "newer version" in message


def test_all_refusals_are_store_errors():
    assert all(
        issubclass(error, StoreError)
        for error in (CorruptStoreError, ForeignDatabaseError, NewerSchemaError)
    )


def test_an_empty_file_becomes_a_new_store(folder):
    path = folder / "experience.db"
    path.touch()
    with SqlExperienceStore(path) as store:
        store.add(make_experience(1))
        assert len(store) == 1
