#!/usr/bin/env python3
"""The symbol_perception node on a real camera's bag at 30 Hz (rs_exp.perception.bag_load);
run it with the venv's Python after ``source devel/setup.bash``, with data/mOSD in place."""

import sys

from rs_exp.perception.bag_load import main

sys.exit(main())
