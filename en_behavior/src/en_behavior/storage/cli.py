"""``experience``: look into, export and import a robot's experience store.

    experience --db ~/.ros/experience.db stats
    experience --db postgresql://rs_robot@127.0.0.1:5433/rs_experience stats --robot amigo
    experience --db-file /tmp/rs_experience_pg/url export fleet.csv
    experience import old_robot.csv            # the store named by RS_EXPERIENCE_URL
    experience --db ~/.ros/experience.db init   # a new, empty store where one is gone

The store is ``--db URL_OR_PATH``, else the URL in ``--db-file FILE`` (its first line;
keep a password there, readable by you only), else ``RS_EXPERIENCE_URL``. Passwords are
never arguments: put them in the file, or leave them to libpq (``PGPASSWORD``,
``PGPASSFILE``, ``~/.pgpass``).
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from en_behavior.storage.csv_io import read_csv, write_csv
from en_behavior.storage.errors import StoreError
from en_behavior.storage.location import Backend, parse_location
from en_behavior.storage.records import Record
from en_behavior.storage.sql_store import SqlExperienceStore
from rs_util.atomic_files import atomic_output
from rs_util.cli import ArgumentParser, entry_point
from rs_util.input_files import check_size

MAX_IMPORT_BYTES = 1024**3
"""The largest CSV file ``import`` reads (1 GiB, some millions of experiences)."""

URL_VARIABLE = "RS_EXPERIENCE_URL"


def parser() -> argparse.ArgumentParser:
    main_parser = ArgumentParser(
        prog="experience",
        description=__doc__.replace("``", ""),
        epilog="Stores: a path or sqlite:///path (SQLite), postgresql://user@host:port/db.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    where = main_parser.add_mutually_exclusive_group()
    where.add_argument("--db", metavar="URL_OR_PATH", help="the store")
    where.add_argument(
        "--db-file", metavar="FILE", type=Path, help="a file whose first line is the store's URL"
    )
    commands = main_parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    stats = commands.add_parser(
        "stats", help="count, mean reward and success rate per failure state and solution"
    )
    export = commands.add_parser("export", help="write the experiences to a CSV file")
    export.add_argument("file", metavar="FILE.csv", type=Path)
    for command in (stats, export):
        command.add_argument("--behaviour", help="only this failing behaviour")
        command.add_argument("--robot", help="only what this robot wrote")
    imported = commands.add_parser(
        "import", help="add the experiences of a CSV file (rows already stored are skipped)"
    )
    imported.add_argument("file", metavar="FILE.csv", type=Path)
    commands.add_parser(
        "init",
        help="start a new, empty store on purpose (where a brain refuses to, because one "
        "was there and is gone)",
    )
    return main_parser


def store_location(args: argparse.Namespace) -> str:
    if args.db:
        return args.db
    if args.db_file:
        lines = [line.strip() for line in args.db_file.read_text().splitlines()]
        urls = [line for line in lines if line and not line.startswith("#")]
        if not urls:
            raise StoreError(f"{args.db_file} holds no store URL")
        return urls[0]
    if os.environ.get(URL_VARIABLE):
        return os.environ[URL_VARIABLE]
    raise StoreError(f"no store given: use --db, --db-file or set {URL_VARIABLE}")


def stats(store: SqlExperienceStore, args: argparse.Namespace) -> None:
    rows = store.statistics(args.behaviour, args.robot)
    width = max([len("state"), *(len(row.state) for row in rows)])
    print(f"{'state':<{width}}  {'solution':<18} {'count':>6} {'mean reward':>12} {'success':>8}")
    for row in rows:
        print(
            f"{row.state:<{width}}  {row.solution:<18} {row.count:>6} "
            f"{row.mean_reward:>12.4f} {row.success_rate:>8.1%}"
        )
    attempts = sum(row.count for row in rows)
    robots = store.robots() if args.robot is None else [args.robot]
    print(f"{attempts} attempts by {len(robots)} robot(s): {', '.join(robots) or '-'}")


def export(store: SqlExperienceStore, args: argparse.Namespace) -> None:
    with atomic_output(args.file, newline="", encoding="utf-8") as stream:
        count = write_csv(stream, store.records(args.behaviour, robot=args.robot))
    print(f"wrote {count} experiences to {args.file}")


def read_import(path: Path) -> list[Record]:
    """The records of an import file, every row checked (before any store is opened)."""
    check_size(path, MAX_IMPORT_BYTES)
    with path.open(newline="", encoding="utf-8") as stream:
        return read_csv(stream, path)


def import_(store: SqlExperienceStore, args: argparse.Namespace) -> None:
    records = args.records
    stored = {(r.robot, r.experience.attempt, r.experience.stamp) for r in store.records()}
    new = [r for r in records if (r.robot, r.experience.attempt, r.experience.stamp) not in stored]
    store.add_records(new)
    print(
        f"imported {len(new)} experiences from {args.file} "
        f"({len(records) - len(new)} already stored)"
    )


def init(store: SqlExperienceStore, args: argparse.Namespace) -> None:
    print(f"the experience store {store.location} is ready; it holds {len(store)} experiences")


COMMANDS = {"stats": stats, "export": export, "import": import_, "init": init}


@entry_point("experience", StoreError)
def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    location = parse_location(store_location(args))
    if location.backend is Backend.MEMORY or (
        location.backend is Backend.SQLITE and location.path is None
    ):
        raise StoreError(
            f"--db {location}: a store in memory holds nothing to look at and keeps nothing "
            "imported: give a database"
        )
    exists = location.path is not None and location.path.exists()
    if args.command == "init" and exists:
        raise StoreError(f"there is a store at {location.path} already: init starts none over it")
    if args.command in ("stats", "export") and location.path is not None and not exists:
        raise StoreError(f"there is no store at {location.path}")
    if args.command == "import":  # all rows checked before a store is opened or created
        args.records = read_import(args.file)
    with SqlExperienceStore(location.url) as store:
        COMMANDS[args.command](store, args)
    return 0
