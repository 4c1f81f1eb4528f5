"""Recoverer plug-ins and method strings: found by name, read in one place."""

import numpy as np
import pytest

from rs_behavior_recovery import registry
from rs_behavior_recovery.methods import (
    ExperimentOptions,
    method_config,
    parse_method,
    robot_method,
)
from rs_behavior_recovery.plugins import BatchInputs, Need, Presets, RecovererPlugin
from rs_util.config import ConfigError


@pytest.mark.parametrize("name", registry.names())
def test_every_built_in_plug_in_is_found_by_name_and_by_module_and_attribute(name):
    plugin = registry.find(name)
    assert isinstance(plugin, RecovererPlugin) and plugin.name == name
    module = registry.BUILTIN[registry.RecovererName(name)]
    assert registry.find(module) is plugin
    assert plugin.presets.default in plugin.presets.named


@pytest.mark.parametrize(
    "name, words",
    [
        ("telepathy", "unknown recoverer 'telepathy' (known: ground_truth, symbolic"),
        ("no_such_lab.recoverers:TOY", "cannot import module 'no_such_lab.recoverers'"),
        ("rs_behavior_recovery.registry:NOTHING", "has no 'NOTHING'"),
        ("rs_behavior_recovery.registry:BUILTIN", "is a dict, not a RecovererPlugin"),
        ("rs_behavior_recovery.registry:", "expected package.module:ATTRIBUTE"),
    ],
)
def test_an_unknown_or_bad_plug_in_is_one_value_error_naming_it(name, words):
    with pytest.raises(ValueError, match=words.replace("(", r"\(")):
        registry.find(name)


def test_extra_names_join_the_built_in_ones():
    extra = {"mine": "rs_behavior_recovery.ground_truth.plugin:PLUGIN"}
    assert registry.find("mine", extra).name == "ground_truth"
    assert registry.names(extra)[-1] == "mine"
    with pytest.raises(ValueError, match="known: ground_truth, symbolic, non_symbolic, mine"):
        registry.find("yours", extra)


@pytest.mark.parametrize("recoverer", ["ground_truth", "non_symbolic"])
def test_naive_n_and_the_scheme_names_are_presets_of_every_recoverer_with_an_exploration(
    recoverer,
):
    assert method_config(f"{recoverer}/naive25") == {
        "exploration.scheme": "naive",
        "exploration.n": 25,
    }
    assert method_config(f"{recoverer}/ie,alpha=0.1") == {
        "exploration.scheme": "ie",
        "exploration.alpha": 0.1,
    }
    assert method_config(f"{recoverer}/naive") == {"exploration.scheme": "naive"}


def test_each_recoverer_s_own_presets_and_its_default():
    assert method_config("non_symbolic/k50") == {"selection": "fixed", "k": 50}
    assert method_config("non_symbolic/kN") == {"selection": "all"}
    assert method_config("symbolic/bayes,epsilon=0.1") == {"use": ["original"], "epsilon": 0.1}
    assert method_config("symbolic") == {}  # dynamic
    assert method_config("ground_truth") == {"exploration.scheme": "egreedy"}
    with pytest.raises(ValueError, match="unknown symbolic preset 'egreedy'"):
        method_config("symbolic/egreedy")
    known = "known: dynamic, all, kN, discovery, views, objects, naive, egreedy, ie, k<N>, naive<N>"
    with pytest.raises(ValueError, match=known):
        method_config("non_symbolic/nearest")


def test_the_experiment_options_are_read_for_the_recoverers_that_need_them():
    perceived = parse_method("symbolic/calibrated+sp")
    assert perceived.options == ExperimentOptions(perceived=True)
    assert perceived.config == parse_method("symbolic/calibrated").config
    variant = parse_method("non_symbolic/dynamic,dataset=facing,window=16")
    assert variant.options == ExperimentOptions(dataset="facing")
    assert variant.config == {"selection": "dynamic", "window": 16}
    with pytest.raises(ConfigError, match=r"\+sp is for recoverers of concepts"):
        parse_method("ground_truth/egreedy+sp")
    with pytest.raises(ConfigError, match="dataset= is for recoverers of features"):
        parse_method("symbolic/dynamic,dataset=facing")


def test_the_robot_runs_the_robot_preset_and_refuses_the_experiment_options():
    assert robot_method("non_symbolic").config == method_config("non_symbolic/objects")
    assert robot_method("symbolic").config == method_config("symbolic/dynamic")
    for method in ("symbolic/dynamic+sp", "non_symbolic/dynamic,dataset="):
        with pytest.raises(ValueError, match="what an experiment hands the recoverer"):
            robot_method(method)


def test_presets_added_keep_the_first_s_names_default_and_bare_sections():
    first = Presets(named={"a": {"x": 1}}, numbered={"k": lambda n: {"k": n}}, default="a")
    second = Presets(named={"a": {"x": 2}, "b": {}}, bare=("exploration",), default="b")
    both = first + second
    assert (both.config("a"), both.config("b"), both.config("k7")) == ({"x": 1}, {}, {"k": 7})
    assert (both.default, both.bare, both.known()) == ("a", ("exploration",), ["a", "b", "k<N>"])
    assert both.config("k") is None and both.config("j7") is None


def test_a_plug_in_makes_the_robot_s_recoverer_and_the_batch_from_its_config():
    plugin = registry.find("ground_truth")
    robot = plugin.recoverer({"exploration": {"scheme": "ie"}}, random_state=0)
    assert robot.config.exploration.scheme.value == "ie"
    batch = plugin.batch(method_config("ground_truth/ie"), 3, 0, BatchInputs(n_states=4))
    chosen = batch.choose(np.array([0, 1, 3]), np.zeros(3, dtype=int))
    assert chosen.shape == (3,)
    told = plugin.batch({}, 2, 0, BatchInputs(n_states=2, situation_states=np.array([1, 0])))
    assert told._states(None, np.array([0, 1])).tolist() == [1, 0]


def test_a_plug_in_that_needs_labels_and_decisive_labels_is_refused():
    with pytest.raises(ValueError, match="labels or decisive labels, not both"):
        RecovererPlugin(
            "both",
            dict,
            make_batch=lambda *args: None,
            needs=frozenset({Need.LABELS, Need.DECISIVE_LABELS}),
        )
