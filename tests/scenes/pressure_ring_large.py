#!/usr/bin/python3
"""A follower pressure at large strain on a ring read from a gmsh file, under
uniform and adaptive refinement, against the exact axisymmetric solution.

  pressure_ring_large.py <suture> <mpiexec> <work dir>

The quarter ring of quarter_ring_coarse.geo (a = 5 mm, b = 10 mm, 16 x 2
cells, rollers on the symmetry lines), neo-Hookean E = 1 MPa, nu = 0.4, Q2,
plane strain, the inner pressure ramped to 100 kPa in four increments:
the inner radius grows by 27% (u(a) = 1.3530 mm).  The reference is the
radial boundary value problem solved to 1e-12 (ring_reference.py), itself
checked against Lame's solution at 100 Pa (to 5e-4: the strains there are
2e-4) and against itself at half its steps (1e-9).

Asserted:
- uniform refinement 0..3: the error of u(a) falls at order >= 1.8 (the
  cells' straight sides converge to the arcs at order 2) and is below 3e-5
  at level 3.  This holds only because refinement puts the new boundary
  vertices on the file's circles: the same mesh from a .msh, which carries
  no CAD, keeps its 16 chords and errs by 1.2e-3 after three refinements;
- an adaptive run (Kelly, fraction 0.3, three final-state cycles from level
  1; hanging nodes next to the arcs): its error at most half of level 1's,
  on fewer cells than level 2;
- the adaptive run on 2 ranks (p4est: each rank refines its part onto the
  circles) gives the same u(a) to 1e-9;
- in every run the pressure's resultant on the deformed quarter face is p
  times the face's extent across it (along x: p (a + u_y(0, a))), and the
  supports balance it; in the uniform runs u(a) on the two axes is the
  same (the mesh and the load are symmetric about the diagonal; adaptive
  marking need not be).
"""
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(__file__))
from check_run import read_table  # noqa: E402
from ring_reference import inner_displacement, lame  # noqa: E402

A, B, E, NU, P = 0.005, 0.01, 1e6, 0.4, 1e5

SCENE = """
subsection Mesh
  set Generator          = file
  set Mesh file          = {mesh}
  set Global refinements = {level}
end
subsection Scene
  set Left wound face  =
  set Right wound face =
  set Supports         = x axis: y; y axis: x
  set Pressures        = inner: 1e5 * lambda
  set Load increments  = 4
end
subsection Finite element
  set Polynomial degree = 2
end
subsection Material
  set Constitutive law = neo_hookean
  set Young's modulus  = 1e6
  set Poisson's ratio  = 0.4
end
subsection Stitches
  set Stitches inserted = 0
end
subsection Adaptivity
  set Refinement      = {refinement}
  set Indicator       = kelly
  set Refine fraction = 0.3
  set Cycles          = 3
end
subsection Output
  set Directory    = runs
  set Run name     = {name}
  set Test mode    = true
  set Write VTU    = false
  set Probe points = 0.005, 0; 0, 0.005
end
"""


def main():
    exe, mpiexec, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)  # a run owns its folder
    os.makedirs(work)
    mesh = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                        "quarter_ring_coarse.geo")
    failed = []

    def check(ok, text):
        print(("PASS " if ok else "FAIL ") + text)
        if not ok:
            failed.append(text)

    reference = inner_displacement(A, B, P, E, NU)
    small = inner_displacement(A, B, 100.0, E, NU)
    check(abs(small / lame(A, B, 100.0, E, NU) - 1) <= 5e-4,
          f"reference at 100 Pa {small:.6e} m = Lame's to 5e-4")
    half = inner_displacement(A, B, P, E, NU, steps=2000)
    check(abs(half / reference - 1) <= 1e-9,
          f"reference at 100 kPa {reference:.12e} m, at half the steps "
          f"{half:.12e} m")

    def run(name, level, refinement, ranks=0):
        prm = os.path.join(work, name + ".prm")
        with open(prm, "w") as f:
            f.write(SCENE.format(mesh=mesh, level=level, name=name,
                                 refinement=refinement))
        command = [exe, prm]
        if ranks > 0:
            command = [mpiexec, "-n", str(ranks)] + command
        env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1",
                   OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                   OMPI_MCA_rmaps_base_oversubscribe="1")
        subprocess.run(command, cwd=work, env=env, check=True,
                       stdout=subprocess.DEVNULL)
        t, _ = read_table(os.path.join(work, "runs", name, "increments.txt"))
        u, v = t["probe_1_ux"][-1], t["probe_2_uy"][-1]
        for axis, force, extent in (("x", "applied_fx", v),
                                    ("y", "applied_fy", u)):
            check(abs(t[force][-1] - P * (A + extent)) <= 1e-7 * P * A,
                  f"{name}: resultant along {axis} {t[force][-1]:.9g} N/m = "
                  f"p times the deformed face's extent across it")
        check(max(t["support_balance"]) <= 1e-10,
              f"{name}: supports balance the pressure "
              f"({max(t['support_balance']):.1e})")
        if refinement == "none":
            check(abs(v / u - 1) <= 1e-8,
                  f"{name}: u(a) on the y axis {v:.12e} = on the x axis "
                  f"{u:.12e}")
        error = u / reference - 1
        print(f"{name}: {int(t['cells'][-1])} cells, {int(t['dofs'][-1])} "
              f"DoFs, u(a) = {u:.12e} m, error {error:+.3e}")
        return abs(error), int(t["cells"][-1]), u

    uniform = [run(f"level_{level}", level, "none") for level in range(4)]
    for k in (1, 2):
        order = math.log2(uniform[k][0] / uniform[k + 1][0])
        check(order >= 1.8, f"order from level {k} to {k + 1}: {order:.2f}")
    check(uniform[3][0] <= 3e-5, f"level 3 error {uniform[3][0]:.2e} <= 3e-5")
    error, cells, u = run("adaptive", 1, "final_state")
    check(error <= 0.5 * uniform[1][0] and cells < uniform[2][1],
          f"adaptive: error {error:.2e} <= half of level 1's "
          f"({uniform[1][0]:.2e}) on {cells} < {uniform[2][1]} cells")
    _, cells_2, u_2 = run("adaptive_two_ranks", 1, "final_state", ranks=2)
    check(abs(u_2 / u - 1) <= 1e-9 and cells_2 == cells,
          f"adaptive on 2 ranks: u(a) {u_2:.12e} on {cells_2} cells = "
          f"{u:.12e} on {cells} on one")
    if failed:
        sys.exit(f"{len(failed)} checks failed")


if __name__ == "__main__":
    main()
