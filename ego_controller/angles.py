"""Angles: the one wrap function of ECAS."""

from __future__ import annotations

import math

import numpy as np

TWO_PI = 2.0 * math.pi


def wrap_angle(a):
    """An angle [rad] (float or array) wrapped to [-pi, pi)."""
    if np.ndim(a):
        return (np.asarray(a) + math.pi) % TWO_PI - math.pi
    return (a + math.pi) % TWO_PI - math.pi
