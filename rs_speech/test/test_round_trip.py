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


def test_the_round_trip_is_the_same_whatever_the_number_of_processes(tmp_path):
    from rs_speech.round_trip_cli import measure

    tables = []
    for jobs in (1, 2):
        rows = measure(
            tmp_path / str(jobs), sentences=3, seed=4, snr=30.0, progress=False, jobs=jobs
        )
        assert dict((name, value) for name, value, _ in rows)["speech.sentences"] == "3"
        tables.append((tmp_path / str(jobs) / "round_trip.csv").read_text().splitlines())
    assert tables[0] == tables[1]
    header, *trials = tables[0]
    assert header == "condition,split,said,heard,confidence,correct"
    assert [t.split(",")[0] for t in trials] == ["clean"] * 3 + ["snr30"] * 3
