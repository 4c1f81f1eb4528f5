"""Teaching by speech: a heard command is the next recovery tried, stored as advised and
learned from; "stop" gives the next failure up; a heard scene is in the memory with its
speaker as source."""

from test_recovery_techniques import World

from en_behavior.experience import Experience
from en_behavior.failure_handling import STOP
from en_behavior.state import BehaviourState
from en_behavior.storage.csv_io import read_csv, write_csv
from en_behavior.storage.records import Record


def test_a_heard_command_is_the_next_recovery_tried_and_stored_as_advised():
    world = World(["continue"])
    world.handler.advise("push", "tester", until=100.0)
    world.run()
    (experience,) = world.handler.store.experiences()
    assert (experience.solution, experience.advised) == ("push", True)
    assert [solution for solution, _ in world.recoverer.learned] == ["push"]
    assert world.listener.decisions[0].decision.explanation == "tester told me to"
    assert world.handler.advice is None


def test_stale_advice_or_advice_not_among_the_options_is_not_followed():
    world = World(["continue"])
    world.handler.advise("push", "tester", until=0.5)  # the failure comes at 2.0
    world.run()
    (experience,) = world.handler.store.experiences()
    assert (experience.solution, experience.advised) == ("continue", False)
    world = World(["continue"])
    world.handler.advise("fly", "tester", until=100.0)
    world.run()
    assert world.handler.store.experiences()[0].solution == "continue"


def test_stop_gives_the_next_failure_up_without_trying_or_learning_anything():
    world = World(["push"])
    world.handler.advise(STOP, "tester", until=100.0)
    world.run()
    assert world.recovering.state is BehaviourState.FAILED
    assert world.listener.give_ups == [("enter_room", "entrance blocked")]
    assert world.listener.give_up_reasons == ["tester told me to stop"]
    assert world.listener.decisions == [] and world.recoverer.learned == []
    assert world.handler.store.experiences() == [] and world.handler.advice is None


def test_a_stale_stop_is_dropped_and_the_failure_recovered_as_usual():
    world = World(["push"])
    world.handler.advise(STOP, "tester", until=0.5)  # the failure comes at 2.0
    world.run()
    assert world.recovering.state is BehaviourState.FINISHED
    assert [e.solution for e in world.handler.store.experiences()] == ["push"]
    assert world.listener.give_ups == [] and world.handler.advice is None


def test_a_later_command_replaces_a_stop_and_a_later_stop_a_command():
    world = World(["continue"])
    world.handler.advise(STOP, "tester", until=100.0)
    world.handler.advise("push", "tester", until=100.0)
    world.run()
    assert [e.solution for e in world.handler.store.experiences()] == ["push"]
    world = World(["continue"])
    world.handler.advise("push", "tester", until=100.0)
    world.handler.advise(STOP, "ann", until=100.0)
    world.run()
    assert world.listener.give_up_reasons == ["ann told me to stop"]


def test_a_heard_scene_is_in_the_memory_with_its_speaker():
    world = World(["continue"])
    observation = world.recovering.memory.add("symbols", ("nearby-blue-middle-box",), source="ann")
    assert world.recovering.memory.last("symbols") == observation
    assert observation.source == "ann"


def test_the_advised_mark_survives_csv_and_old_files_read_as_not_advised(tmp_path):
    import io

    experience = Experience(
        1,
        "enter_room",
        {},
        "nothing",
        "none",
        "push",
        "halt_and_resume",
        True,
        1.0,
        1.0,
        0.0,
        1.0,
        2.0,
        advised=True,
    )
    text = io.StringIO()
    write_csv(text, [Record("r", experience)])
    (back,) = read_csv(io.StringIO(text.getvalue()))
    assert back.experience.advised
    old = "\n".join(
        ",".join(cells.split(",")[:-1]) for cells in text.getvalue().strip().splitlines()
    )
    (back,) = read_csv(io.StringIO(old + "\n"))
    assert not back.experience.advised
