"""Each package.xml tells the truth about what its package uses, and tools/dependencies.txt
names everything those uses take from the machine.

A package's uses are read from its code: Python imports in src/, nodes/, scripts/ and test/,
C++ includes, launch files, catkin's CMake components and literal subprocess commands. Each
is mapped to the key a package.xml declares it by (a workspace package is its own key; the
rest through the table) and compared with the package.xml in both directions. A package
imports only the layers below it (LAYERS): an import of a higher one fails, naming both
packages and the file and line.
"""

import ast
import re
import shlex
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TABLE = ROOT / "tools" / "dependencies.txt"
PACKAGES = (
    "rs_util",
    "rs_msgs",
    "en_description",
    "rs_behavior_recovery",
    "rs_symbol_grounding",
    "rs_speech",
    "en_nav",
    "en_behavior",
    "en_sim",
    "rs_exp",
)
# The layer order: a package may use those of lower layers only (same layer: declared).
LAYERS = (
    ("rs_util",),
    ("rs_msgs", "en_description"),
    ("rs_behavior_recovery", "rs_symbol_grounding"),
    ("rs_speech", "en_nav"),
    ("en_behavior",),
    ("en_sim",),
    ("rs_exp",),
)
LAYER = {package: level for level, layer in enumerate(LAYERS) for package in layer}
# An import of a higher layer cannot be declared (catkin would see a cycle), so none is
# allowed: not in tests, not inside a function.
# Modules loaded by name, never imported: SQLAlchemy loads the PostgreSQL driver named in a
# postgresql+psycopg2 URL. Such a module counts as used where its name appears in the code.
LOADED_BY_NAME = ("psycopg2",)
# Declared although no code names them: catkin, the build tool of every package, and a
# message package's convention: message_generation (found by its CMakeLists) builds the
# messages, message_runtime lets the packages that use them import the generated modules.
CONVENTIONS = {("buildtool_depend", "catkin")}
MESSAGE_CONVENTIONS = {"rs_msgs": {("exec_depend", "message_runtime")}}
# What a use in each scope may be declared as.
SATISFIES = {
    "exec": {"depend", "exec_depend"},
    "test": {"depend", "exec_depend", "test_depend"},
    "build": {"depend", "build_depend"},
}
DECLARATIONS = (
    "buildtool_depend",
    "build_export_depend",
    *sorted(set().union(*SATISFIES.values())),
)
# A package's data files found by name (rs_util.files): a use of that package.
PACKAGE_FILES = re.compile(r"""\bpackage_(?:path|dir)\(\s*["']([a-z_]+)["']""")
FOLDER_SCOPE = dict(
    src="exec", nodes="exec", scripts="exec", launch="exec", include="build", test="test"
)


def read_table(path=TABLE):
    """The rows (kind, name, provider, key) of the table."""
    rows = []
    for line in path.read_text().splitlines():
        fields = line.split("#", 1)[0].split()
        if fields:
            assert len(fields) == 4, f"{path.name}: a row has four fields: {line!r}"
            rows.append(tuple(fields))
    return rows


def python_files(package):
    """(folder, path) of every Python file of the code: *.py and python-shebang scripts."""
    for folder in ("src", "nodes", "scripts", "test"):
        for path in sorted((ROOT / package / folder).rglob("*")):
            if not path.is_file() or "__pycache__" in path.parts or path.name == "setup.py":
                continue
            if path.suffix == ".py" or (
                not path.suffix and re.match(r"#!.*python", path.read_text(errors="replace"))
            ):
                yield folder, path


def imported_modules(tree):
    """(top-level module, line) of imports anywhere in the tree, importorskip's strings too."""
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from ((alias.name.split(".")[0], node.lineno) for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0:
            yield node.module.split(".")[0], node.lineno
        elif (
            isinstance(node, ast.Call)
            and getattr(node.func, "attr", None) == "importorskip"
            and node.args
            and isinstance(node.args[0], ast.Constant)
        ):
            yield node.args[0].value.split(".")[0], node.lineno


def commands(tree):
    """(program, line) of subprocess calls whose command list starts with a literal."""
    lists = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign) and isinstance(node.value, ast.List | ast.Tuple):
            lists.update(
                (target.id, node.value) for target in node.targets if isinstance(target, ast.Name)
            )
    for node in ast.walk(tree):
        if not (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)):
            continue
        owner = node.func.value
        if not (isinstance(owner, ast.Name) and owner.id == "subprocess" and node.args):
            continue
        command = node.args[0]
        command = lists.get(command.id, command) if isinstance(command, ast.Name) else command
        if isinstance(command, ast.List | ast.Tuple) and command.elts:
            first = command.elts[0]
            if isinstance(first, ast.Constant) and isinstance(first.value, str):
                yield first.value, node.lineno


def python_uses(package):
    """("py" or "exe", name, scope, place) of the imports and commands of the Python code."""
    for folder, path in python_files(package):
        place, text = path.relative_to(ROOT / package), path.read_text()
        tree, scope = ast.parse(text), FOLDER_SCOPE[folder]
        helpers = {sibling.stem for sibling in path.parent.glob("*.py")}
        for module, line in imported_modules(tree):
            if module not in sys.stdlib_module_names and module not in helpers:
                yield "py", module, scope, f"{place}:{line}"
        for program, line in commands(tree):
            yield "exe", program, scope, f"{place}:{line}"
        for match in PACKAGE_FILES.finditer(text):
            line = text.count("\n", 0, match.start()) + 1
            yield "ros", match[1], scope, f"{place}:{line}"
        for module in LOADED_BY_NAME:
            lines = [n for n, source in enumerate(text.splitlines(), 1) if module in source]
            if lines:
                yield "py", module, scope, f"{place}:{lines[0]}"


def header_uses(package):
    """("hdr", first folder, scope, place) of the C++ includes."""
    for folder in ("include", "src", "test"):
        for path in sorted((ROOT / package / folder).rglob("*")):
            if path.suffix not in (".cpp", ".hpp", ".h"):
                continue
            for line, source in enumerate(path.read_text().splitlines(), 1):
                header = re.match(r"\s*#\s*include\s*<([^>]+)>", source)
                # A name without a folder (<vector>, <cmath>): the C++ and C standard libraries.
                if header and "/" in header[1]:
                    scope = "test" if folder == "test" else "build"
                    yield (
                        "hdr",
                        header[1].split("/")[0],
                        scope,
                        f"{path.relative_to(ROOT / package)}:{line}",
                    )


def ros_uses(package):
    """("ros", package name, scope, place) of launch files and catkin's CMake components."""
    where = ROOT / package
    for path in sorted([*(where / "launch").glob("*.launch"), *(where / "test").glob("*.test")]):
        for line, source in enumerate(path.read_text().splitlines(), 1):
            for name in re.findall(r'\bpkg="([^"]+)"|\$\(find ([^)\s]+)\)', source):
                place = f"{path.relative_to(where)}:{line}"
                yield "ros", "".join(name), FOLDER_SCOPE[path.parent.name], place
    cmake = (where / "CMakeLists.txt").read_text()
    catkin = re.search(r"find_package\(\s*catkin\s+REQUIRED\s+COMPONENTS\s+([^)]*)\)", cmake)
    for component in catkin[1].split() if catkin else ():
        yield "ros", component, "build", "CMakeLists.txt"


def uses(package):
    """(kind, name, scope, place) of everything the package uses but its own code."""
    found = [*python_uses(package), *header_uses(package), *ros_uses(package)]
    return [use for use in found if use[1] != package]


def keys_of(rows):
    """{(kind, name): key}: a py row by its module, a hdr row by its first folder."""
    keys = {}
    for kind, name, _provider, key in rows:
        keys[kind, name.split("/")[0] if kind == "hdr" else name] = key
    return keys


def declared(package):
    """{(tag, key)} of the package.xml."""
    manifest = ET.parse(ROOT / package / "package.xml").getroot()
    assert manifest.get("format") == "2", f"{package}/package.xml is not format 2"
    return {(tag, element.text.strip()) for tag in DECLARATIONS for element in manifest.iter(tag)}


def check(package, table=TABLE):
    """(problems, upward imports) of one package against its package.xml and the table."""
    rows = read_table(table)
    keys = keys_of(rows)
    table_keys = {row[3] for row in rows} - {"-"}
    problems, upward, needed = [], [], {}
    for kind, name, scope, place in uses(package):
        if name in LAYER:
            if LAYER[name] > LAYER[package]:
                upward.append(f"{package} imports {name}, a layer above it ({package}/{place})")
                continue
            key = name
        elif kind == "ros":
            key = name if name in table_keys else None
        else:
            key = keys.get((kind, name))
        if key is None:
            verb = {"py": "imports", "hdr": "includes", "exe": "runs", "ros": "uses"}[kind]
            problems.append(
                f"{package} {verb} {name} ({package}/{place}), which tools/dependencies.txt"
                " does not name: setup would not install it"
            )
        elif key != "-":
            needed.setdefault(key, {}).setdefault(scope, place)
    have = declared(package)
    for key, scopes in sorted(needed.items()):
        if "exec" in scopes:
            scopes.pop("test", None)  # what runs is there for the tests too
        for scope, place in scopes.items():
            if any((tag, key) in have for tag in SATISFIES[scope]):
                continue
            tags = " or ".join(sorted(SATISFIES[scope]))
            problems.append(f"{package}: missing {tags} {key} (used by {package}/{place})")
    used = set(needed)
    exempt = CONVENTIONS | MESSAGE_CONVENTIONS.get(package, set())
    for tag, key in sorted(have - exempt):
        if key not in used:
            problems.append(f"{package}: unused {tag} {key} (nothing in the package uses it)")
    return problems, upward


@pytest.mark.parametrize("package", PACKAGES)
def test_each_package_xml_declares_what_its_package_uses_and_nothing_more(package):
    problems, _upward = check(package)
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("package", PACKAGES)
def test_a_package_imports_only_the_layers_below_it(package):
    _problems, upward = check(package)
    assert not upward, "\n".join(upward)


def test_an_upward_import_inside_a_function_fails_naming_the_packages_and_the_line(
    tmp_path, monkeypatch
):
    for name in ("package.xml", "CMakeLists.txt"):
        (tmp_path / "rs_util" / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / "rs_util" / name).write_text((ROOT / "rs_util" / name).read_text())
    module = tmp_path / "rs_util" / "src" / "rs_util" / "late.py"
    module.parent.mkdir(parents=True)
    module.write_text('"""A late import."""\n\n\ndef rewards():\n    import rs_exp.reward\n')
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    _problems, upward = check("rs_util")
    assert upward == ["rs_util imports rs_exp, a layer above it (rs_util/src/rs_util/late.py:5)"]


def test_the_metapackage_runs_exactly_the_packages_of_the_workspace():
    assert declared("rs_stack") == {("buildtool_depend", "catkin")} | {
        ("exec_depend", package) for package in PACKAGES
    }


def test_a_module_missing_from_the_table_fails_naming_the_package_and_the_module(tmp_path):
    table = tmp_path / "dependencies.txt"
    lines = TABLE.read_text().splitlines(keepends=True)
    table.write_text("".join(line for line in lines if not line.startswith("py    std_srvs ")))
    assert len(read_table(table)) == len(read_table()) - 1
    problems, _upward = check("en_sim", table)
    place = "src/en_sim/live/rita_sim_node.py:"
    unnamed = "which tools/dependencies.txt does not name: setup would not install it"
    assert any(
        problem.startswith(f"en_sim imports std_srvs (en_sim/{place}") and problem.endswith(unnamed)
        for problem in problems
    ), "\n".join(problems)


def test_every_row_of_the_table_names_a_key_and_an_installed_provider():
    rows = read_table()
    assert {row[0] for row in rows} <= {"deb", "exe", "py", "hdr"}
    assert not [row for row in rows if row[0] in ("py", "hdr") and row[3] == "-"], "rows no key"
    debian = sorted({row[2] for row in rows} - {"pip"})
    status = subprocess.run(
        ["dpkg-query", "-W", "-f=${Package} ${db:Status-Status}\n", *debian],
        capture_output=True,
        text=True,
        check=False,
    ).stdout
    installed = {line.split()[0] for line in status.splitlines() if line.endswith(" installed")}
    assert not set(debian) - installed, f"not installed: {sorted(set(debian) - installed)}"
    requirements = {
        re.split(r"[<>=!~;\[\s]", line, maxsplit=1)[0].lower().replace("_", "-")
        for line in (ROOT / "requirements.txt").read_text().splitlines()
        if line.strip() and not line.startswith("#")
    }
    pip = {row[1].lower().replace("_", "-") for row in rows if row[2] == "pip"}
    assert not pip - requirements, f"pip, not in requirements.txt: {sorted(pip - requirements)}"


def test_every_command_of_the_readme_is_an_executable_of_the_table():
    executables = {row[1] for row in read_table() if row[0] == "exe"}
    blocks = re.findall(r"```sh\n(.*?)```", (ROOT / "README.md").read_text(), re.S)
    unnamed = []
    for line in "".join(blocks).splitlines():
        words = shlex.split(line, comments=True)
        while words and re.match(r"\w+=", words[0]):
            words.pop(0)
        if words and words[0] not in ("source", ".") and not words[0].startswith("tools/"):
            if words[0] not in executables:
                unnamed.append(line)
    assert not unnamed, "README commands without an exe row:\n" + "\n".join(unnamed)
