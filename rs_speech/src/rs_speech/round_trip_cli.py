"""``rosrun rs_speech speech_round_trip``: espeak-ng speaks sentences of the grammar, the
recogniser hears them in grammar mode, clean and in white noise (`rs_speech.round_trip`).

Writes ``<out>/round_trip.csv`` (every trial), ``<out>/confusions.csv`` (said, heard,
count per condition); `measure` returns the ``speech.*`` rows of the main job's metrics.
The sentences are heard by ``--jobs`` processes (default: all cores), each with its own
recogniser; the result does not depend on how many.
"""

from __future__ import annotations

import argparse
import csv
import multiprocessing
import os
import sys
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

from tqdm import tqdm

from rs_speech.config import load_speech
from rs_speech.recognition import Recogniser
from rs_speech.round_trip import HELD_OUT, Trial, draw_sentences, hear, score
from rs_util.atomic_files import atomic_output
from rs_util.cli import ArgumentParser, InputError, entry_point, positive_int


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = ArgumentParser(prog="speech_round_trip", description=__doc__.split("\n\n")[0])
    parser.add_argument("--sentences", type=int, default=200, help="sentences drawn (default 200)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the draw and the noise")
    parser.add_argument("--snr", type=float, default=10.0, help="noise condition, dB (default 10)")
    parser.add_argument("--out", type=Path, default=Path("results/speech"), help="output folder")
    parser.add_argument("--config", type=Path, default=None, help="speech settings (YAML)")
    parser.add_argument(
        "--jobs", type=positive_int, default=None, help="processes (default: all cores)"
    )
    parser.add_argument(
        "--best-path",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="hear the lattice's best path, as the listen node does (default); "
        "--no-best-path: the forward search's sentence, several times faster in noise, "
        "no confidence",
    )
    parser.add_argument(
        "--factored-grammar",
        action=argparse.BooleanOptionalAction,
        default=True,
        help="give the decoder the grammar factored (default: the same sentences, several "
        "times faster in noise); --no-factored-grammar: every head of a phrase listed",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser.parse_args(argv)


@entry_point("speech_round_trip")
def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    if args.sentences < 2:
        raise InputError("--sentences must be at least 2")
    measure(
        args.out,
        args.sentences,
        args.seed,
        args.snr,
        args.config,
        not args.no_progress,
        args.jobs,
        args.best_path,
        args.factored_grammar,
    )
    return 0


def measure(
    out: Path,
    sentences: int = 200,
    seed: int = 0,
    snr: float = 10.0,
    config: Path | None = None,
    progress: bool = True,
    jobs: int | None = None,
    best_path: bool = True,
    factored_grammar: bool = True,
) -> list[tuple[str, str, str]]:
    """Run the round trip, clean and at ``snr`` dB, into ``out``; its metrics rows."""
    speech = load_speech(config)
    drawn = draw_sentences(speech.grammar, sentences, seed)
    conditions = (("clean", None), (f"snr{snr:g}", snr))
    # A task is a sentence in every condition: one process synthesises it once.
    noises = tuple(noise for _, noise in conditions)
    tasks = [(number, split, said, noises, seed) for number, (split, said) in enumerate(drawn)]
    jobs = min(jobs or len(os.sched_getaffinity(0)), len(tasks))
    bar = tqdm(total=len(tasks) * len(noises), desc="speech", disable=not progress)
    heard: list[list[Trial]] = []
    for sentence in _heard(
        tasks, config, jobs, dict(best_path=best_path, factored_grammar=factored_grammar)
    ):
        heard.append(sentence)
        bar.update(len(sentence))
    bar.close()
    trials = [sentence[n] for n in range(len(noises)) for sentence in heard]  # by condition
    out.mkdir(parents=True, exist_ok=True)
    _write_trials(out / "round_trip.csv", trials)
    rows = [("speech.sentences", str(sentences), "sentences")]
    confusions = []
    for condition, noise in conditions:
        of = [t for t in trials if t.snr_db == noise]
        held, every = score([t for t in of if t.split == HELD_OUT]), score(of)
        rows += [
            (f"speech.{condition}.sentence_accuracy", f"{every.sentence_accuracy:.4f}", ""),
            (f"speech.{condition}.wer", f"{every.word_error_rate:.4f}", ""),
            (f"speech.{condition}.held_out_sentence_accuracy", f"{held.sentence_accuracy:.4f}", ""),
            (f"speech.{condition}.held_out_wer", f"{held.word_error_rate:.4f}", ""),
        ]
        confusions += [(condition, *c) for c in every.confusions]
        print(
            f"speech {condition}: {every.sentences} sentences, accuracy "
            f"{every.sentence_accuracy:.3f} (held out {held.sentence_accuracy:.3f}), WER "
            f"{every.word_error_rate:.4f} (held out {held.word_error_rate:.4f})",
            flush=True,
        )
    with atomic_output(out / "confusions.csv", newline="", encoding="utf-8") as stream:
        writer = csv.writer(stream)
        writer.writerow(["condition", "said", "heard", "count"])
        writer.writerows(confusions)
    return rows


Task = tuple[int, str, str, "tuple[float | None, ...]", int]
"""A sentence to hear: its number in the draw, split, text, noises (dB or None), seed."""
_worker: dict[str, Any] = {}


def _heard(
    tasks: Sequence[Task], config: Path | None, jobs: int, ears: dict[str, bool]
) -> Iterator[list[Trial]]:
    """The trials of each of ``tasks`` (one per noise) in their order, heard by ``jobs``
    processes, each with a recogniser of the arguments ``ears``."""
    if jobs <= 1:
        _start_worker(config, ears)
        yield from map(_hear, tasks)
        return
    context = multiprocessing.get_context("spawn")  # a fresh decoder in a fresh process
    with context.Pool(jobs, initializer=_start_worker, initargs=(config, ears)) as pool:
        yield from pool.imap(_hear, tasks)


def _start_worker(config: Path | None, ears: dict[str, bool]) -> None:
    _worker["speech"] = load_speech(config)
    _worker["recogniser"] = Recogniser(**ears)


def _hear(task: Task) -> list[Trial]:
    number, split, said, noises, seed = task
    speech, recogniser = _worker["speech"], _worker["recogniser"]
    return [
        hear(number, split, said, speech.grammar, recogniser, speech.voice, noise, seed)
        for noise in noises
    ]


def _write_trials(path: Path, trials: list[Trial]) -> None:
    with atomic_output(path, newline="", encoding="utf-8") as stream:
        writer = csv.writer(stream)
        writer.writerow(["condition", "split", "said", "heard", "confidence", "correct"])
        for t in trials:
            condition = "clean" if t.snr_db is None else f"snr{t.snr_db:g}"
            writer.writerow(
                [condition, t.split, t.said, t.heard, f"{t.confidence:.4f}", int(t.correct)]
            )


if __name__ == "__main__":
    sys.exit(main())
