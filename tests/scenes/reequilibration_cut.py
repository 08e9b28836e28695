#!/usr/bin/python3
"""A re-equilibration after mesh refinement that needs a cut.

  reequilibration_cut.py <suture executable> <parameter file> <work folder>

The re-equilibration is a homotopy from the transferred state (which it
satisfies at pseudo load 0) to equilibrium (1): at pseudo load b it holds
the share 1 - b of the transferred state's residual, so that a halved step
is a smaller problem.  (Were only the ties scaled, then wherever the
transferred state meets them every cut would repeat the same iterations, bit
for bit, and the bisection could not help.)  From the verbose log:
  - at least one re-equilibration step was cut;
  - the iterations of the attempt after a cut differ from the attempt
    before it (the first residuals differ by more than 1%);
  - every re-equilibration converged after its cuts (no fall-back to a
    fresh solve, no failure), and the run ended normally;
  - the state reached is the one a fresh solve of the whole sequence on the
    final mesh reaches: displacements and tensions agree to 1e-7.
"""
import os
import re
import shutil
import subprocess
import sys

suture, prm, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
run = subprocess.run([suture, os.path.abspath(prm)], cwd=work,
                     capture_output=True, text=True)
log = run.stdout + run.stderr
with open(os.path.join(work, "log.txt"), "w") as f:
    f.write(log)

failures = []
if run.returncode != 0:
    failures.append(f"exit code {run.returncode}")

# attempts: the iteration residuals of each load step, in order, with what
# ended them
attempts, current = [], []
cut_pairs = []
for line in log.splitlines():
    m = re.match(r"\s+iteration\s+(\d+)\s+residual\s+(\S+)", line)
    if m:
        current.append(float(m.group(2)))
        continue
    if "re-equilibration after refinement:" in line and "cutting" in line:
        cut_pairs.append(len(attempts))
    if current and (line.startswith("  ") and not line.startswith("    ")
                    or not line.startswith(" ")):
        attempts.append(current)
        current = []
if current:
    attempts.append(current)

if not cut_pairs:
    failures.append("no re-equilibration step was cut")
for k in cut_pairs:
    # the attempt that failed is the last one before the cut message, the
    # next one is the halved step
    if k == 0 or k >= len(attempts):
        failures.append(f"cut {k}: the attempts around it are not in the log")
        continue
    before, after = attempts[k - 1], attempts[k]
    if abs(before[0] - after[0]) <= 0.01 * abs(before[0]):
        failures.append(f"the halved step repeats the failed one: first "
                        f"residual {before[0]:.4e} then {after[0]:.4e}")
print(f"{len(cut_pairs)} re-equilibration cuts; first residuals before/after:",
      [(f"{attempts[k - 1][0]:.3e}", f"{attempts[k][0]:.3e}")
       for k in cut_pairs if 0 < k < len(attempts)])

for bad in ["afresh on the refined mesh", "Solve failed"]:
    if bad in log:
        failures.append(f"the log says '{bad}'")

m = re.search(r"displacement differs by (\S+) \(relative\), tensions by (\S+)"
              r" of the largest", log)
if not m:
    failures.append("no comparison with a fresh solve in the log")
else:
    du, dt = float(m.group(1)), float(m.group(2))
    print(f"against a fresh solve: displacement {du:.2e}, tensions {dt:.2e}")
    if not (du <= 1e-7 and dt <= 1e-7):
        failures.append(f"the re-equilibrated state is not the fresh "
                        f"solve's: {du:.2e}, {dt:.2e} > 1e-7")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("OK")
