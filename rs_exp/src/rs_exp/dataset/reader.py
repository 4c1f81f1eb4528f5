"""Read a dataset folder without a ROS master: the index, then samples from the bags.

    with Dataset.open("data/dataset") as dataset:
        print(len(dataset), dataset.entries[0].label)
        sample = dataset.sample(0)            # rgb, depth, info, ground_truth
        cloud = sample.point_cloud()
        for sample in dataset.iter_training():
            ...

Opening checks that the index and the bags agree (every bag present, of the size the index
says, readable, with the dataset's topics and one message per topic and sample; with
``verify``, every sample's ground truth at its stamp) and raises a `DatasetError` naming the
file and the problem otherwise. A bag handle stays open per bag, so reading a sample is a
seek by stamp and two PNG decodes. Not thread-safe: one `Dataset` per thread or process.
"""

from __future__ import annotations

import dataclasses
import os
from collections import Counter
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import rospy
from sensor_msgs.msg import CameraInfo

from . import encoding
from .bag_reader import open_dataset_bag
from .cloud import OrganisedCloud, rebuild_cloud
from .errors import CorruptBagError, DatasetError, IndexMismatchError
from .index import INDEX_NAME, DatasetIndex, IndexEntry
from .messages import truth_from_msg
from .plan import SampleKind
from .topics import BagTopic
from .truth import GroundTruth


@dataclasses.dataclass(frozen=True)
class Sample:
    """One sample read back from its bag."""

    rgb: np.ndarray
    """H x W x 3 uint8."""
    depth: np.ndarray
    """H x W float32 metres (1 mm steps), NaN without a return."""
    info: CameraInfo
    """The colour camera's sensor_msgs/CameraInfo (depth is registered to it)."""
    ground_truth: GroundTruth
    entry: IndexEntry

    @property
    def kind(self) -> str:
        return self.ground_truth.kind

    @property
    def label(self) -> str:
        return self.ground_truth.label

    @property
    def sentence(self) -> str:
        return self.ground_truth.sentence

    def point_cloud(self) -> OrganisedCloud:
        """The organised XYZRGB cloud of the depth and colour images."""
        return rebuild_cloud(self.depth, self.rgb, self.info)


class Dataset:
    """A generated dataset folder: ``index.json`` and its bags."""

    def __init__(self, folder: Path, index: DatasetIndex, bags: dict) -> None:
        self.folder = folder
        self.index = index
        self._bags = bags

    @classmethod
    def open(cls, folder: str | os.PathLike, verify: bool = True) -> Dataset:
        """Open ``folder``; `DatasetError` (naming the file) if it is not a whole dataset."""
        folder = Path(folder)
        index = DatasetIndex.read(folder)
        bags = {}
        try:
            per_bag = Counter(entry.bag for entry in index.entries)
            listed = {bag.name for bag in index.bags}
            for name in sorted(set(per_bag) - listed):
                raise IndexMismatchError(
                    folder / INDEX_NAME, f"samples in {name}, which the index does not list"
                )
            for entry in index.bags:
                path = folder / entry.name
                if per_bag[entry.name] != entry.samples:
                    raise IndexMismatchError(
                        folder / INDEX_NAME,
                        f"{entry.name} is listed with {entry.samples} "
                        f"samples but {per_bag[entry.name]} entries",
                    )
                bags[entry.name] = open_dataset_bag(path, entry.samples, entry.size)
            dataset = cls(folder, index, bags)
            if verify:
                dataset.verify()
            return dataset
        except BaseException:
            for bag in bags.values():
                bag.close()
            raise

    # -- the index ----------------------------------------------------------------------
    @property
    def entries(self) -> tuple[IndexEntry, ...]:
        """Every sample's index entry: failures by situation index, then training."""
        return self.index.entries

    def __len__(self) -> int:
        return len(self.index.entries)

    def failures(self) -> list[int]:
        """Positions (for `sample`) of the failure situations."""
        return [i for i, e in enumerate(self.entries) if e.kind == SampleKind.FAILURE]

    def training(self) -> list[int]:
        """Positions (for `sample`) of the training samples."""
        return [i for i, e in enumerate(self.entries) if e.kind == SampleKind.TRAINING]

    # -- samples ------------------------------------------------------------------------
    def sample(self, position: int) -> Sample:
        """The sample at ``position`` of `entries`, read from its bag by stamp."""
        entry = self.entries[position]
        messages = self._messages(entry)
        truth = truth_from_msg(messages[BagTopic.GROUND_TRUTH])
        try:
            rgb = encoding.decode_rgb(bytes(messages[BagTopic.RGB].data))
            depth = encoding.decode_depth(bytes(messages[BagTopic.DEPTH].data))
        except encoding.EncodingError as error:
            raise CorruptBagError(
                self.folder / entry.bag, f"sample at {_seconds(entry.stamp_ns)} s: {error}"
            ) from None
        return Sample(rgb, depth, messages[BagTopic.RGB_INFO], truth, entry)

    def iter_failures(self) -> Iterator[Sample]:
        return (self.sample(i) for i in self.failures())

    def iter_training(self) -> Iterator[Sample]:
        return (self.sample(i) for i in self.training())

    def verify(self) -> None:
        """Every sample's ground truth is in its bag at its stamp, as the index says."""
        for name, bag in self._bags.items():
            expected = {e.stamp_ns: e for e in self.entries if e.bag == name}
            for _, msg, _ in bag.read_messages(topics=[BagTopic.GROUND_TRUTH.value]):
                stamp = msg.header.stamp.to_nsec()
                entry = expected.pop(stamp, None)
                if entry is None:
                    raise IndexMismatchError(
                        self.folder / name,
                        f"a sample at {_seconds(stamp)} s that the index does not list",
                    )
                found = (msg.kind, int(msg.index), msg.label)
                if found != (entry.kind, entry.index, entry.label):
                    raise IndexMismatchError(
                        self.folder / name,
                        f"the sample at {_seconds(stamp)} s is {found}, the "
                        f"index says {(entry.kind, entry.index, entry.label)}",
                    )

    # -- lifetime -----------------------------------------------------------------------
    def close(self) -> None:
        for bag in self._bags.values():
            bag.close()
        self._bags.clear()

    def __enter__(self) -> Dataset:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def _messages(self, entry: IndexEntry) -> dict[BagTopic, Any]:
        """The sample's messages by topic (genpy's, untyped)."""
        stamp = rospy.Time(nsecs=entry.stamp_ns)
        found: dict[BagTopic, Any] = {}
        for topic, msg, _ in self._bags[entry.bag].read_messages(
            topics=[t.value for t in BagTopic], start_time=stamp, end_time=stamp
        ):
            found.setdefault(BagTopic(topic), msg)
        missing = [t.value for t in BagTopic if t not in found]
        if missing:
            raise IndexMismatchError(
                self.folder / entry.bag,
                f"no {', '.join(missing)} at "
                f"{_seconds(entry.stamp_ns)} s ({entry.kind} {entry.index})",
            )
        return found


def _seconds(stamp_ns: int) -> str:
    return f"{stamp_ns / 1e9:.3f}"


__all__ = ["Dataset", "DatasetError", "Sample"]
