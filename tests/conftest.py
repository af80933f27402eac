"""Shared fixtures."""

import pytest
from hypothesis import HealthCheck, settings

import freqlib

# the fuzz harness (tests/hardening/test_fuzz.py): bounded in the suite; by hand
#   pytest -m fuzz --hypothesis-profile=long tests/hardening/test_fuzz.py
settings.register_profile("long", max_examples=20_000, deadline=None, suppress_health_check=list(HealthCheck))


def pytest_configure(config):
    config.addinivalue_line("markers", "fuzz: property-based fuzzing of the CLI contract (docs/reliability.md)")


@pytest.fixture(scope="session")
def moon():
    return freqlib.load_body("moon")


@pytest.fixture(scope="session")
def mercury():
    return freqlib.load_body("mercury")


@pytest.fixture(scope="session")
def earth():
    return freqlib.load_body("earth")


@pytest.fixture(scope="session")
def enceladus():
    return freqlib.load_body("enceladus")


@pytest.fixture(scope="session")
def mars():
    return freqlib.load_body("mars")
