"""Process-level settings that make the batched kernels fast.

The batched kernels (``fkine``, ``jacobian``, ``ikine``, ``rnea`` on ``(N, 6)``) create many
short-lived temporaries of ``N`` floats.  By default glibc returns freed heap memory to the
operating system as soon as more than 128 kB is free at the top of the heap, so the next
temporary page-faults fresh memory; that roughly doubles the time of a 10,000-pose call.
:func:`tune_allocator` raises glibc's trim and mmap thresholds so that freed memory is kept
for reuse.  It changes only how much freed memory the process holds on to (at most the
thresholds set), not any result; :func:`mbotlib.presentation.plotting.setup_notebook` and the
benchmarks call it, and scripts may.
"""

from __future__ import annotations

import ctypes
import ctypes.util

M_TRIM_THRESHOLD = -1
M_TOP_PAD = -2
M_MMAP_THRESHOLD = -3


def tune_allocator(keep_bytes: int = 256 * 2**20) -> bool:
    """Keep up to ``keep_bytes`` of freed heap memory for reuse (glibc only).

    Returns whether the setting took effect (False on a C library without ``mallopt``).
    """
    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    ok = mallopt(M_TRIM_THRESHOLD, keep_bytes) == 1
    ok &= mallopt(M_TOP_PAD, 16 * 2**20) == 1
    ok &= mallopt(M_MMAP_THRESHOLD, 32 * 2**20) == 1
    return bool(ok)
