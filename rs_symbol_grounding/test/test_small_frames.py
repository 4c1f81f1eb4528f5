"""Frames too small for the normals' window, from Python: one `FrameTooSmallError` (a
`ValueError`) whose one line names the size, never a crash of the process.

A frame of a single pixel, row or column ended the Python process with a segmentation fault
inside PCL's integral images; the core now refuses it before that stage (``validation.hpp``).
"""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

from rs_symbol_grounding.config import FilterConfig, PerceptionConfig
from rs_symbol_grounding.perception import FrameTooSmallError, Intrinsics, segment

SHAPES = [(1, 1), (1, 640), (480, 1), (2, 3), (8, 8), (20, 20), (20, 640), (480, 20)]
"""Below 21 pixels a side: the default normal_smoothing 10 at stride 2 (border 5 cells)."""


def frame(height, width, z=2.0):
    depth = np.full((height, width), z, np.float32)
    rgb = np.full((height, width, 3), 128, np.uint8)
    return depth, rgb, Intrinsics(0.9 * width, 0.9 * width, (width - 1) / 2, (height - 1) / 2)


@pytest.mark.parametrize(("height", "width"), SHAPES)
def test_a_frame_smaller_than_the_normals_window_is_refused_naming_its_size(height, width):
    with pytest.raises(FrameTooSmallError) as error:
        segment(*frame(height, width))
    message = str(error.value)
    assert isinstance(error.value, ValueError)
    assert f"frame of {height}x{width} pixels" in message and "at least 21x21" in message
    assert "segmentation.normal_smoothing" in message and "\n" not in message


def test_the_least_frame_is_perceived_and_one_pixel_less_is_refused():
    config = PerceptionConfig(filter=FilterConfig(floor_tolerance=0.0))
    assert isinstance(segment(*frame(21, 21), config=config), list)
    with pytest.raises(FrameTooSmallError):
        segment(*frame(21, 20), config=config)


def test_an_all_nan_frame_of_a_single_pixel_is_a_value_error():
    depth, rgb, k = frame(1, 1, np.nan)
    with pytest.raises(ValueError, match="no valid pixel"):
        segment(depth, rgb, k)


def test_the_process_survives_every_small_frame():
    # In a process of its own: before the checks, this crashed instead of raising.
    script = textwrap.dedent(
        f"""
        import numpy as np
        from rs_symbol_grounding.perception import Intrinsics, segment
        for h, w in {SHAPES!r} + [(1, 1)] * 20:
            for z in (2.0, np.nan, np.inf, 0.6):
                try:
                    segment(np.full((h, w), z, np.float32), np.zeros((h, w, 3), np.uint8),
                            Intrinsics(500.0, 500.0, w / 2, h / 2))
                except ValueError:
                    pass
        print("survived")
        """
    )
    done = subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=120, check=False
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip() == "survived"
