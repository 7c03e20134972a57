"""Angles: the one wrap function of ECAS."""

from __future__ import annotations

import math
from typing import overload

import numpy as np

TWO_PI = 2.0 * math.pi


@overload
def wrap_angle(a: float) -> float: ...
@overload
def wrap_angle(a: np.ndarray) -> np.ndarray: ...
def wrap_angle(a: float | np.ndarray) -> float | np.ndarray:
    """An angle [rad] (float or array) wrapped to [-pi, pi)."""
    if np.ndim(a):
        return (np.asarray(a) + math.pi) % TWO_PI - math.pi
    return (a + math.pi) % TWO_PI - math.pi
