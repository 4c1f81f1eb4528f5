"""Speech synthesis with espeak-ng (thesis 3.4 used MaryTTS, which Debian does not package).

`synthesise` runs ``espeak-ng --stdout`` on the text and returns its WAV as 16 kHz mono
int16, the rate the recogniser and the sound card take.
"""

from __future__ import annotations

import dataclasses
import shutil
import subprocess

import numpy as np

from rs_speech.audio import Audio, AudioError, resample

ESPEAK = "espeak-ng"


@dataclasses.dataclass(frozen=True)
class Voice:
    """How the robot speaks: an espeak-ng voice and its rate and pitch."""

    name: str = "en-us"
    """An espeak-ng voice (``espeak-ng --voices``), with a variant after ``+``."""
    rate: int = 150
    """Words per minute (espeak-ng takes 80-450)."""
    pitch: int = 50
    """0-99."""

    def __post_init__(self) -> None:
        if not 80 <= self.rate <= 450:
            raise ValueError(f"voice rate {self.rate} words per minute; espeak-ng takes 80-450")
        if not 0 <= self.pitch <= 99:
            raise ValueError(f"voice pitch {self.pitch}; espeak-ng takes 0-99")
        if not self.name or self.name.startswith("-") or " " in self.name:
            raise ValueError(f"voice name '{self.name}' is no espeak-ng voice")


class SynthesisError(RuntimeError):
    """espeak-ng is missing or did not speak."""


def synthesise(text: str, voice: Voice = Voice()) -> Audio:
    """``text`` spoken by ``voice``: 16 kHz mono int16 samples."""
    if not text.strip():
        raise AudioError("nothing to say: the text is empty")
    if shutil.which(ESPEAK) is None:
        raise SynthesisError(f"{ESPEAK} is not installed (Debian package espeak-ng)")
    command = [
        "espeak-ng",
        "--stdout",
        "-v",
        voice.name,
        "-s",
        str(voice.rate),
        "-p",
        str(voice.pitch),
    ]
    done = subprocess.run(
        command, input=" ".join(text.split()).encode(), capture_output=True, check=False
    )
    if done.returncode != 0 or len(done.stdout) <= 44:
        message = done.stderr.decode(errors="replace").strip() or "no audio"
        raise SynthesisError(f"{ESPEAK} -v {voice.name}: {message}")
    rate, samples = _streamed_wav(done.stdout)
    return resample(samples, rate)


def _streamed_wav(data: bytes) -> tuple[int, np.ndarray]:
    """The rate and samples of the WAV espeak-ng streams (its sizes are placeholders)."""
    if data[:4] != b"RIFF" or data[8:12] != b"WAVE":
        raise SynthesisError(f"{ESPEAK} wrote no WAV")
    rate = int.from_bytes(data[24:28], "little")
    start = data.find(b"data", 12)
    if start < 0:
        raise SynthesisError(f"{ESPEAK} wrote a WAV without data")
    body = data[start + 8 :]
    return rate, np.frombuffer(body[: len(body) // 2 * 2], dtype="<i2")
