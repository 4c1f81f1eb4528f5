"""The word error rate and the confusions come from a minimal alignment."""

from rs_speech.config import load_speech
from rs_speech.round_trip import HELD_OUT, TUNING, Trial, alignment, draw_sentences, score


def test_alignment_pairs_substitutions_deletions_and_insertions():
    said = "there is a red ball".split()
    assert alignment(said, "there is a red ball".split()) == [(w, w) for w in said]
    assert ("a", "") in alignment(said, "there is red ball".split())
    assert ("ball", "bell") in alignment(said, "there is a red bell".split())
    assert alignment(said, "there is a red ball now".split())[-1] == ("", "now")


def test_score_counts_sentences_and_word_errors():
    trials = [
        Trial(TUNING, "push it", "push it", 0.5, None),
        Trial(HELD_OUT, "there is a red ball", "there is a red box", 0.5, None),
    ]
    result = score(trials)
    assert result.sentence_accuracy == 0.5
    assert result.word_error_rate == 1 / 7
    assert result.confusions == [("ball", "box", 1)]


def test_the_draw_is_seeded_and_half_is_held_out():
    grammar = load_speech().grammar
    drawn = draw_sentences(grammar, 10, 4)
    assert drawn == draw_sentences(grammar, 10, 4)
    assert [split for split, _ in drawn] == [TUNING] * 5 + [HELD_OUT] * 5
