"""Arguments as float arrays, numbers only.

``np.asarray(x, dtype=float)`` turns the string ``"0.5"`` into 0.5 and fails on ``None`` with a
message that names no argument; the public functions that take angles, poses or points convert
through :func:`float_array` instead.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def float_array(value: ArrayLike, name: str) -> NDArray[np.float64]:
    """``value`` as a float64 array (no copy when it is one); raises ``TypeError`` naming
    ``name`` when it holds anything but integers and floats (strings, ``None``, booleans)."""
    array = np.asarray(value)
    if array.dtype.kind not in "iuf":
        raise TypeError(f"{name} must hold numbers, got {array.dtype} values")
    return array.astype(np.float64, copy=False)
