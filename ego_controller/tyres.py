"""Magic Formula 6.1 tyre forces with load sensitivity, road-friction scaling and combined slip.

Pure slip [P ch. 4, sec. 4.3.2 (the full set of MF equations), zero camber, nominal pressure, shifts left out
(params.TyreParams says which terms and why)], with dfz = (Fz - Fz0) / Fz0 and road friction mu:

    F_x0 = D_x sin(C_x atan(B_x k - E_x (B_x k - atan(B_x k))))           k = slip ratio
    D_x = mu (PDX1 + PDX2 dfz) Fz,  C_x = PCX1,  E_x = PEX1 + PEX2 dfz + PEX3 dfz^2 (<= 1)
    K_x = Fz (PKX1 + PKX2 dfz) exp(PKX3 dfz),  B_x = K_x / (C_x D_x)
    F_y0 = D_y sin(C_y atan(B_y a - E_y (B_y a - atan(B_y a))))           a = tan(slip angle)
    D_y = mu (PDY1 + PDY2 dfz) Fz,  C_y = PCY1,  E_y = PEY1 + PEY2 dfz (<= 1)
    K_y = |PKY1| Fz0 sin(PKY4 atan(Fz / (PKY2 Fz0))) LKY,  B_y = K_y / (C_y D_y)

mu scales D only (it is the MF lambda_mu), so K = B C D, the slope at zero slip, does not depend
on the road's friction; the load sensitivity is in D (mu_x, mu_y fall with load) and in K
(K_y saturates: the cornering stiffness per load falls with load, which is what makes lateral
load transfer cost an axle grip and cornering stiffness).

Combined slip: the similarity method with normalised slips [P ch. 4; Bakker, Nyborg &
Pacejka 1987, SAE 870421]: kn = k / k_peak, an = a / a_peak, rho = sqrt(kn^2 + an^2),
F_x = (kn / rho) F_x0(rho k_peak), F_y = (an / rho) F_y0(rho a_peak). With it
(F_x / D_x)^2 + (F_y / D_y)^2 <= 1 at every load and friction (the friction ellipse), and the
pure-slip curves are kept exactly. The measured combined-slip weighting functions of MF 6.1
(G_xa, G_yk with RBX*, RBY*) are not used: they are fixed functions of the slip, not of the
normalised slip, so with lambda_mu < 1 they let a tyre near its lateral peak still transmit most
of its longitudinal peak (a force outside the friction ellipse on a low-friction road).

Peak slips: B s_peak = x_peak, the root of (1 - E) x + E atan(x) = tan(pi / (2 C)) [P ch. 4];
E depends on the load, so x_peak is taken one Newton step from its value at E(Fz0), exact there and
within a fraction of a per cent over the loads of a car (tests/unit/test_tyres.py). It only
normalises the combined slip (the pure-slip forces do not depend on it).

Relaxation length of the lateral slip [P ch. 7, the single-contact-point transient model; MF 6.1:
sigma_alpha = PTY1 sin(2 atan(Fz / (PTY2 Fz0))) R0 LSGAL]: `relaxation_length_m`, used by the plant at
each axle's static load.

The per-wheel force function is a pure function of floats (no objects, no allocation) so that the
plant's loop stays cheap in Python and compiles as it is under a JIT; `AxleTyre` holds the constants
of one axle. [P] Pacejka, "Tire and Vehicle Dynamics", 3rd ed., Butterworth-Heinemann 2012.
"""

from __future__ import annotations

import math
from typing import NamedTuple

from .params import G_MPS2, TyreParams, VehicleParams

_atan = math.atan
_sin = math.sin
_cos = math.cos
_sqrt = math.sqrt
_exp = math.exp

RHO_EPS = 1e-12  # below this normalised combined slip the tyre forces are 0
FZ_EPS_N = 1e-3  # below this load (wheel lift) the tyre forces are 0
MU_EPS = 1e-6  # below this friction the tyre forces are 0 (B = K / (C D) would overflow)


def peak_x(c: float, e: float) -> float:
    """x = B s at which D sin(C atan(x - E (x - atan x))) peaks: C atan(phi) = pi/2, phi increasing
    in x for E <= 1, so bisection. For C close to 1 there is no finite peak; x = 50 is used."""
    target = math.tan(math.pi / (2.0 * c)) if c > 1.0 + 1e-9 else math.inf

    def phi(x: float) -> float:
        return x - e * (x - math.atan(x))

    lo, hi = 0.0, 50.0
    if phi(hi) <= target:
        return hi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if phi(mid) < target:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


class AxleTyre(NamedTuple):
    """Constants of one axle's tyre, in the order `combined_forces` unpacks them (floats only).

    Longitudinal: c_x, mu_x = pdx1 + pdx2 dfz, e_x = pex1 + pex2 dfz + pex3 dfz^2,
    k_x / Fz = (pkx1 + pkx2 dfz) exp(pkx3 dfz); lateral: c_y, mu_y, e_y, K_y = ky_max sin(pky4
    atan(Fz / fz_ky)); the peak x of each curve at its E(Fz0) (xp*) with the Newton-step terms
    (a* = xp* - atan(xp*), q* = xp*^2 / (1 + xp*^2))."""

    inv_fz0: float
    cx: float
    pdx1: float
    pdx2: float
    pex1: float
    pex2: float
    pex3: float
    pkx1: float
    pkx2: float
    pkx3: float
    cy: float
    pdy1: float
    pdy2: float
    pey1: float
    pey2: float
    ky_max: float  # |PKY1| Fz0 LKY [N/rad]
    pky4: float
    inv_fz_ky: float  # 1 / (PKY2 Fz0)
    xpx: float
    ax: float
    qx: float
    xpy: float
    ay: float
    qy: float

    @classmethod
    def of(cls, tyre: TyreParams, lky: float) -> AxleTyre:
        """The constants of the tyre `tyre` with the cornering-stiffness scale factor lky."""
        xpx = peak_x(tyre.pcx1, min(tyre.pex1, 1.0))
        xpy = peak_x(tyre.pcy1, min(tyre.pey1, 1.0))
        return cls(
            1.0 / tyre.fnomin_n,
            tyre.pcx1,
            tyre.pdx1,
            tyre.pdx2,
            tyre.pex1,
            tyre.pex2,
            tyre.pex3,
            tyre.pkx1,
            tyre.pkx2,
            tyre.pkx3,
            tyre.pcy1,
            tyre.pdy1,
            tyre.pdy2,
            tyre.pey1,
            tyre.pey2,
            abs(tyre.pky1) * tyre.fnomin_n * lky,
            tyre.pky4,
            1.0 / (tyre.pky2 * tyre.fnomin_n),
            xpx,
            xpx - math.atan(xpx),
            xpx * xpx / (1.0 + xpx * xpx),
            xpy,
            xpy - math.atan(xpy),
            xpy * xpy / (1.0 + xpy * xpy),
        )

    def cornering_stiffness(self, fz_n: float) -> float:
        """K_y [N/rad] at load fz_n (any friction)."""
        return self.ky_max * _sin(self.pky4 * _atan(fz_n * self.inv_fz_ky)) if fz_n > 0.0 else 0.0

    def slip_stiffness(self, fz_n: float) -> float:
        """K_x [N per unit slip ratio] at load fz_n (any friction)."""
        dfz = (fz_n - 1.0 / self.inv_fz0) * self.inv_fz0
        return fz_n * (self.pkx1 + self.pkx2 * dfz) * _exp(self.pkx3 * dfz) if fz_n > 0.0 else 0.0

    def friction(self, fz_n: float) -> tuple[float, float]:
        """(mu_x, mu_y) of the tyre at load fz_n on a road of mu = 1."""
        dfz = (fz_n - 1.0 / self.inv_fz0) * self.inv_fz0
        return self.pdx1 + self.pdx2 * dfz, self.pdy1 + self.pdy2 * dfz


def combined_forces(
    kappa: float, tan_alpha: float, fz: float, mu: float, t: AxleTyre
) -> tuple[float, float, float, float]:
    """(F_x [N], F_y [N], dF_x/dkappa [N], D_x [N]) of one tyre at slip ratio kappa, lateral slip tan(alpha)
    (alpha > 0 gives F_y > 0), load fz [N] and road friction mu (module docstring).

    The third value is the tangent of the combined-slip F_x(kappa) at constant alpha (for the
    plant's linearly implicit wheel update): with w = kn^2 / rho^2 it is (1 - w) F_x0(s)/s +
    w dF_x0/ds at s = rho k_peak; at zero slip it is K_x. D_x = mu mu_x(Fz) Fz is the largest |F_x|
    at this load and friction."""
    if fz <= FZ_EPS_N or mu <= MU_EPS:
        return 0.0, 0.0, 0.0, 0.0
    (
        inv_fz0,
        cx,
        pdx1,
        pdx2,
        pex1,
        pex2,
        pex3,
        pkx1,
        pkx2,
        pkx3,
        cy,
        pdy1,
        pdy2,
        pey1,
        pey2,
        ky_max,
        pky4,
        inv_fz_ky,
        xpx0,
        ax,
        qx,
        xpy0,
        ay,
        qy,
    ) = t
    dfz = fz * inv_fz0 - 1.0
    # longitudinal pure-slip coefficients
    dx = mu * (pdx1 + pdx2 * dfz) * fz
    ex = pex1 + (pex2 + pex3 * dfz) * dfz
    if ex > 1.0:
        ex = 1.0
    kx = fz * (pkx1 + pkx2 * dfz) * _exp(pkx3 * dfz)
    bx = kx / (cx * dx)
    # lateral
    dy = mu * (pdy1 + pdy2 * dfz) * fz
    ey = pey1 + pey2 * dfz
    if ey > 1.0:
        ey = 1.0
    ky = ky_max * _sin(pky4 * _atan(fz * inv_fz_ky))
    by = ky / (cy * dy)
    # peak x one Newton step from x(E(Fz0)): f = (E0 - E)(xp - atan xp), f' = 1 - E xp^2 / (1 + xp^2)
    xpx = xpx0 - (pex1 - ex) * ax / (1.0 - ex * qx)
    xpy = xpy0 - (pey1 - ey) * ay / (1.0 - ey * qy)
    # combined slip, normalised: kn = kappa B_x / x_peak, an = tan(alpha) B_y / x_peak
    kn = kappa * bx / xpx
    an = tan_alpha * by / xpy
    rho = _sqrt(kn * kn + an * an)
    if rho <= RHO_EPS:
        return 0.0, 0.0, kx, dx
    u = rho * xpx  # B_x s at the combined slip
    phi = u - ex * (u - _atan(u))
    theta = cx * _atan(phi)
    fx0 = dx * _sin(theta)
    u2 = rho * xpy
    fy0 = dy * _sin(cy * _atan(u2 - ey * (u2 - _atan(u2))))
    fx = kn / rho * fx0
    fy = an / rho * fy0
    ksec = fx0 * bx / u  # F_x0(s) / s at s = u / B_x
    slope = dx * cx * bx * _cos(theta) * (1.0 - ex + ex / (1.0 + u * u)) / (1.0 + phi * phi)
    w = kn * kn / (rho * rho)
    return fx, fy, ksec + w * (slope - ksec), dx


def relaxation_length_m(tyre: TyreParams, fz_n: float) -> float:
    """Lateral relaxation length sigma_alpha [m] = PTY1 sin(2 atan(Fz / (PTY2 Fz0))) R0 LSGAL (MF 6.1)."""
    return (
        tyre.pty1 * math.sin(2.0 * math.atan(fz_n / (tyre.pty2 * tyre.fnomin_n))) * tyre.unloaded_radius_m * tyre.lsgal
    )


def static_wheel_loads(vehicle: VehicleParams) -> tuple[float, float]:
    """(front, rear) static load per wheel [N]."""
    wb = vehicle.wheelbase_m
    w = vehicle.mass_kg * G_MPS2
    return 0.5 * w * vehicle.lr_m / wb, 0.5 * w * vehicle.lf_m / wb


def axle_cornering_stiffness(vehicle: VehicleParams, tyre: TyreParams) -> tuple[float, float]:
    """(C_f, C_r): the two tyres' cornering stiffness K_y [N/rad] summed per axle at the static loads,
    the linear single-track model's axle stiffnesses (independent of the road's friction)."""
    fzf, fzr = static_wheel_loads(vehicle)
    return (
        2.0 * AxleTyre.of(tyre, tyre.lky_front).cornering_stiffness(fzf),
        2.0 * AxleTyre.of(tyre, tyre.lky_rear).cornering_stiffness(fzr),
    )


def linear_understeer_gradient(vehicle: VehicleParams, tyre: TyreParams) -> float:
    """K_us [rad/(m/s^2)] of the linear single-track model at the static loads: (M / L) (l_r / C_f -
    l_f / C_r) (Rajamani 2012, "Vehicle Dynamics and Control", sec. 3.5). It leaves out the load
    transfer, which raises the plant's gradient with the lateral acceleration (ISO 4138 measures it)."""
    cf, cr = axle_cornering_stiffness(vehicle, tyre)
    return (vehicle.mass_kg / vehicle.wheelbase_m) * (vehicle.lr_m / cf - vehicle.lf_m / cr)
