"""A fleet: robots sharing one PostgreSQL database learn from each other's experience.

Needs a server: run ``tools/start_postgres.sh`` and set ``RS_EXPERIENCE_PG_URL`` (for
example ``eval "$(tools/start_postgres.sh --export)"``). Every test works in a schema of
its own, dropped afterwards, so runs never see each other's rows.
"""

import os
import threading
import uuid

import pytest
import sqlalchemy as sa
from sqlalchemy.engine import make_url
from store_fixtures import make_experience, make_observation
from test_store_replay import STATES, SeededBandit, live, world

from en_behavior.storage import ForeignDatabaseError, SqlExperienceStore, replay
from en_behavior.storage.migrations import head_revision

URL = os.environ.get("RS_EXPERIENCE_PG_URL")
pytestmark = pytest.mark.skipif(
    not URL,
    reason="RS_EXPERIENCE_PG_URL is not set: run tools/start_postgres.sh first "
    '(eval "$(tools/start_postgres.sh --export)")',
)


@pytest.fixture
def database():
    """The URL of a fresh schema on the fleet's server."""
    schema = f"test_{uuid.uuid4().hex[:12]}"
    admin = sa.create_engine(make_url(URL).set(drivername="postgresql+psycopg2"), future=True)
    with admin.begin() as connection:
        connection.execute(sa.text(f'CREATE SCHEMA "{schema}"'))
    yield make_url(URL).update_query_dict({"options": f"-csearch_path={schema}"})
    with admin.begin() as connection:
        connection.execute(sa.text(f'DROP SCHEMA "{schema}" CASCADE'))
    admin.dispose()


def test_what_robot_a_writes_robot_b_reads_and_learns_from(database):
    with (
        SqlExperienceStore(database, robot="amigo") as a,
        SqlExperienceStore(database, robot="sergey") as b,
    ):
        teacher = SeededBandit(epsilon=0.3, random_state=1)
        live(teacher, a, range(1, 301))
        shared = b.experiences()
        assert shared == a.experiences() and len(shared) == 300
        assert b.robots() == ["amigo"] and b.experiences(robot="sergey") == []
        learner = SeededBandit(epsilon=0.0, random_state=2)  # b only exploits
        assert replay(b, learner) == 300
        assert learner.count_ == teacher.count_
        choices = live(learner, b, range(1001, 1041))
        assert b.robots() == ["amigo", "sergey"] and len(a.experiences(robot="sergey")) == 40
    # b never explored, yet chose the best solution every time: a's experience
    assert choices == [STATES[world(n)] for n in range(1001, 1041)]


def test_robots_writing_at_once_lose_nothing_and_see_everything(database):
    stores = [SqlExperienceStore(database, robot=f"robot{k}") for k in range(3)]

    def write(store):
        for n in range(1, 31):
            store.add(make_experience(n), observation=make_observation(seed=n, surfaces=2))

    threads = [threading.Thread(target=write, args=(store,)) for store in stores]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    for store in stores:
        assert len(store) == 90 and store.last_attempt() == 30
        assert sorted(store.robots()) == ["robot0", "robot1", "robot2"]
        assert [e.attempt for e in store.experiences(robot=store.robot)] == list(range(1, 31))
    observations = stores[0].observations(robot="robot2")
    assert [o.observation for o in observations] == [
        make_observation(seed=n, surfaces=2) for n in range(1, 31)
    ]
    for store in stores:
        store.close()


def test_robots_opening_a_new_database_at_once_migrate_it_once(database):
    errors, stores = [], []

    def open_one(k):
        try:
            stores.append(SqlExperienceStore(database, robot=f"robot{k}"))
        except Exception as error:  # noqa: BLE001  (reported below)
            errors.append(error)

    threads = [threading.Thread(target=open_one, args=(k,)) for k in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert errors == [] and len(stores) == 4
    engine = sa.create_engine(database, future=True)
    with engine.connect() as connection:
        assert connection.execute(
            sa.text("SELECT version_num FROM alembic_version")
        ).scalars().all() == [head_revision()]
    engine.dispose()
    for store in stores:
        store.close()


def test_a_database_of_another_program_is_refused(database):
    engine = sa.create_engine(database, future=True)
    with engine.begin() as connection:
        connection.execute(sa.text("CREATE TABLE invoices (id integer)"))
    engine.dispose()
    with pytest.raises(ForeignDatabaseError, match="invoices"):
        SqlExperienceStore(database)


def test_two_live_brains_of_one_robot_name_on_the_fleets_store_are_refused(database):
    from en_behavior.storage.errors import RobotBusyError

    with (
        SqlExperienceStore(database, robot="amigo") as first,
        SqlExperienceStore(database, robot="amigo") as second,
        SqlExperienceStore(database, robot="sergey") as other,
    ):
        first.claim_robot()
        with pytest.raises(RobotBusyError, match="'amigo' already writes .*server pid \\d+"):
            second.claim_robot()
        other.claim_robot()
        first.close()  # the claim's connection closes: the server drops the lock
        second.claim_robot()
