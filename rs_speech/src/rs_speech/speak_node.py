"""The ``speak`` node: says every sentence published on ``say``, in order (thesis 3.4).

The callback only queues the text, so a publisher (the brain) never waits; one worker
thread synthesises each sentence and plays it on the sound card (``aplay``) or, when there
is none (or ``~output`` is ``files``), writes it as ``utterance_NNNN.wav`` under ``~wav_dir``.
Each utterance, said or not, is published on ``speech/done`` (`rs_msgs/Spoken`); an error
(no sound card, nothing to say) is logged in one line and the node goes on.
"""

from __future__ import annotations

import contextlib
import dataclasses
import enum
import os
import queue
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

from rs_speech.audio import AudioError, write_wav
from rs_speech.config import load_speech
from rs_speech.sound_card import SoundCardError, has_card, play
from rs_speech.synthesis import SynthesisError, Voice, synthesise
from rs_util.config import ConfigError, load_config


class Output(enum.Enum):
    """Where the speech goes."""

    AUTO = "auto"
    """The sound card when ALSA lists one, else WAV files."""
    SOUND_CARD = "sound_card"
    FILES = "files"


@dataclasses.dataclass(frozen=True)
class SpeakConfig:
    output: Output = Output.AUTO
    device: str = "default"
    """The ALSA playback device."""
    wav_dir: str = "~/.ros/speech"
    queue_size: int = 100
    """Sentences waiting to be said; more are dropped (logged)."""
    config: str = ""
    """The speech settings (YAML); "" for rs_speech's config/speech.yaml."""
    voice_name: str = ""
    """An espeak-ng voice instead of the settings' ("" keeps it)."""
    voice_rate: int = 0
    """Words per minute instead of the settings' (0 keeps it)."""


def _check(key: str, value: object) -> None:
    if key == "queue_size" and isinstance(value, int) and value < 1:
        raise ValueError("must be at least 1")
    if key == "voice_rate" and isinstance(value, int) and value and not 80 <= value <= 450:
        raise ValueError("must be 80-450 words per minute (or 0: the settings')")


class Speaker:
    """Queue and worker: synthesise, then play or write, then report."""

    def __init__(
        self, config: SpeakConfig, voice: Voice, publish: Callable[[str, str, bool, str], None]
    ) -> None:
        self.config = config
        self.voice = voice
        self.publish = publish
        self.queue: queue.Queue[str | None] = queue.Queue(config.queue_size)
        self.card = config.output is not Output.FILES and has_card()
        self.wav_dir = Path(os.path.expanduser(config.wav_dir))
        self.count = 0
        self.worker = threading.Thread(target=self._work, daemon=True)

    def say(self, text: str) -> bool:
        """Queue ``text``; False when the queue is full."""
        try:
            self.queue.put_nowait(text)
            return True
        except queue.Full:
            return False

    def _work(self) -> None:
        while (text := self.queue.get()) is not None:
            self.publish(*self.speak(text))

    def speak(self, text: str) -> tuple[str, str, bool, str]:
        """(text, wav, played, error) of saying ``text``."""
        try:
            audio = synthesise(text, self.voice)
        except (AudioError, SynthesisError) as error:
            return text, "", False, str(error)
        if self.card:
            try:
                play(audio, self.config.device)
                return text, "", True, ""
            except SoundCardError as error:
                if self.config.output is Output.SOUND_CARD:
                    return text, "", False, str(error)
        elif self.config.output is Output.SOUND_CARD:
            return text, "", False, "no sound card (aplay -l lists none)"
        self.count += 1
        path = self.wav_dir / f"utterance_{self.count:04d}.wav"
        try:
            self.wav_dir.mkdir(parents=True, exist_ok=True)
            write_wav(path, audio)
        except OSError as error:
            return text, "", False, f"cannot write {path}: {error}"
        return text, str(path), False, ""


def read_config(parameters: dict[str, Any], where: str) -> SpeakConfig:
    """The node's private parameters as its settings."""
    return load_config(SpeakConfig, parameters, where=where, check=_check)


def main(argv: list[str] | None = None) -> None:
    """The node; a bad parameter or speech settings file is one FATAL line, and exit 2."""
    import rospy
    from std_msgs.msg import String

    from rs_msgs.msg import Spoken
    from rs_msgs.node import refuse, start_node

    config = start_node("speak", read_config, argv)
    name = rospy.get_name()
    try:  # ~config: the settings file
        speech = load_speech(config.config or None)
        voice = dataclasses.replace(
            speech.voice,
            name=config.voice_name or speech.voice.name,
            rate=config.voice_rate or speech.voice.rate,
        )
    except (ConfigError, OSError, ValueError) as error:
        refuse("speak", error)
    done = rospy.Publisher("speech/done", Spoken, queue_size=100)

    def publish(text: str, wav: str, played: bool, error: str) -> None:
        if error:
            rospy.logerr('%s: could not say "%s": %s', name, text, error)
        message = Spoken(text=text, wav=wav, played=played, error=error)
        message.header.stamp = rospy.Time.now()
        done.publish(message)

    speaker = Speaker(config, voice, publish)
    if config.output is Output.SOUND_CARD and not speaker.card:
        rospy.logerr("%s: ~output is sound_card but ALSA lists no sound card", name)
    where = "the sound card" if speaker.card else f"WAV files in {speaker.wav_dir}"
    rospy.loginfo(
        "%s: voice %s at %d words/min, speaking to %s", name, voice.name, voice.rate, where
    )

    def heard(message: String) -> None:
        if not speaker.say(message.data):
            rospy.logwarn(
                '%s: %d sentences waiting; dropped "%s"', name, config.queue_size, message.data
            )

    rospy.Subscriber("say", String, heard, queue_size=100)
    speaker.worker.start()
    rospy.spin()
    with contextlib.suppress(queue.Full):
        speaker.queue.put_nowait(None)
