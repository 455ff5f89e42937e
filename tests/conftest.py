"""Shared fixtures; the helpers behind them are in tests/support/."""

import pytest

from support.ground_truth import ground_truth


@pytest.fixture
def perception_ground_truth():
    return ground_truth
