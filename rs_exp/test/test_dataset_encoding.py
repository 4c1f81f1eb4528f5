"""Lossless PNG encodings of the colour and depth images (image_transport's formats)."""

import struct
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from rs_exp.dataset import encoding  # noqa: E402

RNG = np.random.default_rng(3)


def test_a_colour_image_survives_its_png_bit_for_bit():
    rgb = RNG.integers(0, 256, (48, 64, 3), dtype=np.uint8)
    assert np.array_equal(encoding.decode_rgb(encoding.encode_rgb(rgb)), rgb)


def test_depth_keeps_millimetres_and_no_return_stays_no_return():
    depth = RNG.uniform(0.5, 4.5, (48, 64)).astype(np.float32)
    depth[:5] = np.nan
    back = encoding.decode_depth(encoding.encode_depth(depth))
    assert back.dtype == np.float32
    assert np.array_equal(np.isnan(back), np.isnan(depth))
    assert np.nanmax(np.abs(back - depth)) <= 0.0005 + 1e-6


def test_depth_bytes_are_compressed_depth_image_transport_s_header_and_a_16_bit_png():
    data = encoding.encode_depth(np.full((4, 6), 1.234, np.float32))
    assert struct.unpack("<iff", data[:12]) == (0, 0.0, 0.0)
    assert data[12:20] == b"\x89PNG\r\n\x1a\n"
    assert data[12 + 24] == 16  # IHDR bit depth
    assert np.all(encoding.decode_depth_millimetres(data) == 1234)
    assert encoding.DEPTH_FORMAT.startswith("16UC1; compressedDepth")


def test_zero_millimetres_is_no_return_and_a_tiny_depth_is_not_zero():
    mm = encoding.depth_to_millimetres(np.array([[np.nan, 0.0001, 2.0]], np.float32))
    assert mm.tolist() == [[0, 1, 2000]]


@pytest.mark.parametrize("data", [b"", b"not a png", encoding.DEPTH_HEADER + b"\x89PNG\r\n"])
def test_bytes_that_are_no_png_raise_an_encoding_error(data):
    with pytest.raises(encoding.EncodingError):
        encoding.decode_depth(data)
    with pytest.raises(encoding.EncodingError):
        encoding.decode_rgb(data)


def test_a_depth_png_is_not_taken_for_a_colour_image():
    with pytest.raises(encoding.EncodingError, match="mode"):
        encoding.decode_rgb(encoding.encode_depth(np.ones((4, 4), np.float32))[12:])
