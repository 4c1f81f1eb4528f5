"""The ``listen`` node: hears utterances and publishes what they mean on ``heard``.

Audio comes from the topic ``speech/audio`` (`rs_msgs/AudioChunk`: 16 kHz mono int16 PCM,
an utterance ending with ``end_of_utterance``), from a WAV file (``~wav``, heard once at the
start) and, with ``~microphone`` set to an ALSA device, from the microphone (utterances cut
at pauses). Each utterance is recognised in grammar mode (``~grammar``: free dictation when
false) and published as `rs_msgs/Heard`: the text and confidence and, when it parses, its
concepts (the speaker ``~speaker`` their source) or its command. What is not understood is
answered on ``say`` (the settings' apology). Bad audio is logged in one line, never fatal.
"""

from __future__ import annotations

import dataclasses
import threading
from typing import TYPE_CHECKING, Any

import numpy as np

from rs_speech.audio import SAMPLE_RATE, AudioError, check, from_bytes, read_wav
from rs_speech.config import Speech, load_speech
from rs_speech.recognition import Recogniser
from rs_speech.understanding import Meaning, Understood, understand
from rs_util.config import ConfigError, load_config

if TYPE_CHECKING:
    from rs_msgs.msg import Heard


@dataclasses.dataclass(frozen=True)
class ListenConfig:
    grammar: bool = True
    """Recognise in grammar mode; false: free dictation with the language model."""
    speaker: str = "person"
    wav: str = ""
    """A WAV file heard once at the start ("" for none)."""
    microphone: str = ""
    """An ALSA capture device to listen on ("" for none)."""
    max_seconds: float = 60.0
    """The longest utterance; a longer stream is refused and dropped."""
    min_confidence: float = -1.0
    """Under this a sentence is not understood; negative: the settings'."""
    apologise: bool = True
    config: str = ""
    """The speech settings (YAML); "" for rs_speech's config/speech.yaml."""


def _check(key: str, value: object) -> None:
    if key == "max_seconds" and isinstance(value, float) and not 0.5 <= value <= 600:
        raise ValueError("must be 0.5-600 s")
    if key == "min_confidence" and isinstance(value, float) and value > 1.0:
        raise ValueError("must be at most 1 (negative: the settings')")


class Listener:
    """Collects chunks into utterances and understands them (no ROS)."""

    def __init__(self, config: ListenConfig, speech: Speech, recogniser: Recogniser) -> None:
        self.config = config
        self.speech = speech
        self.recogniser = recogniser
        self.min_confidence = (
            config.min_confidence if config.min_confidence >= 0 else speech.config.min_confidence
        )
        self.lock = threading.Lock()
        self.buffer: list[np.ndarray] = []
        self.buffered = 0
        self.dropped = False

    def chunk(self, data: bytes, rate: int, end: bool) -> Understood | None:
        """Add a chunk; the meaning of the utterance when it ends. :class:`AudioError` for
        bad audio, after which the rest of the utterance is dropped up to its end."""
        with self.lock:
            dropped = self.dropped
            if not dropped:
                try:
                    self._add(data, rate)
                except AudioError:
                    self.dropped = True
                    if end:
                        self._reset()
                    raise
            if not end:
                return None
            audio = np.concatenate(self.buffer) if self.buffer else np.zeros(0, np.int16)
            self._reset()
        return None if dropped else self.hear(audio)

    def _add(self, data: bytes, rate: int) -> None:
        if rate != SAMPLE_RATE:
            raise AudioError(f"audio chunk at {rate} Hz; the listener takes {SAMPLE_RATE} Hz")
        samples = from_bytes(data)
        self.buffered += samples.size
        if self.buffered > self.config.max_seconds * SAMPLE_RATE:
            raise AudioError(
                f"an utterance longer than {self.config.max_seconds:g} s (~max_seconds): "
                "dropped up to its end"
            )
        self.buffer.append(samples)

    def _reset(self) -> None:
        self.buffer, self.buffered, self.dropped = [], 0, False

    def hear(self, audio: np.ndarray) -> Understood:
        """The meaning of one utterance; AudioError for bad audio."""
        samples = check(audio, SAMPLE_RATE, self.config.max_seconds)
        grammar = self.speech.grammar if self.config.grammar else None
        heard = self.recogniser.recognise(samples, grammar)
        return understand(heard, self.speech.ontology, self.speech.commands, self.min_confidence)


def heard_message(understood: Understood, speaker: str) -> Heard:
    """An `rs_msgs/Heard` of what was understood."""
    import rospy

    from rs_msgs.concepts import concept_msg
    from rs_msgs.msg import Heard

    message = Heard(
        text=understood.sentence,
        confidence=understood.confidence,
        meaning=understood.meaning.value,
        speaker=speaker,
        concepts=[concept_msg(concept) for concept in understood.concepts],
        command=understood.command.value if understood.command else "",
        reason=understood.reason,
    )
    message.header.stamp = rospy.Time.now()
    message.header.frame_id = speaker
    return message


def read_config(parameters: dict[str, Any], where: str) -> ListenConfig:
    """The node's private parameters as its settings."""
    return load_config(ListenConfig, parameters, where=where, check=_check)


def main(argv: list[str] | None = None) -> None:
    """The node; a bad parameter or speech settings file is one FATAL line, and exit 2."""
    import rospy
    from std_msgs.msg import String

    from rs_msgs.msg import AudioChunk, Heard
    from rs_msgs.node import refuse, start_node

    config = start_node("listen", read_config, argv)
    name = rospy.get_name()
    try:
        speech = load_speech(config.config or None)
    except (ConfigError, OSError, ValueError) as error:  # ~config: the settings file
        refuse("listen", error)
    listener = Listener(config, speech, Recogniser(max_seconds=config.max_seconds))
    publisher = rospy.Publisher("heard", Heard, queue_size=10, latch=True)
    say = rospy.Publisher("say", String, queue_size=10)

    def report(understood: Understood | None, where: str) -> None:
        if understood is None:
            return
        rospy.loginfo(
            '%s: heard "%s" (%.3f) from %s: %s %s',
            name,
            understood.sentence,
            understood.confidence,
            where,
            understood.meaning.value,
            understood.reason,
        )
        publisher.publish(heard_message(understood, config.speaker))
        if understood.meaning is Meaning.NOT_UNDERSTOOD and config.apologise:
            say.publish(String(data=speech.config.apology))

    def on_chunk(message: AudioChunk) -> None:
        try:
            understood = listener.chunk(
                bytes(message.data), message.sample_rate, message.end_of_utterance
            )
        except AudioError as error:
            rospy.logerr("%s: speech/audio: %s", name, error)
            return
        report(understood, "speech/audio")

    rospy.Subscriber("speech/audio", AudioChunk, on_chunk, queue_size=1000)
    if config.microphone:
        from rs_speech.microphone import listen_on

        threading.Thread(
            target=listen_on, args=(config.microphone, listener, report, rospy), daemon=True
        ).start()
    rospy.sleep(0.5)  # let the subscribers of heard and say connect
    if config.wav:
        try:
            report(listener.hear(read_wav(config.wav)), config.wav)
        except AudioError as error:
            rospy.logerr("%s: ~wav: %s", name, error)
    rospy.loginfo(
        "%s: listening on %s (%s)",
        name,
        "speech/audio",
        "grammar" if config.grammar else "free dictation",
    )
    rospy.spin()
