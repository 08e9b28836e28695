// The linear solvers of the equilibrium iterations.
//  - The near null space handed to ML: the tangent of the unloaded body
//    (no supports) annihilates every rigid-body mode, K r = 0 to round-off
//    (|K r|_inf <= 1e-12 |K|_inf |r|_inf), for the translations and the
//    rotations (1 in 2D, 3 in 3D), Q1 and Q2; a field that is not rigid
//    (a simple shear) is not annihilated, so the check can fail.
//  - AMG-CG (ML with those modes) solves a supported, stretched plate to
//    the same displacement as UMFPACK (relative difference <= 1e-8 at a
//    Krylov tolerance of 1e-12), with translations alone too, and 'auto'
//    picks the direct solver below its DoF limit and AMG above.
//  - CHOLMOD's Cholesky solves the plate to UMFPACK's displacement
//    (relative difference <= 1e-10) with either ordering; a second tangent
//    of the same pattern reuses the symbolic analysis (1 analysis for 2
//    factorisations); a tangent made indefinite (one diagonal entry
//    negated) is refused by Cholesky, counted, and solved by UMFPACK to a
//    residual <= 1e-10 |b|.
//  - The direction of most negative curvature: a clamped plate's tangent
//    K lowered to K - s D (D = |diag K|, s = 1.5 theta_1, theta_1 the
//    smallest eigenvalue of K v = theta D v, found independently by 400
//    inverse iterations on UMFPACK) has one known negative eigenvalue,
//    (theta_1 - s) / (1 - s) of its own diagonal, with theta_1's
//    eigenvector.  After a descent solve (shifted Cholesky),
//    negative_curvature() returns that eigenvalue to 1% and its vector
//    (|cos| >= 0.99), from a start that is not it (sin(1 + i)); after a
//    solve of the positive definite K it returns 0 (no shifted factor).

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/assembly/equilibrium.h>
#include <suture/material/material.h>
#include <suture/solver/linear_solver.h>

#include <cmath>
#include <iostream>

#include "common.h"

using namespace dealii;
using namespace Suture;
using suture_tests::yes;

namespace
{
  template <int dim>
  std::unique_ptr<Material<dim>>
  neo_hookean()
  {
    Parameters::Material p;
    p.law            = Parameters::ConstitutiveLaw::neo_hookean;
    p.youngs_modulus = 1e6;
    p.poissons_ratio = 0.4;
    p.plane_model    = Parameters::PlaneModel::plane_strain;
    return create_material<dim>(p);
  }

  template <int dim>
  struct Plate
  {
    Triangulation<dim>             tria;
    FESystem<dim>                  fe;
    DoFHandler<dim>                dof_handler;
    QGauss<dim>                    quadrature;
    std::unique_ptr<Material<dim>> material = neo_hookean<dim>();

    Plate(const unsigned int degree, const std::vector<unsigned int> &cells)
      : fe(FE_Q<dim>(degree), dim)
      , quadrature(degree + 1)
    {
      Point<dim> corner;
      for (unsigned int d = 0; d < dim; ++d)
        corner[d] = d == 0 ? 2.0 : 1.0;
      GridGenerator::subdivided_hyper_rectangle(
        tria, cells, Point<dim>(), corner, true);
      dof_handler.reinit(tria);
      dof_handler.distribute_dofs(fe);
    }

    /** the tangent at u = 0 under @p constraints (and their rhs) */
    std::unique_ptr<EquilibriumSystem<dim>>
    system(const AffineConstraints<double> &constraints) const
    {
      auto s = std::make_unique<EquilibriumSystem<dim>>(dof_handler,
                                                        quadrature,
                                                        *material);
      s->reinit(constraints);
      Vector<double> u(dof_handler.n_dofs());
      s->assemble(u, constraints, true, true);
      return s;
    }
  };

  template <int dim>
  void
  check_null_space(const unsigned int degree)
  {
    Plate<dim>                plate(degree, std::vector<unsigned int>(dim, 2));
    AffineConstraints<double> none;
    none.close();
    const auto s = plate.system(none);
    const auto modes =
      rigid_body_modes(MappingQ1<dim>(), plate.dof_handler, true);
    const auto    &K   = s->tangent;
    bool           all = modes.size() == (dim == 2 ? 3u : 6u);
    Vector<double> Kr(plate.dof_handler.n_dofs());
    for (const auto &r : modes)
      {
        K.vmult(Kr, r);
        all =
          all && Kr.linfty_norm() <= 1e-12 * K.linfty_norm() * r.linfty_norm();
      }
    // a simple shear u_x = y is a deformation: K does not annihilate it
    const auto x_and_y =
      rigid_body_modes(MappingQ1<dim>(), plate.dof_handler, false);
    std::vector<Point<dim>> X(plate.dof_handler.n_dofs());
    DoFTools::map_dofs_to_support_points(MappingQ1<dim>(),
                                         plate.dof_handler,
                                         X);
    Vector<double> shear(plate.dof_handler.n_dofs());
    for (unsigned int i = 0; i < shear.size(); ++i)
      shear[i] = x_and_y[0][i] * X[i][1];
    K.vmult(Kr, shear);
    const bool shear_seen =
      Kr.linfty_norm() > 1e-3 * K.linfty_norm() * shear.linfty_norm();
    std::cout << dim << "D Q" << degree << ": " << modes.size()
              << " rigid-body modes, K r = 0 to round-off: " << yes(all)
              << "; a shear is not annihilated: " << yes(shear_seen)
              << std::endl;
  }

  /** the 2D plate's supports: left clamped, right pulled by 0.01 along x */
  AffineConstraints<double>
  stretched(const Plate<2> &plate)
  {
    AffineConstraints<double> c;
    VectorTools::interpolate_boundary_values(
      MappingQ1<2>(), plate.dof_handler, 0, Functions::ZeroFunction<2>(2), c);
    VectorTools::interpolate_boundary_values(MappingQ1<2>(),
                                             plate.dof_handler,
                                             1,
                                             Functions::ConstantFunction<2>(
                                               std::vector<double>{0.01, 0.0}),
                                             c);
    c.close();
    return c;
  }

  void
  check_amg(const unsigned int degree, const bool rotations)
  {
    Plate<2>                        plate(degree, {32, 16});
    const AffineConstraints<double> c = stretched(plate);
    const auto                      s = plate.system(c);

    Vector<double> direct(s->rhs.size()), iterative(s->rhs.size());
    LinearSolver   umfpack;
    umfpack.solve(s->tangent, direct, s->rhs);

    Parameters::LinearSolver p;
    p.type                  = Parameters::LinearSolverType::amg_cg;
    p.direct_limit          = 0;
    p.rigid_body_modes      = rotations;
    p.krylov_tolerance      = 1e-12;
    p.eisenstat_walker      = false;
    p.max_krylov_iterations = 1000;
    p.rebuild_growth        = 1.5;
    LinearSolver amg;
    amg.configure(p, MappingQ1<2>(), plate.dof_handler);
    amg.solve(s->tangent, iterative, s->rhs);
    Vector<double> d = iterative;
    d -= direct;
    const auto &st = amg.statistics();
    std::cout << "AMG-CG, Q" << degree << ", "
              << (rotations ? "rigid-body modes" : "translations") << ", "
              << s->rhs.size() << " DoFs: iterative "
              << yes(amg.iterative() && st.direct_solves == 0 &&
                     st.fallbacks == 0)
              << ", agrees with UMFPACK to 1e-8: "
              << yes(d.l2_norm() <= 1e-8 * direct.l2_norm()) << std::endl;

    // 'auto' below and above its limit
    p.type         = Parameters::LinearSolverType::automatic;
    p.direct_limit = s->rhs.size();
    amg.configure(p, MappingQ1<2>(), plate.dof_handler);
    const bool below = !amg.iterative();
    p.direct_limit   = s->rhs.size() - 1;
    amg.configure(p, MappingQ1<2>(), plate.dof_handler);
    std::cout << "  auto: direct at the limit " << yes(below)
              << ", AMG above it " << yes(amg.iterative()) << std::endl;
  }

  void
  check_cholesky(const bool nested_dissection)
  {
    Plate<2>                        plate(2, {32, 16});
    const AffineConstraints<double> c = stretched(plate);
    const auto                      s = plate.system(c);

    Vector<double> lu(s->rhs.size()), x(s->rhs.size());
    LinearSolver   umfpack;
    umfpack.solve(s->tangent, lu, s->rhs);

    Parameters::LinearSolver p;
    p.type              = Parameters::LinearSolverType::direct;
    p.direct            = Parameters::DirectSolver::cholmod;
    p.nested_dissection = nested_dissection;
    LinearSolver cholesky;
    cholesky.configure(p, MappingQ1<2>(), plate.dof_handler);
    cholesky.solve(s->tangent, x, s->rhs);
    Vector<double> d = x;
    d -= lu;
    const bool same = d.l2_norm() <= 1e-10 * lu.l2_norm();
    // the same pattern, other values: twice the tangent, half the solution
    SparseMatrix<double> K2(s->tangent.get_sparsity_pattern());
    K2.copy_from(s->tangent);
    K2 *= 2;
    cholesky.solve(K2, x, s->rhs);
    d = x;
    d.add(-0.5, lu);
    const bool  scaled = d.l2_norm() <= 1e-10 * lu.l2_norm();
    const auto &st     = cholesky.statistics();
    std::cout << "Cholesky ("
              << (nested_dissection ? "nested dissection" : "minimum degree")
              << "), " << cholesky.name()
              << ": agrees with UMFPACK to 1e-10: " << yes(same)
              << ", a second tangent of the pattern: " << yes(scaled)
              << ", symbolic analyses " << st.analyses << " for "
              << st.direct_solves << " solves" << std::endl;

    // indefinite: one free DoF's diagonal entry negated
    unsigned int free = 0;
    while (c.is_constrained(free))
      ++free;
    K2.copy_from(s->tangent);
    K2.set(free, free, -K2(free, free));
    cholesky.solve(K2, x, s->rhs);
    Vector<double> r(x.size());
    K2.vmult(r, x);
    r -= s->rhs;
    std::cout << "  indefinite tangent: counted "
              << yes(cholesky.statistics().indefinite == 1)
              << ", solved by UMFPACK to 1e-10: "
              << yes(r.l2_norm() <= 1e-10 * s->rhs.l2_norm()) << std::endl;
  }

  void
  check_negative_curvature()
  {
    Plate<2>                  plate(1, {16, 8});
    AffineConstraints<double> c;
    VectorTools::interpolate_boundary_values(
      MappingQ1<2>(), plate.dof_handler, 0, Functions::ZeroFunction<2>(2), c);
    c.close();
    const auto     s = plate.system(c);
    const auto    &K = s->tangent;
    const unsigned n = K.m();
    Vector<double> d(n), v(n), y(n), Kv(n);
    for (unsigned int i = 0; i < n; ++i)
      d(i) = std::abs(K.diag_element(i));
    // the reference: inverse iteration v <- K^-1 D v with UMFPACK
    SparseDirectUMFPACK lu;
    lu.initialize(K);
    v = 1;
    c.set_zero(v);
    double theta = 0;
    for (unsigned int k = 0; k < 400; ++k)
      {
        y = v;
        y.scale(d);
        lu.vmult(v, y);
        c.set_zero(v);
        v /= v.l2_norm();
        K.vmult(Kv, v);
        double vDv = 0;
        for (unsigned int i = 0; i < n; ++i)
          vDv += v(i) * d(i) * v(i);
        theta = (v * Kv) / vDv;
      }
    const double         shift = 1.5 * theta;
    SparseMatrix<double> lowered(K.get_sparsity_pattern());
    lowered.copy_from(K);
    for (unsigned int i = 0; i < n; ++i)
      if (!c.is_constrained(i))
        lowered.add(i, i, -shift * d(i));
    const double expected = (theta - shift) / (1 - shift);

    Parameters::LinearSolver p;
    p.type   = Parameters::LinearSolverType::direct;
    p.direct = Parameters::DirectSolver::cholmod;
    LinearSolver cholesky;
    cholesky.configure(p, MappingQ1<2>(), plate.dof_handler);
    Vector<double> x(n);
    cholesky.solve(K, x, s->rhs, 0, true);
    Vector<double> start(n);
    start              = 1;
    const bool none_pd = cholesky.negative_curvature(K, start, c) == 0;
    cholesky.solve(lowered, x, s->rhs, 0, true);
    // start from a field that is not the mode
    for (unsigned int i = 0; i < n; ++i)
      start(i) = std::sin(1.0 + i);
    const double found  = cholesky.negative_curvature(lowered, start, c);
    const double cosine = std::abs(start * v) / (start.l2_norm() * v.l2_norm());
    std::cout << "Negative curvature: shifted factor "
              << yes(cholesky.statistics().shifted == 1) << ", eigenvalue "
              << (found < 0 ? "negative" : "not negative")
              << ", within 1% of the reference: "
              << yes(std::abs(found - expected) <= 0.01 * std::abs(expected))
              << ", its mode (|cos| >= 0.99): " << yes(cosine >= 0.99)
              << "; none after a positive definite tangent: " << yes(none_pd)
              << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  for (const unsigned int degree : {1u, 2u})
    {
      check_null_space<2>(degree);
      check_null_space<3>(degree);
    }
  for (const unsigned int degree : {1u, 2u})
    for (const bool rotations : {true, false})
      check_amg(degree, rotations);
  check_cholesky(true);
  check_cholesky(false);
  check_negative_curvature();
}
