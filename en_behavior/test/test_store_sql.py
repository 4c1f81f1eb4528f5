"""The SQL experience store keeps every attempt, in order, across restarts (thesis 4.4)."""

import sqlite3
import threading

import pytest
import sqlalchemy as sa
from alembic.autogenerate import compare_metadata
from alembic.runtime.migration import MigrationContext
from store_fixtures import make_experience

from en_behavior.experience import ExperienceStore, InMemoryExperienceStore
from en_behavior.storage import (
    Backend,
    SqlExperienceStore,
    StoreError,
    open_store,
    parse_location,
)
from en_behavior.storage.migrations import head_revision, known_revisions
from en_behavior.storage.schema import metadata


@pytest.fixture
def db(tmp_path):
    return tmp_path / "experience.db"


def test_a_store_returns_what_was_added_oldest_first(db):
    store = SqlExperienceStore(db, robot="r1")
    added = [make_experience(n, success=n % 3 != 0) for n in range(1, 21)]
    for experience in added:
        store.add(experience)
    assert isinstance(store, ExperienceStore)
    assert store.experiences() == added
    assert list(store) == added
    assert len(store) == 20
    assert store.last_attempt() == 20


def test_a_reopened_store_remembers_every_committed_experience_in_order(db):
    added = [make_experience(n) for n in range(1, 51)]
    with SqlExperienceStore(db, robot="r1") as store:
        for experience in added:
            store.add(experience)
    with SqlExperienceStore(db, robot="r1") as reopened:
        assert reopened.experiences() == added
        assert reopened.last_attempt() == 50


def test_floats_and_parameters_come_back_exactly(db):
    experience = make_experience(3, reward=0.1 + 0.2)
    with SqlExperienceStore(db) as store:
        store.add(experience)
    (back,) = SqlExperienceStore(db).experiences()
    assert back.reward == 0.1 + 0.2 and back.stamp == experience.stamp
    assert back.parameters == {"entrance": 1, "speed": 0.25, "names": ["a", "b"]}


def test_experiences_filter_by_behaviour_and_robot(db):
    first, second = SqlExperienceStore(db, robot="r1"), SqlExperienceStore(db, robot="r2")
    first.add(make_experience(1))
    second.add(make_experience(1, behaviour="grasp"))
    first.add(make_experience(2, behaviour="grasp"))
    assert [e.behaviour for e in first.experiences()] == ["enter_room", "grasp", "grasp"]
    assert [e.attempt for e in first.experiences("grasp")] == [1, 2]
    assert [e.attempt for e in first.experiences(robot="r2")] == [1]
    assert [r.robot for r in second.records()] == ["r1", "r2", "r1"]
    assert first.robots() == ["r1", "r2"]
    assert first.last_attempt() == 2 and second.last_attempt() == 1
    assert first.summary("grasp").attempts == 2


def test_statistics_give_count_mean_reward_and_success_rate_per_state_and_solution(db):
    store = SqlExperienceStore(db)
    store.add(make_experience(1, state="ball", solution="push", reward=0.2))
    store.add(make_experience(2, state="ball", solution="push", success=False))
    store.add(make_experience(3, state="box", solution="ask", success=False))
    rows = {(s.state, s.solution): s for s in store.statistics()}
    assert rows[("ball", "push")].count == 2
    assert rows[("ball", "push")].mean_reward == pytest.approx(0.1)
    assert rows[("ball", "push")].success_rate == pytest.approx(0.5)
    assert rows[("box", "ask")].success_rate == 0.0


def test_adding_from_several_threads_keeps_every_experience(db):
    store = SqlExperienceStore(db)

    def write(start):
        for n in range(start, start + 25):
            store.add(make_experience(n))

    threads = [threading.Thread(target=write, args=(100 * k,)) for k in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert sorted(e.attempt for e in store) == sorted(
        n for k in range(4) for n in range(100 * k, 100 * k + 25)
    )


def test_the_file_is_in_wal_mode_at_the_newest_schema_revision(db):
    store = SqlExperienceStore(db)
    assert store.revision == head_revision() == known_revisions()[-1]
    connection = sqlite3.connect(db)
    assert connection.execute("PRAGMA journal_mode").fetchone() == ("wal",)
    assert connection.execute("SELECT version_num FROM alembic_version").fetchall() == [
        (head_revision(),)
    ]


def test_the_migrations_create_exactly_the_tables_the_code_uses(db):
    SqlExperienceStore(db).close()
    engine = sa.create_engine(f"sqlite:///{db}", future=True)
    with engine.connect() as connection:
        differences = compare_metadata(MigrationContext.configure(connection), metadata)
    assert differences == []


@pytest.mark.parametrize(
    ("text", "backend"),
    [
        ("memory", Backend.MEMORY),
        ("/tmp/x/experience.db", Backend.SQLITE),
        ("relative.db", Backend.SQLITE),
        ("sqlite:///relative.db", Backend.SQLITE),
        ("sqlite://", Backend.SQLITE),
        ("postgresql://robot@127.0.0.1:5433/experience", Backend.POSTGRESQL),
        ("postgresql+psycopg2://robot@localhost/experience", Backend.POSTGRESQL),
    ],
)
def test_locations_name_their_backend(text, backend):
    location = parse_location(text)
    assert location.backend is backend
    if backend is Backend.POSTGRESQL:
        assert location.url.drivername == "postgresql+psycopg2"


def test_a_password_in_a_url_is_never_shown():
    location = parse_location("postgresql://robot:secret@127.0.0.1/experience")
    assert "secret" not in str(location)


def test_an_unsupported_url_is_refused():
    with pytest.raises(StoreError, match="unsupported store"):
        parse_location("mysql://robot@localhost/experience")


def test_open_store_gives_memory_sqlite_file_and_sqlite_memory_stores(db):
    assert isinstance(open_store("memory"), InMemoryExperienceStore)
    on_file = open_store(db, robot="r1")
    assert isinstance(on_file, SqlExperienceStore) and on_file.location.path == db
    in_memory = open_store("sqlite://")
    in_memory.add(make_experience(1))
    assert [e.attempt for e in in_memory] == [1]


def test_stores_on_different_files_open_at_once_from_several_threads(tmp_path):
    stores, errors = [], []

    def open_one(k):
        try:
            store = SqlExperienceStore(tmp_path / f"robot{k}.db", robot=f"robot{k}")
            store.add(make_experience(k))
            stores.append(store)
        except Exception as error:  # noqa: BLE001  (reported below)
            errors.append(error)

    threads = [threading.Thread(target=open_one, args=(k,)) for k in range(6)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert errors == []
    assert sorted(store.last_attempt() for store in stores) == list(range(6))
    assert all(store.revision == head_revision() for store in stores)
