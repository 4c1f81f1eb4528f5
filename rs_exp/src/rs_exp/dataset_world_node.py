"""The ``dataset_world`` node: scenario failures replayed from the dataset bags, outcomes
from SPEC 2.

The logic is `rs_exp.replay_world` (ROS-free); this is its rospy part. Its behaviours are
actions, as RITA's are (`rs_exp.dataset_world_actions`): the brain's action executor drives
the task as move_base goals and the solutions as Recovery goals. It owns time: it
publishes ``/clock`` (``use_sim_time``), ``~speed`` simulated seconds per wall second,
and holds it still while it replays a situation (``~settle`` wall seconds), so the brain
has the perception before the failure. Its parameters are `DatasetWorldConfig`'s
(`rs_exp.dataset_world_config`); docs/dataset.md describes the replay.
"""

from __future__ import annotations

import dataclasses
import json
import time
from pathlib import Path

import numpy as np
import rospy
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage

from en_sim.perception_answer import PerceptionAnswer
from en_sim.world_behaviours import BehaviourState
from rs_exp.dataset import Dataset
from rs_exp.dataset.errors import DatasetError
from rs_exp.dataset.topics import ReplayTopic
from rs_exp.dataset_world_actions import ActionFront
from rs_exp.dataset_world_config import DatasetWorldConfig, load_config
from rs_exp.replay_world import (
    FAILURE_REASON,
    Command,
    Outcome,
    PlannedAttempt,
    ReplayWorld,
    perception_messages,
    plan_attempts,
    truth_record,
)
from rs_exp.reward import RewardModel
from rs_exp.scenario import load_scenario
from rs_msgs.msg import (
    FailureEvent,
    GroundTruth,
    KeyValue,
    SymbolicRepresentation,
)
from rs_msgs.node import start_node
from rs_util.cli import entry_point

CLASSES = {
    "symbols": SymbolicRepresentation,
    "/tf": TFMessage,
    ReplayTopic.RGB.value: Image,
    ReplayTopic.DEPTH.value: Image,
    ReplayTopic.RGB_INFO.value: CameraInfo,
    ReplayTopic.DEPTH_INFO.value: CameraInfo,
    ReplayTopic.GROUND_TRUTH.value: GroundTruth,
}


@entry_point("dataset_world", DatasetError, report=rospy.logfatal)
def main() -> None:
    """A bad parameter, scenario or dataset is one line in the log, and exit status 2."""
    config = start_node("dataset_world", load_config)
    folder, scenario = Path(config.dataset), load_scenario(config.scenario)
    if config.dataset and config.wait_for_dataset > 0:
        wait_for_index(folder, config.wait_for_dataset)
    # Without a dataset (~dataset: ""), the situations are only told, as ground-truth symbols.
    dataset = Dataset.open(folder, verify=False) if config.dataset else None
    entries = None if dataset is None else dataset.entries
    plan = plan_attempts(scenario, entries, config.seed, config.attempts)
    rospy.loginfo(
        "dataset_world: %d attempts of %s from %s (%d replay a situation of the same state)",
        len(plan),
        scenario.name,
        folder,
        sum(a.shown != a.situation for a in plan),
    )
    front = ActionFront(config.move_base)
    output = RosOutput(
        dataset, front, config.settle, config.truth_symbols, config.perception_timeout
    )
    world = ReplayWorld(
        plan,
        output,
        scenario.reward_model(RewardModel.from_file()),  # the scenario's overrides, if any
        np.random.default_rng(config.seed + 1),
        approach=config.approach,
        journal=Journal(config.journal),
    )
    clock = rospy.Publisher("/clock", Clock, queue_size=10)
    front.setup()
    wait_for_subscribers(config, output, front)
    run(config, world, front, clock)


def wait_for_index(folder: Path, timeout: float) -> None:
    """Until ``folder`` has an index.json newer than now (a generator running beside us)."""
    started, index = time.time(), folder / "index.json"
    deadline = time.monotonic() + timeout
    while not rospy.is_shutdown() and time.monotonic() < deadline:
        if index.is_file() and index.stat().st_mtime >= started - 1.0:
            return
        time.sleep(0.2)
    raise SystemExit(f"dataset_world: no new {index} within {timeout:.0f} s")


class Journal:
    """The outcomes the world reports, appended to ``path`` as JSON lines with the wall
    time they were reported at (``wall``); an abandoned attempt is logged too."""

    def __init__(self, path: str) -> None:
        self.path = Path(path) if path else None

    def __call__(self, outcome: Outcome) -> None:
        if outcome.abandoned:
            rospy.logwarn(
                "dataset_world: attempt %d abandoned: a new enter_room started before its "
                "recovery ended (a restarted brain?)",
                outcome.attempt,
            )
        if self.path is not None:
            with self.path.open("a", encoding="utf-8") as out:
                record = {**dataclasses.asdict(outcome), "wall": time.time()}
                out.write(json.dumps(record) + "\n")


class RosOutput:
    """`WorldOutput` as ROS messages."""

    def __init__(
        self,
        dataset: Dataset | None,
        front: ActionFront,
        settle: float,
        truth_symbols: bool,
        perception_timeout: float,
    ) -> None:
        self.dataset, self.front = dataset, front
        self.settle, self.truth_symbols = settle, truth_symbols
        self.perception_timeout = perception_timeout
        self.perception = {
            name: rospy.Publisher(name, cls, queue_size=10) for name, cls in CLASSES.items()
        }
        self.failure_pub = rospy.Publisher("failure", FailureEvent, queue_size=100)
        self.truth = rospy.Publisher("world/truth", String, queue_size=1000)
        self.answer = PerceptionAnswer()
        if not truth_symbols and dataset is not None:
            rospy.Subscriber("symbols", SymbolicRepresentation, self.answer.received, queue_size=10)

    @property
    def symbols_source(self) -> rospy.Publisher:
        """What whoever makes the symbols listens to: the brain itself takes the ground-truth
        symbols, symbol perception the camera images."""
        truth = self.truth_symbols or self.dataset is None
        return self.perception["symbols" if truth else ReplayTopic.RGB.value]

    def perceive(self, attempt: PlannedAttempt, stamp: float) -> None:
        perceiving = not self.truth_symbols
        self.answer.expect(rospy.Time.from_sec(stamp))
        for name, message in perception_messages(
            self.dataset, attempt, stamp, self.truth_symbols
        ).items():
            self.perception[name].publish(message)
        # The clock stands still until symbol perception has answered for this frame (or
        # perception_timeout wall seconds), then settle: the brain has it before the failure.
        if (
            perceiving
            and self.dataset is not None
            and not self.answer.wait(self.perception_timeout)
        ):
            rospy.logwarn(
                "dataset_world: no symbols for the frame of attempt %d within %.1f s",
                attempt.number,
                self.perception_timeout,
            )
        time.sleep(self.settle)

    def failure(self, command: Command, attempt: PlannedAttempt, stamp: float) -> None:
        truth = None if self.dataset is None else self.dataset.entries[attempt.position].truth
        self.truth.publish(String(data=json.dumps(truth_record(attempt, stamp, truth))))
        event = FailureEvent(
            behaviour_id=command.id,
            behaviour=command.behaviour.value,
            reason=FAILURE_REASON,
            label=attempt.label,
            parameters=[KeyValue(k, v) for k, v in command.parameters],
        )
        event.header.stamp = rospy.Time.from_sec(stamp)
        self.failure_pub.publish(event)

    def status(
        self,
        command: Command,
        state: BehaviourState,
        stamp: float,
        reason: str = "",
        label: str = "",
    ) -> None:
        self.front.status(command, state, reason)


def wait_for_subscribers(config: DatasetWorldConfig, output: RosOutput, front: ActionFront) -> None:
    """Until the brain's action clients, ``~truth_subscribers`` test nodes and whoever makes
    the symbols are connected (at most ``~subscriber_timeout`` wall seconds): they must be
    before the first failure."""
    deadline = time.monotonic() + config.subscriber_timeout
    while (
        not rospy.is_shutdown()
        and time.monotonic() < deadline
        and not (
            front.connected()
            and output.symbols_source.get_num_connections()
            and output.truth.get_num_connections() >= config.truth_subscribers
        )
    ):
        time.sleep(0.05)
    time.sleep(0.5)  # let the remaining subscriptions settle


def run(
    config: DatasetWorldConfig, world: ReplayWorld, front: ActionFront, clock: rospy.Publisher
) -> None:
    """Move simulated time on at ``~speed`` and carry out the goals that came meanwhile."""
    step = config.speed / config.clock_rate
    while not rospy.is_shutdown():
        time.sleep(1.0 / config.clock_rate)
        clock.publish(Clock(clock=rospy.Time.from_sec(world.now + step)))
        for command in world.advance(step, front.take(world)):
            front.refuse(command)
