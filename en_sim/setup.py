from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["en_sim", "en_sim.live"], package_dir={"": "src"}))
