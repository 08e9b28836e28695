#!/usr/bin/python3
"""Checks of a refinement study's tables (scenes/refinement_study.prm).

  check_study.py <study dir> <runs> <min order> <max order> <limit tol>
                 <dof ratio>

  - refinement_study.csv holds <runs> converged runs, and every run's own
    table (<label>_<level>/increments.txt) ends in equilibrium: support
    reactions and each stitch's two flank forces balance to 1e-10, closed
    stitches leave no gap (1e-12 m), det F > 0;
  - the stitch-force sum of each uniform sequence converges monotonically
    (successive differences of one sign, shrinking);
  - the reference (Richardson, Q2 uniform) converged with an observed order
    in [min order, max order];
  - the Q1 uniform sequence, extrapolated on its own from its three finest
    levels, reaches the same limit within <limit tol> (relative): two
    discretisations agree on the mesh limit, which a wrong extrapolation or
    a discretisation-dependent stitch model would not give;
  - adaptive Q2 reaches the error of uniform Q1's finest run with at most
    <dof ratio> times its DoFs (machine-independent: DoF counts).
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_run import read_table  # noqa: E402


def main():
    folder = sys.argv[1]
    n_runs, p_min, p_max, limit_tol, dof_ratio = (
        int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]),
        float(sys.argv[5]), float(sys.argv[6]))
    rows = list(csv.DictReader(open(os.path.join(folder,
                                                 "refinement_study.csv"))))
    ref = {r["quantity"]: r for r in
           csv.DictReader(open(os.path.join(folder, "reference.csv")))}
    checks = []

    def check(ok, what):
        checks.append(ok)
        print(("PASS " if ok else "FAIL ") + what)

    check(len(rows) == n_runs, f"{len(rows)} converged runs (expected {n_runs})")
    for name in sorted({f"{r['discretisation']}_{r['level']}" for r in rows}):
        t, _ = read_table(os.path.join(folder, name, "increments.txt"))
        ok = (t["support_balance"][-1] <= 1e-10 and t["tie_balance"][-1] <= 1e-10
              and t["max_closed_gap"][-1] <= 1e-12 and t["min_det_F"][-1] > 0)
        check(ok, f"{name}: final state balanced (support "
              f"{t['support_balance'][-1]:.1e}, ties {t['tie_balance'][-1]:.1e})"
              f", closed, det F > 0")

    def sums(label):
        return [float(r["tension_sum"]) for r in rows
                if r["discretisation"] == label]

    for label in ("q1_uniform", "q2_uniform"):
        q = sums(label)
        d = [b - a for a, b in zip(q, q[1:])]
        ok = all(x * y > 0 and abs(y) < abs(x) for x, y in zip(d, d[1:]))
        check(ok, f"{label}: tension sums {', '.join(f'{v:.2f}' for v in q)}"
              " converge monotonically")

    s = ref["tension_sum"]
    q_ref, order = float(s["value"]), float(s["order"])
    check(s["converged"] == "1" and p_min <= order <= p_max,
          f"reference sum {q_ref:.3f} N/m, order {order:.3f} in "
          f"[{p_min}, {p_max}]")

    q1, q2, q3 = sums("q1_uniform")[-3:]
    p1 = math.log((q2 - q1) / (q3 - q2)) / math.log(2)
    q1_limit = q3 + (q3 - q2) / (2 ** p1 - 1)
    rel = abs(q1_limit - q_ref) / abs(q_ref)
    check(rel <= limit_tol, f"Q1 extrapolates to {q1_limit:.3f} (order "
          f"{p1:.3f}): {rel:.2e} from the Q2 reference (<= {limit_tol})")

    q1_rows = [r for r in rows if r["discretisation"] == "q1_uniform"]
    target = float(q1_rows[-1]["error_tension_sum"])
    q1_dofs = int(q1_rows[-1]["dofs"])
    adaptive = [r for r in rows if r["discretisation"] == "q2_adaptive"
                and float(r["error_tension_sum"]) <= target]
    if adaptive:
        ratio = int(adaptive[0]["dofs"]) / q1_dofs
        check(ratio <= dof_ratio,
              f"adaptive Q2 reaches error {target:.3e} with "
              f"{adaptive[0]['dofs']} DoFs, uniform Q1 with {q1_dofs}: "
              f"ratio {ratio:.3f} <= {dof_ratio}")
    else:
        check(False, f"adaptive Q2 never reaches error {target:.3e}")
    if not all(checks):
        sys.exit(f"{checks.count(False)} of {len(checks)} checks failed")


if __name__ == "__main__":
    main()
