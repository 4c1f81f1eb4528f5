"""tools/test_results.py fails the runs that rostest and pytest would let pass.

The rostests here are real: rostest runs the launch files in fixtures/ with their own master.
"""

import os
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TOOL = ROOT / "tools" / "test_results.py"
FIXTURES = Path(__file__).resolve().parent / "fixtures"


def run_rostest(launch: Path, results: Path) -> tuple[int, Path]:
    """rostest on a fixture as tools/test.sh runs it; its exit code and its log."""
    env = dict(os.environ)
    # rostest finds the fixture nodes in the "tests" folder by its manifest.xml.
    env["ROS_PACKAGE_PATH"] = os.pathsep.join(
        p for p in (str(ROOT), env.get("ROS_PACKAGE_PATH", "")) if p
    )
    log = results / f"{launch.stem}.log"
    with log.open("w") as out:
        run = subprocess.run(
            [
                "rostest",
                f"--results-base-dir={results / 'rostest'}",
                f"--results-filename={launch.stem}.xml",
                str(launch),
            ],
            stdout=out,
            stderr=subprocess.STDOUT,
            env=env,
            timeout=120,
            check=False,
        )
    return run.returncode, log


def verdict(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, str(TOOL), *args], capture_output=True, text=True, timeout=60
    )


def test_a_rostest_whose_required_node_dies_at_import_is_a_failure(tmp_path):
    _, log = run_rostest(FIXTURES / "required_node_dies.xml", tmp_path)
    assert "ModuleNotFoundError" in log.read_text()
    run = verdict("rostest", "required_node_dies", str(log), str(tmp_path))
    assert run.returncode == 1
    assert "required node dies_at_import-1 died (exit code 1)" in run.stdout
    summary = verdict("summary", str(tmp_path))
    assert summary.returncode == 1
    assert "0 passed" in summary.stdout


def test_a_rostest_that_reports_success_with_no_test_is_a_failure(tmp_path):
    code, log = run_rostest(FIXTURES / "runs_no_test.xml", tmp_path)
    assert code == 0, "rostest itself calls this run a success"
    assert "RESULT: SUCCESS" in log.read_text()
    # Without the verdict, rostest's wrapper test case would be counted as a pass.
    assert verdict("summary", str(tmp_path)).returncode == 1
    run = verdict("rostest", "runs_no_test", str(log), str(tmp_path))
    assert run.returncode == 1
    assert "rostest ran no test" in run.stdout
    assert "0 passed, 1 failed" in verdict("summary", str(tmp_path)).stdout


def test_a_rostest_whose_tests_pass_is_counted_by_its_test_cases(tmp_path):
    log = tmp_path / "ok.log"
    log.write_text("SUMMARY\n * RESULT: SUCCESS\n * TESTS: 3\n * ERRORS: 0\n * FAILURES: 0\n")
    assert verdict("rostest", "ok", str(log), str(tmp_path)).returncode == 0
    assert not (tmp_path / "verdicts").exists()


def test_a_required_node_that_ends_cleanly_under_the_tests_is_a_failure(tmp_path):
    log = tmp_path / "ends.log"
    log.write_text(
        "REQUIRED process [brain-3] has died!\nprocess has finished cleanly\n"
        "SUMMARY\n * RESULT: SUCCESS\n * TESTS: 2\n * ERRORS: 0\n * FAILURES: 0\n"
    )
    run = verdict("rostest", "ends", str(log), str(tmp_path))
    assert run.returncode == 1
    assert "required node brain-3 ended cleanly during the tests" in run.stdout


def test_a_pytest_run_that_collects_nothing_is_a_failure(tmp_path):
    (tmp_path / "test_empty.py").write_text('"""No test here."""\n')
    junit = tmp_path / "out" / "pytest.xml"
    run = subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "-q",
            "-p",
            "no:cacheprovider",
            str(tmp_path),
            f"--junitxml={junit}",
        ],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
        check=False,
    )
    assert run.returncode == pytest.ExitCode.NO_TESTS_COLLECTED
    judged = verdict("junit", "pytest", str(junit), str(tmp_path / "out"))
    assert judged.returncode == 1
    assert "no test ran" in judged.stdout
    assert "0 passed, 1 failed" in verdict("summary", str(tmp_path / "out")).stdout


def test_a_missing_junit_file_is_a_failure(tmp_path):
    run = verdict("junit", "gtest", str(tmp_path / "absent.xml"), str(tmp_path))
    assert run.returncode == 1
    assert "no junit file" in run.stdout


def test_a_wrong_call_prints_the_usage_and_exits_2():
    run = verdict("rostest", "only-a-name")
    assert run.returncode == 2
    assert "usage:" in run.stderr


def test_the_slowest_cases_of_every_runner_are_listed_slowest_first(tmp_path):
    (tmp_path / "rostest" / "pkg").mkdir(parents=True)
    (tmp_path / "pytest.xml").write_text(
        '<testsuite><testcase classname="a" name="quick" time="0.5"/>'
        '<testcase classname="a" name="slow" time="12.25"/></testsuite>'
    )
    (tmp_path / "rostest" / "pkg" / "rosunit-x.xml").write_text(
        '<testsuite><testcase classname="b" name="middle" time="3"/>'
        '<testcase classname="b" name="untimed"/></testsuite>'
    )
    run = verdict("slowest", str(tmp_path), "2")
    assert run.returncode == 0
    lines = run.stdout.splitlines()
    assert lines[0] == "the 2 slowest test cases:"
    assert lines[1].split() == ["12.2", "s", "pytest.xml:", "a::slow"]
    assert lines[2].split() == ["3.0", "s", "rostest/pkg/rosunit-x.xml:", "b::middle"]
    assert len(lines) == 3


def test_a_count_that_is_not_a_number_is_refused_in_one_line(tmp_path):
    run = verdict("slowest", str(tmp_path), "many")
    assert run.returncode == 2
    assert run.stderr.strip() == "slowest: the count must be a whole number, not 'many'"


def test_a_run_not_started_is_counted_skipped_with_its_reason(tmp_path):
    (tmp_path / "pytest.xml").write_text(
        '<testsuite><testcase classname="a" name="t"/></testsuite>'
    )
    run = verdict("skipped", "real_camera_bag", 'no data/mOSD <"&"> here', str(tmp_path))
    assert run.returncode == 0
    assert run.stdout.strip() == 'real_camera_bag: skipped: no data/mOSD <"&"> here'
    written = ET.parse(tmp_path / "verdicts" / "real_camera_bag.xml").getroot()
    assert written.find("testcase/skipped").get("message") == 'no data/mOSD <"&"> here'
    summary = verdict("summary", str(tmp_path))
    assert summary.returncode == 0
    assert summary.stdout.strip() == "tests: 1 passed, 0 failed, 1 skipped"
