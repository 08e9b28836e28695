#!/usr/bin/python3
"""Check a run of the skin strip (tests/scenes/skin_strip_*.prm) against
the exact homogeneous uniaxial tension of its law.

  check_strip.py <run dir> <L> <W> <T> <E> <nu> <k1> <k2> <kappa_f> <angle>
  check_strip.py <run dir> <L> <W> <T> <E> <nu> demiray <b>

The strip [0, L] x [0, W] x [0, T] on rollers at x = 0, y = 0 and z = 0 is
pulled to u_x = 0.6 L lambda at x = L with its other faces free; two
fibre families lie at +-angle to x in the x-y plane, so that F = diag(a,
b, c) with the lateral stretches b and c from P22 = P33 = 0.  W is the
law's energy (goh_material.h) with mu = E / (2 (1 + nu)) and kappa = E /
(3 (1 - 2 nu)); its derivatives are taken by complex steps (exact to
round-off), independent of the program's Sacado ones.  'demiray': the
compressible Demiray law W = mu/(2 b) [exp(b psi) - 1] + lambda/2 (ln J)^2,
psi = I1 - 3 - 2 ln J (material.h), no fibres (b = c).  Every row must
match the reaction at x = L (P11 W T) and the energy (W L W T) to 1e-8.
"""
import cmath
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_run import read_table  # noqa: E402


def energy(s, mu, kappa, k1, k2, kf, angle):
    a, b, c = s
    J = a * b * c
    scale = J ** (-2 / 3)
    I1 = scale * (a * a + b * b + c * c)
    W = mu / 2 * (I1 - 3) + kappa / 4 * (J * J - 1 - 2 * cmath.log(J))
    for sign in (1, -1):
        t = math.radians(sign * angle)
        I4 = scale * (math.cos(t) ** 2 * a * a + math.sin(t) ** 2 * b * b)
        E = kf * (I1 - 3) + (1 - 3 * kf) * (I4 - 1)
        if E.real > 0:
            W += k1 / (2 * k2) * (cmath.exp(k2 * E * E) - 1)
    return W


def demiray_energy(s, mu, lam, b):
    a1, a2, a3 = s
    J = a1 * a2 * a3
    psi = a1 * a1 + a2 * a2 + a3 * a3 - 3 - 2 * cmath.log(J)
    return mu / (2 * b) * (cmath.exp(b * psi) - 1) + lam / 2 * cmath.log(J) ** 2


def law_energy(s, law):
    return demiray_energy(s, *law[1:]) if law[0] == "demiray" else \
        energy(s, *law[1:])


def nominal(s, law, h=1e-30):
    """P_i = dW/d(stretch i) by complex steps."""
    P = []
    for i in range(3):
        t = [complex(v) for v in s]
        t[i] += 1j * h
        P.append(law_energy(t, law).imag / h)
    return P


def lateral(a, law, start):
    """b, c with P22 = P33 = 0 (Newton, difference Jacobian)."""
    b, c = start
    for _ in range(100):
        P = nominal((a, b, c), law)
        r = (P[1], P[2])
        d = 1e-7
        Pb = nominal((a, b + d, c), law)
        Pc = nominal((a, b, c + d), law)
        J = ((Pb[1] - P[1]) / d, (Pc[1] - P[1]) / d,
             (Pb[2] - P[2]) / d, (Pc[2] - P[2]) / d)
        det = J[0] * J[3] - J[1] * J[2]
        db = -(J[3] * r[0] - J[1] * r[1]) / det
        dc = -(J[0] * r[1] - J[2] * r[0]) / det
        b += db
        c += dc
        if abs(db) + abs(dc) < 1e-15:
            break
    return b, c


def main():
    directory = sys.argv[1]
    L, W, T, E, nu = (float(v) for v in sys.argv[2:7])
    mu = E / (2 * (1 + nu))
    if sys.argv[7] == "demiray":
        law = ("demiray", mu, E * nu / ((1 + nu) * (1 - 2 * nu)),
               float(sys.argv[8]))
    else:
        k1, k2, kf, angle = (float(v) for v in sys.argv[7:11])
        law = ("goh", mu, E / (3 * (1 - 2 * nu)), k1, k2, kf, angle)
    table, n = read_table(os.path.join(directory, "increments.txt"))
    failed = 0
    worst = {"reaction_x1_x": 0.0, "energy": 0.0}
    scale = {name: max(abs(v) for v in table[name]) or 1.0 for name in worst}
    lateral_stretches = (1.0, 1.0)
    for i in range(n):
        a = 1 + 0.6 * table["load_factor"][i]
        lateral_stretches = lateral(a, law, lateral_stretches)
        s = (a, *lateral_stretches)
        expected = {"reaction_x1_x": nominal(s, law)[0] * W * T,
                    "energy": law_energy(s, law).real * L * W * T}
        for name, value in expected.items():
            error = abs(table[name][i] - value) / scale[name]
            worst[name] = max(worst[name], error)
            if not error <= 1e-8:
                print(f"FAIL row {i} {name}: {table[name][i]!r}, exact {value!r}")
                failed += 1
    for name, error in worst.items():
        print(f"{name}: largest error {error:.2e} of its largest value "
              "(1e-8 allowed)")
    if n < 2 or failed:
        sys.exit(f"{failed} values differ from the exact solution ({n} rows)")


if __name__ == "__main__":
    main()
