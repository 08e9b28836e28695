#!/usr/bin/python3
"""Checks of a refinement study run with the stitch forces' error estimate.

  check_study_estimate.py <study dir> <plot script> <dof ratio>
                          [--contact-force F]

  - every run of refinement_study.csv has a finite estimated error of the
    sum, and the table's estimate of the sum is the sum of the tensions'
    estimates (1e-9 relative): the study reads the runs' estimates, not
    another quantity;
  - the adaptive runs' |estimated error| of the sum falls: the last
    cycle's is at most half the first's, no cycle's is more than 25% above
    the one before (the one-degree estimate captures a fraction of the
    error that rises from about half toward one as the cycles resolve the
    bite ends, so it may grow a little while the error falls: measured
    33.2, 17.3, 10.2, 11.7, 10.5 N/m while the sums fall from 1612.8 to
    1571.9 N/m), and the last one's is below that of the finest uniform run
    of the same degree with at most <dof ratio> times that run's DoFs: the
    goal-oriented indicator sends the cells to where the sum's error is (a
    wrong or missing share of the indicator refines cells that do not
    reduce it);
  - with --contact-force, the final state of every run of the adaptive
    discretisation's degree (its increments.txt: each uniform level, the
    adaptive run's last cycle) presses the flanks together with at least F
    N/m, so the contact terms are exercised;
  - <plot script> (scripts/plot_study.py) draws, for each discretisation,
    the error against the reference and a second curve of the estimated
    error with one point per run, and writes the PNG.
"""
import argparse
import csv
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_run import read_table  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("folder")
ap.add_argument("plot")
ap.add_argument("dof_ratio", type=float)
ap.add_argument("--contact-force", type=float)
a = ap.parse_args()

rows = list(csv.DictReader(open(os.path.join(a.folder,
                                             "refinement_study.csv"))))
checks = []


def check(ok, text):
    checks.append(ok)
    print(("ok    " if ok else "FAIL  ") + text)


def eta(r):
    return float(r["estimated_error_tension_sum"])


for r in rows:
    label = "%s level %s cycle %s" % (r["discretisation"], r["level"],
                                      r["cycle"])
    e = eta(r)
    parts = sum(float(v) for k, v in r.items()
                if k.startswith("estimated_error_tension_")
                and k != "estimated_error_tension_sum")
    check(math.isfinite(e) and abs(parts - e) <= 1e-9 * max(abs(e), 1e-300),
          "%s: estimated error of the sum %.6g, sum of the tensions' %.6g"
          % (label, e, parts))

degree = next((r["degree"] for r in rows if r["refinement"] == "adaptive"),
              None)
if a.contact_force is not None:
    for folder in sorted({"%s_%s" % (r["discretisation"], r["level"])
                          for r in rows if r["degree"] == degree}):
        table, _ = read_table(os.path.join(a.folder, folder,
                                           "increments.txt"))
        force = table["contact_force"][-1]
        check(force >= a.contact_force,
              "%s, final state: contact force %.4g N/m >= %g"
              % (folder, force, a.contact_force))

adaptive = [r for r in rows if r["refinement"] == "adaptive"]
uniform = [r for r in rows
           if r["refinement"] == "uniform" and r["degree"] == degree]
if not uniform or not adaptive:
    sys.exit("the study needs an adaptive discretisation and a uniform one "
             "of its degree")
falls = (abs(eta(adaptive[-1])) <= 0.5 * abs(eta(adaptive[0])) and
         all(abs(eta(b)) <= 1.25 * abs(eta(c))
             for c, b in zip(adaptive, adaptive[1:])))
check(falls, "adaptive |estimated error| falls to at most half, no cycle "
      "25% above the one before: "
      + ", ".join("%.3g" % abs(eta(r)) for r in adaptive))
finest, last = uniform[-1], adaptive[-1]
check(abs(eta(last)) < abs(eta(finest))
      and int(last["dofs"]) <= a.dof_ratio * int(finest["dofs"]),
      "adaptive cycle %s: |estimated error| %.3g at %s DoFs, uniform level "
      "%s: %.3g at %s DoFs (at most %g times its DoFs)"
      % (last["cycle"], abs(eta(last)), last["dofs"], finest["level"],
         abs(eta(finest)), finest["dofs"], a.dof_ratio))

png = os.path.join(a.folder, "check_error_vs_cost.png")
out = subprocess.run([sys.executable, a.plot, a.folder, "--out", png],
                     capture_output=True, text=True)
print(out.stdout, end="")
for label in sorted({r["discretisation"] for r in rows}):
    n = sum(1 for r in rows if r["discretisation"] == label)
    check(("curve %s, estimated: %d points" % (label, n)) in out.stdout,
          "the plot's estimated curve of %s has its %d points" % (label, n))
check(out.returncode == 0 and os.path.getsize(png) > 0, "the plot is written")
sys.exit(0 if all(checks) else 1)
