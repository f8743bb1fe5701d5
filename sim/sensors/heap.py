"""Keep freed memory in the process heap instead of returning it to the kernel.

A grid LiDAR sweep allocates and frees a few dozen numpy temporaries of 0.1-1 MB.
With glibc's defaults such blocks are ``mmap``-ed and ``munmap``-ed, or the heap top
is trimmed and regrown, every time: each sweep then takes ~2,300 page faults, which
cost more system time than the sweep's arithmetic (measured 6.7 ms system + 7.3 ms
user per sweep in Town05, 0 faults and 5.1 ms user with the heap kept). Raising
glibc's mmap and trim thresholds once per process stops that churn; the price is
that up to ``TRIM_THRESHOLD`` of freed memory stays resident.

``keep_heap`` does nothing off glibc, when the user set any ``MALLOC_*`` tuning
variable, or with ``MJTOWN_KEEP_HEAP=0``.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os

MMAP_THRESHOLD = 64 << 20  # [bytes] blocks below this come from the heap
TRIM_THRESHOLD = 256 << 20  # [bytes] free heap top kept before trimming
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3  # glibc's mallopt parameters
_done: bool | None = None


def keep_heap() -> bool:
    """Raise glibc's mmap and trim thresholds, once per process.

    Returns:
        True if the thresholds are (now or already) raised by this function.
    """
    global _done
    if _done is not None:
        return _done
    _done = False
    if os.environ.get("MJTOWN_KEEP_HEAP", "1") == "0" or any(
        k.startswith("MALLOC_") for k in os.environ
    ):
        return False
    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name) if name else None
        mallopt = libc.mallopt if libc is not None else None
    except (OSError, AttributeError):
        return False
    if mallopt is None or not hasattr(libc, "gnu_get_libc_version"):
        return False
    ok = mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD) and mallopt(
        _M_TRIM_THRESHOLD, TRIM_THRESHOLD
    )
    _done = bool(ok)
    return _done
