"""A package's data files (launch, config, scenarios, sweeps, URDFs, migrations), found in one way.

``package_path(package, "urdf", "rita.urdf")`` is the file in the first of these folders
that holds the package's ``package.xml``:

1. ``<source space>/<package>`` when this code runs from a catkin source space: the source
   space itself, or its devel space, whose Python packages are catkin's shims over the
   sources;
2. ``<prefix>/share/<package>`` of the install space this code was installed into (it is
   then ``<prefix>/lib/python3/dist-packages/rs_util/files.py``; catkin installs each
   package's ``package.xml`` and data there);
3. ``share/<package>`` of each prefix on ``CMAKE_PREFIX_PATH``, in order: the workspaces the
   shell sourced (a devel space has no ``package.xml`` there, so only install spaces count).

It needs no ROS master and no ``rospack``; the path is returned whether or not the file
exists. ``source_space()`` says which of the two kinds of space the code runs from.
"""

from __future__ import annotations

import os
from pathlib import Path

_HERE = Path(__file__).resolve()
_SOURCE_SPACE = _HERE.parents[3]
"""``<source space>`` when this file is ``<source space>/rs_util/src/rs_util/files.py``."""
_INSTALL_PREFIX = (
    _HERE.parents[4] if _HERE.parents[1].name in ("dist-packages", "site-packages") else None
)
"""``<prefix>`` when this file is ``<prefix>/lib/python3/dist-packages/rs_util/files.py``."""


class PackageNotFoundError(LookupError):
    """No folder of the package in the source space, the install space or a sourced prefix."""


def package_dir(package: str) -> Path:
    """The folder holding ``package``'s data files (its ``package.xml``)."""
    candidates = _candidates(package)
    for candidate in candidates:
        if (candidate / "package.xml").is_file():
            return candidate
    raise PackageNotFoundError(
        f"package {package!r} not found: no package.xml in "
        + ", ".join(str(candidate) for candidate in candidates)
    )


def package_path(package: str, *parts: str) -> Path:
    """``parts`` under the folder of ``package``'s data files."""
    return package_dir(package).joinpath(*parts)


def source_space() -> Path | None:
    """The catkin source space this code runs from (also from its devel space), or None
    when it runs from an install space."""
    if (_SOURCE_SPACE / "rs_util" / "package.xml").is_file():
        return _SOURCE_SPACE
    return None


def _candidates(package: str) -> list[Path]:
    found = []
    if source_space() is not None:
        found.append(_SOURCE_SPACE / package)
    if _INSTALL_PREFIX is not None:
        found.append(_INSTALL_PREFIX / "share" / package)
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        if prefix:
            found.append(Path(prefix) / "share" / package)
    return list(dict.fromkeys(found))
