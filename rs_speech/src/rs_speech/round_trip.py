"""The round trip: the robot's voice speaks sentences of the grammar and its ears hear them.

Sentences are drawn from the grammar with a seed; the first half is the tuning half (what
the voice was chosen on), the second is held out. Each is
synthesised, optionally buried in white noise at a signal-to-noise ratio (seeded by the
seed and the sentence's number, so any sentence can be heard on its own, in any process),
and recognised in grammar mode. A sentence is synthesised once per process (`spoken`) and
heard in every condition from those samples. Sentence accuracy is the share heard exactly; the word
error rate is the word-level edit distance over the words said. The confusions are the
aligned word pairs that differ (a deletion hears "", an insertion says "").
"""

from __future__ import annotations

import collections
import dataclasses
import functools
from collections.abc import Iterable, Sequence

import numpy as np

from rs_speech.audio import Audio, with_noise
from rs_speech.grammar import Grammar
from rs_speech.recognition import Recogniser
from rs_speech.synthesis import Voice, synthesise

TUNING = "tuning"
HELD_OUT = "held_out"


@dataclasses.dataclass(frozen=True)
class Trial:
    """One sentence said and what was heard."""

    split: str
    said: str
    heard: str
    confidence: float
    snr_db: float | None
    """None: clean."""

    @property
    def correct(self) -> bool:
        return self.said == self.heard


def draw_sentences(grammar: Grammar, count: int, seed: int) -> list[tuple[str, str]]:
    """``count`` sentences of the grammar with their split: the first half tuning."""
    rng = np.random.default_rng(seed)
    return [(TUNING if i < count // 2 else HELD_OUT, grammar.sample(rng)) for i in range(count)]


def run(
    sentences: Iterable[tuple[str, str]],
    grammar: Grammar,
    recogniser: Recogniser,
    voice: Voice,
    snr_db: float | None,
    seed: int,
) -> list[Trial]:
    """Speak and hear each sentence (with noise at ``snr_db`` dB, if given)."""
    return [
        hear(number, split, said, grammar, recogniser, voice, snr_db, seed)
        for number, (split, said) in enumerate(sentences)
    ]


def hear(
    number: int,
    split: str,
    said: str,
    grammar: Grammar,
    recogniser: Recogniser,
    voice: Voice,
    snr_db: float | None,
    seed: int,
) -> Trial:
    """Speak and hear sentence ``number`` of a draw; its noise depends on ``seed`` and it."""
    audio = spoken(said, voice)
    if snr_db is not None:
        audio = with_noise(audio, snr_db, np.random.default_rng((seed, number)))
    heard = recogniser.recognise(audio, grammar)
    return Trial(split, said, heard.sentence, heard.confidence, snr_db)


@functools.lru_cache(maxsize=512)
def spoken(said: str, voice: Voice) -> Audio:
    """``said`` synthesised by ``voice``, once per process (read-only: every condition
    hears the same samples)."""
    audio = synthesise(said, voice)
    audio.setflags(write=False)
    return audio


def alignment(said: Sequence[str], heard: Sequence[str]) -> list[tuple[str, str]]:
    """The word pairs of a minimal edit (Levenshtein) alignment; "" marks a gap."""
    n, m = len(said), len(heard)
    cost = np.zeros((n + 1, m + 1), dtype=int)
    cost[:, 0] = np.arange(n + 1)
    cost[0, :] = np.arange(m + 1)
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            cost[i, j] = min(
                cost[i - 1, j] + 1,
                cost[i, j - 1] + 1,
                cost[i - 1, j - 1] + (said[i - 1] != heard[j - 1]),
            )
    pairs: list[tuple[str, str]] = []
    i, j = n, m
    while i > 0 or j > 0:
        if i > 0 and j > 0 and cost[i, j] == cost[i - 1, j - 1] + (said[i - 1] != heard[j - 1]):
            pairs.append((said[i - 1], heard[j - 1]))
            i, j = i - 1, j - 1
        elif i > 0 and cost[i, j] == cost[i - 1, j] + 1:
            pairs.append((said[i - 1], ""))
            i -= 1
        else:
            pairs.append(("", heard[j - 1]))
            j -= 1
    return pairs[::-1]


@dataclasses.dataclass(frozen=True)
class Score:
    sentences: int
    sentence_accuracy: float
    word_error_rate: float
    confusions: list[tuple[str, str, int]]
    """(said, heard, count), most frequent first."""


def score(trials: Sequence[Trial]) -> Score:
    errors = words = 0
    confused: collections.Counter[tuple[str, str]] = collections.Counter()
    for trial in trials:
        said = trial.said.split()
        for pair in alignment(said, trial.heard.split()):
            if pair[0] != pair[1]:
                errors += 1
                confused[pair] += 1
        words += len(said)
    accuracy = sum(t.correct for t in trials) / len(trials) if trials else float("nan")
    listed = sorted(((s, h, c) for (s, h), c in confused.items()), key=lambda r: (-r[2], r[:2]))
    return Score(len(trials), accuracy, errors / words if words else float("nan"), listed)
