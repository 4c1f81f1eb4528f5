"""espeak-ng speaks 16 kHz mono int16; pocketsphinx hears it back in grammar mode, takes
free dictation without a grammar, and refuses what it cannot use."""

import dataclasses
import math

import numpy as np
import pytest

from rs_speech.audio import SAMPLE_RATE, AudioError
from rs_speech.config import load_speech
from rs_speech.grammar import Grammar
from rs_speech.recognition import GrammarError, Recogniser
from rs_speech.synthesis import SynthesisError, Voice, synthesise
from rs_speech.understanding import Meaning, understand

SPEECH = load_speech()


@pytest.fixture(scope="module")
def recogniser():
    return Recogniser()


def test_synthesis_is_16k_mono_int16_of_a_plausible_length():
    audio = synthesise("push it", SPEECH.voice)
    assert audio.dtype == np.int16 and audio.ndim == 1
    assert 0.3 < audio.size / SAMPLE_RATE < 2.0
    slower = synthesise("push it", dataclasses.replace(SPEECH.voice, rate=100))
    assert slower.size > audio.size


def test_synthesis_refuses_empty_text_and_unknown_voices():
    with pytest.raises(AudioError, match="nothing to say"):
        synthesise("  ")
    with pytest.raises(ValueError, match="voice rate 20 words per minute"):
        Voice(rate=20)
    with pytest.raises(SynthesisError, match="espeak-ng -v nosuchvoice"):
        synthesise("hello", Voice("nosuchvoice"))


@pytest.mark.parametrize(
    "sentence", ["there is a blue box nearby in the middle", "push it", "take another route"]
)
def test_a_spoken_sentence_of_the_grammar_is_heard_back(recogniser, sentence):
    heard = recogniser.recognise(synthesise(sentence, SPEECH.voice), SPEECH.grammar)
    assert heard.sentence == sentence
    assert heard.confidence >= SPEECH.config.min_confidence


def test_a_sentence_is_heard_alike_whatever_was_heard_before(recogniser):
    sentence = synthesise("there is a distant yellow person", SPEECH.voice)
    first = recogniser.recognise(sentence, SPEECH.grammar)
    recogniser.recognise(synthesise("push it", SPEECH.voice), SPEECH.grammar)
    assert recogniser.recognise(sentence, SPEECH.grammar) == first


def test_an_utterance_heard_first_is_heard_alike_after_50_others():
    from rs_speech.audio import with_noise

    utterance = synthesise("there is a red ball nearby on the left", SPEECH.voice)
    fresh = Recogniser()
    first = fresh.recognise(utterance, SPEECH.grammar)
    others = [synthesise(s, SPEECH.voice) for s in ("push it", "go on", "ask the person")]
    rng = np.random.default_rng(5)
    for n in range(50):  # loud, quiet and noisy: what the normalisation would carry over
        other = others[n % len(others)].astype(np.float64) * (0.2 + 1.5 * (n % 2))
        fresh.recognise(with_noise(other, float(rng.uniform(0.0, 20.0)), rng), SPEECH.grammar)
    assert fresh.recognise(utterance, SPEECH.grammar) == first


def test_the_factored_grammar_hears_what_the_listed_grammar_hears(recogniser):
    from rs_speech.audio import with_noise

    listed = Recogniser(factored_grammar=False)
    utterance = synthesise("there is a green box on the left", SPEECH.voice)
    for audio in (utterance, with_noise(utterance, 10.0, np.random.default_rng(3))):
        heard = recogniser.recognise(audio, SPEECH.grammar)
        before = listed.recognise(audio, SPEECH.grammar)
        assert heard.sentence == before.sentence
        assert heard.confidence == pytest.approx(before.confidence, abs=0.02)


def test_without_the_best_path_the_forward_search_hears_the_sentence_without_a_confidence():
    forward = Recogniser(best_path=False)
    heard = forward.recognise(synthesise("push it", SPEECH.voice), SPEECH.grammar)
    assert heard.sentence == "push it" and math.isnan(heard.confidence)


def test_free_dictation_hears_words_without_a_grammar(recogniser):
    heard = recogniser.recognise(synthesise("take another route", SPEECH.voice))
    assert heard.sentence.split()[:2] == ["take", "another"]


def gibberish():
    yield np.random.default_rng(1).normal(0, 3000, 3 * SAMPLE_RATE).astype(np.int16)
    for text in ("blah florp zing wibble", "the weather is lovely today", "banana"):
        yield synthesise(text, SPEECH.voice)


def test_noise_and_gibberish_are_not_understood(recogniser):
    for audio in gibberish():
        heard = recogniser.recognise(audio, SPEECH.grammar)
        meaning = understand(heard, SPEECH.ontology, SPEECH.commands, SPEECH.config.min_confidence)
        assert meaning.meaning is Meaning.NOT_UNDERSTOOD, heard


def test_bad_audio_and_unknown_words_are_refused(recogniser):
    with pytest.raises(AudioError, match="empty audio"):
        recogniser.recognise(np.zeros(0, np.int16), SPEECH.grammar)
    with pytest.raises(AudioError, match="NaN"):
        recogniser.recognise(np.full(1000, np.nan), SPEECH.grammar)
    strange = dataclasses.replace(SPEECH.grammar, nouns={"zxqvbnm": "ball"})
    assert isinstance(strange, Grammar)
    with pytest.raises(GrammarError, match="lacks 'zxqvbnm'"):
        recogniser.recognise(synthesise("push it"), strange)
