"""The simulator's configuration: one schema, the YAML file, dotted overrides."""

import shutil
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # without devel/setup.bash

from en_sim import (  # noqa: E402
    DATA_DIR,
    Concept,
    Pose2D,
    Scene,
    SceneObject,
    SimConfig,
    Simulator,
    load_config,
)
from en_sim.config import DEFAULTS_FILE  # noqa: E402


def test_the_yaml_file_lists_exactly_the_defaults_of_the_schema():
    assert load_config(DEFAULTS_FILE) == SimConfig()


def test_dotted_overrides_change_one_value_and_keep_the_rest():
    config = load_config(overrides={"camera.fx": 525.0, "layout.nearby": 2.0})
    assert config.camera.fx == 525.0 and config.layout.nearby == 2.0
    assert config.camera.fy == SimConfig().camera.fy
    assert config.lower_camera == SimConfig().lower_camera


def test_an_unknown_key_is_rejected_with_its_dotted_name():
    with pytest.raises(ValueError, match="camera.focal"):
        load_config(overrides={"camera.focal": 500.0})


@pytest.mark.parametrize(
    "key, value", [("camera.width", 640.5), ("camera.shadows", "yes"), ("arena.wall_rgba", [1, 1])]
)
def test_a_value_of_the_wrong_type_is_rejected(key, value):
    with pytest.raises(ValueError, match=key):
        load_config(overrides={key: value})


def test_the_data_folder_holds_the_robot_and_the_object_models():
    for name in ("rita.urdf", "objects/box.urdf", "objects/ball.urdf", "objects/person.urdf"):
        assert (DATA_DIR / name).is_file(), name


def test_the_models_can_be_loaded_from_another_folder(tmp_path):
    shutil.copytree(DATA_DIR, tmp_path / "share")
    config = load_config(overrides={"data_dir": str(tmp_path / "share")})
    assert config.data_path == tmp_path / "share"
    with Simulator(config) as sim:
        sim.build(Scene((SceneObject(Concept("ball", "red"), Pose2D(2.0, 0.0)),), mode="empty"))
        assert set(sim.object_poses()) == {"ball"}
    missing = load_config(overrides={"data_dir": str(tmp_path / "nowhere")})
    with Simulator(missing) as sim, pytest.raises(Exception, match="URDF"):
        sim.build(Scene(mode="empty"))
