"""Files that are whole or not there: a kill at any moment leaves the old file or the new.

:func:`atomic_output` writes to a hidden file beside the target and renames it over the
target only when the writing has finished and reached the disk, so a reader (or the next
run) never sees half a file, and an existing file is not lost when the writer dies.
:func:`exclusive` serialises the read-modify-write of a file that several processes add to
(a results table), with an advisory lock on its folder::

    with exclusive(path), atomic_output(path) as stream:
        stream.write(merged)
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import secrets
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

PARTIAL_SUFFIX = ".partial"
"""What a file being written is called until it is whole: ``.<name>.<random>.partial``."""


@contextlib.contextmanager
def atomic_output(
    path: str | os.PathLike, mode: str = "w", **open_kwargs: Any
) -> Iterator[IO[Any]]:
    """A stream whose content replaces ``path`` when the block ends without an exception.

    The folder is made if needed; the file gets the permissions a plain ``open`` would give
    it (0666 less the umask). On an exception the partial file is removed and ``path`` is
    left as it was.
    """
    if "w" not in mode:
        raise ValueError(f"atomic_output writes a whole file; mode {mode!r} has no 'w'")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    partial = path.with_name(f".{path.name}.{secrets.token_hex(4)}{PARTIAL_SUFFIX}")
    descriptor = os.open(partial, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
    try:
        with os.fdopen(descriptor, mode, **open_kwargs) as stream:
            yield stream
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(partial, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            partial.unlink()
        raise
    _sync_folder(path.parent)


@contextlib.contextmanager
def exclusive(path: str | os.PathLike) -> Iterator[None]:
    """Hold an exclusive advisory lock for the block on the folder of ``path`` (blocking).

    The folder, not a lock file, carries the lock, so nothing is left beside the results;
    the writes of one folder take turns, which for tables of a few hundred rows is no wait.
    """
    folder = Path(path).parent
    folder.mkdir(parents=True, exist_ok=True)
    descriptor = os.open(folder, os.O_RDONLY)
    try:
        fcntl.flock(descriptor, fcntl.LOCK_EX)
        yield
    finally:
        os.close(descriptor)


def _sync_folder(folder: Path) -> None:
    """Make the rename itself durable (best effort: some file systems refuse it)."""
    with contextlib.suppress(OSError):
        descriptor = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(descriptor)
        finally:
            os.close(descriptor)
