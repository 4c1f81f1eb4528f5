from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(
    **generate_distutils_setup(
        packages=["en_behavior", "en_behavior.recovery_layer", "en_behavior.storage"],
        package_dir={"": "src"},
    )
)
