"""A camera's recording as a rosbag: labelled real frames on the topics a Kinect's driver
publishes, stamped at its rate, for `symbol_perception.launch` to hear as from the camera.

    rosrun rs_exp camera_bag --data data/mOSD --split test --frames 0-5 --out mosd.bag
    rosbag play --clock mosd.bag        # with use_sim_time (docs/perception.md)

Each frame (an organised PCD file, `rs_symbol_grounding.recordings`) becomes the messages
of the ``openni``/``freenect`` drivers' registered output, all with one header (the frame's
stamp, the colour camera's optical frame), so the node's synchroniser pairs them:
``camera/rgb/image_raw`` (``rgb8``), ``camera/depth/image_raw`` (``16UC1`` millimetres, 0
without depth, as the drivers give it) and ``camera/rgb/camera_info`` (the intrinsics the
recording's points give, no distortion). Frame k of the bag is stamped ``start + k / rate``:
30 Hz is a Kinect's (and Xtion's) frame rate; ``--repeat`` plays the frames over again,
each time with new stamps, for longer runs.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from rs_exp.perception.node_load import IntrinsicsInfo
from rs_exp.perception.real_depth import frame_paths
from rs_symbol_grounding.recordings import LabelledFrame, load_labelled_frame
from rs_util.cli import ArgumentParser, entry_point, positive_int

KINECT_RATE = 30.0
"""Frames per second of a Kinect v1 / PrimeSense camera at 640 x 480."""
CAMERA_FRAME = "camera_rgb_optical_frame"
"""The optical frame of the drivers' registered colour and depth."""
TOPICS = ("camera/rgb/image_raw", "camera/depth/image_raw", "camera/rgb/camera_info")
"""What the ``symbol_perception`` node subscribes to with ``~input: images``."""
START = 100.0
"""The stamp of the bag's first frame, seconds (a fixed one: the same frames give the same
bag)."""


def frame_messages(frame: LabelledFrame, stamp: float, frame_id: str = CAMERA_FRAME) -> list[Any]:
    """The frame's colour Image, depth Image and CameraInfo messages (in `TOPICS` order)."""
    import rospy
    from std_msgs.msg import Header

    from rs_msgs.camera import camera_info_msg, image_msg

    head = Header(stamp=rospy.Time.from_sec(stamp), frame_id=frame_id)
    depth = frame.depth
    millimetres = np.where(np.isfinite(depth), np.round(depth * 1000.0), 0).astype("<u2")
    return [
        image_msg(np.ascontiguousarray(frame.rgb, dtype=np.uint8), "rgb8", head),
        image_msg(millimetres, "16UC1", head),
        camera_info_msg(IntrinsicsInfo(frame.depth.shape, frame.intrinsics), head),
    ]


def write_camera_bag(
    frames: Sequence[LabelledFrame],
    path: str | os.PathLike,
    rate: float = KINECT_RATE,
    repeat: int = 1,
    start: float = START,
) -> list[float]:
    """A bag of the frames, `repeat` times over, at `rate` Hz; the stamps written, in order.
    Written under a temporary name and renamed when whole."""
    import rosbag
    import rospy

    path = Path(path)
    temporary = path.with_name(f".{path.name}.partial")
    stamps = []
    bag = rosbag.Bag(os.fspath(temporary), "w", compression=rosbag.Compression.NONE)
    try:
        for k in range(repeat * len(frames)):
            stamp = start + k / rate
            messages = frame_messages(frames[k % len(frames)], stamp)
            for topic, message in zip(TOPICS, messages, strict=True):
                bag.write(topic, message, t=rospy.Time.from_sec(stamp))
            stamps.append(stamp)
    except BaseException:
        bag.close()
        temporary.unlink(missing_ok=True)
        raise
    bag.close()
    os.replace(temporary, path)
    return stamps


def parse_frames(text: str, split: str) -> list[str]:
    """``0-3,7`` as the names ``<split>0 .. <split>3, <split>7``."""
    names: list[str] = []
    for part in text.split(","):
        first, _, last = part.strip().partition("-")
        if not first.isdigit() or (last and not last.isdigit()):
            raise ValueError(f"--frames: {part!r} is not a number or a range (e.g. 0-3,7)")
        names += [f"{split}{n}" for n in range(int(first), int(last or first) + 1)]
    return names


def main(argv: list[str] | None = None) -> int:
    return entry_point("camera_bag")(_main)(argv)


def _main(argv: list[str]) -> None:
    parser = ArgumentParser(prog="camera_bag", description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", required=True, help="the mOSD folder (learn/, test/)")
    parser.add_argument("--split", default="test", choices=("learn", "test"))
    parser.add_argument("--frames", default="0-5", help="frame numbers, e.g. 0-3,7")
    parser.add_argument("--rate", type=float, default=KINECT_RATE, help="frames per second")
    parser.add_argument("--repeat", type=positive_int, default=1, help="times over")
    parser.add_argument("--out", required=True, help="the bag to write")
    args = parser.parse_args(argv)
    if not args.rate > 0:
        parser.error(f"--rate: must be above 0, not {args.rate}")
    wanted = parse_frames(args.frames, args.split)
    paths = {p.stem: p for p in frame_paths(args.data, args.split)}
    missing = [n for n in wanted if n not in paths]
    if missing:
        raise ValueError(f"--frames: no {missing[0]}.pcd in {Path(args.data) / args.split}")
    frames = [load_labelled_frame(paths[n]) for n in wanted]
    stamps = write_camera_bag(frames, args.out, args.rate, args.repeat)
    print(
        f"camera_bag: {len(stamps)} frames ({', '.join(wanted)}) at {args.rate:g} Hz, "
        f"{stamps[-1] - stamps[0] + 1.0 / args.rate:.2f} s, in {args.out}"
    )
