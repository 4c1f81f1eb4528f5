"""What can be wrong with a dataset on disk; every error names the file and the problem."""

from __future__ import annotations

import os


class DatasetError(Exception):
    """A dataset file that cannot be used as it is."""

    def __init__(self, path: str | os.PathLike, problem: str) -> None:
        super().__init__(f"{os.fspath(path)}: {problem}")
        self.path = os.fspath(path)
        self.problem = problem


class CorruptBagError(DatasetError):
    """A bag that rosbag cannot read: truncated, unindexed or not a bag at all."""


class ForeignBagError(DatasetError):
    """A readable bag that is not a dataset bag: other topics or message types."""


class IndexMismatchError(DatasetError):
    """The index and the bags disagree: a missing bag, a different size, a sample missing
    from its bag or with other ground truth."""
