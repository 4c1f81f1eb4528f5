"""rs_util.files finds a package's data files in the source, the devel and an install space."""

import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from rs_util import files

ROOT = Path(__file__).resolve().parents[2]
SOURCE = ROOT / "rs_util" / "src" / "rs_util" / "files.py"


def installed_copy(prefix: Path):
    """rs_util.files as catkin installs it under ``prefix``, imported from there."""
    folder = prefix / "lib" / "python3" / "dist-packages" / "rs_util"
    folder.mkdir(parents=True)
    shutil.copy(SOURCE, folder / "files.py")
    spec = importlib.util.spec_from_file_location("installed_files", folder / "files.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def make_package(prefix: Path, package: str, manifest: bool = True) -> Path:
    """``<prefix>/share/<package>``, with a package.xml as catkin installs it."""
    folder = prefix / "share" / package
    (folder / "cmake").mkdir(parents=True)
    if manifest:
        (folder / "package.xml").write_text(f"<package><name>{package}</name></package>\n")
    return folder


def test_a_package_of_the_source_space_is_its_folder_there():
    assert files.source_space() == ROOT
    assert files.package_dir("rs_util") == ROOT / "rs_util"
    module = files.package_path("rs_util", "src", "rs_util", "files.py")
    assert module == SOURCE
    assert module.is_file()


def test_the_source_space_comes_before_a_sourced_install_space(tmp_path, monkeypatch):
    make_package(tmp_path / "install", "rs_util")
    monkeypatch.setenv("CMAKE_PREFIX_PATH", str(tmp_path / "install"))
    assert files.package_dir("rs_util") == ROOT / "rs_util"


def test_the_devel_space_finds_the_files_of_the_source_space(tmp_path):
    devel = ROOT / "devel" / "lib" / "python3" / "dist-packages"
    assert (devel / "rs_util" / "__init__.py").is_file(), "build the workspace: tools/setup.sh"
    env = {"PATH": os.defpath, "PYTHONPATH": str(devel), "CMAKE_PREFIX_PATH": ""}
    script = "from rs_util import files; print(files.package_dir('rs_util'), files.source_space())"
    answer = subprocess.run(
        [sys.executable, "-c", script], env=env, cwd=tmp_path, capture_output=True, text=True
    )
    assert answer.returncode == 0, answer.stderr
    assert answer.stdout.split() == [str(ROOT / "rs_util"), str(ROOT)]


def test_an_installed_copy_finds_the_files_in_share_of_its_own_prefix(tmp_path, monkeypatch):
    monkeypatch.delenv("CMAKE_PREFIX_PATH", raising=False)
    prefix = tmp_path / "install"
    installed = installed_copy(prefix)
    folder = make_package(prefix, "rs_util")
    assert installed.source_space() is None
    assert installed.package_dir("rs_util") == folder
    assert installed.package_path("rs_util", "cmake", "rs_util-extras.cmake") == (
        folder / "cmake" / "rs_util-extras.cmake"
    )


def test_an_installed_copy_looks_in_the_prefixes_on_cmake_prefix_path_in_order(
    tmp_path, monkeypatch
):
    installed = installed_copy(tmp_path / "install")
    devel, first, second = (tmp_path / name for name in ("devel", "first", "second"))
    make_package(devel, "rs_util", manifest=False)  # a devel space's share: cmake/ only
    found = make_package(first, "rs_util")
    make_package(second, "rs_util")
    path = os.pathsep.join(["", str(devel), str(first), str(second)])
    monkeypatch.setenv("CMAKE_PREFIX_PATH", path)
    assert installed.package_dir("rs_util") == found


def test_a_package_found_nowhere_is_refused_naming_every_place_looked_in(tmp_path, monkeypatch):
    prefix = tmp_path / "install"
    installed = installed_copy(prefix)
    monkeypatch.setenv("CMAKE_PREFIX_PATH", str(tmp_path / "other"))
    with pytest.raises(installed.PackageNotFoundError) as refused:
        installed.package_dir("rs_util")
    message = str(refused.value)
    assert message.startswith("package 'rs_util' not found: no package.xml in ")
    assert str(prefix / "share" / "rs_util") in message
    assert str(tmp_path / "other" / "share" / "rs_util") in message
