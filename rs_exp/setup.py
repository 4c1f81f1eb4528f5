from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(
    **generate_distutils_setup(
        packages=[
            "rs_exp",
            "rs_exp.dataset",
            "rs_exp.perception",
            "rs_exp.sweep",
        ],
        package_dir={"": "src"},
    )
)
