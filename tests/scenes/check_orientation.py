#!/usr/bin/python3
"""Checks of a wound-orientation study's table (orientation_study.csv).

  check_orientation.py <study dir> <check> [<check> ...]

  tolerance T    the relative tolerance of the checks after it (1e-9)
  mirror A B     the runs at angles A and B agree in every column to the
                 tolerance (relative to the column's largest magnitude): a
                 symmetry of the scene maps the one fibre direction onto
                 the other
  same           every angle agrees with the first in every column
  increasing A B C ...
                 the final stitch-force sum rises strictly along the angles
  columns N      the table has N rows, one per angle, every value finite
  has NAME       the table has the column NAME

Every angle's own table (angle_<a>/increments.txt) must end in
equilibrium: support reactions and each stitch's two flank forces balance
to 1e-10, closed stitches leave no gap (1e-12 m), det F > 0.
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_run import read_table  # noqa: E402


def main():
    folder = sys.argv[1]
    rows = list(csv.DictReader(open(os.path.join(folder,
                                                 "orientation_study.csv"))))
    by_angle = {float(r["angle"]): {k: float(v) for k, v in r.items()}
                for r in rows}
    columns = [k for k in rows[0] if k != "angle"]
    scale = {c: max(abs(r[c]) for r in by_angle.values()) for c in columns}
    failures = []
    tolerance = [1e-9]

    def agree(a, b, what):
        for c in columns:
            d = abs(by_angle[a][c] - by_angle[b][c])
            if d > tolerance[0] * max(scale[c], 1e-300):
                failures.append("%s: %s at %g (%.12g) and %g (%.12g) differ "
                                "by %.3g of the largest" % (
                                    what, c, a, by_angle[a][c], b,
                                    by_angle[b][c], d / scale[c]))

    args = sys.argv[2:]
    i = 0
    while i < len(args):
        check = args[i]
        if check == "tolerance":
            tolerance[0] = float(args[i + 1])
            i += 2
        elif check == "mirror":
            agree(float(args[i + 1]), float(args[i + 2]), "mirror")
            i += 3
        elif check == "same":
            first = float(rows[0]["angle"])
            for a in by_angle:
                agree(first, a, "same")
            i += 1
        elif check == "increasing":
            angles = []
            i += 1
            while i < len(args) and args[i] not in (
                    "tolerance", "mirror", "same", "increasing", "columns",
                    "has"):
                angles.append(float(args[i]))
                i += 1
            sums = [by_angle[a]["tension_sum"] for a in angles]
            if any(b <= a for a, b in zip(sums, sums[1:])):
                failures.append("the force sum does not rise along angles "
                                "%s: %s" % (angles, sums))
        elif check == "has":
            if args[i + 1] not in columns:
                failures.append("no column %s" % args[i + 1])
            i += 2
        elif check == "columns":
            n = int(args[i + 1])
            if len(rows) != n:
                failures.append("%d rows, expected %d" % (len(rows), n))
            for r in by_angle.values():
                if not all(math.isfinite(v) for v in r.values()):
                    failures.append("a value is not finite: %s" % r)
            i += 2
        else:
            sys.exit("unknown check '%s'" % check)

    for a in by_angle:
        name = "angle_%s" % ("%g" % a)
        t, _ = read_table(os.path.join(folder, name, "increments.txt"))
        last = {k: v[-1] for k, v in t.items()}
        for key, limit in (("support_balance", 1e-10), ("tie_balance", 1e-10),
                           ("max_closed_gap", 1e-12)):
            if key in last and not last[key] <= limit:
                failures.append("%s: %s = %g > %g" % (name, key, last[key],
                                                      limit))
        if not last["min_det_F"] > 0:
            failures.append("%s: det F <= 0" % name)

    for f in failures:
        print("FAILED:", f)
    if failures:
        sys.exit(1)
    print("orientation study: %d angles, all checks passed" % len(rows))


if __name__ == "__main__":
    main()
