"""Open a dataset bag after checking it, and read its samples' index entries back.

Used by the reader (against the index) and by the generator's ``--resume`` (to keep the bags
of an earlier run that are whole).
"""

from __future__ import annotations

import os
import struct
from pathlib import Path

import rosbag

from .errors import CorruptBagError, ForeignBagError, IndexMismatchError
from .index import IndexEntry
from .messages import truth_from_msg
from .topics import BAG_TYPES, BagTopic


def open_dataset_bag(path: Path, samples: int, size: int | None = None) -> rosbag.Bag:
    """A dataset bag open for reading, after checking its size (if given), that rosbag reads
    it, that it has the dataset's topics and types, and ``samples`` messages on each."""
    if not path.is_file():
        raise IndexMismatchError(path, "listed in the index but missing")
    actual = path.stat().st_size
    if size is not None and actual != size:
        raise IndexMismatchError(
            path, f"{actual} bytes, the index says {size} (cut short or replaced)"
        )
    try:
        bag = rosbag.Bag(os.fspath(path), "r")
    except (rosbag.ROSBagException, struct.error, OSError, ValueError) as error:
        raise CorruptBagError(
            path, f"not a readable bag ({type(error).__name__}: {error})"
        ) from None
    try:
        topics = bag.get_type_and_topic_info().topics
        problems = [
            f"{topic.value} ({kind}) missing"
            for topic, kind in BAG_TYPES.items()
            if topics.get(topic.value) is None or topics[topic.value].msg_type != kind
        ]
        if problems:
            found = ", ".join(f"{name} ({info.msg_type})" for name, info in topics.items())
            raise ForeignBagError(
                path, f"not a dataset bag: {'; '.join(problems)}; it has {found or 'no topics'}"
            )
        counts = {topic: topics[topic.value].message_count for topic in BAG_TYPES}
        wrong = {t.value: n for t, n in counts.items() if n != samples}
        if wrong:
            raise IndexMismatchError(path, f"{samples} samples expected but message counts {wrong}")
        return bag
    except BaseException:
        bag.close()
        raise


def bag_entries(bag: rosbag.Bag, name: str) -> list[IndexEntry]:
    """The index entries of a bag's samples, from its ground-truth messages."""
    return [
        IndexEntry(name, msg.header.stamp.to_nsec(), truth_from_msg(msg))
        for _, msg, _ in bag.read_messages(topics=[BagTopic.GROUND_TRUTH.value])
    ]
