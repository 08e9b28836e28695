#!/usr/bin/python3
"""Cook's membrane against its published tip displacements (issue #20's
large-deformation benchmark with a traction load).  Release build.

  benchmarks/cook_membrane.py [--n 1,2,4,8,16,32] [--degrees 1,2]
                              [--exe build/release/suture]
                              [--work output/benchmarks/cook_membrane]

Runs, for each cells-per-side n and each degree:
  slab          parameters/cook_membrane_slab.prm: the 1 mm slab with free
                faces that the deal.II code gallery computed (Pelteret and
                McBride 2016), against its published vertical displacement
                of the corner (48, 60) mm, given to 0.01 mm;
  plane strain  parameters/cook_membrane.prm: the 2D plane-strain membrane
                that the gallery's README describes.
Per run: DoFs, wall time, the corner's displacement [mm], and for the slab
the difference from the published value and whether it rounds to it
(|difference| <= 0.005 mm).  Results: <work>/results.md; the exit status is
1 if a slab run misses its published value.
"""
import argparse
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene_runs  # noqa: E402

top = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
published = {  # mm, the gallery README's table: n -> (Q1, Q2)
    1: (5.15, 12.19), 2: (8.72, 13.83), 4: (12.02, 14.22),
    8: (13.61, 14.30), 16: (14.13, 14.32), 32: (14.28, 14.33),
    64: (14.32, 14.33)}
ap = argparse.ArgumentParser()
ap.add_argument("--n", default="1,2,4,8,16,32")
ap.add_argument("--degrees", default="1,2")
ap.add_argument("--exe", default=os.path.join(top, "build/release/suture"))
ap.add_argument("--work",
                default=os.path.join(top, "output/benchmarks/cook_membrane"))
a = ap.parse_args()
work = scene_runs.WorkFolder(a.work)


def run(scene, n, degree):
    """Run parameters/<scene>.prm on n cells per side at @p degree."""
    name = f"{scene}_q{degree}_n{n}"
    work.write(name + ".geo",
               f'n = {n};\nInclude "{top}/parameters/{scene}.geo";\n')
    text = open(os.path.join(top, "parameters", scene + ".prm")).read()
    text = text.replace(f"set Mesh file          = {scene}.geo",
                        f"set Mesh file          = {name}.geo")
    text = text.replace("set Polynomial degree = 2",
                        f"set Polynomial degree = {degree}")
    text = text.replace(f"set Run name     = {scene}",
                        f"set Run name     = {name}")
    text += "\nsubsection Output\n  set Write VTU = false\nend\n"
    prm = work.write(name + ".prm", text)
    start = time.time()
    out = subprocess.run([a.exe, prm], cwd=work.path, capture_output=True,
                         text=True)
    wall = time.time() - start
    if out.returncode != 0:
        return dict(name=name, failed=out.stderr.strip().splitlines()[-1:])
    dofs = int(re.search(r"(\d+) DoFs", out.stdout).group(1))
    moved = re.search(r"probe 1 at \([^)]*\) moved by \(([^)]*)\)",
                      out.stdout).group(1)
    u = [float(v) * 1e3 for v in moved.split(",")]
    return dict(name=name, dofs=dofs, wall=wall, u=u)


lines = ["# Cook's membrane: the corner's vertical displacement [mm]", "",
         "| scene | degree | n | DoFs | wall [s] | u_y | u_x | published"
         " | difference | rounds to it |",
         "|---|---|---|---|---|---|---|---|---|---|"]
missed = 0
for degree in [int(d) for d in a.degrees.split(",")]:
    for n in [int(v) for v in a.n.split(",")]:
        for scene in ("cook_membrane_slab", "cook_membrane"):
            r = run(scene, n, degree)
            label = "slab" if scene.endswith("slab") else "plane strain"
            if "failed" in r:
                lines.append(f"| {label} | Q{degree} | {n} | failed: "
                             f"{r['failed']} | | | | | | |")
                missed += label == "slab"
                continue
            ref = published.get(n, (None, None))[degree - 1]
            uy, ux = r["u"][1], r["u"][0]
            cells = [label, f"Q{degree}", str(n), f"{r['dofs']:,}",
                     f"{r['wall']:.1f}", f"{uy:.4f}", f"{ux:.4f}"]
            if label == "slab" and ref is not None:
                ok = abs(uy - ref) <= 0.005
                missed += not ok
                cells += [f"{ref:.2f}", f"{uy - ref:+.4f}",
                          "yes" if ok else "NO"]
            else:
                cells += ["", "", ""]
            lines.append("| " + " | ".join(cells) + " |")
            print(lines[-1], flush=True)
work.write("results.md", "\n".join(lines) + "\n")
print("\n".join(lines))
sys.exit(1 if missed else 0)
