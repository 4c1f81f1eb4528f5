"""The node's stage clock: laps in milliseconds, medians over the frames kept."""

import pytest

from rs_symbol_grounding.node_timing import KEPT, StageTimes


def test_done_frames_give_the_median_of_each_stage():
    times = StageTimes()
    for ms in (10.0, 30.0, 20.0):
        clock = times.frame()
        assert clock.lap("perception") >= 0.0
        clock.add("waiting", ms)
        clock.done()
    assert times.frames == 3
    assert times.medians()["waiting"] == 20.0
    assert set(times.medians()) == {"perception", "waiting"}
    summary = times.summary()
    assert "waiting 20.0" in summary and "of the newest 3 frames" in summary
    assert "ms per perceived frame, of which the worker" in summary


def test_a_frame_that_is_not_done_is_not_counted_and_only_the_newest_are_kept():
    times = StageTimes()
    times.frame().lap("conversion")  # dropped before it was perceived
    assert times.frames == 0 and times.summary() == "no frame perceived"
    for i in range(KEPT + 10):
        clock = times.frame()
        clock.add("waiting", float(i))
        clock.done()
    assert times.medians()["waiting"] == pytest.approx(10 + (KEPT - 1) / 2.0)
