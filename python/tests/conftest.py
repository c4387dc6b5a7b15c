"""Shared robots for the tests: the UR10 (TOML), the Panda with its hand (URDF, fingers locked)
and a tree (two fingers on a wrist), each on the reference engine and compiled (once per
session, into a cache directory of the session's own)."""

import atexit
import os
import pathlib
import shutil
import tempfile

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(__file__).resolve().parent / "data"

# A cache of this session's own, set before kanegen compiles anything, and removed at exit
# (the loaded libraries stay mapped).
os.environ["KANEGEN_CACHE_DIR"] = tempfile.mkdtemp(prefix="kanegen-pytest-cache-")
atexit.register(shutil.rmtree, os.environ["KANEGEN_CACHE_DIR"], ignore_errors=True)

import kanegen  # noqa: E402

ROBOTS = {
    "ur10": (str(ROOT / "robots" / "ur10.toml"), {}),
    "panda": (
        str(DATA / "panda.urdf"),
        {"tip": "panda_hand", "lock": {"panda_finger_joint1": 0.02, "panda_finger_joint2": 0.02}},
    ),
    "tree": (str(ROOT / "robots" / "two_finger_hand.toml"), {"tip": "left_tip"}),
}


def load(name, compile=False):
    path, options = ROBOTS[name]
    return kanegen.Robot(path, compile=compile, **options)


@pytest.fixture(scope="session", params=sorted(ROBOTS))
def pair(request):
    """(reference, compiled, name) for each robot."""
    compiled = load(request.param, compile=True)
    assert compiled.engine == "compiled", compiled.engine_info
    return load(request.param), compiled, request.param


def states(robot, count, seed=7):
    """`count` seeded random states (q within the limits where they are finite)."""
    rng = np.random.default_rng(seed)
    lo, hi = robot.position_limits.T
    lo = np.where(np.isfinite(lo), lo, -np.pi)
    hi = np.where(np.isfinite(hi), hi, np.pi)
    n = robot.dof
    q = lo + (hi - lo) * rng.uniform(0.05, 0.95, (count, n))
    return q, rng.uniform(-1, 1, (count, n)), rng.uniform(-1, 1, (count, n))


def assert_close(actual, expected, tol, what=""):
    """|actual - expected| <= tol * max(1, |expected|), elementwise."""
    actual, expected = np.asarray(actual, dtype=float), np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, (what, actual.shape, expected.shape)
    err = np.abs(actual - expected) / np.maximum(1.0, np.abs(expected))
    assert np.all(err <= tol), f"{what}: worst relative error {err.max():.3e} > {tol:.0e}"
