"""The reward of thesis 4.2."""

import pytest

from en_behavior.reward import recovery_reward
from rs_behavior_recovery.solutions import Technique


@pytest.mark.parametrize("technique", [Technique.CONTINUE, Technique.HALT_AND_RESUME])
def test_continue_and_halt_and_resume_earn_the_inverse_of_d_o(technique):
    assert recovery_reward(technique, True, d_o=8.0) == pytest.approx(1 / 8.0)


def test_cancel_and_replace_earns_the_inverse_of_d_o_plus_d_a():
    assert recovery_reward(Technique.CANCEL_AND_REPLACE, True, d_o=0.5, d_a=14.5) == pytest.approx(
        1 / 15.0
    )


@pytest.mark.parametrize("technique", list(Technique))
def test_an_unresolved_failure_earns_nothing(technique):
    assert recovery_reward(technique, False, d_o=3.0, d_a=2.0) == 0.0


def test_an_instant_recovery_has_a_finite_reward():
    assert recovery_reward(Technique.CONTINUE, True, d_o=0.0) == pytest.approx(1000.0)


def test_negative_durations_are_refused():
    with pytest.raises(ValueError, match="negative"):
        recovery_reward(Technique.CONTINUE, True, d_o=-1.0)
