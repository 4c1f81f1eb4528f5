#!/usr/bin/env python3
"""The symbol_perception node under 30 Hz input (rs_exp.perception.node_load); run it with
the venv's Python after ``source devel/setup.bash``."""

import sys

from rs_exp.perception.node_load import main

sys.exit(main())
