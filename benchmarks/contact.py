#!/usr/bin/python3
"""Speed at equal error on the contact scene (issue #44): the scene whose
answer is unique.  Release build, one invocation.

  benchmarks/contact.py [--half-levels 0,1,2] [--full-levels 0,1]
                        [--adaptive-cycles 4,6,8] [--reference 1555.2]
                        [--exe build/release/suture]
                        [--work output/benchmarks/contact]

The scene: parameters/v_wound_bite.prm (neo-Hookean, E = 1 MPa, nu = 0.4,
plane strain, Q2, the graded mesh) with the lower 7 stitches closed
together in 8 increments, bites of 0.527 mm along the flank (0.5 mm in
height, as the FEniCS peer grips them) and 'Contact/Mode = on'.  Its
stitch-force sum converges to one limit (issue #44: the uniform levels of
the whole section extrapolate to 1555.15 N/m, an independent P2 code to
1555.2 N/m), unlike the scene without contact, whose creased second branch
lies 4 N/m below the smooth one.
  half, uniform   'Geometry/Domain = left_half' (the flank in contact with
                  its mirror image), 'Global refinements' = each level;
  full, uniform   the whole section, the same levels (the half must equal
                  it: the sums are printed side by side);
  half, adaptive  goal-oriented refinement of the final state for the sum
                  of the stitch forces, from the coarse built-in mesh of
                  the refinement study, closed in 2 increments, each of
                  --adaptive-cycles as its own run (its wall time is that
                  of all its cycles).
Per run: DoFs, wall time (of the whole program), linear solves, tangents
not positive definite (and, in brackets, those the contact's convex
tangent made positive definite), the sum and its error against
--reference.  Then
the wall time at equal error, interpolated log-log between the uniform
levels around each error of --errors.  Results: <work>/results.md.
"""
import argparse
import os
import shutil

import scene_runs

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser()
ap.add_argument("--half-levels", default="0,1,2")
ap.add_argument("--full-levels", default="0,1")
ap.add_argument("--adaptive-cycles", default="4,6,8")
ap.add_argument("--reference", type=float, default=1555.2)
ap.add_argument("--errors", default="0.004,0.002,0.001")
ap.add_argument("--exe", default=os.path.join(top, "build/release/suture"))
ap.add_argument("--work",
                default=os.path.join(top, "output/benchmarks/contact"))
a = ap.parse_args()

shutil.rmtree(a.work, ignore_errors=True)
os.makedirs(a.work)
base = os.path.join(top, "parameters/v_wound_bite.prm")
scene = {"Stitches": {"Insertion mode": "simultaneous",
                      "Increments per stitch": 8, "Bite width": 0.000527},
         "Contact": {"Mode": "on"},
         "Linear solver": {"Direct solver limit": 10 ** 7}}


def run(name, **changes):
    sections = {k: dict(v) for k, v in scene.items()}
    for section, entries in changes.items():
        sections.setdefault(section, {}).update(entries)
    r = scene_runs.run(a.exe, base, a.work, name, sections, a.reference)
    print(r, flush=True)
    return r


def levels(text):
    return [int(x) for x in text.split(",") if x]


series = {"half": [], "full": []}
for domain, text in (("half", a.half_levels), ("full", a.full_levels)):
    for level in levels(text):
        series[domain].append(run(
            f"{domain}_graded_{level}",
            Geometry={"Domain": "left_half" if domain == "half" else "full"},
            Mesh={"Global refinements": level}))
adaptive = []
for cycles in levels(a.adaptive_cycles):
    adaptive.append(run(
        f"half_adaptive_{cycles}",
        Geometry={"Domain": "left_half"},
        Mesh={"Generator": "builtin", "Elements along flank": 10,
              "Elements below apex": 4, "Elements along half-length": 12,
              "Grading toward wound": 4, "Global refinements": 0},
        Stitches={"Increments per stitch": 2},
        Solver={"Relative residual tolerance": 1e-10,
                "Update tolerance": 1e-10},
        Adaptivity={"Refinement": "final_state",
                    "Indicator": "goal_oriented", "Refine fraction": 0.6,
                    "Coarsen fraction": 0, "Max level": 20,
                    "Cycles": cycles},
        **{"Error estimate": {"Stitch forces": "true"}}))

lines = ["# Contact scene: speed at equal error (benchmarks/contact.py)", "",
         f"Reference stitch-force sum {a.reference} N/m.", "",
         "| run | DoFs | wall time [s] | linear solves | indefinite "
         "(convexified) | sum [N/m] | error |", "|---|---|---|---|---|---|---|"]
for r in series["half"] + series["full"] + adaptive:
    if "failed" in r:
        lines.append(f"| {r['name']} | - | {r['wall']:.1f} | - | - | - | "
                     f"failed ({r['failed']}) |")
        continue
    lines.append(f"| {r['name']} | {r['dofs']} | {r['wall']:.1f} | "
                 f"{r['solves']} | {r['indefinite']} ({r['convexified']}) | "
                 f"{r['sum']:.2f} | "
                 f"{100 * r['error']:.3f}% |")
for domain, rows in series.items():
    rows[:] = [r for r in rows if "failed" not in r]
    if len(rows) >= 3:
        fit = scene_runs.richardson([r["sum"] for r in rows])
        if fit:
            lines += ["", f"{domain}, Richardson from its last three levels: "
                      f"{fit[0]:.2f} N/m (order {fit[1]:.2f} in h)"]
ok = [r for r in adaptive if "failed" not in r]
lines += ["", "Wall time at equal error (uniform: interpolated log-log "
          "between levels).", "",
          "| error | half, uniform [s] | full, uniform [s] | full / half | "
          "half, adaptive [s] |", "|---|---|---|---|---|"]
cell = lambda t: f"{t:.1f}" if t else "outside the runs"
for e in [float(x) for x in a.errors.split(",")]:
    th, tf = (scene_runs.time_at(series[d], e) for d in ("half", "full"))
    ta = scene_runs.time_at(ok, e)
    lines.append(f"| {100 * e:.2f}% | {cell(th)} | {cell(tf)} | " +
                 (f"{tf / th:.1f}" if th and tf else "-") + f" | {cell(ta)} |")
with open(os.path.join(a.work, "results.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))
