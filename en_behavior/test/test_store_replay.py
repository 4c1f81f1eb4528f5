"""Restart without forgetting: a restarted learner replays the store and chooses as before.

A brain learns for a while with a durable store, stops (a restart, a crash), and a new
brain replays the store into a fresh learner and goes on. With randomness drawn from
(seed, attempt) the restarted learner makes exactly the choices an uninterrupted one
makes; so do the real recoverers, which draw each choice from (seed, attempt).
"""

import numpy as np
import pytest

from en_behavior.experience import Experience, InMemoryExperienceStore
from en_behavior.storage import SqlExperienceStore, context_from_experience, replay
from rs_behavior_recovery.ground_truth import GroundTruthRecoverer
from rs_behavior_recovery.methods import method_config
from rs_behavior_recovery.recoverer import Decision, FailureContext, Recoverer

SOLUTIONS = ("continue", "push", "ask", "alternative_route")
STATES = {"none": "continue", "ball": "push", "box": "alternative_route", "person": "ask"}
ATTEMPTS = 200


class SeededBandit(Recoverer):
    """epsilon-greedy per state; every random draw comes from (seed, attempt)."""

    def __init__(self, epsilon=0.1, random_state=0):
        self.epsilon = epsilon
        self.random_state = random_state
        self.count_: dict[tuple[str, str], int] = {}
        self.total_: dict[tuple[str, str], float] = {}
        self.attempts_ = 0

    def choose(self, context):
        rng = np.random.default_rng([self.random_state, self.attempts_])
        options = list(context.options)
        if rng.random() < self.epsilon:
            return Decision(options[int(rng.integers(len(options)))], state=context.label)
        means = [
            self.total_.get((context.label, o), 0.0) / self.count_.get((context.label, o), 1)
            for o in options
        ]
        untried = [o for o in options if (context.label, o) not in self.count_]
        pool = untried or [o for o, m in zip(options, means, strict=True) if m == max(means)]
        return Decision(pool[int(rng.integers(len(pool)))], state=context.label)

    def learn(self, context, decision, reward):
        key = (context.label, decision.solution)
        self.count_[key] = self.count_.get(key, 0) + 1
        self.total_[key] = self.total_.get(key, 0.0) + reward
        self.attempts_ += 1


def world(attempt, solution=None, seed=5):
    """The failure state of ``attempt`` and the reward of ``solution`` in it (SPEC 2)."""
    rng = np.random.default_rng([seed, attempt])
    state = list(STATES)[int(rng.integers(len(STATES)))]
    if solution is None:
        return state
    p = 0.9 if solution == STATES[state] else 0.5 if solution == "alternative_route" else 0.0
    return state, (1.0 / (10.0 + rng.uniform(-2.5, 2.5)) if rng.random() < p else 0.0)


def remembered(attempt, observation, state, solution, reward):
    """The experience the brain stores of a continue-technique attempt of 10 s."""
    return Experience(
        attempt=attempt,
        behaviour="enter_room",
        parameters={},
        observation=observation,
        state=state,
        solution=solution,
        technique="continue",
        success=reward > 0,
        duration=10.0,
        d_o=10.0,
        d_a=0.0,
        reward=reward,
        stamp=float(attempt),
    )


def live(learner, store, attempts):
    """The brain's loop: choose, act, learn, remember; returns the choices."""
    choices = []
    for attempt in attempts:
        label = world(attempt)
        # What the symbolic recoverer sees; the ground-truth one reads the label.
        observation = "" if label == "none" else f"nearby-red-middle-{label}"
        context = FailureContext(
            behaviour="enter_room",
            options=SOLUTIONS,
            label=label,
            observation=tuple(observation.split()),
            stamp=float(attempt),
        )
        decision = learner.choose(context)
        _, reward = world(attempt, decision.solution)
        learner.learn(context, decision, reward)
        store.add(remembered(attempt, observation, context.label, decision.solution, reward))
        choices.append(decision.solution)
    return choices


def restarted(make_learner, path, stop):
    """Learn attempts 1..stop, restart from the store, learn stop+1..ATTEMPTS."""
    with SqlExperienceStore(path, robot="amigo") as store:
        before = live(make_learner(), store, range(1, stop + 1))
    with SqlExperienceStore(path, robot="amigo") as store:  # a new brain process
        learner = make_learner()
        assert replay(store, learner) == stop
        after = live(learner, store, range(stop + 1, ATTEMPTS + 1))
        return before + after, learner, store.experiences()


@pytest.mark.parametrize("stop", [1, 57, 150, 199])
def test_a_restarted_learner_makes_exactly_the_choices_of_an_uninterrupted_one(tmp_path, stop):
    uninterrupted = InMemoryExperienceStore()
    expected = live(SeededBandit(random_state=3), uninterrupted, range(1, ATTEMPTS + 1))
    choices, _, remembered = restarted(
        lambda: SeededBandit(random_state=3), tmp_path / "experience.db", stop
    )
    assert choices == expected
    assert remembered == uninterrupted.experiences()
    assert sum(c == STATES[world(n)] for n, c in enumerate(expected, 1)) > ATTEMPTS * 0.6


@pytest.mark.parametrize("stop", [1, 57, 150])
@pytest.mark.parametrize(
    "name",
    [
        "ground_truth",
        "ground_truth_ie",
        "symbolic",
        "symbolic_calibrated",
        "symbolic_induced",
        "symbolic_induced_averaged",
    ],
)
def test_a_restarted_recoverer_makes_exactly_the_choices_of_an_uninterrupted_one(
    tmp_path, name, stop
):
    from rs_behavior_recovery import registry

    def make():
        if name == "ground_truth_ie":
            return registry.create(
                "ground_truth", {"exploration": {"scheme": "ie"}}, random_state=3
            )
        if name.startswith("symbolic_"):
            preset = method_config(name.replace("_", "/", 1))
            return registry.create("symbolic", preset, random_state=3)
        return registry.create(name, random_state=3)

    uninterrupted = InMemoryExperienceStore()
    expected = live(make(), uninterrupted, range(1, ATTEMPTS + 1))
    choices, _, _ = restarted(make, tmp_path / "experience.db", stop)
    assert choices == expected


def test_replay_gives_the_ground_truth_recoverer_back_its_learned_table(tmp_path):
    uninterrupted = GroundTruthRecoverer(random_state=3)
    store = InMemoryExperienceStore()
    live(uninterrupted, store, range(1, 121))
    with SqlExperienceStore(tmp_path / "experience.db") as durable:
        for experience in store:
            durable.add(experience)
    with SqlExperienceStore(tmp_path / "experience.db") as reopened:
        fresh = GroundTruthRecoverer(random_state=3)
        replay(reopened, fresh)
    assert sorted(fresh.statistics()) == sorted(uninterrupted.statistics())
    assert fresh.batch_.attempts_.tolist() == uninterrupted.batch_.attempts_.tolist()


def test_the_default_context_gives_back_label_observation_and_parameters():
    experience = Experience(
        attempt=1,
        behaviour="enter_room",
        parameters={"entrance": 2},
        observation="nearby-red-middle-ball distant-blue-left-box",
        state="ball",
        solution="push",
        technique="halt_and_resume",
        success=True,
        duration=9.0,
        d_o=9.0,
        d_a=0.0,
        reward=1 / 9,
        stamp=4.0,
    )
    context = context_from_experience(experience)
    assert (context.behaviour, context.label, context.stamp) == ("enter_room", "ball", 4.0)
    assert context.observation == ("nearby-red-middle-ball", "distant-blue-left-box")
    assert context.parameters == {"entrance": 2}
    nothing = context_from_experience(
        Experience(**{**experience.__dict__, "observation": "nothing"})
    )
    assert nothing.observation == ()


def test_replay_of_one_behaviour_skips_the_others():
    learner = SeededBandit()
    experiences = [
        Experience(
            attempt=n,
            behaviour=b,
            parameters={},
            observation="",
            state="s",
            solution="push",
            technique="continue",
            success=True,
            duration=1.0,
            d_o=1.0,
            d_a=0.0,
            reward=1.0,
            stamp=0.0,
        )
        for n, b in enumerate(["enter_room", "grasp", "enter_room"], 1)
    ]
    assert replay(experiences, learner, behaviour="enter_room") == 2
    assert learner.count_ == {("s", "push"): 2}


def snapshot(label, attempt):
    """A colour and depth image of ``label`` in front of the robot, a little noisy."""
    rng = np.random.default_rng([9, attempt])
    hue = {"none": (40, 40, 40), "ball": (200, 30, 30), "box": (150, 100, 40)}
    colour = np.full((24, 32, 3), 180, dtype=np.uint8)
    colour[6:18, 8:24] = hue.get(label, (30, 30, 200))
    depth = np.full((24, 32), 4.0, dtype=np.float32)
    depth[6:18, 8:24] = 1.8 + rng.uniform(-0.05, 0.05)
    return {"colour": colour, "depth": depth}


@pytest.mark.parametrize("preset", ["objects", "views", "discovery"])
def test_a_restarted_non_symbolic_recoverer_learns_its_snapshots_again(tmp_path, preset):
    # The store keeps the features the recoverer computed (FailureHandler.stored_observation):
    # a restarted brain learns them again and chooses as the uninterrupted one.
    from en_behavior.failure_handling import FailureHandler
    from rs_behavior_recovery import registry
    from rs_behavior_recovery.methods import method_config

    def make():
        return registry.create(
            "non_symbolic", method_config(f"non_symbolic/{preset}"), random_state=3
        )

    def run(learner, store, attempts):
        handler = FailureHandler(learner, observation_key="colour+depth")
        choices = []
        for attempt in attempts:
            label = world(attempt)
            context = FailureContext(
                "enter_room", SOLUTIONS, label=label, observation=snapshot(label, attempt)
            )
            decision = learner.choose(context)
            _, reward = world(attempt, decision.solution)
            learner.learn(context, decision, reward)
            observation = handler.stored_observation(context)
            store.add(remembered(attempt, observation, label, decision.solution, reward))
            choices.append(decision.solution)
        return choices

    expected = run(make(), InMemoryExperienceStore(), range(1, 81))
    with SqlExperienceStore(tmp_path / "experience.db", robot="amigo") as store:
        before = run(make(), store, range(1, 41))
        assert store.experiences()[0].observation.startswith("colour:24x32x3 depth:24x32 ")
    with SqlExperienceStore(tmp_path / "experience.db", robot="amigo") as store:
        learner = make()
        assert replay(store, learner) == 40
        after = run(learner, store, range(41, 81))
    assert before + after == expected


def test_a_stored_observation_without_features_is_refused_in_one_line():
    from rs_behavior_recovery import registry
    from rs_behavior_recovery.methods import method_config
    from rs_behavior_recovery.non_symbolic.errors import SnapshotError

    learner = registry.create("non_symbolic", method_config("non_symbolic/views"), random_state=3)
    old = FailureContext("enter_room", ("push",), observation=("colour:24x32x3", "depth:24x32"))
    with pytest.raises(SnapshotError, match="holds no hue_depth_doorway features"):
        learner.learn(old, Decision("push"), 0.1)
