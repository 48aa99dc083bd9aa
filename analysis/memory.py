"""Keep freed memory for reuse. The analysis makes large numpy temporaries per frame (pair arrays
of ~1e5 entries); glibc gives every block above its mmap threshold back to the system on free, so
the next frame's arrays page-fault in afresh: on the wake summary that was 0.2 million faults per
run and a third of its time. Raising the mmap and trim thresholds keeps the memory in the heap
(the process holds its peak, a few hundred MB at most, until it exits)."""
from __future__ import annotations

import ctypes
import ctypes.util

_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3  # glibc's mallopt parameters (malloc.h)
_done = False


def keep_freed_memory() -> bool:
    """Sets glibc's thresholds once per process (inherited by forked workers); False where the C
    library is not glibc, which is left as it is."""
    global _done
    if _done:
        return True
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        ok = bool(libc.mallopt(_M_MMAP_THRESHOLD, 256 << 20)) and bool(libc.mallopt(_M_TRIM_THRESHOLD, 1 << 30))
    except (OSError, AttributeError):
        return False
    _done = ok
    return ok
