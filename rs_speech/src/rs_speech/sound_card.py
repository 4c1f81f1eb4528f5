"""The sound card through ALSA's command-line tools: is there one, play, record."""

from __future__ import annotations

import shutil
import subprocess

from rs_speech.audio import SAMPLE_RATE, Audio

RAW = ["-q", "-t", "raw", "-f", "S16_LE", "-r", str(SAMPLE_RATE), "-c", "1"]


class SoundCardError(RuntimeError):
    """No sound card, or ALSA could not play or record."""


def has_card(capture: bool = False) -> bool:
    """Whether ALSA lists a playback (or capture) device."""
    tool = "arecord" if capture else "aplay"
    if shutil.which(tool) is None:
        return False
    listed = subprocess.run([tool, "-l"], capture_output=True, text=True, check=False)
    return listed.returncode == 0 and "card " in listed.stdout


def play(samples: Audio, device: str = "default") -> None:
    """Play 16 kHz mono int16 samples on ``device``; :class:`SoundCardError` if it fails."""
    if shutil.which("aplay") is None:
        raise SoundCardError("aplay is missing (Debian package alsa-utils)")
    done = subprocess.run(
        ["aplay", "-D", device, *RAW], input=samples.tobytes(), capture_output=True, check=False
    )
    if done.returncode != 0:
        message = done.stderr.decode(errors="replace").strip().splitlines()
        raise SoundCardError(f"aplay -D {device}: {message[-1] if message else 'failed'}")


def record(device: str = "default") -> subprocess.Popen:
    """``arecord`` streaming 16 kHz mono int16 from ``device`` on its stdout."""
    if shutil.which("arecord") is None:
        raise SoundCardError("arecord is missing (Debian package alsa-utils)")
    return subprocess.Popen(["arecord", "-D", device, *RAW], stdout=subprocess.PIPE)
