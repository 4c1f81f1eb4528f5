"""Lossless PNG encodings of the colour and depth images, as image_transport writes them.

- colour: a plain RGB PNG, ``format = "rgb8; png compressed bgr8"``, the message of the
  ``compressed`` transport (compressed_image_transport) for an rgb8 image;
- depth: millimetres as a 16-bit grey PNG behind a 12-byte header (format, two float
  parameters, all zero for 16UC1), ``format = "16UC1; compressedDepth png"``, the message of
  the ``compressedDepth`` transport (compressed_depth_image_transport). 0 mm means no return
  (REP 118); metres are ``mm / 1000``, so depth keeps 1 mm steps.

Why PNG and not raw images in compressed bag chunks: the depth noise of the simulator makes
the depth image the larger part; lossless PNG keeps a failure situation at about 0.3 MB
(bz2 chunks: 0.23 MB but four times slower to write and to read, lz4 chunks: 0.5 MB, which
would put the dataset over 1 GB). docs/dataset.md has the measurements.
"""

from __future__ import annotations

import io
import struct

import numpy as np
from PIL import Image

RGB_FORMAT = "rgb8; png compressed bgr8"
DEPTH_FORMAT = "16UC1; compressedDepth png"
DEPTH_HEADER = struct.pack("<iff", 0, 0.0, 0.0)
"""compressed_depth_image_transport's ConfigHeader: format and two quantisation parameters
(used for 32FC1 only)."""
RGB_PNG_LEVEL = 6
DEPTH_PNG_LEVEL = 2
"""zlib levels: level 2 makes the noisy depth PNG 5% larger than level 9, 10 times faster."""
MAX_MILLIMETRES = np.iinfo(np.uint16).max


class EncodingError(ValueError):
    """Image bytes that are not what the dataset's encodings produce."""


def depth_to_millimetres(depth: np.ndarray) -> np.ndarray:
    """H x W uint16 millimetres of float metres, 0 where NaN (no return)."""
    depth = np.asarray(depth, dtype=np.float32)
    valid = np.isfinite(depth)
    mm = np.zeros(depth.shape, dtype=np.uint16)
    mm[valid] = np.clip(np.rint(depth[valid] * 1000.0), 1, MAX_MILLIMETRES)
    return mm


def millimetres_to_depth(mm: np.ndarray) -> np.ndarray:
    """H x W float32 metres of uint16 millimetres, NaN where 0."""
    depth = np.asarray(mm, dtype=np.float32) / np.float32(1000.0)
    depth[mm == 0] = np.nan
    return depth


def encode_rgb(rgb: np.ndarray) -> bytes:
    """PNG of an H x W x 3 uint8 image."""
    rgb = np.asarray(rgb)
    if rgb.dtype != np.uint8 or rgb.ndim != 3 or rgb.shape[2] != 3:
        raise EncodingError(f"colour image must be H x W x 3 uint8, got {rgb.shape} {rgb.dtype}")
    return _png(Image.fromarray(rgb, "RGB"), RGB_PNG_LEVEL)


def decode_rgb(data: bytes) -> np.ndarray:
    """H x W x 3 uint8 of a colour PNG."""
    image = _open(data)
    if image.mode != "RGB":
        raise EncodingError(f"colour PNG has mode {image.mode}, expected RGB")
    return np.asarray(image, dtype=np.uint8)


def encode_depth(depth: np.ndarray) -> bytes:
    """compressedDepth bytes (header + 16-bit PNG of millimetres) of float metres."""
    mm = depth_to_millimetres(depth)
    image = Image.fromarray(mm.astype("<u2"), "I;16")  # PIL writes it big-endian, as PNG wants
    return DEPTH_HEADER + _png(image, DEPTH_PNG_LEVEL)


def decode_depth_millimetres(data: bytes) -> np.ndarray:
    """H x W uint16 millimetres of compressedDepth bytes."""
    if len(data) <= len(DEPTH_HEADER):
        raise EncodingError(f"compressedDepth data of {len(data)} bytes has no PNG")
    image = _open(data[len(DEPTH_HEADER) :])
    if image.mode not in ("I;16", "I;16B", "I"):
        raise EncodingError(f"depth PNG has mode {image.mode}, expected 16-bit grey")
    return np.asarray(image).astype(np.uint16)


def decode_depth(data: bytes) -> np.ndarray:
    """H x W float32 metres (NaN: no return) of compressedDepth bytes."""
    return millimetres_to_depth(decode_depth_millimetres(data))


def _png(image: Image.Image, level: int) -> bytes:
    stream = io.BytesIO()
    image.save(stream, "PNG", compress_level=level)
    return stream.getvalue()


def _open(data: bytes) -> Image.Image:
    try:
        image = Image.open(io.BytesIO(data), formats=["PNG"])
        image.load()
    except (OSError, SyntaxError, ValueError) as error:
        raise EncodingError(f"not a readable PNG ({error})") from None
    return image
