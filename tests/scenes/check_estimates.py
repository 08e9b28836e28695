#!/usr/bin/python3
"""Check the stitch forces' error estimate of a run (stitch_errors.csv).

  check_estimates.py <run dir> (--reference Q | --enriched <run dir>)
                     [--effectivity LO HI] [--max-error E]
                     [--same-as <run dir>] [--pairs a:b,c:d] [--closer F]
                     [--closer-each G] [--functionals-closer H]

The effectivity of the sum's estimate, estimated error / (Q - sum), must
lie in [LO, HI]; with --max-error the sum must lie within E of Q; with
--same-as the tensions and estimated errors must equal those of the other
run to 1e-6 of the largest (the mirrored half against the whole section);
with --pairs site a's tension and estimated error must equal site b's to
1e-6 of the largest (two identical wounds); with --closer the corrected sum
must lie F times closer to Q than the sum.  With --enriched, Q is the
final sum of the other run, the same scene solved one degree higher on the
same mesh (its increments.csv): the problem whose solution the one-degree
estimate (the column one_degree_error; estimated_error is extrapolated in
the degree where the run did that) approximates, and the corrected values
are the one-degree ones; with --closer-each, every stitch whose estimate is
in its asymptotic range (second- and first-order values within half of
each other) must lie G times closer to that run's tension than Q_h; with
--functionals-closer, the corrected energy and probe displacements of
functional_errors.csv must lie H times closer to that run's final values
(its columns energy, probe_k_ux, ..) than the run's own (a component that
both runs hold at 0, a symmetry's, passes).  --same-as compares
functional_errors.csv too, where both runs have one.
Prints what it compares; exits 1 if a check fails.
"""
import argparse
import csv
import os
import sys


def read(run):
    with open(os.path.join(run, "stitch_errors.csv")) as f:
        return {row["site"]: row for row in csv.DictReader(f)}


ap = argparse.ArgumentParser()
ap.add_argument("run")
ap.add_argument("--reference", type=float)
ap.add_argument("--enriched")
ap.add_argument("--closer-each", type=float)
ap.add_argument("--effectivity", type=float, nargs=2)
ap.add_argument("--pairs")
ap.add_argument("--closer", type=float)
ap.add_argument("--max-error", type=float)
ap.add_argument("--same-as")
ap.add_argument("--functionals-closer", type=float)
a = ap.parse_args()


def read_functionals(run):
    path = os.path.join(run, "functional_errors.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return {row["quantity"]: row for row in csv.DictReader(f)}


run = read(a.run)
ok = True


def corrected(row):
    """The corrected tension; against --enriched (the same mesh one degree
    higher) the one-degree estimate's, which approximates that run."""
    if a.enriched:
        return float(row["tension"]) + float(row["one_degree_error"])
    return float(row["corrected"])


if (a.reference is None) == (a.enriched is None):
    sys.exit("give one of --reference and --enriched")
if a.closer_each is not None and a.enriched is None:
    sys.exit("--closer-each compares with the tensions of --enriched")
if a.functionals_closer is not None and a.enriched is None:
    sys.exit("--functionals-closer compares with the values of --enriched")
if a.enriched:
    with open(os.path.join(a.enriched, "increments.csv")) as f:
        rows = list(csv.DictReader(f))
    final = rows[-1]
    enriched = {k[len("tension_"):]: float(v) for k, v in final.items()
                if k.startswith("tension_")}
    a.reference = sum(enriched.values())
    print("the enriched run's sum: %.6g" % a.reference)
if a.closer_each is not None:
    for site, row in sorted(run.items()):
        if site == "sum":
            continue
        error, first = float(row["one_degree_error"]), float(row["first_order_error"])
        if abs(error - first) > 0.5 * abs(error):
            print("stitch %s: not in its asymptotic range, not compared" % site)
            continue
        before = abs(enriched[site] - float(row["tension"]))
        left = abs(enriched[site] - corrected(row))
        good = left * a.closer_each <= before
        print("stitch %s: corrected %.9g is %.3g from %.6g, the tension %.3g: "
              "%.1f times closer, at least %g: %s"
              % (site, corrected(row), left, enriched[site], before,
                 before / left if left > 0 else float("inf"), a.closer_each,
                 "yes" if good else "NO"))
        ok = ok and good
if a.functionals_closer is not None:
    functionals = read_functionals(a.run)
    if not functionals:
        print("no functional_errors.csv in %s: NO" % a.run)
        ok = False
    for name, row in sorted((functionals or {}).items()):
        target = float(final[name])
        before = abs(target - float(row["value"]))
        left = abs(target - float(row["corrected"]))
        good = left * a.functionals_closer <= before
        print("%s: corrected %s is %.3g from %.9g, the run's %.3g: %s times "
              "closer, at least %g: %s"
              % (name, row["corrected"], left, target, before,
                 "%.1f" % (before / left) if left > 0 else "inf",
                 a.functionals_closer, "yes" if good else "NO"))
        ok = ok and good
if a.same_as:
    other = read(a.same_as)
    mine, theirs = read_functionals(a.run), read_functionals(a.same_as)
    if mine is not None and theirs is not None:
        # to 1e-6 of each quantity's value
        for column in ("value", "estimated_error"):
            worst = max((abs(float(r[column]) - float(theirs[n][column])) -
                         1e-6 * abs(float(r["value"])) - 1e-18
                         for n, r in mine.items() if n in theirs), default=0)
            good = sorted(mine) == sorted(theirs) and worst <= 0
            print("functionals' %s: against %s within 1e-6 of the value: %s"
                  % (column, a.same_as, "yes" if good else "NO"))
            ok = ok and good
    for column in ("tension", "estimated_error"):
        largest = max(abs(float(r[column])) for r in run.values())
        worst = max(abs(float(run[s][column]) - float(other.get(s, run[s])[column]))
                    for s in run)
        good = sorted(run) == sorted(other) and worst <= 1e-6 * largest
        print("%s: against %s %.3g of the largest %.6g: %s"
              % (column, a.same_as, worst / largest, largest,
                 "yes" if good else "NO"))
        ok = ok and good
if a.pairs:
    for column in ("tension", "estimated_error"):
        largest = max(abs(float(r[column])) for r in run.values())
        for pair in a.pairs.split(","):
            i, j = pair.split(":")
            worst = abs(float(run[i][column]) - float(run[j][column]))
            good = worst <= 1e-6 * largest
            print("%s of site %s against site %s: %.3g of the largest "
                  "%.6g: %s" % (column, i, j, worst / largest, largest,
                                "yes" if good else "NO"))
            ok = ok and good
total = run["sum"]
error = a.reference - float(total["tension"])
effectivity = float(total["estimated_error"]) / error
if a.effectivity:
    lo, hi = a.effectivity
    good = lo <= effectivity <= hi
    print("sum %s, estimated error %s against %.6g: effectivity %.3f in "
          "[%g, %g]: %s" % (total["tension"], total["estimated_error"], error,
                            effectivity, lo, hi, "yes" if good else "NO"))
    ok = ok and good
if a.closer is not None:
    left = abs(a.reference - corrected(total))
    good = left * a.closer <= abs(error)
    print("corrected sum %.9g is %.3g from %g, the sum %.3g: %.1f times "
          "closer, at least %g: %s"
          % (corrected(total), left, a.reference, abs(error),
             abs(error) / left if left > 0 else float("inf"), a.closer,
             "yes" if good else "NO"))
    ok = ok and good
if a.max_error is not None:
    good = abs(error) <= a.max_error
    print("sum within %g of %g: %s" % (a.max_error, a.reference,
                                       "yes" if good else "NO"))
    ok = ok and good
sys.exit(0 if ok else 1)
