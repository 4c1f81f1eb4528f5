"""A durable :class:`~en_behavior.experience.ExperienceStore` on SQLite or PostgreSQL.

Every ``add`` is one transaction: the attempt (with its observation, if given) is in the
database whole when ``add`` returns, or not at all if the process dies first. Opening a
store checks the database (see :mod:`en_behavior.storage.inspection`) and upgrades its
schema to the newest revision. Rows carry the robot that wrote them; reads see every
robot's rows unless asked for one robot's.

Every write first checks that the SQLite file is still the one opened (same device and
inode): a store deleted, moved or replaced under a running brain is reported
(``StoreReplacedError``) and never silently written into the unlinked file or recreated.
A ``-wal`` left without its database is refused at open: its committed frames would be
dropped. A writer claims its robot name (``claim_robot``; see
:mod:`en_behavior.storage.robot_claim`).
"""

from __future__ import annotations

import os
import socket
import threading
from collections.abc import Iterable
from pathlib import Path

import sqlalchemy as sa
from sqlalchemy.engine import URL

from en_behavior.experience import Experience, ExperienceStore
from en_behavior.storage import migrations
from en_behavior.storage.engine import WRITE, Synchronous, postgresql_engine, sqlite_engine
from en_behavior.storage.errors import StoreError, StoreReplacedError
from en_behavior.storage.inspection import inspect_sqlite_file
from en_behavior.storage.location import Backend, Location, parse_location
from en_behavior.storage.perception import (
    Observation,
    StoredObservation,
    insert_observation,
    select_observations,
)
from en_behavior.storage.records import Record, from_row, to_row
from en_behavior.storage.robot_claim import RobotClaim
from en_behavior.storage.schema import experiences, observations
from en_behavior.storage.statistics import SolutionStatistics, solution_statistics

ROBOT_VARIABLE = "RS_ROBOT_NAME"
MIGRATION_LOCK = 0x72735F657870  # "rs_exp": one PostgreSQL advisory lock for upgrades
_INSERT_EXPERIENCE = experiences.insert()  # values as parameters: compiled once, cached


def default_robot_name() -> str:
    """``RS_ROBOT_NAME`` if set, else the host name."""
    return os.environ.get(ROBOT_VARIABLE) or socket.gethostname()


class SqlExperienceStore(ExperienceStore):
    """Experiences in an SQLite file (default) or a PostgreSQL database shared by robots.

    ``url_or_path`` is anything :func:`~en_behavior.storage.location.parse_location`
    reads except ``memory``; ``robot`` names the writer (default: ``RS_ROBOT_NAME`` or
    the host name). Raises a :class:`~en_behavior.storage.errors.StoreError` subclass if
    the database is damaged, another program's or of a newer schema.
    """

    def __init__(
        self,
        url_or_path: str | os.PathLike | URL,
        robot: str | None = None,
        synchronous: Synchronous = Synchronous.FULL,
    ) -> None:
        self.location: Location = parse_location(url_or_path)
        if self.location.backend is Backend.MEMORY:
            raise StoreError(
                "SqlExperienceStore needs a database; use open_store('memory') "
                "for a store in memory"
            )
        self.robot = robot or default_robot_name()
        if not self.robot or len(self.robot) > 64:
            raise ValueError(f"a robot name has 1 to 64 characters, got {self.robot!r}")
        self._lock = threading.RLock()
        self._claim: RobotClaim | None = None
        self._identity: tuple[int, int] | None = None
        self._engine = self._open(synchronous)
        if self.location.path is not None:
            self._identity = _identity(self.location.path)

    # -- ExperienceStore ---------------------------------------------------------------
    def add(self, experience: Experience, *, observation: Observation | None = None) -> None:
        """Keep ``experience`` (and the ``observation`` it was taken for) in one transaction."""
        row = to_row(experience, self.robot)
        with self._lock, self._write() as connection:
            with connection.begin():
                result = connection.execute(_INSERT_EXPERIENCE, row)
                if observation is not None:
                    insert_observation(
                        connection, observation, self.robot, int(result.inserted_primary_key[0])
                    )

    def experiences(
        self, behaviour: str | None = None, *, robot: str | None = None
    ) -> list[Experience]:
        """Oldest first; of every robot unless ``robot`` is given."""
        return [record.experience for record in self.records(behaviour, robot=robot)]

    def __len__(self) -> int:
        with self._lock, self._engine.connect() as connection:
            return int(
                connection.execute(sa.select(sa.func.count()).select_from(experiences)).scalar_one()
            )

    # -- beyond the interface ----------------------------------------------------------
    def records(self, behaviour: str | None = None, *, robot: str | None = None) -> list[Record]:
        """The stored experiences with their robot and id, oldest first."""
        query = sa.select(experiences).order_by(experiences.c.id)
        if behaviour is not None:
            query = query.where(experiences.c.behaviour == behaviour)
        if robot is not None:
            query = query.where(experiences.c.robot == robot)
        with self._lock, self._engine.connect() as connection:
            rows = connection.execute(query).mappings().all()
        return [Record(row["robot"], from_row(row), row["id"]) for row in rows]

    def add_records(self, records: Iterable[Record]) -> int:
        """Keep experiences under their own robots' names, all in one transaction."""
        rows = [to_row(record.experience, record.robot) for record in records]
        if rows:
            with self._lock, self._write() as connection:
                with connection.begin():
                    connection.execute(_INSERT_EXPERIENCE, rows)
        return len(rows)

    def last_attempt(self, robot: str | None = None) -> int:
        """The highest attempt number ``robot`` (default: this one) stored; 0 if none."""
        query = sa.select(sa.func.max(experiences.c.attempt)).where(
            experiences.c.robot == (robot or self.robot)
        )
        with self._lock, self._engine.connect() as connection:
            return int(connection.execute(query).scalar_one() or 0)

    def robots(self) -> list[str]:
        """The robots that wrote experiences here, sorted."""
        query = sa.select(experiences.c.robot).distinct().order_by(experiences.c.robot)
        with self._lock, self._engine.connect() as connection:
            return list(connection.execute(query).scalars())

    def statistics(
        self, behaviour: str | None = None, robot: str | None = None
    ) -> list[SolutionStatistics]:
        """Count, mean reward and success rate per failure state and solution."""
        with self._lock, self._engine.connect() as connection:
            return solution_statistics(connection, behaviour, robot)

    def add_observation(self, observation: Observation) -> int:
        """Keep an observation of no attempt (e.g. a training scene, 7.1); returns its id."""
        with self._lock, self._write() as connection:
            with connection.begin():
                return insert_observation(connection, observation, self.robot)

    def observations(
        self, *, robot: str | None = None, label: str | None = None, training: bool | None = None
    ) -> list[StoredObservation]:
        """Stored observations, oldest first, filtered by robot, label, and whether they
        are training scenes (``True``) or belong to attempts (``False``)."""
        conditions = []
        if robot is not None:
            conditions.append(observations.c.robot == robot)
        if label is not None:
            conditions.append(observations.c.label == label)
        if training is not None:
            column = observations.c.experience_id
            conditions.append(column.is_(None) if training else column.is_not(None))
        with self._lock, self._engine.connect() as connection:
            return select_observations(connection, sa.and_(sa.true(), *conditions))

    @property
    def revision(self) -> str | None:
        """The schema revision of the database."""
        with self._lock, self._engine.connect() as connection:
            return migrations.current_revision(connection)

    def claim_robot(self) -> None:
        """Claim this store's robot name for this process until ``close``: a writer must.
        ``RobotBusyError`` (naming the holder) if another live process holds it."""
        with self._lock:
            if self._claim is None:
                self._claim = RobotClaim(self.location, self.robot)

    def close(self) -> None:
        if self._claim is not None:
            self._claim.release()
            self._claim = None
        self._engine.dispose()

    def _write(self) -> sa.engine.Connection:
        """A connection to write with, once the file is known to be the one opened."""
        path = self.location.path
        if self._identity is not None and path is not None:
            now = _identity(path)
            if now != self._identity:
                what = "deleted (or moved away)" if now is None else "replaced by another file"
                raise StoreReplacedError(
                    f"the experience store {path} was {what} after it was opened; nothing "
                    "is written to it, and it is not recreated: put the file back or restart "
                    "the brain on the store it should use"
                )
        return self._engine.connect().execution_options(**WRITE)

    def __enter__(self) -> SqlExperienceStore:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"SqlExperienceStore({str(self.location)!r}, robot={self.robot!r})"

    # -- opening -----------------------------------------------------------------------
    def _open(self, synchronous: Synchronous) -> sa.engine.Engine:
        where = str(self.location)
        path = self.location.path
        if self.location.backend is Backend.SQLITE:
            if path is not None:
                if not path.exists() and Path(f"{path}-wal").exists():
                    raise StoreError(
                        f"{path} is missing but its write-ahead log {path}-wal is there: "
                        "opening would drop the commits in the log. Put the database back "
                        "beside it (or remove the -wal to start an empty store)"
                    )
                inspect_sqlite_file(path)  # before anything may write to the file
                Path(path).parent.mkdir(parents=True, exist_ok=True)
            engine = sqlite_engine(self.location.url, synchronous)
        else:
            engine = postgresql_engine(self.location.url)
        try:
            with engine.connect().execution_options(**WRITE) as connection:
                with connection.begin():
                    if self.location.backend is Backend.POSTGRESQL:
                        connection.execute(
                            sa.text("SELECT pg_advisory_xact_lock(:key)"), {"key": MIGRATION_LOCK}
                        )
                        self._check_postgresql(connection, where)
                    if migrations.current_revision(connection) != migrations.head_revision():
                        migrations.upgrade(connection)
        except sa.exc.OperationalError as error:
            engine.dispose()
            raise StoreError(
                f"cannot open the experience store {where}: {error.orig or error}"
            ) from None
        except BaseException:
            engine.dispose()
            raise
        return engine

    @staticmethod
    def _check_postgresql(connection: sa.engine.Connection, where: str) -> None:
        tables = sa.inspect(connection).get_table_names()
        revisions: list[str] = []
        if migrations.VERSION_TABLE in tables:
            revisions = list(
                connection.execute(
                    sa.text(f"SELECT version_num FROM {migrations.VERSION_TABLE}")
                ).scalars()
            )
        migrations.check_schema(tables, revisions, where)


def _identity(path: Path) -> tuple[int, int] | None:
    """The file's device and inode; None if there is no file at ``path``."""
    try:
        status = os.stat(path)
    except FileNotFoundError:
        return None
    return status.st_dev, status.st_ino
