"""The arena stages the failures of a plan given by name, and refuses a name it cannot load."""

from dataclasses import dataclass

import pytest

from en_sim import Pose2D
from en_sim.live.config import load_config
from en_sim.live.failures import NoFailures, StagedFailure, load_failure_plan
from en_sim.live.world import ArenaWorld, FailureNotice, Report
from en_sim.world_behaviours import BehaviourState, behaviour_of, command_of
from rs_util.concepts import Concept
from rs_util.config import ConfigError

PLAN = f"{__name__}:BallEveryTime"


@dataclass(frozen=True)
class Placed:
    concept: Concept
    pose: Pose2D


@dataclass(frozen=True)
class Situation:
    placed: tuple[Placed, ...]
    robot: Pose2D


class BallEveryTime:
    """A plan of this test's own: a red ball in the middle of the doorway at every attempt."""

    def __init__(self, scenario: str, seed: int, attempts: int) -> None:
        self.attempts = attempts
        self.scenario = scenario

    def __len__(self) -> int:
        return self.attempts

    def __getitem__(self, attempt: int) -> StagedFailure:
        ball = Concept("ball", "red")
        situation = Situation((Placed(ball, Pose2D(1.2, 0.0, 0.0)),), Pose2D(0.0, 0.0, 0.0))
        return StagedFailure(situation, 7, "ball", "push", (ball,))


def not_a_plan(scenario: str, seed: int, attempts: int) -> int:
    return attempts


def test_a_plan_named_module_and_callable_gets_the_episode_settings():
    plan = load_failure_plan(PLAN, "any scenario", seed=3, attempts=2)
    assert isinstance(plan, BallEveryTime) and len(plan) == 2 and plan.scenario == "any scenario"


def test_no_name_stages_no_failure():
    assert len(load_failure_plan("", "scenario1", 1, 100)) == 0
    with pytest.raises(IndexError):
        NoFailures()[0]


@pytest.mark.parametrize(
    "name, words",
    [
        ("no_colon", "is not of the form module:callable"),
        (":BallEveryTime", "is not of the form module:callable"),
        ("en_sim.no_such_module:Plan", "cannot import 'en_sim.no_such_module'"),
        (f"{__name__}:NoSuchPlan", "has no 'NoSuchPlan'"),
        (f"{__name__}:PLAN", "is not callable"),
        ("en_sim:Pose2D", "makes no plan"),
        (f"{__name__}:not_a_plan", "made a int, not a plan"),
        ("..relative:Plan", "cannot import '..relative'"),
    ],
)
def test_a_plan_that_cannot_be_loaded_is_refused_naming_the_key(name, words):
    with pytest.raises(ConfigError, match="episode.failures") as refused:
        load_failure_plan(name, "scenario1", 1, 10)
    assert words in str(refused.value)


def test_the_world_stages_the_plans_failure_and_reports_its_truth():
    config = load_config({"episode.failures": PLAN, "episode.attempts": 1})
    world = ArenaWorld(config).setup()
    try:
        world.command(1, behaviour_of("enter_room"), command_of("start"), {"entrance": "2"})
        ended = (BehaviourState.FAILED, BehaviourState.FINISHED)
        seen: list = []
        while world.now < 60.0 and not any(
            isinstance(item, Report) and item.state in ended for item in seen
        ):
            world.tick()
            seen += world.take_outbox()
        notice = next(item for item in seen if isinstance(item, FailureNotice))
        report = next(item for item in seen if isinstance(item, Report) and item.state in ended)
        assert report.state is BehaviourState.FAILED and report.label == "ball"
        assert (notice.label, notice.best) == ("ball", "push")
        assert world.episode.situation == 7 and "ball" in world.sim.object_poses()
    finally:
        world.close()


def test_random_plan_names_load_a_plan_or_are_refused_in_one_line():
    import numpy as np

    rng = np.random.default_rng(5)
    pieces = [
        "",
        ":",
        ".",
        "en_sim",
        "live",
        "failures",
        "NoFailures",
        "os",
        "path",
        "x",
        "rs_exp",
        "\x00",
        " ",
        "é",
        __name__,
        "BallEveryTime",
        "PLAN",
        "..",
        "-",
    ]
    loaded = refused = 0
    for _ in range(1000):
        name = "".join(str(rng.choice(pieces)) for _ in range(int(rng.integers(0, 5))))
        try:
            plan = load_failure_plan(name, "scenario1", 1, 3)
        except ConfigError as error:
            assert str(error).startswith("episode.failures: ") and "\n" not in str(error)
            refused += 1
        else:
            assert len(plan) >= 0
            loaded += 1
    assert loaded and refused
