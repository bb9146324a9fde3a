"""Shared fixtures: paths into the source tree and the satsim tool, from ctest's environment
(python/CMakeLists.txt); run by hand with PYTHONPATH=build/python and these set, or from the
source tree's root."""

import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("SATSIM_TEST_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SATSIM_TOOL = os.environ.get("SATSIM_TEST_SATSIM", str(SOURCE_DIR / "build" / "app" / "satsim"))

FIGURE1_MAP = (SOURCE_DIR / "scenarios" / "maps" / "figure1.txt").read_text()


@pytest.fixture
def source_dir():
    return SOURCE_DIR


@pytest.fixture
def satsim_tool():
    return SATSIM_TOOL


@pytest.fixture
def tiny_scenario(tmp_path):
    """A figure-1 scenario small enough to run in a test: 2 learners, 200 epochs."""
    (tmp_path / "figure1.txt").write_text(FIGURE1_MAP)
    path = tmp_path / "tiny.toml"
    path.write_text(
        'mode = "gridworld"\nname = "tiny"\nseed = 5\n\n[world]\nmap = "figure1.txt"\nrc = 0.9\n\n'
        '[learner]\nalgorithms = ["satisficing", "softmax"]\n\n'
        "[experiment]\nlearners = 2\nepochs = 200\ntest_every = 50\n\n"
        '[output]\ntables = "all"\npictures = false\nfigures = false\n')
    return path
