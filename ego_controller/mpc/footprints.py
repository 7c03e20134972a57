"""Predicted footprint overlaps of a planned trajectory with the obstacles' predicted footprints, all steps
and obstacles at once: the collision test of the candidate manoeuvres (module candidates).

Two rectangles overlap when no separating axis exists among their four edge normals (the separating
axis theorem for convex polygons; Gottschalk, Lin & Manocha 1996, "OBBTree", sec. 4): on the axis n the
centres' distance |d . n| exceeds the sum of the two half extents projected on n. Elementwise on
(obstacles, steps) arrays; the same footprints as ecas.ego_controller.kpi.footprint (the ego's geometric
centre `centre_offset_m` ahead of its CG).
"""

from __future__ import annotations

import numpy as np


def overlaps(
    ego_x: np.ndarray,
    ego_y: np.ndarray,
    ego_psi: np.ndarray,
    ego_length_m: float,
    ego_width_m: float,
    centre_offset_m: float,
    obs_x: np.ndarray,
    obs_y: np.ndarray,
    obs_psi: np.ndarray,
    obs_length_m: np.ndarray,
    obs_width_m: np.ndarray,
    clearance_m: float = 0.0,
) -> np.ndarray:
    """(J, N) bool: the ego's footprint at step k (arrays (N,)) and obstacle j's at step k ((J, N) arrays;
    lengths and widths (J,)) overlap, or come closer than clearance_m along one of the axes (0: touching
    counts as overlap, like kpi.rect_gap <= 0)."""
    c1, s1 = np.cos(ego_psi), np.sin(ego_psi)
    ex = ego_x + centre_offset_m * c1
    ey = ego_y + centre_offset_m * s1
    a1, b1 = 0.5 * ego_length_m + clearance_m, 0.5 * ego_width_m + clearance_m
    a2 = 0.5 * np.asarray(obs_length_m, dtype=float)[:, None]
    b2 = 0.5 * np.asarray(obs_width_m, dtype=float)[:, None]
    c2, s2 = np.cos(obs_psi), np.sin(obs_psi)
    dx, dy = obs_x - ex, obs_y - ey
    cd = np.abs(c1 * c2 + s1 * s2)  # |cos(psi_2 - psi_1)|
    sd = np.abs(s2 * c1 - c2 * s1)  # |sin(psi_2 - psi_1)|
    on_u1 = np.abs(dx * c1 + dy * s1) <= a1 + a2 * cd + b2 * sd
    on_v1 = np.abs(-dx * s1 + dy * c1) <= b1 + a2 * sd + b2 * cd
    on_u2 = np.abs(dx * c2 + dy * s2) <= a2 + a1 * cd + b1 * sd
    on_v2 = np.abs(-dx * s2 + dy * c2) <= b2 + a1 * sd + b1 * cd
    return on_u1 & on_v1 & on_u2 & on_v2
