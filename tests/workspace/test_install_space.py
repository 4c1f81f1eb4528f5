"""The workspace installed with ``catkin_make install`` runs from its install space alone.

catkin builds the workspace into a build, devel and install space of a temporary folder (the
workspace's own build/ and devel/ stay as they are). In an environment that has sourced
only ``<install>/setup.bash`` (no source tree on ``PYTHONPATH`` or ``ROS_PACKAGE_PATH``),
every data file, node, script and Python module of every package is installed, the data
lookups (rs_util.files) land in ``share/``, ``run_experiment`` draws the curves the source
space draws, and ``arena.launch`` runs RITA and the brain through their attempts.

Building takes a few minutes (the PCL core), once for the module; ``-m "not install_space"``
leaves these tests out. The C++ objects of the workspace's own build/ are reused where their
compile flags are those of this build and they are newer than every file they were compiled
from (their .o.d lists), as a compiler cache would: the install space then links and installs
what a clean build compiles, without compiling the PCL core a second time.
"""

import json
import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

import pytest

from rs_exp import experiment, live_demo

pytestmark = pytest.mark.install_space

ROOT = Path(__file__).resolve().parents[2]
PYTHON = ROOT / ".venv" / "bin" / "python"
"""The interpreter tools/setup.sh builds the workspace for."""
PACKAGES = sorted(path.parent.name for path in ROOT.glob("*/package.xml"))
CODE_FOLDERS = {"src", "test", "include", "nodes", "scripts", "fuzz"}
"""A package's top-level folders that are no data; every other one is installed to share/."""
EXECUTABLE_FOLDERS = ("nodes", "scripts")
WITH_EXECUTABLES = [p for p in PACKAGES if any((ROOT / p / f).is_dir() for f in EXECUTABLE_FOLDERS)]
WITH_MODULES = [p for p in PACKAGES if (ROOT / p / "src" / p / "__init__.py").is_file()]
SYSTEM_PATH = "/usr/sbin:/usr/bin:/sbin:/bin"
"""A fresh shell's PATH: no .venv, no other Python before Debian's."""


@dataclass(frozen=True)
class InstallSpace:
    prefix: Path
    env: dict[str, str]
    """The environment of a fresh shell after ``source <prefix>/setup.bash``."""
    home: Path
    """The shell's home and ROS_HOME, and the working folder of its commands."""

    def run(self, *command: str, timeout: float = 300) -> subprocess.CompletedProcess:
        return subprocess.run(
            command, env=self.env, cwd=self.home, capture_output=True, text=True, timeout=timeout
        )


@pytest.fixture(scope="module")
def install_space(tmp_path_factory) -> InstallSpace:
    base = tmp_path_factory.mktemp("install_space")
    prefix, home = base / "install", base / "home"
    home.mkdir()
    fresh = {"HOME": str(home), "PATH": SYSTEM_PATH, "LANG": "C.UTF-8"}
    assert PYTHON.is_file(), f"no {PYTHON}: run tools/setup.sh"
    log = base / "build.log"
    catkin_make = [
        "catkin_make",
        "--source",
        str(ROOT),
        "--directory",
        str(base),
        f"-DCMAKE_INSTALL_PREFIX={prefix}",
        f"-DPYTHON_EXECUTABLE={PYTHON}",
        "-DCATKIN_ENABLE_TESTING=OFF",
        "-DCMAKE_BUILD_TYPE=Release",
    ]
    with log.open("w") as stream:
        # Configure only (the make target that checks the build system), reuse the
        # objects that are up to date in build/, then build and install.
        for target in ("cmake_check_build_system", "install"):
            build = subprocess.run(
                [*catkin_make, target],
                env=fresh,
                cwd=base,
                stdout=stream,
                stderr=subprocess.STDOUT,
                timeout=3600,
            )
            if build.returncode != 0:
                break
            if target == "cmake_check_build_system":
                stream.write(f"reused {reuse_objects(ROOT / 'build', base / 'build')} objects\n")
                stream.flush()
    assert build.returncode == 0, "catkin_make install failed:\n" + "".join(
        log.read_text().splitlines(keepends=True)[-40:]
    )
    sourced = subprocess.run(
        ["bash", "-c", f'source "{prefix}/setup.bash" && env -0'],
        env=fresh,
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    env = dict(line.split("=", 1) for line in sourced.split("\0") if line)
    env.update(ROS_HOME=str(home / ".ros"), MPLBACKEND="Agg")
    return InstallSpace(prefix, env, home)


def reuse_objects(built: Path, fresh: Path) -> int:
    """Copies into the configured tree fresh the objects of the tree built that it would
    compile alike: the same flags.make (its own folder aside) and each object newer than
    every file its .o.d names. Returns how many were copied (0 when build/ is absent)."""
    copied = 0
    for flags in sorted(fresh.glob("*/CMakeFiles/*.dir/flags.make")):
        folder = flags.parent.relative_to(fresh)
        theirs = built / folder / "flags.make"
        wanted = flags.read_text().replace(str(fresh.parent), str(ROOT))
        if not theirs.is_file() or theirs.read_text() != wanted:
            continue
        for obj in sorted((built / folder).rglob("*.o")):
            if up_to_date(obj):
                target = fresh / obj.relative_to(built)
                target.parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(obj, target)  # a new mtime: newer than flags.make
                copied += 1
    return copied


def up_to_date(obj: Path) -> bool:
    """Whether the object is newer than every file its depfile (obj.d, from -MD) names."""
    depfile = obj.with_name(obj.name + ".d")
    if not depfile.is_file():
        return False
    _target, _, depends = depfile.read_text().replace("\\\n", " ").partition(":")
    built = obj.stat().st_mtime
    for name in depends.split():
        path = Path(name)
        if not path.is_absolute() or not path.is_file() or path.stat().st_mtime > built:
            return False
    return True


def source_files(package: str, folder: str):
    """(path relative to the folder, path) of a package folder's files."""
    for path in sorted((ROOT / package / folder).rglob("*")):
        if path.is_file() and "__pycache__" not in path.parts:
            yield path.relative_to(ROOT / package / folder), path


def test_the_install_space_alone_is_on_the_paths_of_the_shell(install_space):
    for variable in ("ROS_PACKAGE_PATH", "PYTHONPATH", "CMAKE_PREFIX_PATH", "LD_LIBRARY_PATH"):
        entries = install_space.env.get(variable, "").split(os.pathsep)
        assert not [entry for entry in entries if entry.startswith(str(ROOT))], variable
    for package in PACKAGES:
        if "<metapackage/>" in (ROOT / package / "package.xml").read_text():
            continue  # rospack finds no metapackage, not even in the source space
        found = install_space.run("rospack", "find", package)
        assert found.stdout.strip() == str(install_space.prefix / "share" / package), found


@pytest.mark.parametrize("package", PACKAGES)
def test_every_data_file_of_a_package_is_installed_in_its_share_folder(install_space, package):
    share = install_space.prefix / "share" / package
    folders = [
        path.name
        for path in (ROOT / package).iterdir()
        if path.is_dir() and path.name not in CODE_FOLDERS
    ]
    missing = [
        f"{package}/{folder}/{relative}"
        for folder in folders
        for relative, _path in source_files(package, folder)
        if not (share / folder / relative).is_file()
    ]
    assert (share / "package.xml").is_file()
    assert not missing, f"not installed in {share}: {missing}"


@pytest.mark.parametrize("package", WITH_EXECUTABLES)
def test_every_node_and_script_is_installed_to_run_on_the_interpreter_of_the_build(
    install_space, package
):
    bin_dir = install_space.prefix / "lib" / package
    for folder in EXECUTABLE_FOLDERS:
        for relative, _path in source_files(package, folder):
            installed = bin_dir / relative
            assert installed.is_file(), f"{package}/{folder}/{relative} is not installed"
            assert os.access(installed, os.X_OK), f"{installed} is not executable"
            first = installed.read_text().splitlines()[0]
            assert first == f"#!{PYTHON}", f"{installed} starts with {first!r}"


@pytest.mark.parametrize("package", WITH_MODULES)
def test_every_module_of_a_package_imports_from_the_install_space(install_space, package):
    modules = [
        ".".join(relative.with_suffix("").parts).removesuffix(".__init__")
        for relative, path in source_files(package, "src")
        if path.suffix == ".py"
    ]
    script = (
        "import importlib, json, sys\n"
        "print(json.dumps({m: importlib.import_module(m).__file__ for m in sys.argv[1:]}))"
    )
    imported = install_space.run(str(PYTHON), "-c", script, *modules)
    assert imported.returncode == 0, imported.stderr
    python_dir = install_space.prefix / "lib" / "python3" / "dist-packages"
    elsewhere = {
        module: file
        for module, file in json.loads(imported.stdout).items()
        if not Path(file).is_relative_to(python_dir)
    }
    assert not elsewhere, f"imported from outside {python_dir}: {elsewhere}"


LOOKUPS = """
import json
from en_behavior.storage.migrations import migrations_directory
from en_sim.config import DATA_DIR, DEFAULTS_FILE
from rs_behavior_recovery.symbolic.files import CONFIG_DIR
from rs_exp.reward import DEFAULT_PATH
from rs_exp.scenario import SCENARIO_DIR
from rs_speech.config import CONFIG
print(json.dumps([str(p) for p in (migrations_directory(), DATA_DIR, DEFAULTS_FILE, CONFIG_DIR,
                                   DEFAULT_PATH, SCENARIO_DIR, CONFIG)]))
"""


def test_the_data_files_are_found_in_share_and_generated_data_goes_to_the_working_folder(
    install_space,
):
    found = install_space.run(str(PYTHON), "-c", LOOKUPS)
    assert found.returncode == 0, found.stderr
    share = install_space.prefix / "share"
    for path in map(Path, json.loads(found.stdout)):
        assert path.is_relative_to(share) and path.exists(), path
    root = install_space.run(
        str(PYTHON), "-c", "from rs_exp import workspace; print(workspace.workspace_root())"
    )
    assert root.stdout.strip() == str(install_space.home), root.stderr


def test_run_experiment_from_the_install_space_draws_the_curves_of_the_source_space(
    install_space, tmp_path
):
    argv = ["--scenario", "scenario2", "--exploration", "egreedy", "ie", "--runs", "20"]
    argv += ["--attempts", "40", "--seed", "3", "--jobs", "1", "--no-progress"]
    installed = install_space.run("rosrun", "rs_exp", "run_experiment", *argv, "--out", "out")
    assert installed.returncode == 0, installed.stderr
    assert experiment.main([*argv, "--out", str(tmp_path)]) == 0
    written = sorted(path.name for path in tmp_path.glob("*.csv"))
    assert "summary.csv" in written and "scenario2__ground_truth-ie.csv" in written
    for name in written:
        assert (install_space.home / "out" / name).read_text() == (tmp_path / name).read_text()
    assert (install_space.home / "out" / "curves.png").stat().st_size > 0


def test_arena_launch_from_the_install_space_runs_rita_and_the_brain_through_their_attempts(
    install_space,
):
    record = install_space.home / "arena.jsonl"
    run = live_demo.run_demo(seed=1, attempts=3, record=record, timeout=600, env=install_space.env)
    assert [attempt["attempt"] for attempt in run.attempts] == [1, 2, 3]
    # The world (rita_sim) carried out each solution the brain chose.
    assert all(attempt["chosen"] == attempt["solution"] for attempt in run.attempts)
