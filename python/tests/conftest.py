"""Shared fixtures: where the real data, the CLI and the sources are (set by CTest; defaults
for a run by hand from the repository root with PYTHONPATH=build-py/python)."""

import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(
    os.environ.get("NEUROHEX_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DATA_DIR = pathlib.Path(
    os.environ.get("NEUROHEX_DATA_DIR")
    or os.environ.get("NEUROHEX_DEFAULT_DATA_DIR")
    or SOURCE_DIR / "data")
FM_DATA = DATA_DIR / "amos2-tetrapod-ctr-footcontact"


@pytest.fixture(scope="session")
def fm_data():
    if not (FM_DATA / "InputData_4000.txt").exists():
        # Like the C++ real-data tests: a visible skip where $NEUROHEX_DATA_DIR is absent (the repository ships it in data/).
        pytest.skip(f"SKIPPED: real data missing: {FM_DATA} (set NEUROHEX_DATA_DIR)")
    return FM_DATA


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("NEUROHEX_CLI")
    if not path:
        pytest.skip("NEUROHEX_CLI (the built neurohex executable) is not set")
    if not pathlib.Path(path).exists():
        pytest.fail(f"NEUROHEX_CLI = {path} does not exist (build the neurohex target)")
    return path


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR
