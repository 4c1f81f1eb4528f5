"""Write the samples of one bag atomically: to a temporary name, renamed when complete.

A worker that dies half-way leaves only ``.<name>.partial``, never a bag under its final
name, so what a dataset folder lists as ``*.bag`` is always whole. The bag's chunks are not
compressed: the images are PNG already (`rs_exp.dataset.encoding`).
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path

import rosbag
import rospy

from .topics import BagTopic


def partial_path(path: Path) -> Path:
    """Where a bag is written before it is complete."""
    return path.with_name(f".{path.name}.partial")


@contextlib.contextmanager
def atomic_bag(path: str | os.PathLike) -> Iterator[rosbag.Bag]:
    """A bag open for writing that appears at ``path`` only if the block completes."""
    path = Path(path)
    temporary = partial_path(path)
    bag = rosbag.Bag(os.fspath(temporary), "w", compression=rosbag.Compression.NONE)
    try:
        yield bag
        bag.close()
        with open(temporary, "rb") as written:
            os.fsync(written.fileno())
        os.replace(temporary, path)
    except BaseException:
        bag.close()
        temporary.unlink(missing_ok=True)
        raise


def write_sample(bag: rosbag.Bag, messages: dict[BagTopic, object], stamp: float) -> None:
    """One sample's messages, recorded at their header stamp."""
    time = rospy.Time.from_sec(stamp)
    for topic in BagTopic:
        bag.write(topic.value, messages[topic], t=time)
