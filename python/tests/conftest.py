"""Shared fixtures of the thirdeye module's tests (run by CTest: python.pytest)."""

import os
import pathlib

import pytest

import thirdeye

ROOT = pathlib.Path(os.environ.get("THIRDEYE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


def shared_data(rel: str) -> pathlib.Path:
    """A file of the shared data folder (beside the project root, or
    THIRDEYE_SHARED_DATA); skips the test when it is missing, unless
    THIRDEYE_REQUIRE_SHARED_DATA=1 makes that a failure (as in CI)."""
    base = pathlib.Path(os.environ.get("THIRDEYE_SHARED_DATA", ROOT.parent / "shared" / "data"))
    path = base / rel
    if not path.exists():
        if os.environ.get("THIRDEYE_REQUIRE_SHARED_DATA") == "1":
            pytest.fail(f"shared data missing: {path}")
        pytest.skip(f"shared data missing: {path}")
    return path


@pytest.fixture
def small_source():
    """A short, quiet synthetic sequence at 640x480 with both markers visible."""
    return thirdeye.SyntheticSource(frames=4, width=640, height=480)
