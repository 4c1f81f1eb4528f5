#!/usr/bin/python3
"""The verdicts of tools/test.sh over the junit files its runners write.

A runner that says it passed is not believed alone: a rostest whose REQUIRED node died, or
that ran no test, and a pytest or gtest run that wrote no test case, are failures. Each such
verdict is written as a junit file of its own, so that the closing line counts it.

    test_results.py rostest NAME LOG RESULTS   # after `rostest --results-base-dir=RESULTS/rostest
                                               #   --results-filename=NAME.xml ... >LOG 2>&1`
    test_results.py junit NAME JUNIT RESULTS   # after `pytest --junitxml=JUNIT`, a gtest
    test_results.py skipped NAME WHY RESULTS   # a run not started, e.g. without its data
    test_results.py summary RESULTS            # "tests: N passed, N failed, N skipped"
    test_results.py slowest RESULTS [N]        # the N (20) slowest test cases, slowest first

The verdict commands exit 1 when they wrote a failure; summary exits 1 when anything failed
or nothing passed.
"""

from __future__ import annotations

import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path
from xml.sax.saxutils import quoteattr

# roslaunch's words when a node with required="true" exits, whatever its status; the line
# after tells "process has died [pid P, exit code N, ..." from "process has finished cleanly".
# Either way the launch shuts down under the tests, so either fails the run.
REQUIRED_DIED = re.compile(r"REQUIRED process \[([^\]]+)\] has died")
HOW = re.compile(r"!?\s*process has (?:died \[pid \d+, exit code (-?\d+)|(finished cleanly))")
# rostest's summary of the test nodes' own results (rosunit files), not of its wrappers.
TESTS_RUN = re.compile(r"\* TESTS: (\d+)")
# Where rostest says it logged the run; read up to this many characters of each file.
ROSTEST_LOG = re.compile(r"rostest log file is in (\S+\.log)")
MAX_LOG_CHARS = 16 * 1024 * 1024
# rostest's wrapper test case of each <test> node; it passes when the node wrote any result.
ROSTEST_WRAPPER = "rostest.runner.RosTest"


def rostest_problems(log: str) -> list[str]:
    """Why a rostest run must count as failed, whatever its RESULT line says."""
    ended: dict[str, str] = {}
    for match in REQUIRED_DIED.finditer(log):
        how = HOW.match(log, match.end())
        if how and how.group(2):
            said = "ended cleanly during the tests"
        elif how:
            said = f"died (exit code {how.group(1)})"
        else:
            said = "died"
        if ended.get(match.group(1), "died") == "died":
            ended[match.group(1)] = said
    problems = [f"required node {name} {said}" for name, said in ended.items()]
    counts = TESTS_RUN.findall(log)
    if not counts:
        problems.append("rostest printed no summary")
    elif int(counts[-1]) == 0:
        problems.append("rostest ran no test")
    return problems


def junit_problems(junit: Path) -> list[str]:
    """Why a runner's run must count as failed although it may have exited 0."""
    try:
        root = ET.parse(junit).getroot()
    except FileNotFoundError:
        return [f"no junit file {junit}"]
    except (OSError, ET.ParseError) as error:
        return [f"unreadable junit file {junit} ({error})"]
    if root.find(".//testcase") is None:
        return ["no test ran"]
    return []


def write_verdict(results: Path, name: str, problems: list[str]) -> None:
    """One failing test case per problem, in results/verdicts/NAME.xml."""
    folder = results / "verdicts"
    folder.mkdir(parents=True, exist_ok=True)
    cases = "".join(
        f'<testcase classname="verdict" name={quoteattr(name)}>'
        f"<failure message={quoteattr(problem)}/></testcase>"
        for problem in problems
    )
    (folder / f"{name}.xml").write_text(
        f'<?xml version="1.0" encoding="utf-8"?><testsuite name="verdicts">{cases}</testsuite>\n'
    )


def write_skipped(results: Path, name: str, why: str) -> None:
    """One skipped test case, in results/verdicts/NAME.xml: a run not started, and why."""
    folder = results / "verdicts"
    folder.mkdir(parents=True, exist_ok=True)
    case = (
        f'<testcase classname="verdict" name={quoteattr(name)}>'
        f"<skipped message={quoteattr(why)}/></testcase>"
    )
    (folder / f"{name}.xml").write_text(
        f'<?xml version="1.0" encoding="utf-8"?><testsuite name="verdicts">{case}</testsuite>\n'
    )


def summary(results: Path) -> tuple[int, int, int]:
    """Passed, failed and skipped test cases over every junit file below results."""
    passed = failed = skipped = 0
    for path in sorted(results.rglob("*.xml")):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as error:
            print(f"unreadable test result {path}: {error}")
            failed += 1
            continue
        for case in root.iter("testcase"):
            broken = case.find("failure") is not None or case.find("error") is not None
            if broken:
                failed += 1
            elif case.get("classname") == ROSTEST_WRAPPER:
                continue  # the node's own test cases are counted from its rosunit file
            elif case.find("skipped") is not None:
                skipped += 1
            else:
                passed += 1
    return passed, failed, skipped


def slowest(results: Path, count: int) -> list[tuple[float, str]]:
    """The count slowest test cases below results: (seconds, "file: class::name")."""
    cases: list[tuple[float, str]] = []
    for path in sorted(results.rglob("*.xml")):
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError:
            continue  # summary names it
        for case in root.iter("testcase"):
            try:
                seconds = float(case.get("time", "0"))
            except ValueError:
                continue
            name = f"{case.get('classname', '')}::{case.get('name', '')}"
            cases.append((seconds, f"{path.relative_to(results)}: {name}"))
    cases.sort(key=lambda case: (-case[0], case[1]))
    return cases[:count]


def main(argv: list[str]) -> int:
    usage = __doc__.split("\n\n")[2]
    if len(argv) == 2 and argv[0] == "summary":
        passed, failed, skipped = summary(Path(argv[1]))
        print(f"tests: {passed} passed, {failed} failed, {skipped} skipped")
        return 1 if failed or not passed else 0
    if len(argv) in (2, 3) and argv[0] == "slowest":
        if len(argv) == 3 and not argv[2].isdigit():
            print(f"slowest: the count must be a whole number, not {argv[2]!r}", file=sys.stderr)
            return 2
        cases = slowest(Path(argv[1]), int(argv[2]) if len(argv) == 3 else 20)
        print(f"the {len(cases)} slowest test cases:")
        for seconds, name in cases:
            print(f"{seconds:8.1f} s  {name}")
        return 0
    if len(argv) == 4 and argv[0] == "skipped":
        write_skipped(Path(argv[3]), argv[1], argv[2])
        print(f"{argv[1]}: skipped: {argv[2]}")
        return 0
    if len(argv) == 4 and argv[0] in ("rostest", "junit"):
        kind, name, source, results = argv[0], argv[1], Path(argv[2]), Path(argv[3])
        if kind == "rostest":
            try:
                log = source.read_text(errors="replace")
            except OSError as error:
                log = ""
                print(f"{name}: no rostest log {source} ({error.strerror})")
            # roslaunch's word on a dead node goes to rostest's own log file, and to the
            # wrapper's captured stderr when its capture was still open.
            extra = [Path(p) for p in ROSTEST_LOG.findall(log)]
            extra += sorted((results / "rostest").glob(f"*/rostest-{name}.xml"))
            for path in dict.fromkeys(extra):
                try:
                    with path.open(errors="replace") as file:
                        log += file.read(MAX_LOG_CHARS)
                except OSError:
                    pass
            problems = rostest_problems(log)
        else:
            problems = junit_problems(source)
        if problems:
            write_verdict(results, name, problems)
            print(f"{name}: failed: {'; '.join(problems)}")
            return 1
        return 0
    print(f"usage:\n{usage}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
