"""Shared fixtures: the `aif` command line next to the module in the build tree (or $AIF_CLI)."""

import os
import pathlib

import pytest

import aif


@pytest.fixture(scope="session")
def aif_cli():
    path = os.environ.get("AIF_CLI")
    if not path:
        # build/python/aif/__init__.py -> build/aif
        path = str(pathlib.Path(aif.__file__).resolve().parents[2] / "aif")
    if not os.access(path, os.X_OK):
        pytest.skip(f"the aif command line is not at {path} (set AIF_CLI)")
    return path


@pytest.fixture
def episode():
    """Seed 3 of the default room, calibrated, no step taken."""
    ep = aif.Episode(aif.Config(), aif.Scene.default(), 3)
    ep.calibrate()
    return ep


def _planned_step(ep, limit=200):
    for _ in range(limit):
        rec = ep.step()
        if rec.planned:
            return rec
    raise AssertionError("no planned step")


@pytest.fixture
def planned_step():
    """planned_step(ep): steps ep until the planner decides a step (not a routine); its record."""
    return _planned_step


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "slow: builds the module with CMake (test_install.py; ~100 s from scratch "
        "on 2 cores); -m 'not slow' leaves it out")
