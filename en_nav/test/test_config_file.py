"""The node's YAML file lists every setting with its default."""

import yaml

from en_nav import NavConfig, load_config
from rs_util.config import dotted_keys, flatten
from rs_util.files import package_path


def test_the_yaml_file_equals_the_schema_defaults():
    values = yaml.safe_load(package_path("en_nav", "config", "move_base.yaml").read_text())
    assert flatten(load_config(values)) == flatten(NavConfig())
    assert dotted_keys(values) == flatten(NavConfig())  # every key, at its default
