"""Settings of the property-based tests (Hypothesis), shared by every package's tests.

The ``ci`` profile, loaded unless ``HYPOTHESIS_PROFILE`` names another, runs each property
on 1,000 examples drawn from a seed derived from the test's name (``derandomize``), so two
runs test the same inputs; no deadline (a shared machine's timing says nothing of a
parser), and no example database written into the tree. ``HYPOTHESIS_PROFILE=dev`` runs
100 examples while a property is being written; ``HYPOTHESIS_PROFILE=long`` runs 20,000
with fresh randomness, to search further than CI does.
"""

import os

from hypothesis import HealthCheck, settings

_COMMON = dict(deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("ci", max_examples=1000, derandomize=True, **_COMMON)
settings.register_profile("dev", max_examples=100, derandomize=True, **_COMMON)
settings.register_profile("long", max_examples=20000, **_COMMON)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))
