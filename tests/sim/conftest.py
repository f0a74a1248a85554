"""The built-in suite, loaded once for the simulated-household tests."""

from __future__ import annotations

import pytest

from alignbot.sim.suite import Suite, load_suite


@pytest.fixture(scope="session")
def suite() -> Suite:
    return load_suite()
