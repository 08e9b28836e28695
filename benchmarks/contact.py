#!/usr/bin/python3
"""Speed at equal error on the contact scene (issue #44): the scene whose
answer is unique.  Release build, one invocation.

  benchmarks/contact.py [--half-levels 0,1,2] [--full-levels 0,1]
                        [--adaptive-cycles 4,5,6,8,9,10] [--reference 1555.2]
                        [--search-levels 0,1,2,3] [--peer-levels 1,2,3,4]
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
  search          the half on --search-levels, the first quarter of the
                  closure in one increment: the contact assembly's time
                  (closest-point search and penalty terms, the program's
                  own timing) per assembly and its share of the assembly
                  and of the Newton iterations.
Per run: DoFs, wall time (of the whole program), linear solves, tangents
not positive definite (and, in brackets, those the contact's convex
tangent made positive definite), the sum and its error against
--reference.  Then
the wall time at equal error, interpolated log-log between the uniform
levels around each error of --errors.  After the program's runs, where
legacy FEniCS is installed (Debian's python3-dolfin and python3-gmsh), the
same scene by a short FEniCS script, benchmarks/peer_fenics.py --contact,
on --peer-levels, timed beside them (skipped, with a message, otherwise).
Results: <work>/results.md; the work folder only ever loses the files an
earlier run of this benchmark listed (scene_runs.WorkFolder).
"""
import argparse
import os
import subprocess

import scene_runs

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser()
ap.add_argument("--half-levels", default="0,1,2")
ap.add_argument("--full-levels", default="0,1")
ap.add_argument("--adaptive-cycles", default="4,5,6,8,9,10")
ap.add_argument("--reference", type=float, default=1555.2)
ap.add_argument("--errors", default="0.004,0.002,0.001")
ap.add_argument("--search-levels", default="0,1,2,3",
                help="graded levels of the half at which the contact "
                "assembly's share is measured ('' for none)")
ap.add_argument("--peer-levels", default="1,2,3,4",
                help="levels of benchmarks/peer_fenics.py ('' for none)")
ap.add_argument("--exe", default=os.path.join(top, "build/release/suture"))
ap.add_argument("--work",
                default=os.path.join(top, "output/benchmarks/contact"))
a = ap.parse_args()

work = scene_runs.WorkFolder(a.work)
base = os.path.join(top, "parameters/v_wound_bite.prm")
scene = {"Stitches": {"Insertion mode": "simultaneous",
                      "Increments per stitch": 8, "Bite width": 0.000527},
         "Contact": {"Mode": "on"},
         "Linear solver": {"Direct solver limit": 10 ** 7}}


def run(name, **changes):
    sections = {k: dict(v) for k, v in scene.items()}
    for section, entries in changes.items():
        sections.setdefault(section, {}).update(entries)
    r = scene_runs.run(a.exe, base, work, name, sections, a.reference)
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
        # the one-degree estimate: its influence function steers the
        # refinement; the extrapolation in degree (a Q4 space at the final
        # state) gives an error bar the peer does not, and is left out of
        # the timing
        **{"Error estimate": {"Stitch forces": "true",
                              "Extrapolation in degree": "false"}}))

# the contact search's share: the half on each graded level, the first
# quarter of the closure in one increment (contact on: every assembly
# searches every point against every face within reach)
search = []
for level in levels(a.search_levels):
    search.append(run(
        f"search_graded_{level}", Geometry={"Domain": "left_half"},
        Mesh={"Global refinements": level},
        Stitches={"Increments per stitch": 1, "Closure fraction": 0.25}))


def peer(text):
    """The FEniCS script's levels (benchmarks/peer_fenics.py --contact, the
    same scene in legacy FEniCS), run after the program's, or why not."""
    if not levels(text):
        return [], "not run (--peer-levels is empty)"
    check = subprocess.run(["/usr/bin/python3", "-c", "import dolfin, gmsh"],
                           capture_output=True)
    if check.returncode != 0:
        return [], ("skipped: legacy FEniCS is not installed (apt-get "
                    "install python3-dolfin python3-gmsh)")
    p = subprocess.run(["/usr/bin/python3",
                        os.path.join(top, "benchmarks/peer_fenics.py"),
                        "--contact", "100", "--bite", "0.000527",
                        "--reference", str(a.reference), "--levels", text],
                       capture_output=True, text=True)
    work.write("peer_fenics.log", p.stdout + p.stderr)
    rows = []
    for line in p.stdout.splitlines():
        f = line.split()
        if len(f) > 7 and f[0].isdigit():
            rows.append(dict(name=f"script, level {f[0]}", dofs=int(f[1]),
                             wall=float(f[4]), solves=int(f[5]),
                             sum=float(f[6]), indefinite=0, convexified=0,
                             error=abs(float(f[6]) - a.reference) /
                             a.reference))
    if p.returncode != 0:
        return rows, f"failed (exit {p.returncode}, see peer_fenics.log)"
    return rows, "ran after the program's runs"


script, script_status = peer(a.peer_levels)
print("FEniCS script:", script_status, flush=True)
lines = ["# Contact scene: speed at equal error (benchmarks/contact.py)", "",
         f"Reference stitch-force sum {a.reference} N/m.", "",
         "| run | DoFs | wall time [s] | linear solves | indefinite "
         "(convexified) | sum [N/m] | error |", "|---|---|---|---|---|---|---|"]
for r in series["half"] + series["full"] + adaptive + script:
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
if len(script) >= 3:
    fit = scene_runs.richardson([r["sum"] for r in script])
    if fit:
        lines += ["", f"script, Richardson from its last three levels: "
                  f"{fit[0]:.2f} N/m (order {fit[1]:.2f} in h)"]
lines += ["", f"The FEniCS script (benchmarks/peer_fenics.py --contact 100 "
          f"--bite 0.000527: P2 triangles, half section, MUMPS, 10 "
          f"increments; its wall time excludes the form compilation and "
          f"Python's start): {script_status}.", "",
          "Wall time at equal error (interpolated log-log between levels or "
          "cycles); 'x' is the script's time over the program's.", "",
          "| error | half, uniform [s] | full, uniform [s] | full / half | "
          "half, adaptive [s] | script [s] | script / half uniform | "
          "script / half adaptive |", "|---|---|---|---|---|---|---|---|"]
cell = lambda t: f"{t:.1f}" if t else "outside the runs"
ratio = lambda t, u: f"{t / u:.1f}x" if t and u else "-"
for e in [float(x) for x in a.errors.split(",")]:
    th, tf = (scene_runs.time_at(series[d], e) for d in ("half", "full"))
    ta = scene_runs.time_at(ok, e)
    ts = scene_runs.time_at(script, e)
    lines.append(f"| {100 * e:.2f}% | {cell(th)} | {cell(tf)} | " +
                 (f"{tf / th:.1f}" if th and tf else "-") +
                 f" | {cell(ta)} | {cell(ts)} | {ratio(ts, th)} | "
                 f"{ratio(ts, ta)} |")
ok_search = [r for r in search if "failed" not in r]
if ok_search:
    lines += ["", "The contact assembly's share (the half, the first quarter "
              "of the closure in one increment):", "",
              "| level | DoFs | assemblies | contact per assembly [ms] | "
              "of the assembly | of assembly + solves |", "|---|---|---|---|---|---|"]
    for r in ok_search:
        per = 1e3 * r["contact_time"] / max(r["assemblies"], 1)
        lines.append(
            f"| {r['name']} | {r['dofs']} | {r['assemblies']} | {per:.1f} | "
            f"{100 * r['contact_time'] / r['assembly_time']:.0f}% | "
            f"{100 * r['contact_time'] / (r['assembly_time'] + r['solve_time']):.1f}% |")
work.write("results.md", "\n".join(lines) + "\n")
print("\n".join(lines))
