"""Shared fixtures for the fixture-suite tests.

The directory under test is $MR_FIXTURES_DIR, by default the repository's fixtures/.
"""

import json
import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FIXTURE_DIR = Path(os.environ.get("MR_FIXTURES_DIR", ROOT / "fixtures"))


def all_json_files():
    return sorted(FIXTURE_DIR.glob("*.json"))


def is_oracle_file(path):
    """A file of a function the reference does not have: it names its "oracle"
    (docs/SPEC.md §4, "Oracle fixtures"; tested by test_oracle_fixtures.py)."""
    return "oracle" in load(path)


def fixture_files():
    """The files of the reference's 47 functions."""
    return [p for p in all_json_files() if not is_oracle_file(p)]


def oracle_files():
    return [p for p in all_json_files() if is_oracle_file(p)]


_CACHE = {}


def _reject_constant(name):
    raise ValueError(f"{name} is not JSON (NaN/Infinity must be spelled as strings)")


def load(path):
    """Parse a fixture strictly: Python's json would otherwise accept NaN and Infinity."""
    if path not in _CACHE:
        _CACHE[path] = json.loads(Path(path).read_text(), parse_constant=_reject_constant)
    return _CACHE[path]


@pytest.fixture(scope="session")
def all_fixtures():
    return {p.stem: load(p) for p in fixture_files()}
