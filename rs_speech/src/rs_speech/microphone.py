"""Utterances from an ALSA microphone, cut at pauses by their energy."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from types import ModuleType
from typing import TYPE_CHECKING

import numpy as np

from rs_speech.audio import SAMPLE_RATE, AudioError, from_bytes
from rs_speech.sound_card import SoundCardError, has_card, record
from rs_speech.understanding import Understood

if TYPE_CHECKING:
    from rs_speech.listen_node import Listener

FRAME = SAMPLE_RATE // 10
"""0.1 s frames."""


def utterances(
    frames: Iterable[np.ndarray], threshold: float = 500.0, pause: int = 5
) -> Iterator[np.ndarray]:
    """The runs of frames louder than ``threshold`` (RMS), each ended by ``pause`` quiet
    frames, with one quiet frame before and after."""
    speech: list[np.ndarray] = []
    quiet = 0
    previous = None
    for frame in frames:
        loud = float(np.sqrt(np.mean(frame.astype(np.float64) ** 2))) > threshold
        if loud:
            if not speech and previous is not None:
                speech.append(previous)
            speech.append(frame)
            quiet = 0
        elif speech:
            speech.append(frame)
            quiet += 1
            if quiet >= pause:
                yield np.concatenate(speech)
                speech, quiet = [], 0
        previous = frame


def listen_on(
    device: str,
    listener: Listener,
    report: Callable[[Understood | None, str], None],
    rospy: ModuleType,
) -> None:
    """Hear the microphone ``device`` until shutdown; a missing card is logged once."""
    name = rospy.get_name()
    if not has_card(capture=True):
        rospy.logerr("%s: ~microphone %s: ALSA lists no capture device", name, device)
        return
    try:
        process = record(device)
    except SoundCardError as error:
        rospy.logerr("%s: ~microphone: %s", name, error)
        return
    assert process.stdout is not None
    read = process.stdout.read
    frames = iter(lambda: read(2 * FRAME), b"")
    for audio in utterances(from_bytes(data) for data in frames):
        if rospy.is_shutdown():
            break
        try:
            report(listener.hear(audio), f"microphone {device}")
        except AudioError as error:
            rospy.logerr("%s: microphone: %s", name, error)
    process.terminate()
    if process.wait() != 0 and not rospy.is_shutdown():
        rospy.logerr(
            "%s: ~microphone %s: arecord stopped (exit code %d)", name, device, process.returncode
        )
