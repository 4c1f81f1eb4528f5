"""Bad audio gets one clear error; noise is added at the signal-to-noise ratio asked."""

import numpy as np
import pytest

from rs_speech.audio import AudioError, check, read_wav, resample, with_noise, write_wav


@pytest.mark.parametrize(
    ("samples", "rate", "message"),
    [
        (np.zeros(0, np.int16), 16000, "empty audio"),
        (np.zeros(16000, np.int16), 44100, "audio at 44100 Hz; the recogniser takes 16000 Hz"),
        (np.zeros(16000 * 600, np.int16), 16000, "audio of 600.0 s; at most 60 s"),
        (np.array([0.0, np.nan, 1.0]), 16000, "audio has 1 samples that are NaN or infinite"),
        (np.zeros((100, 2), np.int16), 16000, "audio of shape \\(100, 2\\); expected one mono"),
    ],
)
def test_bad_audio_is_refused_saying_what_is_wrong(samples, rate, message):
    with pytest.raises(AudioError, match=message):
        check(samples, rate)


def test_a_wav_file_of_another_rate_is_refused_or_resampled(tmp_path):
    path = tmp_path / "a.wav"
    tone = (1000 * np.sin(np.arange(22050) * 0.1)).astype(np.int16)
    write_wav(path, tone, 22050)
    with pytest.raises(AudioError, match="a.wav: audio at 22050 Hz; expected 16000 Hz"):
        read_wav(path)
    assert read_wav(path, resample_to_16k=True).size == 16000
    (tmp_path / "b.wav").write_bytes(b"not a wav")
    with pytest.raises(AudioError, match="b.wav: not a readable WAV file"):
        read_wav(tmp_path / "b.wav")


def test_resampling_keeps_the_duration():
    assert resample(np.zeros(44100), 44100).size == 16000


def test_noise_is_added_at_the_asked_signal_to_noise_ratio():
    rng = np.random.default_rng(0)
    speech = (8000 * np.sin(np.arange(32000) * 0.05)).astype(np.int16)
    noisy = with_noise(speech, 10.0, rng).astype(float) - speech
    snr = 10 * np.log10(np.mean(speech.astype(float) ** 2) / np.mean(noisy**2))
    assert abs(snr - 10.0) < 0.5
