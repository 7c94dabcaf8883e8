"""pytest configuration of the Python tests.

The tests import `pamesh` from wherever PYTHONPATH points: a build tree's
python/ folder (PYTHONPATH=<build>/python python3 -m pytest tests/python,
which is what ctest runs) or an installed wheel.
"""

import os
import sys

import pytest

# Make the shared helpers importable whatever pytest's import mode.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

try:
    import pamesh  # noqa: F401
except ImportError as error:  # pragma: no cover - a setup problem, not a test result
    raise pytest.UsageError(
        f"cannot import pamesh ({error}); build the project and run the tests with "
        "PYTHONPATH=<build>/python, or pip install ./python"
    ) from error


@pytest.fixture
def rng():
    """A seeded generator, so every run tests the same inputs."""
    import numpy as np

    return np.random.default_rng(20240611)
