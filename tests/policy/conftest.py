"""Shared fixtures of the policy tests."""

import pytest


@pytest.fixture(scope="module")
def one_thread():
    """One intra-op torch thread for a module: the shared 2-core box oversubscribes
    (10x slower) otherwise. Use with ``pytestmark = usefixtures("one_thread")``."""
    torch = pytest.importorskip("torch")
    n = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(n)
