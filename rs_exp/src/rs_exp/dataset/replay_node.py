"""Publish one dataset sample on the camera topics (the thin rospy part of `replay`).

    python -m rs_exp.dataset.replay_node --dataset data/dataset --kind failure --index 17

Publishers are latched, so a node that subscribes later still gets the sample; with
``--rate`` the sample is published again at that rate (new stamps) until shutdown.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path

import rospy
from sensor_msgs.msg import CameraInfo, Image

from rs_msgs.msg import GroundTruth
from rs_msgs.node import start_node
from rs_util.cli import ArgumentParser, entry_point, non_negative_int

from .errors import DatasetError
from .reader import Dataset, Sample
from .replay import replay_messages
from .topics import ReplayTopic

_CLASSES = {
    ReplayTopic.RGB: Image,
    ReplayTopic.DEPTH: Image,
    ReplayTopic.RGB_INFO: CameraInfo,
    ReplayTopic.DEPTH_INFO: CameraInfo,
    ReplayTopic.GROUND_TRUTH: GroundTruth,
}


class SampleReplayer:
    """Latched publishers of the replay topics; `publish` sends one sample."""

    def __init__(self) -> None:
        self.publishers = {
            topic: rospy.Publisher(topic.value, _CLASSES[topic], queue_size=1, latch=True)
            for topic in ReplayTopic
        }

    def publish(self, sample: Sample, keep_stamp: bool = False) -> None:
        messages = replay_messages(sample, None if keep_stamp else rospy.Time.now())
        for topic, message in messages.items():
            self.publishers[topic].publish(message)


@entry_point("dataset_replay", DatasetError)
def main(argv: Sequence[str] | None = None) -> int:
    parser = ArgumentParser(prog="dataset_replay", description=__doc__.split("\n\n")[0])
    parser.add_argument("--dataset", type=Path, default=Path("data/dataset"))
    parser.add_argument("--kind", choices=["failure", "training"], default="failure")
    parser.add_argument(
        "--index",
        type=non_negative_int,
        default=0,
        help="situation index (failure) or training sample number",
    )
    parser.add_argument("--rate", type=float, default=0.0, help="Hz; 0: publish once")
    parser.add_argument(
        "--keep-stamp", action="store_true", help="the dataset's stamp instead of the current time"
    )
    args = parser.parse_args(rospy.myargv(sys.argv[1:] if argv is None else list(argv)))
    # Its settings are its arguments, logged one a line as every node's are.
    start_node("dataset_replay", lambda _parameters, _where: args, settings=vars)
    with Dataset.open(args.dataset, verify=False) as dataset:
        position = next(
            (
                i
                for i, e in enumerate(dataset.entries)
                if e.kind == args.kind and e.index == args.index
            ),
            None,
        )
        if position is None:
            parser.error(f"no {args.kind} sample {args.index} in {args.dataset}")
        sample = dataset.sample(position)
    replayer = SampleReplayer()
    rospy.loginfo("replaying %s %d: %s", args.kind, args.index, sample.sentence)
    replayer.publish(sample, args.keep_stamp)
    if args.rate > 0.0:
        rate = rospy.Rate(args.rate)
        while not rospy.is_shutdown():
            rate.sleep()
            replayer.publish(sample, args.keep_stamp)
    else:
        rospy.spin()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
