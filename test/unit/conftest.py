"""Shared helpers for the core's unit tests (Python 3.8+, numpy/scikit-learn/pyyaml only)."""
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture
def repo():
    return REPO
