"""Speech recognition with CMUSphinx (thesis 3.4): pocketsphinx 5 and its US English model.

A `Recogniser` loads the speaker-independent acoustic model once. By default the sentence
heard is the best path through the lattice of the utterance and its confidence that path's
posterior. In grammar mode most of the CPU time of a noisy utterance goes into building that
lattice: pocketsphinx makes a node per word, start frame and grammar state and looks each one
up in a list, so the time grows with the square of the nodes, which grow with the noise and
with the grammar's states. The grammar is therefore given factored (`Grammar.jsgf`, the same
sentences with the same probabilities in a few states): on the round trip's sentences it
hears the same sentences as the listed grammar at a fraction of the time. ``best_path=False``
takes the forward search's best sentence alone, faster still, without a confidence.
`recognise` decodes one utterance in grammar mode (JSGF, `rs_speech.grammar`) or, with no
grammar, as free dictation with the model's language model. The confidence is the decoder's
posterior probability of the sentence.
"""

from __future__ import annotations

import dataclasses
import logging
import math

import numpy as np

from rs_speech.audio import MAX_SECONDS, SAMPLE_RATE, Audio, check
from rs_speech.grammar import Grammar

PADDING = 0.25
"""Seconds of silence put around an utterance, so that the decoder hears where it starts."""
NOISE_FLOOR = 5.0
"""The standard deviation of the faint white noise (in int16 steps) added to every
utterance, seeded: a microphone is never silent, and digital silence throws the decoder's
cepstral normalisation off (the ends of synthesised sentences get lost without it)."""


class GrammarError(ValueError):
    """A grammar the recogniser cannot use (a word its dictionary lacks)."""


@dataclasses.dataclass(frozen=True)
class Recognition:
    """What was heard: the sentence (lower case, "" for nothing) and its confidence."""

    sentence: str
    confidence: float
    """The posterior probability of the sentence, 0-1 (NaN from a recogniser without the
    best path: it has no lattice to take it from)."""
    seconds: float
    """How long the audio was."""


class Recogniser:
    """pocketsphinx's decoder with one grammar search and the language model.

    ``best_path``: hear the lattice's best path and its posterior (default), else the forward
    search's sentence without a confidence. ``factored_grammar``: give the decoder the grammar
    factored (default: the same sentences, several times faster in noise), else with every
    head of a phrase listed, as the round trip's figures before it were heard.
    """

    def __init__(
        self,
        max_seconds: float = MAX_SECONDS,
        noise_floor: float = NOISE_FLOOR,
        best_path: bool = True,
        factored_grammar: bool = True,
    ) -> None:
        from pocketsphinx import Decoder  # the model loads here, once

        logging.getLogger("pocketsphinx").setLevel(logging.ERROR)
        self.max_seconds = max_seconds
        self.noise_floor = noise_floor
        self.best_path = best_path
        self.factored_grammar = factored_grammar
        self._decoder = Decoder(
            samprate=SAMPLE_RATE, dither=True, bestpath=best_path, loglevel="FATAL"
        )
        self._dictation = self._decoder.current_search()
        self._grammars: dict[str, str] = {}  # JSGF text -> search name

    def missing_words(self, grammar: Grammar) -> list[str]:
        """The grammar's words the pronunciation dictionary lacks."""
        return sorted(w for w in grammar.words() if self._decoder.lookup_word(w) is None)

    def recognise(self, audio: Audio, grammar: Grammar | None = None) -> Recognition:
        """The sentence in ``audio`` (16 kHz mono int16): one of ``grammar`` or, with no
        grammar, free dictation. :class:`rs_speech.audio.AudioError` for bad audio."""
        samples = check(audio, SAMPLE_RATE, self.max_seconds)
        self._decoder.activate_search(self._search(grammar))
        pad = np.zeros(int(PADDING * SAMPLE_RATE))
        padded = np.concatenate([pad, samples.astype(np.float64), pad])
        padded += np.random.default_rng(0).normal(0.0, self.noise_floor, padded.size)
        pcm = np.clip(np.round(padded), -32768, 32767).astype(np.int16)
        self._decoder.reinit_feat()  # the dither starts anew: heard alike whatever came before
        self._decoder.start_utt()
        self._decoder.process_raw(pcm.tobytes(), full_utt=True)
        self._decoder.end_utt()
        hypothesis = self._decoder.hyp()
        seconds = samples.size / SAMPLE_RATE
        if hypothesis is None or not hypothesis.hypstr.strip():
            return Recognition("", 0.0, seconds)
        if not self.best_path:
            return Recognition(" ".join(hypothesis.hypstr.split()), math.nan, seconds)
        confidence = float(self._decoder.get_prob())
        if not math.isfinite(confidence):
            confidence = 0.0
        return Recognition(" ".join(hypothesis.hypstr.split()), min(1.0, confidence), seconds)

    def _search(self, grammar: Grammar | None) -> str:
        if grammar is None:
            return self._dictation
        text = grammar.jsgf(factored=self.factored_grammar)
        if text not in self._grammars:
            missing = self.missing_words(grammar)
            if missing:
                raise GrammarError(
                    f"the pronunciation dictionary lacks {', '.join(repr(w) for w in missing)}"
                )
            name = f"grammar{len(self._grammars)}"
            self._decoder.add_jsgf_string(name, text)
            self._grammars[text] = name
        return self._grammars[text]
