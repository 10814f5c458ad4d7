import os

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "projlib", deadline=None, max_examples=40,
    suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("ci", parent=settings.get_profile("projlib"), derandomize=True)
settings.load_profile("ci" if os.environ.get("CI") else "projlib")


@pytest.fixture
def deg():
    import math
    return math.degrees
