#!/usr/bin/python3
"""Speed and scale of the suture program: one invocation, Release build.

  benchmarks/scale.py [--levels 3,4,5,6] [--levels-3d 1,2] [--direct-max N]
                      [--direct-max-3d N]
                      [--first-stitch-levels 6] [--wide-levels 5]
                      [--wide-half-length 20]
                      [--exe build/release/suture] [--work output/benchmarks/scale]

For every level of the 2D V-wound (Q1, neo-Hookean, node pairs, the lowest 7
stitches one after the other, one increment each, contact off; the first
stitch alone on --first-stitch-levels) and of the 3D interrupted-suture scene
(Q1 hexahedra, the lowest 3 stitch rows) it runs the cases below; the
--wide-levels run the whole 2D sequence again on a base mesh with
--wide-half-length elements along each half-length (20: 1.15M DoFs on
level 5, the default mesh's flank and tie resolution there), sim-1 and the
linear-elastic solves only,

  sim-1    the whole sequence on 1 core (deal.II matrices, DEAL_II_NUM_THREADS=1),
           AMG-CG with AMG reuse and Eisenstat-Walker forcing terms,
  sim-2    the same on 2 MPI ranks (Trilinos matrices, 1 thread each),
  lin-amg  one linear-elastic solve on the same mesh (small strain, all
           stitches at once, one increment of the incremental scheme, 1% of
           the closure: the same matrix and iterations as the whole, whose
           linear solution would invert elements at the node pairs),
           AMG-CG to 1e-8, 1 core,
  lin-lu   the same solve with UMFPACK (up to --direct-max DoFs, in 3D
           --direct-max-3d),

and prints per level: DoFs, Newton iterations (linear solves), CG iterations
per solve, assembly DoFs/s, time per Newton iteration, core-microseconds per
DoF per Newton iteration, peak memory per DoF, and the ratios

  sim / lin      whole-sequence time (assembly + linear solves) over one
                 linear-elastic AMG solve (linear-solve equivalents),
  newton / lin   one Newton iteration (assembly + preconditioner + solve)
                 over one linear-elastic AMG solve,
  amg / lu       iterative over direct linear-elastic solve time,
  2 / 1 ranks    wall time of sim-2 over sim-1.

Times are the program's own (assembly, linear solves incl. AMG setup) from
its end-of-run line; wall times are the processes'.  Nothing here is a test:
the figures depend on the machine.
"""
import argparse
import os
import platform
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene_runs  # noqa: E402

SCENE_2D = """
subsection Mesh
  set Elements along flank       = 10
  set Elements below apex        = 4
  set Elements along half-length = {half_length}
  set Grading toward wound       = 4
  set Global refinements         = {level}
end
subsection Finite element
  set Polynomial degree = 1
end
{model}
subsection Stitches
  set Stitches inserted     = {stitches}
  set Increments per stitch = 1
  set Insertion mode        = {mode}
  set Closure fraction      = {closure}
end
"""

SCENE_3D = """
subsection Geometry
  set Dimension    = 3
  set Wound length = 0.03
end
subsection Mesh
  set Elements along flank        = 10
  set Elements below apex         = 2
  set Elements along half-length  = 6
  set Elements along wound length = 6
  set Global refinements          = {level}
end
subsection Finite element
  set Polynomial degree = 1
end
{model}
subsection Stitches
  set Stitches inserted      = {stitches}
  set Increments per stitch  = 1
  set Suture spacing along z = 0.01
  set Insertion mode         = {mode}
  set Closure fraction       = {closure}
end
"""

FINITE_STRAIN = """
subsection Material
  set Constitutive law = neo_hookean
end
subsection Solver
  set Solution mode = newton
  set Max increment cuts = 6
end
subsection Linear solver
  set Type             = amg_cg
  set Eisenstat-Walker = true
end
"""

LINEAR_ELASTIC = """
subsection Material
  set Constitutive law = neo_hookean
  set Kinematics       = small_strain
end
subsection Solver
  set Solution mode = incremental
end
subsection Linear solver
  set Type = {solver}
end
"""

OUTPUT = """
subsection Output
  set Directory = runs
  set Run name  = {name}
  set Write VTU = false
  set Verbosity = normal
end
"""


def run(args, scene, name, level, triangulation, model, mode, ranks,
        stitches, half_length):
    """Run one case; return its figures (dict)."""
    prm = args.folder.file(name + ".prm")
    with open(prm, "w") as f:
        # the linear-elastic solve closes 1% of the gaps: the same matrix
        # and CG iterations as the whole closure, whose linear solution
        # inverts elements at the node-pair ties of fine meshes (and is
        # then rejected)
        closure = 1 if mode == "sequential" else 0.01
        f.write(scene.format(level=level, model=model, mode=mode,
                             stitches=stitches, closure=closure,
                             half_length=half_length))
        # 'serial': deal.II's matrices on one rank; 'distributed': Trilinos'
        f.write("subsection Linear solver\n  set Back end = " +
                ("deal.II" if triangulation == "serial" else "trilinos") +
                "\nend\n")
        f.write(OUTPUT.format(name=name))
    env = dict(os.environ, DEAL_II_NUM_THREADS="1",
               OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    command = [args.exe, prm]
    if ranks > 1:
        command = [args.mpiexec, "-n", str(ranks)] + command
    start = time.time()
    process = subprocess.Popen(command, cwd=args.work, env=env, text=True,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    out = process.communicate()[0]
    wall = time.time() - start
    args.folder.write(name + ".log", out)
    if process.returncode != 0:
        print(f"  {name}: exit code {process.returncode}, see {name}.log",
              flush=True)
    r = {"wall": wall, "ok": process.returncode == 0, "name": name}
    m = re.search(r"(\d+) DoFs", out)
    r["dofs"] = int(m.group(1)) if m else 0
    m = re.search(r"Newton: (\d+) linear solves, (\d+) assemblies; assembly "
                  r"([\d.e+-]+) s, linear solves ([\d.e+-]+) s", out)
    if m:
        r.update(solves=int(m.group(1)), assemblies=int(m.group(2)),
                 assembly=float(m.group(3)), solve=float(m.group(4)))
    m = re.search(r"([\d.]+) CG iterations per solve, (\d+) AMG setups "
                  r"\(([\d.e+-]+) s\)", out)
    if m:
        r.update(cg=float(m.group(1)), setups=int(m.group(2)),
                 setup=float(m.group(3)))
    m = re.search(r"Memory: peak ([\d.e+]+) MB", out)
    if m:
        r["memory"] = float(m.group(1))
    r["cuts"] = len(re.findall(r"cutting the step", out))
    return r


def fmt(x, digits=3):
    if x is None:
        return "-"
    if isinstance(x, int):
        return str(x)
    return f"{x:.{digits}g}"


def level_row(args, dim, scene, level, stitches, half_length=12,
              two_ranks=True):
    """Run the cases of one level; @p half_length: 2D base-mesh elements
    along each half-length (12: the default mesh)."""
    tag = f"{dim}d_l{level}"
    if dim == 2 and half_length != 12:
        tag += f"_h{half_length}"
    print(f"{dim}D level {tag.split('_l')[1]}, {stitches} stitches:",
          flush=True)
    sim1 = run(args, scene, f"sim1_{tag}", level, "serial", FINITE_STRAIN,
               "sequential", 1, stitches, half_length)
    print(f"  sim-1: {sim1['dofs']} DoFs, {sim1.get('solves')} solves, "
          f"{sim1['wall']:.1f} s", flush=True)
    sim2 = None
    if two_ranks:
        sim2 = run(args, scene, f"sim2_{tag}", level, "distributed",
                   FINITE_STRAIN, "sequential", 2, stitches, half_length)
        print(f"  sim-2: {sim2['wall']:.1f} s", flush=True)
    amg = run(args, scene, f"lin_amg_{tag}", level, "serial",
              LINEAR_ELASTIC.format(solver="amg_cg"), "simultaneous", 1,
              stitches, half_length)
    lu = None
    if sim1["dofs"] <= (args.direct_max if dim == 2 else args.direct_max_3d):
        lu = run(args, scene, f"lin_lu_{tag}", level, "serial",
                 LINEAR_ELASTIC.format(solver="direct"), "simultaneous", 1,
                 stitches, half_length)
    print(f"  linear-elastic: AMG {amg.get('solve')} s"
          + (f", UMFPACK {lu.get('solve')} s" if lu else ""), flush=True)

    n = sim1["dofs"]
    label = str(level)
    if dim == 2 and half_length != 12:
        label += f" ({half_length} along half-length)"
    row = {"dim": dim, "level": label, "dofs": n, "stitches": stitches}
    if "solves" in sim1:
        per_newton = (sim1["assembly"] + sim1["solve"]) / sim1["solves"]
        row.update(
            newton=sim1["solves"], cuts=sim1["cuts"], cg=sim1.get("cg"),
            setups=sim1.get("setups"),
            assembly_rate=n * sim1["assemblies"] / sim1["assembly"],
            per_newton=per_newton,
            core_us=per_newton * 1e6 / n,
            sim=sim1["assembly"] + sim1["solve"], wall1=sim1["wall"],
            memory=sim1.get("memory"))
        if row["memory"]:
            row["bytes_per_dof"] = row["memory"] * 2**20 / n
    row["ok"] = sim1["ok"] and (sim2 is None or sim2["ok"])
    if sim2 is not None and "wall1" in row:
        row["ranks_ratio"] = sim2["wall"] / row["wall1"]
    if "solve" in amg:
        row["lin_amg"] = amg["solve"]
        row["lin_cg"] = amg.get("cg")
        if "sim" in row:
            row["sim_over_lin"] = row["sim"] / amg["solve"]
            row["newton_over_lin"] = row["per_newton"] / amg["solve"]
    if lu and "solve" in lu and "solve" in amg:
        row["lin_lu"] = lu["solve"]
        row["amg_over_lu"] = amg["solve"] / lu["solve"]
    return row


def print_table(rows, out):
    head = ("| dim | level | DoFs | stitches | Newton its | cuts | CG its/solve | AMG setups "
            "| assembly DoFs/s | s per Newton it | core-us/DoF/Newton it "
            "| bytes/DoF | lin. AMG solve (CG its) | UMFPACK "
            "| sim / lin | Newton it / lin | AMG / LU | 2 ranks / 1 rank |")
    print(head, file=out)
    print("|" + "|".join([" --- "] * (head.count("|") - 1)) + "|", file=out)
    for r in rows:
        cells = [
            str(r["dim"]), str(r["level"]), str(r["dofs"]),
            str(r["stitches"]), fmt(r.get("newton")), fmt(r.get("cuts")), fmt(r.get("cg")),
            fmt(r.get("setups")), fmt(r.get("assembly_rate")),
            fmt(r.get("per_newton")), fmt(r.get("core_us")),
            fmt(r.get("bytes_per_dof")),
            f"{fmt(r.get('lin_amg'))} s ({fmt(r.get('lin_cg'))})",
            (fmt(r.get("lin_lu")) + " s") if "lin_lu" in r else "-",
            fmt(r.get("sim_over_lin")), fmt(r.get("newton_over_lin")),
            fmt(r.get("amg_over_lu")), fmt(r.get("ranks_ratio"))]
        if not r["ok"]:
            cells[4] += " (failed)"
        print("| " + " | ".join(cells) + " |", file=out)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--levels", default="3,4,5,6")
    p.add_argument("--levels-3d", default="1,2")
    p.add_argument("--direct-max", type=int, default=4_000_000)
    p.add_argument("--direct-max-3d", type=int, default=50_000,
                   help="UMFPACK in 3D: at 183k DoFs it runs > 9 minutes")
    p.add_argument("--first-stitch-levels", default="6",
                   help="2D levels that tie the first stitch only (the "
                   "whole sequence there takes hours on 2 cores)")
    p.add_argument("--wide-levels", default="5",
                   help="2D levels of the whole sequence on the wide base "
                   "mesh, 1 core only (level 5: 1.15M DoFs with the flank "
                   "and tie resolution of the default mesh's level 5)")
    p.add_argument("--wide-half-length", type=int, default=20,
                   help="elements along each half-length of the wide base "
                   "mesh (the default mesh has 12)")
    p.add_argument("--exe", default=os.path.join(root, "build/release/suture"))
    p.add_argument("--mpiexec", default="mpiexec")
    p.add_argument("--work",
                   default=os.path.join(root, "output/benchmarks/scale"))
    args = p.parse_args()
    args.exe = os.path.abspath(args.exe)
    args.folder = scene_runs.WorkFolder(args.work)
    args.work = args.folder.path

    rows = []
    partial = [int(x) for x in args.first_stitch_levels.split(",") if x]
    for level in [int(x) for x in args.levels.split(",") if x]:
        rows.append(level_row(args, 2, SCENE_2D, level,
                              1 if level in partial else 7))
    for level in [int(x) for x in args.wide_levels.split(",") if x]:
        rows.append(level_row(args, 2, SCENE_2D, level, 7,
                              half_length=args.wide_half_length,
                              two_ranks=False))
    for level in [int(x) for x in args.levels_3d.split(",") if x]:
        rows.append(level_row(args, 3, SCENE_3D, level, 3))

    with open(args.folder.file("results.md"), "w") as f:
        cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo")
                    if l.startswith("model name")), platform.processor())
        print(f"Machine: {os.cpu_count()} cores, {cpu}, "
              f"{os.sysconf('SC_PAGE_SIZE') * os.sysconf('SC_PHYS_PAGES') / 2**30:.0f}"
              f" GB", file=f)
        print_table(rows, f)
    print(open(os.path.join(args.work, "results.md")).read())
    if not all(r["ok"] for r in rows):
        sys.exit("some runs failed (see their logs)")


if __name__ == "__main__":
    main()
