"""Audio as the speech core passes it: 16 kHz mono int16 samples in a numpy array.

Every way in (a WAV file, a topic's PCM chunks, a synthesiser's output) is checked here,
so that bad audio fails with one line naming what is wrong (`AudioError`).
"""

from __future__ import annotations

import io
import os
import wave
from math import gcd

import numpy as np
import numpy.typing as npt
from scipy.signal import resample_poly

SAMPLE_RATE = 16000
"""The rate of all audio of the speech core, in Hz (the acoustic model's)."""
MAX_SECONDS = 60.0
"""The longest utterance recognised at once; a longer stream is refused."""

Audio = npt.NDArray[np.int16]


class AudioError(ValueError):
    """Audio that cannot be spoken or recognised: empty, too long, not finite, wrong rate."""


def check(samples: object, rate: int = SAMPLE_RATE, max_seconds: float = MAX_SECONDS) -> Audio:
    """``samples`` as 16 kHz mono int16, or :class:`AudioError` saying what is wrong."""
    if rate != SAMPLE_RATE:
        raise AudioError(f"audio at {rate} Hz; the recogniser takes {SAMPLE_RATE} Hz mono")
    array = np.asarray(samples)
    if array.ndim != 1:
        raise AudioError(f"audio of shape {array.shape}; expected one mono channel")
    if array.size == 0:
        raise AudioError("empty audio: no samples")
    if array.dtype.kind == "f" and not np.all(np.isfinite(array)):
        bad = int(np.count_nonzero(~np.isfinite(array)))
        raise AudioError(f"audio has {bad} samples that are NaN or infinite")
    seconds = array.size / SAMPLE_RATE
    if seconds > max_seconds:
        raise AudioError(f"audio of {seconds:.1f} s; at most {max_seconds:.0f} s at once")
    if array.dtype == np.int16:
        return array
    if array.dtype.kind not in "iuf":
        raise AudioError(f"audio samples of type {array.dtype}; expected int16")
    return np.clip(np.round(array), -32768, 32767).astype(np.int16)


def resample(samples: npt.ArrayLike, rate: int) -> Audio:
    """Mono samples at ``rate`` Hz as 16 kHz int16."""
    array = np.asarray(samples, dtype=np.float64)
    if rate != SAMPLE_RATE:
        divisor = gcd(SAMPLE_RATE, rate)
        array = resample_poly(array, SAMPLE_RATE // divisor, rate // divisor)
    return np.clip(np.round(array), -32768, 32767).astype(np.int16)


def from_bytes(data: bytes) -> Audio:
    """Little-endian int16 PCM bytes (a topic's chunk) as samples."""
    if len(data) % 2:
        raise AudioError(f"{len(data)} bytes of PCM: int16 samples take 2 bytes each")
    return np.frombuffer(data, dtype="<i2").astype(np.int16)


def read_wav(path: str | os.PathLike, resample_to_16k: bool = False) -> Audio:
    """The samples of a 16-bit mono WAV file (resampled to 16 kHz if asked)."""
    try:
        with wave.open(os.fspath(path), "rb") as stream:
            rate, width, channels = (
                stream.getframerate(),
                stream.getsampwidth(),
                stream.getnchannels(),
            )
            frames = stream.readframes(stream.getnframes())
    except (OSError, EOFError, wave.Error) as error:
        raise AudioError(f"{path}: not a readable WAV file ({error})") from None
    if width != 2 or channels != 1:
        raise AudioError(f"{path}: {channels} channels of {8 * width} bits; expected 16-bit mono")
    samples = from_bytes(frames)
    if rate != SAMPLE_RATE:
        if not resample_to_16k:
            raise AudioError(f"{path}: audio at {rate} Hz; expected {SAMPLE_RATE} Hz")
        samples = resample(samples, rate)
    return samples


def wav_bytes(samples: Audio, rate: int = SAMPLE_RATE) -> bytes:
    """A WAV file's bytes of 16-bit mono samples."""
    buffer = io.BytesIO()
    with wave.open(buffer, "wb") as stream:
        stream.setnchannels(1)
        stream.setsampwidth(2)
        stream.setframerate(rate)
        stream.writeframes(np.asarray(samples, dtype="<i2").tobytes())
    return buffer.getvalue()


def write_wav(path: str | os.PathLike, samples: Audio, rate: int = SAMPLE_RATE) -> None:
    with open(path, "wb") as stream:
        stream.write(wav_bytes(samples, rate))


def with_noise(samples: Audio, snr_db: float, rng: np.random.Generator) -> Audio:
    """``samples`` with white Gaussian noise at ``snr_db`` dB below the speech's power (the
    power of the samples above a twentieth of the peak, so that silence does not count)."""
    signal = np.asarray(samples, dtype=np.float64)
    voiced = signal[np.abs(signal) > 0.05 * np.abs(signal).max()] if signal.any() else signal
    power = float(np.mean(voiced**2)) if voiced.size else 0.0
    noise = rng.normal(0.0, np.sqrt(power / 10 ** (snr_db / 10)), signal.size)
    return np.clip(np.round(signal + noise), -32768, 32767).astype(np.int16)
