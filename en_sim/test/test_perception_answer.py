"""A world waits for the symbols of the frame it published, not for older ones."""

import threading
from types import SimpleNamespace

import genpy

from en_sim.perception_answer import PerceptionAnswer


def symbols(seconds):
    return SimpleNamespace(header=SimpleNamespace(stamp=genpy.Time.from_sec(seconds)))


def test_only_symbols_of_the_expected_frame_or_later_answer_it():
    answer = PerceptionAnswer()
    answer.expect(genpy.Time.from_sec(10.0))
    answer.received(symbols(9.5))  # an earlier frame's, late
    assert not answer.wait(0.01)
    threading.Timer(0.05, answer.received, args=(symbols(10.0),)).start()
    assert answer.wait(2.0)
    answer.expect(genpy.Time.from_sec(11.0))
    assert not answer.wait(0.01)
