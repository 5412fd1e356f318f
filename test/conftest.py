"""Shared fixtures of the pytest suite (test modules import paths from repo_paths)."""
import pytest

from repo_paths import DATA, REPO


@pytest.fixture
def repo():
    """The repository root."""
    return REPO


@pytest.fixture
def data_dir():
    """test/data: the tests' own small worlds and maps."""
    return DATA
