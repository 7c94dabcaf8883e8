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


@pytest.fixture(scope="module")
def creature():
    """The built-in creature (4 legs, resolution 32) as (positions, triangles).
    (test_convert.py has its own, with the tips.)"""
    positions, triangles, _ = pamesh.example_creature(legs=4, resolution=32)
    return positions, triangles


@pytest.fixture
def pam(creature):
    """A coarse PAM of the creature (40 slices, no refit by slicing), closed after the test."""
    mesh, _ = pamesh.convert(*creature, slices=40, fit_tolerance=0, report_distance=False)
    with mesh:
        yield mesh
