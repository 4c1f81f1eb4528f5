"""The report's layout: one opening screen (the share of the oracle and each thesis claim
against ours), the figures, and the long tables (stage times, targets, metrics) at the end;
and the stage times of the main job as the report reads them."""

import csv
import os
import subprocess
import sys
import time

from rs_exp.figures import figure
from rs_exp.report import SECTIONS, render_report
from rs_exp.results_io import SUMMARY_COLUMNS, update_metrics
from rs_exp.stages import StageClock, stage_table


def _write_summary(path, finals):
    with open(path, "w", newline="") as stream:
        writer = csv.DictWriter(stream, SUMMARY_COLUMNS)
        writer.writeheader()
        for (key, scenario, method), final in finals.items():
            writer.writerow(
                {
                    "figure": key,
                    "scenario": scenario,
                    "method": method,
                    "final_mean": final,
                    "auc": 0.5,
                    "runs": 10,
                    "attempts": 200,
                }
            )


def test_the_report_opens_with_each_thesis_claim_and_ends_with_the_metrics(tmp_path):
    claims = figure("fig4.1").claims
    agreeing, disagreeing = claims[0], claims[1]
    _write_summary(
        tmp_path / "summary.csv",
        {
            ("fig4.1", agreeing.scenario, agreeing.method): (agreeing.low + agreeing.high) / 2,
            ("fig4.1", disagreeing.scenario, disagreeing.method): disagreeing.low - 0.1,
        },
    )
    (tmp_path / "oracle_share.png").write_bytes(b"png")
    clock = StageClock()
    clock.record_beside("demo", 2.0, 1.5)
    update_metrics(tmp_path / "metrics.csv", [("speech.clean.wer", "0.003", ""), *clock.rows()])

    report = render_report(tmp_path)
    opening, rest = report.split("## Figure 4.1", 1)
    assert "![oracle share](oracle_share.png)" in opening
    assert "claims against ours: 1 of 2 agree" in opening
    assert f"| {agreeing.thesis} | {(agreeing.low + agreeing.high) / 2:.3f} | yes |" in opening
    assert f"| **{disagreeing.low - 0.1:.3f}** | **no** |" in opening
    assert "## Metrics" not in opening
    # The long tables come last, the stage times before the metrics.
    assert rest.index("## Stages of the main job") < rest.index("## Metrics")
    assert "| demo | 2.0 | 1.5 |" in rest
    assert rest.rstrip().endswith("| reproduce.stage_demo.cpu_s | 1.50 | s |")


def test_a_report_section_is_one_entry_of_the_section_list(tmp_path):
    assert all(callable(section) for section in SECTIONS)
    assert render_report(tmp_path).startswith("# Reproduction report")


def test_a_stage_is_timed_in_wall_and_cpu_seconds_and_read_back_in_order():
    clock = StageClock()
    with clock.stage("busy"):
        until = time.process_time() + 0.2
        while time.process_time() < until:
            pass
    with clock.stage("idle"):
        time.sleep(0.2)
    wall, cpu = clock.times["busy"]
    assert cpu >= 0.2 and wall >= 0.2
    wall, cpu = clock.times["idle"]
    assert wall >= 0.2 and cpu < 0.1
    table = stage_table({name: value for name, value, _ in clock.rows()})
    assert [stage for stage, _, _ in table] == ["busy", "idle"]


def test_a_stage_beside_the_others_keeps_its_cpu_time_out_of_theirs():
    clock = StageClock()
    busy = "import time\nt = time.process_time() + 0.3\nwhile time.process_time() < t: pass"
    with clock.stage("figure"):
        child = subprocess.Popen([sys.executable, "-c", busy])
        _, _, usage = os.wait4(child.pid, 0)
        child.returncode = 0
        clock.record_beside("demo", 1.0, usage.ru_utime + usage.ru_stime)
    assert clock.times["demo"][1] >= 0.3
    assert clock.times["figure"][1] < 0.2  # the child's time reached the parent meanwhile
