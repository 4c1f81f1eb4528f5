from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

PACKAGES = [
    "rs_behavior_recovery",
    "rs_behavior_recovery.ground_truth",
    "rs_behavior_recovery.ground_truth.exploration",
    "rs_behavior_recovery.non_symbolic",
    "rs_behavior_recovery.peer",
    "rs_behavior_recovery.symbolic",
]

setup(**generate_distutils_setup(packages=PACKAGES, package_dir={"": "src"}))
