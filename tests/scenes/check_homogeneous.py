#!/usr/bin/python3
"""Check a run of plane-strain uniaxial tension against its exact solution.

  check_homogeneous.py <run dir> <L> <H> <E> <nu> <curve> prescribed <u>
  check_homogeneous.py <run dir> <L> <H> <E> <nu> <curve> traction <T>
  check_homogeneous.py <run dir> <L> <H> <E> <nu> <curve> series <u> <E2> <nu2>
  check_homogeneous.py <run dir> <L> <H> <E> <nu> <curve> series_mixed <u> <E2> <nu2>
  check_homogeneous.py <run dir> <L> <H> <E> <nu> <curve> series_goh <u> <E2> <nu2>
      <k1> <k2> <kappa_f> <angle 1> <angle 2>

The block [0, L] x [0, H] on rollers at x = 0 and y = 0 is pulled at
x = L, either to u_x = u * lambda (prescribed) or by the nominal traction
T * lambda (traction); lambda is the load curve ('t f; t f; ...', piecewise
linear, held beyond its ends) at each row's load (to the load column's 6
digits; the exact solution takes the table's factor itself).  The neo-Hookean law
W = mu/2 (I1 - 3 - 2 ln J) + lambda_L/2 (ln J)^2 in plane strain gives the
homogeneous F = diag(a, b), b from S22 = 0, and the nominal stress
P11 = mu (a - 1/a) + lambda_L ln(ab) / a.  Every row must match the
reaction on the held side (P11 H at x = L, prescribed; -P11 H
at x = 0, traction), the strain energy W L H and the largest displacement
to 1e-8 (the Newton tolerance's order; Q1 holds the exact field), and
so must the displacement of the corner (L, H) where a run probes it
('Output/Probe points' = L, H: columns probe_1_ux, probe_1_uy).

series: two halves x < L/2 (E, nu) and x > L/2 (E2, nu2) in uniaxial
strain (rollers on every other side), F = diag(a_i, 1), the same P11 in
both and (a_1 + a_2) L/2 = L + u lambda; the reaction P11 H, the energy
and the largest displacement must match to 1e-8.

series_mixed: the same with 'Material/Formulation = mixed' in both halves,
whose law is W = mu/2 (J^-2/3 I1 - 3) + kappa/2 (J - 1)^2 (I1 of the 3D C,
kappa = E / (3 (1 - 2 nu))): under F = diag(a, 1) the projected J is J = a
itself, and P11 = 2 mu/3 (a^1/3 - a^-5/3) + kappa (a - 1).

series_goh: the same with the Gasser-Ogden-Holzapfel law in both halves,
W = mu/2 (I1b - 3) + k1/(2 k2) [exp(k2 <E>^2) - 1] + kappa/4 (J^2 - 1 -
2 ln J), E = kappa_f (I1b - 3) + (1 - 3 kappa_f)(I4b - 1), one fibre
family per half at the given angle to x (0 or 90 degrees: no shear under
F = diag(a, 1)); I1b = a^-2/3 (a^2 + 2), I4b = a^-2/3 (c^2 a^2 + s^2), and
P11 = dW/da term by term.
"""
import math
import os
import sys

from check_run import read_table


def curve_value(points, t):
    if t <= points[0][0]:
        return points[0][1]
    for (t0, f0), (t1, f1) in zip(points, points[1:]):
        if t <= t1:
            return f0 + (f1 - f0) * (t - t0) / (t1 - t0)
    return points[-1][1]


def lateral_stretch(a, mu, lam):
    """b with S22 = mu (1 - 1/b^2) + lam ln(ab) / b^2 = 0 (Newton)."""
    b = 1.0
    for _ in range(100):
        g = mu * (b * b - 1) + lam * math.log(a * b)
        dg = 2 * mu * b + lam / b
        step = g / dg
        b -= step
        if abs(step) < 1e-15:
            break
    return b


def nominal_stress(a, b, mu, lam):
    return mu * (a - 1 / a) + lam * math.log(a * b) / a


def stretch_for_traction(T, mu, lam):
    """a with P11(a, b(a)) = T, by bisection on the monotone branch."""
    lo, hi = 0.2, 5.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if nominal_stress(mid, lateral_stretch(mid, mu, lam), mu, lam) < T:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def confined_stress(a, mu, lam):
    """P11 of uniaxial strain F = diag(a, 1)."""
    return mu * (a - 1 / a) + lam * math.log(a) / a


def confined_energy(a, mu, lam):
    return mu / 2 * (a * a - 1 - 2 * math.log(a)) + lam / 2 * math.log(a) ** 2


def mixed_stress(a, mu, kappa):
    """P11 of uniaxial strain F = diag(a, 1), the mixed formulation's law."""
    return 2 * mu / 3 * (a ** (1 / 3) - a ** (-5 / 3)) + kappa * (a - 1)


def mixed_energy(a, mu, kappa):
    return mu / 2 * (a ** (-2 / 3) * (a * a + 2) - 3) + kappa / 2 * (a - 1) ** 2


def mixed_moduli(E, nu):
    return E / (2 * (1 + nu)), E / (3 * (1 - 2 * nu))


def goh_terms(a, mu, kappa, k1, k2, kf, angle):
    """W and P11 = dW/da of the GOH law under F = diag(a, 1)."""
    c2 = math.cos(math.radians(angle)) ** 2
    s2 = 1 - c2
    I1 = a ** (-2 / 3) * (a * a + 2)
    dI1 = -2 / 3 * a ** (-5 / 3) * (a * a + 2) + 2 * a ** (1 / 3)
    I4 = a ** (-2 / 3) * (c2 * a * a + s2)
    dI4 = -2 / 3 * a ** (-5 / 3) * (c2 * a * a + s2) + 2 * c2 * a ** (1 / 3)
    E = kf * (I1 - 3) + (1 - 3 * kf) * (I4 - 1)
    dE = kf * dI1 + (1 - 3 * kf) * dI4
    W = mu / 2 * (I1 - 3) + kappa / 4 * (a * a - 1 - 2 * math.log(a))
    P = mu / 2 * dI1 + kappa / 4 * (2 * a - 2 / a)
    if E > 0:
        W += k1 / (2 * k2) * (math.exp(k2 * E * E) - 1)
        P += k1 * E * math.exp(k2 * E * E) * dE
    return W, P


def goh_stress(a, *law):
    return goh_terms(a, *law)[1]


def goh_energy(a, *law):
    return goh_terms(a, *law)[0]


def lame(E, nu):
    return E / (2 * (1 + nu)), E * nu / ((1 + nu) * (1 - 2 * nu))


def series_split(total, soft, stiff, stress=confined_stress):
    """a_1 + a_2 = total with the same P11 in both halves (bisection)."""
    lo, hi = 0.2, total - 0.2
    for _ in range(200):
        a1 = 0.5 * (lo + hi)
        if stress(a1, *soft) < stress(total - a1, *stiff):
            lo = a1
        else:
            hi = a1
    a1 = 0.5 * (lo + hi)
    return a1, total - a1


def series_row(f, L, H, soft, stiff, u, stress=confined_stress,
               energy=confined_energy):
    """Two halves in series under uniaxial strain, pulled to u * f."""
    a1, a2 = series_split(2 + 2 * u * f / L, soft, stiff, stress)
    return {
        "reaction_right_side_x": stress(a1, *soft) * H,
        "energy": (energy(a1, *soft) + energy(a2, *stiff)) * L / 2 * H,
        "max_displacement": u * f,
    }


def uniaxial_row(mode, f, L, H, mu, lam, size, probed):
    """Plane-strain uniaxial tension at factor f (prescribed or traction)."""
    if mode == "prescribed":
        a = 1 + size * f / L
        b = lateral_stretch(a, mu, lam)
        expected = {"reaction_right_side_x": nominal_stress(a, b, mu, lam) * H}
    else:
        a = stretch_for_traction(size * f, mu, lam)
        b = lateral_stretch(a, mu, lam)
        expected = {"reaction_left_side_x": -size * f * H}
    J = a * b
    W = mu / 2 * (a * a + b * b - 2 - 2 * math.log(J)) + lam / 2 * math.log(J) ** 2
    expected["energy"] = W * L * H
    expected["max_displacement"] = max(abs(a - 1) * L, abs(b - 1) * H)
    if probed:
        # 'Output/Probe points' = the corner (L, H)
        expected["probe_1_ux"] = (a - 1) * L
        expected["probe_1_uy"] = (b - 1) * H
    return expected


def main():
    directory = sys.argv[1]
    L, H, E, nu = (float(v) for v in sys.argv[2:6])
    points = [tuple(float(v) for v in p.split()) for p in sys.argv[6].split(";")]
    mode, size = sys.argv[7], float(sys.argv[8])
    mu, lam = lame(E, nu)
    table, n = read_table(os.path.join(directory, "increments.txt"))
    failed = 0
    worst = {}
    for i in range(n):
        f = table["load_factor"][i]
        if mode == "series":
            expected = series_row(f, L, H, (mu, lam),
                                  lame(float(sys.argv[9]), float(sys.argv[10])),
                                  size)
        elif mode == "series_goh":
            k1, k2, kf, angle1, angle2 = (float(v) for v in sys.argv[11:16])
            expected = series_row(
                f, L, H, (*mixed_moduli(E, nu), k1, k2, kf, angle1),
                (*mixed_moduli(float(sys.argv[9]), float(sys.argv[10])), k1,
                 k2, kf, angle2), size, goh_stress, goh_energy)
        elif mode == "series_mixed":
            expected = series_row(f, L, H, mixed_moduli(E, nu),
                                  mixed_moduli(float(sys.argv[9]),
                                               float(sys.argv[10])),
                                  size, mixed_stress, mixed_energy)
        else:
            # the factor to round-off; the load column has 6 digits
            if not abs(f - curve_value(points, table["load"][i])) <= 1e-6:
                print(f"FAIL row {i} load_factor {f!r} is not the curve's "
                      f"{curve_value(points, table['load'][i])!r}")
                failed += 1
            expected = uniaxial_row(mode, f, L, H, mu, lam, size,
                                    "probe_1_ux" in table)
        for name, value in expected.items():
            scale = max(abs(v) for v in table[name]) or 1.0
            error = abs(table[name][i] - value) / scale
            worst[name] = max(worst.get(name, 0.0), error)
            if not error <= 1e-8:
                print(f"FAIL row {i} {name}: {table[name][i]!r}, exact {value!r}")
                failed += 1
    for name, error in worst.items():
        print(f"{name}: largest error {error:.2e} of its largest value (1e-8 allowed)")
    if n < 2 or failed:
        sys.exit(f"{failed} values differ from the exact solution ({n} rows)")


if __name__ == "__main__":
    main()
