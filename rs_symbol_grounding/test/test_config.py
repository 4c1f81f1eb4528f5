"""The configuration schema: YAML, dotted overrides and the core's defaults agree."""

import dataclasses
from pathlib import Path

import pytest

from rs_symbol_grounding import _core
from rs_symbol_grounding.config import (
    ConfigError,
    NeighbourSearch,
    PerceptionConfig,
    load_config,
    to_core,
)

YAML = Path(__file__).resolve().parents[1] / "config" / "perception.yaml"


def test_the_yaml_file_lists_exactly_the_defaults():
    assert load_config(YAML) == PerceptionConfig()


def test_overrides_use_dotted_keys_and_win_over_the_file():
    config = load_config(YAML, {"filter.stride": 1, "templates.match_sigma": 3})
    assert config.filter.stride == 1
    assert config.templates.match_sigma == 3.0


@pytest.mark.parametrize(
    "overrides, message",
    [
        ({"filter.strides": 2}, "unknown key 'filter.strides'"),
        ({"nothing.stride": 2}, "unknown key 'nothing'"),
        ({"filter.stride": "two"}, "'filter.stride' must be an integer"),
        ({"features.max_iterations": 1.5}, "'features.max_iterations' must be an integer"),
        ({"templates.bandwidth": float("nan")}, "'templates.bandwidth' must be a number"),
    ],
)
def test_unknown_keys_and_wrong_types_are_rejected_by_name(overrides, message):
    with pytest.raises(ConfigError, match=message):
        load_config(overrides=overrides)


def test_the_plain_variant_turns_the_pre_filter_off():
    plain = PerceptionConfig().plain()
    assert plain.filter.stride == 1 and plain.filter.floor_tolerance == 0.0
    assert plain.filter.max_forward == float("inf")
    # PCL's region growing with a kd-tree; its thresholds are the filtered one's.
    assert PerceptionConfig().segmentation.search is NeighbourSearch.WINDOW
    assert plain.segmentation.search is NeighbourSearch.KD_TREE
    assert dataclasses.replace(plain.segmentation, search=NeighbourSearch.WINDOW) == (
        PerceptionConfig().segmentation
    )


def test_the_core_receives_the_neighbour_search():
    search = to_core(load_config(overrides={"segmentation.search": "kd_tree"}))
    assert search.segmentation.search == _core._NeighbourSearch.KD_TREE
    assert to_core(PerceptionConfig()).segmentation.search == _core._NeighbourSearch.WINDOW
    window = to_core(load_config(overrides={"segmentation.window": 9}))
    assert window.segmentation.window == 9


def test_the_core_receives_every_setting():
    core = to_core(load_config(overrides={"filter.stride": 3, "features.max_radius": 0.7}))
    assert core.filter.stride == 3
    assert core.features.max_radius == pytest.approx(0.7)
