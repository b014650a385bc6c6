"""Bit-for-bit comparison of outputs, for the tests that check a fast path against the code it
replaced (imported by those tests: pytest puts this folder on the path)."""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np


def same_bits(a: Any, b: Any) -> bool:
    """Equal to the bit and of the same types: arrays by bytes, dtype and shape, floats by
    value and sign (NaN equal to NaN), dataclasses field by field, their ``__dict__`` in the
    same order."""
    if type(a) is not type(b):
        return False
    if isinstance(a, np.ndarray):
        return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()
    if dataclasses.is_dataclass(a) and not isinstance(a, type):
        return list(vars(a)) == list(vars(b)) and all(
            same_bits(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a))
    if isinstance(a, float):
        return (math.isnan(a) and math.isnan(b)) or (a == b and math.copysign(1, a)
                                                      == math.copysign(1, b))
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(map(same_bits, a, b))
    return bool(a == b)
