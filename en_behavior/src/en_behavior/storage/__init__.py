"""Durable experience (thesis 4.4) and the perception dataset (figure 7.2), free of ROS.

``open_store(url_or_path)`` gives the brain its :class:`~en_behavior.experience.ExperienceStore`:
``memory``, an SQLite file (the default for one robot), or a PostgreSQL database that a
fleet shares. ``replay`` re-teaches a recoverer from what a store remembers, so that a
restarted brain goes on learning where it stopped. See docs/experience_store.md.
"""

from en_behavior.storage.engine import Synchronous
from en_behavior.storage.errors import (
    CorruptStoreError,
    ForeignDatabaseError,
    NewerSchemaError,
    StoreError,
)
from en_behavior.storage.factory import open_store
from en_behavior.storage.location import Backend, Location, parse_location
from en_behavior.storage.perception import FeatureSet, Observation, StoredObservation
from en_behavior.storage.records import Record
from en_behavior.storage.replay import context_from_experience, replay
from en_behavior.storage.sql_store import SqlExperienceStore, default_robot_name
from en_behavior.storage.statistics import SolutionStatistics

__all__ = [
    "Backend",
    "CorruptStoreError",
    "FeatureSet",
    "ForeignDatabaseError",
    "Location",
    "NewerSchemaError",
    "Observation",
    "Record",
    "SolutionStatistics",
    "SqlExperienceStore",
    "StoreError",
    "StoredObservation",
    "Synchronous",
    "context_from_experience",
    "default_robot_name",
    "open_store",
    "parse_location",
    "replay",
]
