#!/usr/bin/python3
"""Benchmark: how long the robot takes to say a sentence and to hear one (thesis 3.4).

Synthesis: espeak-ng says sentences drawn from the grammar, ``--repeats`` times each
(default 5); the median per sentence. Recognition: a 3 s utterance (a sentence of the
grammar, cut or padded with silence to 3.0 s) heard in grammar mode, pinned to one core
(the decoder is single-threaded), ``--repeats`` times; the median of the process's CPU time
(what one core spends; the wall time too, which a loaded machine inflates). Records
``speech.synthesis_ms`` and ``speech.recognise_3s_ms`` in the metrics CSV (targets: at most
300 ms and 1000 ms), and the mean CPU time of the sentences at 10 dB SNR heard with the
lattice's best path, with it on the grammar with every head listed and with the forward
search alone (``speech.recognise_snr10_ms``, ``speech.recognise_snr10_listed_ms``,
``speech.recognise_snr10_forward_ms``).

Usage: ``tools/benchmark_speech.py [--repeats 5] [--metrics results/metrics.csv]``
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
for _package in ("rs_speech", "rs_behavior_recovery", "rs_util", "rs_exp"):
    if str(ROOT / _package / "src") not in sys.path:
        sys.path.append(str(ROOT / _package / "src"))

import numpy as np  # noqa: E402

from rs_speech.audio import SAMPLE_RATE, with_noise  # noqa: E402
from rs_speech.config import load_speech  # noqa: E402
from rs_speech.recognition import Recogniser  # noqa: E402
from rs_speech.synthesis import synthesise  # noqa: E402

SYNTHESIS_MS = 300.0
RECOGNISE_3S_MS = 1000.0


def median_ms(action, repeats: int, clock=time.perf_counter) -> float:
    """The median of ``repeats`` runs of ``action`` in ms of ``clock``."""
    times = []
    for _ in range(repeats):
        started = clock()
        action()
        times.append(1000 * (clock() - started))
    return statistics.median(times)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--sentences", type=int, default=10)
    parser.add_argument("--metrics", type=Path, default=ROOT / "results" / "metrics.csv")
    args = parser.parse_args(argv)
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    speech = load_speech()
    rng = np.random.default_rng(0)
    sentences = [speech.grammar.sample(rng, commands=0.0) for _ in range(args.sentences)]
    synthesis = statistics.median(
        median_ms(lambda s=s: synthesise(s, speech.voice), args.repeats) for s in sentences
    )
    recogniser = Recogniser()
    long = max(sentences, key=len)
    audio = synthesise(long, speech.voice)[: 3 * SAMPLE_RATE]
    audio = np.concatenate([audio, np.zeros(3 * SAMPLE_RATE - audio.size, np.int16)])
    recogniser.recognise(audio, speech.grammar)  # the grammar compiles once, here
    hear = lambda: recogniser.recognise(audio, speech.grammar)  # noqa: E731
    recognition = median_ms(hear, args.repeats, time.process_time)
    wall = median_ms(hear, args.repeats)
    # In noise the lattice of the best path takes most of the time, the more the grammar's
    # states: the sentences at 10 dB SNR heard with it (on the factored and on the listed
    # grammar) and with the forward search alone, CPU time per sentence.
    noisy = [
        with_noise(synthesise(s, speech.voice), 10.0, np.random.default_rng(n))
        for n, s in enumerate(sentences)
    ]
    noisy_ms = {}
    every = {
        "best": recogniser,
        "listed": Recogniser(factored_grammar=False),
        "forward": Recogniser(best_path=False),
    }
    for name, ears in every.items():
        ears.recognise(noisy[0], speech.grammar)  # its grammar compiles once, here
        started = time.process_time()
        for utterance in noisy:
            ears.recognise(utterance, speech.grammar)
        noisy_ms[name] = 1000 * (time.process_time() - started) / len(noisy)
    print(f"synthesis of a sentence: median {synthesis:.1f} ms (target <= {SYNTHESIS_MS:.0f})")
    print(
        f"a sentence at 10 dB SNR: {noisy_ms['best']:.1f} ms of CPU with the best path, "
        f"{noisy_ms['listed']:.1f} ms with it on the listed grammar, "
        f"{noisy_ms['forward']:.1f} ms with the forward search alone (mean of {len(noisy)})"
    )
    print(
        f"recognising a 3 s utterance on one core: median {recognition:.1f} ms of CPU "
        f"(target <= {RECOGNISE_3S_MS:.0f}), {wall:.1f} ms of wall time on this machine's load"
    )
    from rs_exp.results_io import update_metrics

    update_metrics(
        args.metrics,
        [
            ("speech.synthesis_ms", f"{synthesis:.2f}", "ms"),
            ("speech.recognise_3s_ms", f"{recognition:.2f}", "ms"),
            ("speech.recognise_3s_wall_ms", f"{wall:.2f}", "ms"),
            ("speech.recognise_snr10_ms", f"{noisy_ms['best']:.2f}", "ms"),
            ("speech.recognise_snr10_listed_ms", f"{noisy_ms['listed']:.2f}", "ms"),
            ("speech.recognise_snr10_forward_ms", f"{noisy_ms['forward']:.2f}", "ms"),
        ],
    )
    return 0 if synthesis <= SYNTHESIS_MS and recognition <= RECOGNISE_3S_MS else 1


if __name__ == "__main__":
    sys.exit(main())
