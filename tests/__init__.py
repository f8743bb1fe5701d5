"""The mjtown test suite (a package, so ``from tests._support import ...`` works)."""
