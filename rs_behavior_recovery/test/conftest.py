"""The rs_behavior_recovery tests import what they share (views_doubles) from this folder."""

import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
