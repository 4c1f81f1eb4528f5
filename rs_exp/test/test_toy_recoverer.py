"""A recoverer no file of the workspace names joins by its plug-in alone: this module.

The toy recoverer always chooses the one solution its preset names (``asker``: ask,
``pusher``: push). Declared here and named ``<module>:TOY``, it runs in the batch runner,
through ``run_experiment`` as a user starts it and in the brain against the dataset world,
and the curve and the decisions are exactly those of that fixed choice.
"""

from __future__ import annotations

import csv
import dataclasses
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from rs_behavior_recovery.plugins import BatchInputs, Presets, RecovererPlugin
from rs_behavior_recovery.recoverer import Decision, FailureContext, Recoverer
from rs_behavior_recovery.solutions import SOLUTIONS, Solution
from rs_util.network import free_port

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


@dataclasses.dataclass(frozen=True)
class ToyConfig:
    """The toy's one setting."""

    solution: Solution = Solution.PUSH
    """What it always chooses."""


class ToyRecoverer(Recoverer):
    """The robot's toy: the configured solution whatever the failure."""

    def __init__(self, config: ToyConfig) -> None:
        self.config = config
        self.learned_ = 0

    def choose(self, context: FailureContext) -> Decision:
        solution = self.config.solution.value
        return Decision(solution, explanation=f"I will {solution}: I always do.", state="toy")

    def learn(self, context: FailureContext, decision: Decision, reward: float) -> None:
        self.learned_ += 1


class ToyBatch:
    """The experiments' toy: the configured solution's index in every run."""

    def __init__(self, config: ToyConfig, n_runs: int) -> None:
        self.action = SOLUTIONS.index(config.solution)
        self.n_runs = n_runs

    def choose(self, states: np.ndarray, situations: np.ndarray) -> np.ndarray:
        return np.full(self.n_runs, self.action)

    def learn(self, states, situations, actions, rewards) -> None:
        pass


def _batch(config: ToyConfig, n_runs: int, random_state, inputs: BatchInputs) -> ToyBatch:
    return ToyBatch(config, n_runs)


TOY = RecovererPlugin(
    name="toy",
    schema=ToyConfig,
    make_batch=_batch,
    make_recoverer=lambda config, random_state: ToyRecoverer(config),
    presets=Presets(
        named={"asker": {"solution": "ask"}, "pusher": {"solution": "push"}}, default="pusher"
    ),
    summary="always the solution its preset names",
)

IN_PROCESS = f"{__name__}:TOY"
"""The toy as this process imported it."""
BY_PATH = f"{Path(__file__).stem}:TOY"
"""The toy for a process with this folder on its PYTHONPATH."""


def best_is(solution: Solution, scenario: str, runs: int, attempts: int, seed: int):
    """1 where ``solution`` is the best of the failures a curve with ``seed`` draws, block
    by block as the runner seeds them."""
    from rs_exp.runner import BLOCK_RUNS
    from rs_exp.scenario import load_scenario

    blocks = np.random.SeedSequence(seed).spawn(-(-runs // BLOCK_RUNS))
    best = []
    for i, block in enumerate(blocks):
        failure_seed = block.spawn(3)[0]
        size = min(BLOCK_RUNS, runs - i * BLOCK_RUNS)
        rng = np.random.default_rng(failure_seed)
        best.append(load_scenario(scenario).draw_runs(size, rng, attempts).best)
    return np.concatenate(best) == SOLUTIONS.index(solution)


def with_this_folder(env: dict[str, str]) -> dict[str, str]:
    return {**env, "PYTHONPATH": os.pathsep.join([str(HERE), env.get("PYTHONPATH", "")])}


def test_the_runner_plays_the_toy_and_its_curve_is_where_its_choice_is_best():
    from rs_exp.methods import Method
    from rs_exp.runner import CurveSpec, run_curve

    method = Method.parse(f"{IN_PROCESS}/asker")
    assert method.config() == {"solution": "ask"}
    assert (method.perceives, method.needs_dataset, method.dataset) == (False, False, None)
    # Two blocks, two worker processes: the toy reaches them by its name.
    curve = run_curve(CurveSpec("scenario1", method, runs=300, attempts=30, seed=4), jobs=2)
    expected = best_is(Solution.ASK, "scenario1", 300, 30, 4)
    assert curve.method == f"{IN_PROCESS}/asker"
    assert np.array_equal(curve.performance, expected)
    assert 0 < expected.mean() < 1  # ask is the best of some failures, not of all


def test_a_method_without_a_preset_is_the_toy_s_default_and_bad_presets_are_named():
    from rs_exp.methods import Method

    assert Method(IN_PROCESS).exploration == "pusher"
    with pytest.raises(ValueError, match="unknown toy preset 'shouter'"):
        Method(IN_PROCESS, "shouter").config()
    with pytest.raises(ValueError, match="unknown key 'loudness'"):
        Method(IN_PROCESS, "asker,loudness=3").config()
    with pytest.raises(ValueError, match=r"\+sp is for recoverers of concepts"):
        Method(IN_PROCESS, "asker+sp").config()


def test_run_experiment_takes_the_toy_by_module_and_name(tmp_path):
    out = tmp_path / "out"
    done = subprocess.run(
        [
            sys.executable,
            str(ROOT / "rs_exp" / "scripts" / "run_experiment"),
            *("--recoverer", BY_PATH, "--exploration", "asker", "pusher"),
            *("--runs", "25", "--attempts", "20", "--seed", "2", "--jobs", "1"),
            *("--out", str(out), "--no-progress"),
        ],
        capture_output=True,
        text=True,
        env=with_this_folder(dict(os.environ)),
        timeout=300,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    for preset, solution in (("asker", Solution.ASK), ("pusher", Solution.PUSH)):
        stem = f"scenario1__{BY_PATH.replace(':', '-')}-{preset}"
        with open(out / f"{stem}.csv", newline="", encoding="utf-8") as stream:
            means = [float(row["mean"]) for row in csv.DictReader(stream)]
        expected = best_is(solution, "scenario1", 25, 20, 2).mean(axis=0)
        np.testing.assert_allclose(means, expected, atol=1e-6)


def test_run_experiment_refuses_a_plug_in_it_cannot_import_in_one_line(tmp_path):
    done = subprocess.run(
        [
            sys.executable,
            str(ROOT / "rs_exp" / "scripts" / "run_experiment"),
            *("--recoverer", "no_such_lab.recoverers:TOY", "--out", str(tmp_path / "out")),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 2
    assert done.stderr.strip().splitlines() == [
        "run_experiment: error: recoverer 'no_such_lab.recoverers:TOY': cannot import module "
        "'no_such_lab.recoverers' (ModuleNotFoundError: No module named 'no_such_lab')"
    ]
    assert not (tmp_path / "out").exists()


BRAIN_LAUNCH = """<launch>
  <param name="use_sim_time" value="true"/>
  <node name="brain" pkg="en_behavior" type="brain" required="true" output="log">
    <rosparam command="load" file="$(find rs_exp)/config/dataset_world_navigation.yaml"
              ns="navigation"/>
    <param name="recoverer" value="{method}"/>
    <param name="seed" value="3"/>
    <param name="attempts" value="{attempts}"/>
    <param name="exit_when_done" value="true"/>
    <param name="experience_store" value="{store}"/>
  </node>
  <node name="world" pkg="rs_exp" type="dataset_world" required="true" output="log">
    <param name="dataset" value=""/>
    <param name="approach" value="1.0"/>
    <param name="scenario" value="scenario1"/>
    <param name="seed" value="3"/>
    <param name="attempts" value="{attempts}"/>
    <param name="speed" value="100.0"/>
  </node>
</launch>
"""


@pytest.mark.skipif(shutil.which("roslaunch") is None, reason="no roslaunch")
def test_the_brain_runs_the_toy_it_is_given_by_module_and_name(tmp_path):
    from en_behavior.storage import SqlExperienceStore

    attempts, store, method = 8, tmp_path / "experience.db", f"{BY_PATH}/asker"
    launch = tmp_path / "toy.launch"
    launch.write_text(BRAIN_LAUNCH.format(method=method, attempts=attempts, store=store))
    port = free_port()
    env = with_this_folder(dict(os.environ))
    env.update(ROS_MASTER_URI=f"http://localhost:{port}", ROS_LOG_DIR=str(tmp_path / "log"))
    env.pop("ROS_NAMESPACE", None)
    done = subprocess.run(
        ["roslaunch", "-p", str(port), "--skip-log-check", str(launch)],
        capture_output=True,
        text=True,
        env=env,
        timeout=240,
    )
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    with SqlExperienceStore(store, robot="reader") as kept:
        experiences = kept.experiences()
    assert [e.attempt for e in experiences] == list(range(1, attempts + 1))
    # Whatever failed (the world's labels), the toy asked.
    assert {e.solution for e in experiences} == {"ask"}
    assert len({e.state for e in experiences}) > 1
    (log,) = (tmp_path / "log").rglob("brain-*-stdout.log")
    text = log.read_text()
    assert f"recoverer {method} (ToyRecoverer)" in text
    assert "recoverer.solution = 'ask'" in text
