"""The rs_exp tests import their shared checks (refusals) from this folder."""

import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
