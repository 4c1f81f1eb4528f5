#!/usr/bin/env python3
"""Symbol perception benchmark (rs_exp.perception.benchmark); run it with the venv's
Python (``.venv/bin/python tools/benchmark_perception.py``, after ``source devel/setup.bash``)
or as ``rosrun rs_exp benchmark_perception``: /usr/bin/python3 and the pyenv
python3 on PATH do not see pybullet."""

import sys

from rs_exp.perception.benchmark import main

sys.exit(main())
