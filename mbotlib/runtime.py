"""An opt-in, process-wide allocator setting (glibc), for scripts that want every microsecond.

The batched kernels evaluate in cache-sized chunks into preallocated work rows, so they are
fast in a process that only imports ``mbotlib``; importing changes no global state.
:func:`tune_allocator` additionally raises glibc's trim and mmap thresholds, so that memory a
call frees is kept for the next instead of being returned to the operating system and
page-faulted back.  It changes only how much freed memory the process keeps (at most the
thresholds set), never a result, and it affects the whole process: nothing in ``mbotlib``
calls it.  ``benchmarks/run.py`` reports the kernels with and without it.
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
