"""The ``brain`` node: the behaviour architecture and failure recovery on ROS (appendix B.3).

``rosrun en_behavior brain _recoverer:=symbolic/calibrated``. Reads its private parameters
into a validated :class:`~en_behavior.config.BrainConfig`, builds the recoverer of the
method ``~recoverer`` names with what its plug-in observes
(:mod:`en_behavior.brain_recoverer`), logs every value of both, and ticks the top-level
behaviour at ``~rate`` Hz of ROS time (simulated time when ``use_sim_time`` is set):

* sensor integration: perception topics (``failure``, ``symbols``, ...) into memory, and
  what people say on ``heard`` (a scene as symbols, a command as the next recovery);
* behaviours: episodes of ``enter_room`` with failure recovery;
* body: the remote behaviours as action goals (``ros_action_executor``): the task a route of
  ``move_base_msgs/MoveBaseAction`` goals, the solutions ``rs_msgs/RecoveryAction`` goals,
  each attempt staged on the world's ``next_attempt`` (``~navigation``).

The brain claims its robot name on the store (a second live brain of that name is
refused) and keeps an experience the store refuses, in memory and in a journal fsynced
beside the store (or in ``~store_journal_fallback``), retrying with a growing delay and
saying so, instead of exiting (``en_behavior.storage.retrying``). At start it stores what
a killed brain left in the journal before it learns; an SQLite store that is gone (its
claim files remain) is refused, unless ``~new_store`` is set.

Publishes ``recovery/decision``, ``recovery/experience`` and ``say``; serves
``recovery/statistics`` (``rs_msgs/GetStatistics``). After ``~attempts`` attempts it logs a
summary and either keeps serving the statistics or, with ``~exit_when_done``, shuts down
with exit status 0 (a launch's required node: the launch ends). See docs/architecture.md.
"""

from __future__ import annotations

import threading
import time
from typing import Any

import numpy as np
import rospy

from en_behavior import remote
from en_behavior.brain import Brain
from en_behavior.brain_recoverer import BrainRecoverer, make_brain_recoverer
from en_behavior.clock import Clock
from en_behavior.config import ConfigError, load_config
from en_behavior.experience import ExperienceStore, describe
from en_behavior.failure_handling import FailureHandler
from en_behavior.memory import Memory
from en_behavior.ros_action_executor import ActionExecutor
from en_behavior.ros_hearing import HearingCache
from en_behavior.ros_perception import PerceptionCache
from en_behavior.ros_reporter import RosRecoveryReporter
from en_behavior.storage import (
    Backend,
    Location,
    StoreError,
    default_robot_name,
    open_store,
    parse_location,
    replay,
)
from en_behavior.storage.journal import ExperienceJournal
from en_behavior.storage.retrying import RetryingStore
from en_behavior.storage.robot_claim import refuse_gone_store
from en_behavior.task import attempt_budget, build_task
from rs_behavior_recovery.recoverer import Recoverer
from rs_msgs.msg import SolutionStatistics
from rs_msgs.node import start_node
from rs_msgs.srv import GetStatistics, GetStatisticsRequest, GetStatisticsResponse
from rs_util.config import flatten

DELIVERY_GRACE = 1.0
"""Wall seconds between the last publish and the shutdown with ``~exit_when_done``."""


class RosClock(Clock):
    """ROS time: follows ``/clock`` when ``use_sim_time`` is set."""

    def now(self) -> float:
        return rospy.get_time()


class StatisticsService:
    """``recovery/statistics``: what was tried and learned so far."""

    def __init__(self, store: ExperienceStore, recoverer: Recoverer, lock: threading.Lock):
        self.store = store
        self.recoverer = recoverer
        self.lock = lock

    def setup(self) -> None:
        rospy.Service("recovery/statistics", GetStatistics, self.handle)

    def handle(self, request: GetStatisticsRequest) -> GetStatisticsResponse:
        behaviour = request.behaviour or None
        summary = self.store.summary(behaviour)
        with self.lock:  # the recoverer's tables change during ticks
            rows = self.recoverer.statistics()
        statistics = [
            SolutionStatistics(
                state=str(state), solution=solution, count=count, mean_reward=mean, std_reward=std
            )
            for state, solution, count, mean, std in rows
        ]
        return GetStatisticsResponse(
            attempts=summary.attempts,
            successes=summary.successes,
            mean_reward=summary.mean_reward,
            statistics=statistics,
        )


def sleep(seconds: float) -> None:
    """Sleep on ROS time; a jump back of simulated time (a restarted simulator) is survived."""
    try:
        rospy.sleep(seconds)
    except rospy.ROSTimeMovedBackwardsException:
        rospy.logwarn("%s: ROS time moved backwards; ticking on", rospy.get_name())


def read_config(parameters: dict[str, Any], where: str) -> BrainRecoverer:
    """The private parameters as a validated config and the recoverer they name."""
    return make_brain_recoverer(load_config(parameters, where=where))


def settings(built: BrainRecoverer) -> dict[str, Any]:
    """What the brain logs at start: every value of its config and, under ``recoverer.``,
    of the recoverer's settings, by dotted key."""
    recoverer = {f"recoverer.{key}": value for key, value in flatten(built.settings).items()}
    return {**flatten(built.config), **recoverer}


def remember(store: ExperienceStore, recoverer: Recoverer, handler: FailureHandler) -> None:
    """Teach the recoverer what the store holds and number new attempts after it."""
    replayed = replay(store, recoverer)
    last_attempt = getattr(store, "last_attempt", None)
    handler.attempts = last_attempt() if last_attempt is not None else replayed
    if replayed:
        rospy.loginfo(
            "%s: learned from %d stored experiences; attempts go on from %d",
            rospy.get_name(),
            replayed,
            handler.attempts,
        )


def open_journal(location: Location, robot: str, fallback: str) -> ExperienceJournal | None:
    """The journal of refused writes to the store at ``location``; None for a store in
    memory, which refuses none."""
    if location.backend is Backend.MEMORY or (
        location.backend is Backend.SQLITE and location.path is None
    ):
        return None
    return ExperienceJournal.for_store(location, robot, fallback or None)


def main(argv: list[str] | None = None) -> None:
    built = start_node("brain", read_config, argv, settings=settings)
    try:
        config, recoverer = built.config, built.recoverer
        location = parse_location(config.experience_store)
        robot = config.robot_name or default_robot_name()
        journal = open_journal(location, robot, config.store_journal_fallback)
        if not config.new_store:  # never an empty store in place of one that is gone
            refuse_gone_store(location, journal.files if journal is not None else [])
        store = open_store(location.url or config.experience_store, robot=robot)
        claim_robot = getattr(store, "claim_robot", None)
        if claim_robot is not None:  # one live brain per robot name and store
            claim_robot()
    except (ConfigError, ValueError, StoreError) as error:
        rospy.logfatal("%s: %s", rospy.get_name(), error)
        raise SystemExit(2) from error
    rospy.loginfo(
        "%s: recoverer %s (%s)", rospy.get_name(), config.recoverer, type(recoverer).__name__
    )
    rospy.loginfo("%s: behaviour instance ids from %d", rospy.get_name(), remote.FIRST_ID)

    # __init__ configures ...
    clock = RosClock()
    memory = Memory(clock, capacity=config.memory_capacity)
    reporter = RosRecoveryReporter()
    handler = FailureHandler(
        recoverer,
        store=store,
        listener=reporter,
        max_attempts=config.task.max_attempts,
        observation_key=config.observation_key,
        failure_key=config.failure_key,
        max_observation_age=config.max_observation_age,
        observation_wait=config.observation_wait,
        timing_origin=config.timing_origin,
    )
    writes = RetryingStore(
        store, reporter.store_fault, config.store_retry_first, config.store_retry_max, journal
    )
    handler.store = writes
    try:
        recovered = writes.recover()  # what a killed brain kept, before anything new
    except OSError as error:
        rospy.logfatal("%s: cannot read the journal %s: %s", rospy.get_name(), journal, error)
        raise SystemExit(2) from error
    if recovered:
        rospy.loginfo(
            "%s: %d experiences from the journal; %d still wait for the store",
            rospy.get_name(),
            recovered,
            writes.waiting,
        )
    if config.replay_experience:
        try:
            remember(writes, recoverer, handler)
        except ValueError as error:  # a stored observation this recoverer cannot learn from
            rospy.logfatal(
                "%s: cannot learn from the stored experience: %s (~replay_experience: false "
                "starts afresh)",
                rospy.get_name(),
                error,
            )
            raise SystemExit(2) from error
    navigation = config.navigation
    executor = ActionExecutor(
        config.task.behaviour,
        navigation.goals,
        navigation.frame,
        navigation.move_base,
        navigation.recovery_ns,
        navigation.world,
        navigation.label_wait,
        navigation.lost_after,
        navigation.result_timeout,
    )
    perception = PerceptionCache(config.perception_sources)
    heard_key = "symbols" if "+" in config.observation_key else config.observation_key
    hearing = HearingCache(config.hearing_topic, handler, heard_key, config.advice_age)
    sensors = [perception.integrate] + ([hearing.integrate] if config.hearing_topic else [])
    root = build_task(
        config.task,
        executor,
        handler,
        np.random.default_rng(config.seed),
        until=attempt_budget(handler, config.attempts),
    )
    brain = Brain(root, memory, rate=config.rate, sensors=sensors, body=[executor.flush])
    service = StatisticsService(writes, recoverer, brain.lock)
    rospy.on_shutdown(writes.close)  # a last try to store what is kept

    # ... setup() creates the middleware ...
    try:
        reporter.setup()
        executor.setup([*config.task.recoveries, *config.task.alternatives])
        perception.setup()
        if config.hearing_topic:
            hearing.setup()
        service.setup()
    except ValueError as error:  # e.g. a perception topic of an unknown message type
        rospy.logfatal("%s: %s", rospy.get_name(), error)
        raise SystemExit(2) from error
    if rospy.get_time() == 0.0:
        rospy.loginfo("%s: use_sim_time is set; waiting for /clock", rospy.get_name())
    while not rospy.is_shutdown() and rospy.get_time() == 0.0:
        rospy.sleep(0.01)

    # ... and the loop ticks.
    try:
        brain.run(sleep=sleep, should_stop=rospy.is_shutdown)
    except rospy.ROSInterruptException:
        return
    if rospy.is_shutdown():
        return
    # The last attempt is closed: learned from, in the store, published.
    rospy.loginfo("%s: done: %s", rospy.get_name(), describe(writes.experiences()))
    if config.exit_when_done:
        # A publish returns before rospy's sender threads wrote the message: give the
        # last decision, experience and sentence time to reach their subscribers.
        time.sleep(DELIVERY_GRACE)
        rospy.loginfo("%s: exit_when_done is set; shutting down", rospy.get_name())
        rospy.signal_shutdown(f"done after {handler.attempts} attempts")  # closes the store
        return
    rospy.loginfo("%s: serving recovery/statistics until shut down", rospy.get_name())
    rospy.spin()
