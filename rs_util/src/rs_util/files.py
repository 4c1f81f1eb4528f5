"""A package's data files (launch, config, scenarios, URDFs), found in one way.

``package_path(package, "urdf", "rita.urdf")`` is the file in the package's folder
of the source space when the module runs from it (the source or the devel space, where
catkin's Python points at the sources), else in ``share/<package>`` of the install space
this module was installed into, else in ``share/<package>`` of a prefix on
``CMAKE_PREFIX_PATH`` (a workspace the shell sourced). It needs no ROS master and no
``rospack``; the path is returned whether or not the file exists.
"""

from __future__ import annotations

import os
from pathlib import Path

_HERE = Path(__file__).resolve()
_SOURCE_SPACE = _HERE.parents[3]
"""``<source space>`` when this file is ``<source space>/rs_util/src/rs_util/files.py``."""
_INSTALL_PREFIX = _HERE.parents[4]
"""``<prefix>`` when this file is ``<prefix>/lib/python3/dist-packages/rs_util/files.py``."""


class PackageNotFoundError(LookupError):
    """No folder of the package in the source space, the install space or a sourced prefix."""


def package_dir(package: str) -> Path:
    """The folder holding ``package``'s data files (its ``package.xml``)."""
    for candidate in _candidates(package):
        if (candidate / "package.xml").is_file():
            return candidate
    raise PackageNotFoundError(
        f"package {package!r} has no folder in the source space ({_SOURCE_SPACE}) or in "
        "share/ of an install space or of a prefix on CMAKE_PREFIX_PATH"
    )


def package_path(package: str, *parts: str) -> Path:
    """``parts`` under the folder of ``package``'s data files."""
    return package_dir(package).joinpath(*parts)


def _candidates(package: str) -> list[Path]:
    found = [_SOURCE_SPACE / package, _INSTALL_PREFIX / "share" / package]
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep):
        if prefix:
            found.append(Path(prefix) / "share" / package)
    return found
