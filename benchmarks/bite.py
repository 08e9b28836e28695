#!/usr/bin/python3
"""Speed at equal error on the bite scenes (issue #19): what a user must run
for a trustworthy stitch force.  Release build, one invocation.

  benchmarks/bite.py [--builtin-levels 1,2,3] [--graded-levels 0,1,2]
                     [--amg-levels 0,1,2] [--coarse-levels 0,1,2]
                     [--cycles 10] [--reference 1481.2]
                     [--exe build/release/suture] [--work output/benchmarks/bite]

Scenes (parameters/v_wound_bite.prm: neo-Hookean, 0.5 mm bites, the lower
7 stitches fully closed, all together in 8 increments, Q2):
  half, uniform    'Geometry/Domain = left_half', 'Global refinements' =
                   each level, on the built-in mesh (the mapped blocks of
                   the refinement study) and on the graded mesh;
  full, adaptive   the whole section from the coarse built-in and the
                   coarse graded mesh, 'final_state' stitch-weighted Kelly
                   (fraction 0.6), --cycles cycles, the final state
                   reported (a run that fails is reported with its reason).
  half, AMG-CG     the graded levels of --amg-levels again with AMG-CG
                   and Eisenstat-Walker forcing terms (CG iterations per
                   solve; the issue's target is 25 or fewer).
  half, 2 increments  the graded levels of --coarse-levels closed in 2
                   increments instead of 8 (the largest step Newton takes
                   here without a cut; the final state is the same).
--cycles 0 skips the adaptive runs, an empty level list its series.
Every other run solves directly (CHOLMOD; 'Direct solver limit' raised past the
largest level: at 204,194 DoFs CHOLMOD took 51 s where the default's AMG-CG
took 177 s at 154 CG iterations per solve).
Per run: DoFs, wall time (of the whole program), linear solves, CG
iterations per solve, the stitch-force sum and its error against
--reference (the refinement study's Richardson value, 1481.2 +- 5.1 N/m,
itself uncertain by 0.35%; doc/studies.md).  Then the time at equal error:
for each error of --errors, the wall time interpolated log-log between the
two uniform levels around it.  Results: <work>/results.md.
"""
import argparse
import os

import scene_runs

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ap = argparse.ArgumentParser()
ap.add_argument("--builtin-levels", default="1,2,3")
ap.add_argument("--graded-levels", default="0,1,2")
ap.add_argument("--amg-levels", default="0,1,2")
ap.add_argument("--coarse-levels", default="0,1,2")
ap.add_argument("--cycles", type=int, default=10)
ap.add_argument("--reference", type=float, default=1481.2)
ap.add_argument("--errors", default="0.006,0.003,0.0016")
ap.add_argument("--exe", default=os.path.join(top, "build/release/suture"))
ap.add_argument("--work", default=os.path.join(top, "output/benchmarks/bite"))
a = ap.parse_args()

work = scene_runs.WorkFolder(a.work)
base = os.path.join(top, "parameters/v_wound_bite.prm")


def run(name, sections):
    return scene_runs.run(a.exe, base, work, name, sections, a.reference)


closed = {"Insertion mode": "simultaneous", "Increments per stitch": 8}
direct = {"Direct solver limit": 10 ** 7}
builtin = {"Generator": "builtin", "Elements along flank": 10,
           "Elements below apex": 4, "Elements along half-length": 12,
           "Grading toward wound": 4}
amg = {"Type": "amg_cg", "Eisenstat-Walker": "true"}
series = {}
for mesh, levels in (("builtin", a.builtin_levels), ("graded", a.graded_levels),
                     ("graded_amg", a.amg_levels),
                     ("graded_2_increments", a.coarse_levels)):
    series[mesh] = []
    for level in [int(x) for x in levels.split(",") if x]:
        entries = dict(builtin) if mesh == "builtin" else {}
        entries["Global refinements"] = level
        stitches = dict(closed)
        if mesh == "graded_2_increments":
            stitches["Increments per stitch"] = 2
        series[mesh].append(run(f"half_{mesh}_{level}",
                                {"Geometry": {"Domain": "left_half"},
                                 "Mesh": entries, "Stitches": stitches,
                                 "Linear solver": amg if mesh == "graded_amg"
                                 else direct}))
        print(series[mesh][-1], flush=True)
        if "failed" in series[mesh][-1]:
            series[mesh].pop()
adaptive = []
for mesh in ("builtin", "graded") if a.cycles > 0 else ():
    entries = dict(builtin) if mesh == "builtin" else {}
    entries["Global refinements"] = 0
    adaptive.append(run(f"full_{mesh}_adaptive",
                        {"Mesh": entries, "Stitches": closed,
                         "Linear solver": direct,
                         "Adaptivity": {"Refinement": "final_state",
                                        "Indicator": "stitch_weighted",
                                        "Refine fraction": 0.6,
                                        "Max level": 10,
                                        "Cycles": a.cycles}}))
    print(adaptive[-1], flush=True)

lines = ["# Bite scenes: speed at equal error (benchmarks/bite.py)", "",
         f"Reference stitch-force sum {a.reference} N/m.", "",
         "| run | DoFs | wall time [s] | linear solves | CG its/solve | "
         "sum [N/m] | error |", "|---|---|---|---|---|---|---|"]
for r in sum(series.values(), []) + adaptive:
    if "failed" in r:
        lines.append(f"| {r['name']} | - | {r['wall']:.1f} | - | - | - | "
                     f"failed ({r['failed']}) |")
        continue
    lines.append(f"| {r['name']} | {r['dofs']} | {r['wall']:.1f} | "
                 f"{r['solves']} | {r['cg']:.0f} | {r['sum']:.1f} | "
                 f"{100 * r['error']:.2f}% |")
# each mesh's own Richardson value from its three finest levels
for mesh, rows in series.items():
    if len(rows) >= 3 and mesh in ("builtin", "graded"):
        fit = scene_runs.richardson([r["sum"] for r in rows])
        if fit:
            lines += ["", f"{mesh} mesh, Richardson from its last three "
                      f"levels: {fit[0]:.1f} N/m (order {fit[1]:.2f} in h)"]


time_at = scene_runs.time_at

lines += ["", "Half scene, uniform levels: wall time at equal error "
          "(interpolated log-log between levels).", "",
          "| error | built-in mesh [s] | graded mesh [s] | ratio | "
          "graded, 2 increments [s] |", "|---|---|---|---|---|"]
for e in [float(x) for x in a.errors.split(",")]:
    tb, tg = time_at(series["builtin"], e), time_at(series["graded"], e)
    t2 = time_at(series["graded_2_increments"], e)
    cell = lambda t: f"{t:.1f}" if t else "outside the levels run"
    lines.append(f"| {100 * e:.2f}% | {cell(tb)} | {cell(tg)} | " +
                 (f"{tb / tg:.1f}" if tb and tg else "-") + f" | {cell(t2)} |")
work.write("results.md", "\n".join(lines) + "\n")
print("\n".join(lines))
