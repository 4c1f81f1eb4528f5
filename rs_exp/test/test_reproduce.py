"""The main job's contract: figures as data, the results files and their columns."""

import csv

from rs_exp import reproduce
from rs_exp.figures import FIGURES, figure
from rs_exp.methods import Method


def test_a_perceiving_method_is_the_symbolic_preset_with_perceived_symbols():
    method = Method.parse("symbolic/dynamic+sp")
    assert method.perceives and not Method.parse("symbolic/dynamic").perceives
    assert method.config() == Method.parse("symbolic/dynamic").config()
    assert method.name == "symbolic/dynamic+sp"


def test_the_figures_that_compare_recordings_say_so():
    assert not figure("fig4.1").needs_dataset
    assert figure("fig5.4").needs_dataset and not figure("fig5.4").needs_perception
    assert figure("fig6.3").needs_perception and figure("fig6.3").needs_dataset
    assert len({spec.key for spec in FIGURES}) == len(FIGURES)


def test_reproduce_writes_the_summary_metrics_and_report_of_a_figure(tmp_path):
    assert (
        reproduce.main(
            [
                "--out",
                str(tmp_path),
                "--figures",
                "fig4.1",
                "--runs",
                "20",
                "--no-progress",
                "--no-demo",
                "--no-speech",
            ]
        )
        == 0
    )
    with open(tmp_path / "summary.csv", newline="") as stream:
        rows = list(csv.DictReader(stream))
    assert list(rows[0]) == [
        "figure",
        "scenario",
        "method",
        "final_mean",
        "auc",
        "runs",
        "attempts",
    ]
    assert {(r["scenario"], r["method"]) for r in rows} == {
        (s, f"ground_truth/{m}")
        for s in ("scenario1", "scenario2", "scenario3")
        for m in ("naive25", "naive100", "egreedy", "ie")
    }
    with open(tmp_path / "metrics.csv", newline="") as stream:
        metrics = {r["name"]: r for r in csv.DictReader(stream)}
    assert metrics["scenario1.n_states"]["value"] == "4"
    # One figure is not the whole job: its time does not replace the whole job's.
    assert "reproduce.figures_wall_s" in metrics and "reproduce.wall_s" not in metrics
    # Every stage is timed, in wall and CPU seconds, and the report shows it.
    for stage in ("fig4.1", "share_and_report"):
        assert float(metrics[f"reproduce.stage_{stage}.wall_s"]["value"]) >= 0.0
        assert float(metrics[f"reproduce.stage_{stage}.cpu_s"]["value"]) >= 0.0
    # The share of the oracle may take under the rows' 10 ms; 20 runs of a figure do not.
    assert float(metrics["reproduce.stage_fig4.1.wall_s"]["value"]) > 0.0
    report = (tmp_path / "REPORT.md").read_text()
    assert "![fig4.1](fig4.1.png)" in report and (tmp_path / "fig4.1.png").stat().st_size > 0
    assert "| fig4.1 | " in report.split("## Stages of the main job")[1]


def test_the_report_checks_each_measurement_against_its_target(tmp_path):
    from rs_exp.report import render_report
    from rs_exp.results_io import update_metrics

    update_metrics(
        tmp_path / "metrics.csv",
        [
            ("perception.exact_match", "0.832", "rate"),
            ("perception.ms_per_frame", "120.5", "ms"),
            ("perception.benchmark_exact_match", "0.82", "rate"),
            ("perception.benchmark_exact_match_plain", "0.17", "rate"),
        ],
    )
    targets = render_report(tmp_path).split("## Measurements against their targets")[1]
    assert "| perception.exact_match | 0.832 | thesis 7.7: 0.71 | yes |" in targets
    assert (
        "| perception.ms_per_frame | 120.500 | one 640 x 480 frame, one core: at most "
        "33 ms | **no** |" in targets
    )
    assert (
        "| perception.benchmark_exact_match | 0.820 | at least the plain pipeline's | "
        "yes |" in targets
    )
    assert "non_symbolic.decision_ms" not in targets  # not measured: not listed


def test_the_report_shows_the_speech_round_trip_with_its_targets_and_confusions(tmp_path):
    from rs_exp.report import render_report
    from rs_exp.results_io import update_metrics

    speech = tmp_path / "speech"
    speech.mkdir()
    (speech / "round_trip.csv").write_text(
        "condition,split,said,heard,confidence,correct\n"
        "clean,held_out,push it,push it,0.2,1\nsnr10,held_out,push it,put it,0.1,0\n"
    )
    (speech / "confusions.csv").write_text("condition,said,heard,count\nsnr10,push,put,1\n")
    update_metrics(
        tmp_path / "metrics.csv",
        [
            ("speech.clean.held_out_sentence_accuracy", "0.95", ""),
            ("speech.clean.held_out_wer", "0.08", ""),
        ],
    )
    report = render_report(tmp_path)
    assert "| speech.clean.held_out_sentence_accuracy | 0.950 | at least 0.9 | yes |" in report
    assert "| speech.clean.held_out_wer | 0.080 | at most 0.05 | **no** |" in report
    assert "| clean | (none) | | 0 |" in report and "| snr10 | push | put | 1 |" in report
