"""The en_behavior tests import their scripted stand-ins from this folder."""

import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
