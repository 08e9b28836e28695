#!/usr/bin/python3
"""The inner radius of a thick ring under a follower pressure, at any strain.

The program's compressible neo-Hookean law (W = mu/2 (I1 - 3 - 2 ln J) +
lambda/2 (ln J)^2) in plane strain, ring a <= R <= b, Cauchy pressure p on
the deformed inner face, the outer face free.  The deformation is radial,
r(R), with stretches lambda_r = r', lambda_t = r / R, and the nominal
stresses P_i = dW/d(lambda_i) satisfy d P_r / dR = (P_t - P_r) / R, with
P_r(a) = -p lambda_t(a) (the pressure on the deformed face, per reference
area) and P_r(b) = 0.  Shooting on u(a) = r(a) - a (secant, from Lame's
small-strain value), the radial ODE integrated by classical Runge-Kutta.

  ring_reference.py     prints u(a) of the pressure tests' ring (a = 5 mm,
                        b = 10 mm, E = 1 MPa, nu = 0.4) at 100 Pa and 100 kPa
"""
import math


def inner_displacement(a, b, p, E, nu, steps=4000):
    """u(a) [m] of the ring a..b [m] under p [Pa], E [Pa], nu."""
    mu = E / (2 * (1 + nu))
    lam = E * nu / ((1 + nu) * (1 - 2 * nu))

    def P_r(lr, lt):  # nominal radial stress dW/d(lambda_r)
        return mu * (lr - 1 / lr) + lam * math.log(lr * lt) / lr

    def P_t(lr, lt):
        return mu * (lt - 1 / lt) + lam * math.log(lr * lt) / lt

    def dP_r_dlr(lr, lt):
        return mu * (1 + 1 / lr**2) + lam * (1 - math.log(lr * lt)) / lr**2

    def rhs(R, r, lr):
        lt = r / R
        # d P_r / dR = (P_t - P_r) / R, with d lt / dR = (lr - lt) / R
        dlr = ((P_t(lr, lt) - P_r(lr, lt)) / R
               - lam / (lr * lt) * (lr - lt) / R) / dP_r_dlr(lr, lt)
        return lr, dlr

    def outer_stress(ua):
        r, lt = a + ua, (a + ua) / a
        lr = 1.0
        for _ in range(60):  # P_r(lr, lt) = -p lt (Cauchy -p on r = a + u)
            lr -= (P_r(lr, lt) + p * lt) / dP_r_dlr(lr, lt)
        h, R = (b - a) / steps, a
        for _ in range(steps):  # classical Runge-Kutta
            k1 = rhs(R, r, lr)
            k2 = rhs(R + h / 2, r + h / 2 * k1[0], lr + h / 2 * k1[1])
            k3 = rhs(R + h / 2, r + h / 2 * k2[0], lr + h / 2 * k2[1])
            k4 = rhs(R + h, r + h * k3[0], lr + h * k3[1])
            r += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
            lr += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
            R += h
        return P_r(lr, r / b)

    # secant on u(a), from Lame's small-strain value
    u0 = lame(a, b, p, E, nu)
    u1, f0 = 1.01 * u0, outer_stress(u0)
    for _ in range(50):
        f1 = outer_stress(u1)
        if f1 == f0:
            break
        u0, u1, f0 = u1, u1 - f1 * (u1 - u0) / (f1 - f0), f1
        if abs(u1 - u0) < 1e-15 * a:
            break
    return u1


def lame(a, b, p, E, nu):
    """u(a) at small strain (Lame, plane strain)."""
    mu = E / (2 * (1 + nu))
    lam = E * nu / ((1 + nu) * (1 - 2 * nu))
    return p * a**2 / (b**2 - a**2) * (a / (2 * (lam + mu))
                                      + b**2 / (2 * mu * a))


if __name__ == "__main__":
    for p in (100.0, 1e5):
        print(f"p = {p:g} Pa: u(a) = {inner_displacement(0.005, 0.01, p, 1e6, 0.4):.12e} m"
              f" (Lame {lame(0.005, 0.01, p, 1e6, 0.4):.6e} m)")
