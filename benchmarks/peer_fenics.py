#!/usr/bin/python3
"""A peer for the bite benchmark: the half bite scene solved by a generic
finite-strain P2 solver written in legacy FEniCS (dolfin 2019.2, Debian's
python3-dolfin: dolfin's own Newton solver, MUMPS LU through PETSc).
Issue #19 compares the program with such a solver; this script
re-measures it on the same machine, at the same time.

The scene is the one benchmarks/bite.py runs (parameters/v_wound_bite.prm
with Geometry/Domain = left_half, all 7 stitches together):
  - the left half of Zhou & Bruce's 10 x 2 cm section with its V notch
    (depth 15 mm, opening 5 mm on this side), plane strain, the program's
    compressible neo-Hookean law W = mu/2 (I1 - 3 - 2 ln J) + lambda/2
    (ln J)^2, E = 1 MPa, nu = 0.4;
  - bottom clamped, the left side on rollers, the centre line below the
    apex on rollers (the mirror plane);
  - stitch k (k = 1..7) at height 5 + 1.5 k mm grips the flank over
    --bite (0.5 mm) of its length: every node of the flank within half a bite of the site
    (in flank length) is moved to the centre line, u_x = t (0.05 - X), in
    10 equal increments of t to t = 1 -- in the half scene the program's
    tie to the mirrored partner is exactly this condition;
  - the stitch tension is the x reaction on its bite nodes: the assembled
    residual (internal force) summed over them;
  - with --contact ALPHA (the contact scene of benchmarks/contact.py, which
    passes --bite 0.527 mm and ALPHA = 100, the program's default 'Penalty
    factor'): the flank is kept off the centre line, where its mirror image
    lies, by a penalty on its overlap, equivalent to the program's
    two-face penalty (see solve()).
The mesh: gmsh triangles (Frontal-Delaunay), a vertex at every bite end and
stitch site, size --flank at the flank and --ends at the bite ends, growing
by --growth per unit distance to --far: by default the issue's 0.5 mm /
5 mm mesh at level 0, every size halved per level.

  /usr/bin/python3 benchmarks/peer_fenics.py --levels 0,1,2
prints, per level, DoFs, mesh time, solve time, Newton iterations, the
tensions and the error of their sum against --reference (the study's
Richardson value 1481.2 N/m).  The forms are compiled once before the
levels (dolfin caches them), outside the timings; quadrature of degree
--quadrature (4).  Needs: apt-get install python3-dolfin
python3-gmsh (not part of the test suite).
"""

import argparse
import math
import sys
import time

import dolfin as df
import gmsh

LENGTH, HEIGHT, DEPTH, HALF_OPENING = 0.10, 0.02, 0.015, 0.005
N_SITES, TIED = 10, 7
E, NU = 1e6, 0.4
BITE = 0.0005  # along the flank; --bite


def flank_x(y):
    """x of the left flank at height y"""
    centre = 0.5 * LENGTH
    return centre - HALF_OPENING * (y - (HEIGHT - DEPTH)) / DEPTH


def heights():
    """stitch sites and bite ends on the flank (the mesh's vertices there),
    and half a bite in y"""
    reach = 0.5 * BITE * DEPTH / math.hypot(DEPTH, HALF_OPENING)
    sites = [(HEIGHT - DEPTH) + k * DEPTH / N_SITES for k in range(1, N_SITES + 1)]
    ys = set()
    for y in sites:
        for e in (y - reach, y, y + reach):
            if HEIGHT - DEPTH < e < HEIGHT - 1e-12:
                ys.add(round(e, 12))
    return sites, reach, sorted(ys)


def make_mesh(h_flank, h_end, h_far, growth):
    sites, reach, ys = heights()
    apex = (0.5 * LENGTH, HEIGHT - DEPTH)
    top = (flank_x(HEIGHT), HEIGHT)
    ends = [(flank_x(y), y) for y in ys]

    gmsh.initialize(["-noenv"])
    gmsh.option.setNumber("General.Terminal", 0)
    g = gmsh.model.geo
    corners = [(0, 0), (0.5 * LENGTH, 0), apex] + ends + [top, (0, HEIGHT)]
    tags = [g.addPoint(x, y, 0) for (x, y) in corners]
    lines = [g.addLine(tags[i], tags[(i + 1) % len(tags)]) for i in range(len(tags))]
    g.addPlaneSurface([g.addCurveLoop(lines)])
    g.synchronize()

    def dist_segment(p, a, b):
        ax, ay = b[0] - a[0], b[1] - a[1]
        s = max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / (ax * ax + ay * ay)))
        return math.hypot(p[0] - a[0] - s * ax, p[1] - a[1] - s * ay)

    def size(dim, tag, x, y, z, lc=0.0):
        p = (x, y)
        h = min(h_far, h_flank + growth * dist_segment(p, apex, top))
        for e in ends:
            h = min(h, h_end + growth * math.hypot(x - e[0], y - e[1]))
        return h

    gmsh.option.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromPoints", 0)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
    gmsh.option.setNumber("Mesh.Algorithm", 6)
    gmsh.model.mesh.setSizeCallback(size)
    gmsh.model.mesh.generate(2)
    node_tags, coords, _ = gmsh.model.mesh.getNodes()
    _, tri_nodes = gmsh.model.mesh.getElementsByType(2)
    gmsh.finalize()

    index = {int(t): i for i, t in enumerate(node_tags)}
    mesh = df.Mesh()
    editor = df.MeshEditor()
    editor.open(mesh, "triangle", 2, 2)
    editor.init_vertices(len(node_tags))
    for i in range(len(node_tags)):
        editor.add_vertex(i, [coords[3 * i], coords[3 * i + 1]])
    n_cells = len(tri_nodes) // 3
    editor.init_cells(n_cells)
    for c in range(n_cells):
        editor.add_cell(c, [index[int(t)] for t in tri_nodes[3 * c:3 * c + 3]])
    editor.close()
    return mesh


def solve(mesh, increments, contact_factor=0.0, degree=4):
    sites, reach, _ = heights()
    tol = 1e-9 * LENGTH
    mu = E / (2 * (1 + NU))
    lam = E * NU / ((1 + NU) * (1 - 2 * NU))

    V = df.VectorFunctionSpace(mesh, "CG", 2)
    u, v, du = df.Function(V), df.TestFunction(V), df.TrialFunction(V)
    F = df.Identity(2) + df.grad(u)
    C = F.T * F
    J = df.det(F)
    I1 = df.tr(C) + 1  # plane strain: C33 = 1
    W = mu / 2 * (I1 - 3 - 2 * df.ln(J)) + lam / 2 * df.ln(J) ** 2
    Pi = W * df.dx(metadata={"quadrature_degree": degree})
    on_flank = lambda x: abs(x[0] - flank_x(x[1])) <= 1e-9 and x[1] >= HEIGHT - DEPTH - tol
    if contact_factor > 0:
        # the flank kept off the centre line (its mirror image's place) by
        # a penalty on its overlap d = x + u_x - L/2 > 0: the energy
        # 1/2 eps d^2 per unit length, eps = 2 alpha E' / h (h the facet's
        # length, E' = E / (1 - nu^2)), which is the program's two-face
        # penalty alpha E' / (2 h) on each face, with the gap 2 d between
        # the flank and its image, halved with the domain
        facets = df.MeshFunction("size_t", mesh, 1, 0)
        df.AutoSubDomain(lambda x, on: on and on_flank(x)).mark(facets, 1)
        ds = df.Measure("ds", domain=mesh, subdomain_data=facets,
                        metadata={"quadrature_degree": degree})
        X = df.SpatialCoordinate(mesh)
        d = X[0] + u[0] - 0.5 * LENGTH
        # h per cell, the length of its flank facet: dolfin's system
        # assembler leaves FacetArea undefined
        h = df.Function(df.FunctionSpace(mesh, "DG", 0))
        values = h.vector().get_local()
        values[:] = 1.0
        mesh.init(1, 2)
        for facet in df.facets(mesh):
            if facets[facet] == 1:
                for c in facet.entities(2):
                    values[h.function_space().dofmap().cell_dofs(c)[0]] = df.Edge(mesh, facet.index()).length()
        h.vector().set_local(values)
        h.vector().apply("insert")
        eps = 2 * contact_factor * E / (1 - NU ** 2) / h
        overlap = df.conditional(df.gt(d, 0), d, 0)
        # overlap * overlap: UFL's derivative of ** 2 takes ln(overlap)
        Pi += 0.5 * eps * overlap * overlap * ds(1)
    R = df.derivative(Pi, u, v)
    K = df.derivative(R, u, du)

    def bite(y_k):
        return lambda x, on: on_flank(x) and abs(x[1] - y_k) <= reach + tol

    bites = [bite(sites[k - 1]) for k in range(1, TIED + 1)]

    pull = df.Expression("t * (0.05 - x[0])", t=0.0, degree=1)
    bcs = [df.DirichletBC(V, df.Constant((0, 0)), lambda x, on: on and x[1] <= tol),
           df.DirichletBC(V.sub(0), df.Constant(0), lambda x, on: on and x[0] <= tol),
           df.DirichletBC(V.sub(0), df.Constant(0),
                          lambda x, on: on and abs(x[0] - 0.5 * LENGTH) <= tol
                          and x[1] <= HEIGHT - DEPTH + tol)]
    bite_bcs = [df.DirichletBC(V.sub(0), pull, b, method="pointwise") for b in bites]

    problem = df.NonlinearVariationalProblem(R, u, bcs + bite_bcs, K)
    solver = df.NonlinearVariationalSolver(problem)
    prm = solver.parameters["newton_solver"]
    prm["linear_solver"] = "mumps"
    prm["relative_tolerance"] = 1e-10
    prm["absolute_tolerance"] = 1e-8
    prm["maximum_iterations"] = 25
    newton = 0
    for i in range(1, increments + 1):
        pull.t = i / increments
        its, converged = solver.solve()
        newton += its
        if not converged:
            raise RuntimeError("increment %d did not converge" % i)

    if increments == 0:  # the warm-up: compile the forms
        df.assemble(K)
    residual = df.assemble(R)
    tensions = []
    for b in bite_bcs:
        dofs = list(b.get_boundary_values().keys())
        tensions.append(sum(residual[d] for d in dofs))
    return V.dim(), newton, tensions


def main():
    global BITE
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("--levels", default="0,1,2")
    a.add_argument("--increments", type=int, default=10)
    a.add_argument("--growth", type=float, default=0.3)
    a.add_argument("--flank", type=float, default=0.0005, help="size at the flank, level 0 [m]")
    a.add_argument("--ends", type=float, default=0.0005, help="size at the bite ends, level 0 [m]")
    a.add_argument("--far", type=float, default=0.005, help="largest size, level 0 [m]")
    a.add_argument("--reference", type=float, default=1481.2)
    a.add_argument("--quadrature", type=int, default=4,
                   help="quadrature degree (4: exact for P2 products)")
    a.add_argument("--bite", type=float, default=BITE,
                   help="length of flank each stitch grips [m]")
    a.add_argument("--contact", type=float, default=0.0, metavar="ALPHA",
                   help="penalty contact of the flank with the centre line, "
                   "the program's 'Penalty factor' (0: none)")
    args = a.parse_args()
    BITE = args.bite
    df.set_log_level(df.LogLevel.INFO if "PEER_VERBOSE" in __import__("os").environ else df.LogLevel.WARNING)
    print("level  DoFs  mesh [s]  solve [s]  total [s]  Newton  sum [N/m]  error  tensions [N/m]")
    # the forms compiled once, outside the timings (dolfin caches them)
    solve(make_mesh(args.flank, args.ends, args.far, args.growth), 0,
          args.contact, args.quadrature)
    for level in [int(x) for x in args.levels.split(",")]:
        f = 0.5 ** level
        t0 = time.time()
        mesh = make_mesh(args.flank * f, args.ends * f, args.far * f, args.growth)
        t1 = time.time()
        dofs, newton, tensions = solve(mesh, args.increments, args.contact,
                                       args.quadrature)
        t2 = time.time()
        total = sum(tensions)
        print("%d  %d  %.2f  %.2f  %.2f  %d  %.1f  %.2f%%  %s" % (
            level, dofs, t1 - t0, t2 - t1, t2 - t0, newton, total,
            100 * abs(total - args.reference) / args.reference,
            " ".join("%.1f" % x for x in tensions)), flush=True)


if __name__ == "__main__":
    sys.exit(main())
