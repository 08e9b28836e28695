// Near-incompressibility: plain displacements lock, the mixed formulation
// ('Material/Formulation = mixed', Q1-P0 and Q2-P1) does not.
//
//  1. The mixed system's tangent equals central differences of its internal
//     force (random distorted mesh, random large displacement), Q1-P0 and
//     Q2-P1, to 1e-6: the condensed term kappa B^T M^-1 B and the pressure
//     part of D are the exact linearisation.
//  2. Benchmark with a published exact solution: Auricchio, Beirao da Veiga,
//     Lovadina & Reali, "An analysis of some mixed-enhanced finite elements
//     for plane linear elasticity", Comput. Methods Appl. Mech. Engrg. 194
//     (2005) 2947-2968 (also Code_Aster validation test v6.03.176).  On
//     [-1, 1]^2, clamped, E = 120, nu = 0.499999, plane strain, body force
//       f_x = mu y (-3/2 x^4 + 6 x^2 - 3 x^2 y^2 + y^2 - 5/2) - 15 x^2 (y - 1),
//       f_y = mu x (3/2 y^4 - 6 y^2 + 3 y^2 x^2 - x^2 + 5/2) - 3 y^2 - 5 x^3,
//     the solution is u_x = (x^2 - 1)^2 (y^2 - 1) y / 4,
//     u_y = (y^2 - 1)^2 (1 - x^2) x / 4 (divergence-free) with the mean
//     stress p = 5 x^3 (y - 1) + y^3; the reference value at (0.5, 0.5) is
//     u = (-0.052734375, 0.052734375), p = -0.1875.  (The body force is
//     -div(2 mu eps(u) + p I), checked symbolically when this test was
//     written.)  The finite-strain code is run at the load factor s = 1e-6,
//     where it is linear elasticity to O(s |Grad u|) ~ 1e-7, and compared
//     with s times the exact solution on 4, 8, 16, 32 cells per side.
//     Asserted: plain Q1 locks (relative L2 error > 0.5 on every mesh, not
//     converging), plain Q2 converges below its optimal rate 3; Q1-P0
//     converges at rate >= 1.8 and Q2-P1 at rate >= 2.8 in L2, both with
//     errors < 2% (Q1-P0) and 0.1% (Q2-P1) on the finest mesh; the Q2-P1
//     pressure converges (rate >= 1.5) and matches p(0.5, 0.5) to 2%.
// The output holds the error figures (3 digits) and the verdicts.

#include <deal.II/base/function.h>
#include <deal.II/base/multithread_info.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/assembly/equilibrium.h>
#include <suture/assembly/mixed.h>
#include <suture/material/material.h>
#include <suture/material/material_parameters.h>
#include <suture/solver/linear_solver.h>
#include <suture/solver/linear_solver_parameters.h>
#include <suture/solver/newton.h>
#include <suture/solver/solver_parameters.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>

#include "common.h"

using namespace dealii;
using namespace Suture;
using suture_tests::yes;

namespace
{
  constexpr double youngs_modulus = 120, poissons_ratio = 0.499999;
  constexpr double load_factor = 1e-6;

  Parameters::Material
  benchmark_material(const bool mixed)
  {
    Parameters::Material p;
    p.law            = Parameters::ConstitutiveLaw::neo_hookean;
    p.youngs_modulus = youngs_modulus;
    p.poissons_ratio = poissons_ratio;
    p.plane_model    = Parameters::PlaneModel::plane_strain;
    p.small_strain   = false;
    p.formulation    = mixed ? Parameters::Formulation::mixed :
                               Parameters::Formulation::displacement;
    return p;
  }

  /** s times the exact displacement */
  class ExactDisplacement : public Function<2>
  {
  public:
    ExactDisplacement()
      : Function<2>(2)
    {}
    double
    value(const Point<2> &X, const unsigned int c) const override
    {
      const double x = X[0], y = X[1];
      return load_factor * (c == 0 ?
                              (x * x - 1) * (x * x - 1) * (y * y - 1) * y / 4 :
                              (y * y - 1) * (y * y - 1) * (1 - x * x) * x / 4);
    }
  };

  double
  exact_pressure(const Point<2> &X)
  {
    const double x = X[0], y = X[1];
    return load_factor * (5 * x * x * x * (y - 1) + y * y * y);
  }

  /** s times the published body force, per reference volume */
  class BodyForce : public TensorFunction<1, 2>
  {
  public:
    explicit BodyForce(const double mu)
      : mu(mu)
    {}
    Tensor<1, 2>
    value(const Point<2> &X) const override
    {
      const double x = X[0], y = X[1];
      Tensor<1, 2> f;
      f[0] = mu * y *
               (-1.5 * std::pow(x, 4) + 6 * x * x - 3 * x * x * y * y + y * y -
                2.5) -
             15 * x * x * (y - 1);
      f[1] =
        mu * x *
          (1.5 * std::pow(y, 4) - 6 * y * y + 3 * y * y * x * x - x * x + 2.5) -
        3 * y * y - 5 * x * x * x;
      return load_factor * f;
    }

  private:
    const double mu;
  };

  struct BenchmarkResult
  {
    double u_error, p_error, p_at_point;
  };

  BenchmarkResult
  solve_benchmark(const unsigned int degree,
                  const bool         mixed,
                  const unsigned int cells)
  {
    Triangulation<2> tria;
    GridGenerator::subdivided_hyper_cube(tria, cells, -1, 1);
    const FESystem<2>  fe(FE_Q<2>(degree), 2);
    DoFHandler<2>      dof_handler(tria);
    const QGauss<2>    quadrature(degree + 1);
    const MappingQ1<2> mapping;
    dof_handler.distribute_dofs(fe);

    const Parameters::Material    m        = benchmark_material(mixed);
    const auto                    material = create_material<2>(m);
    const DilatationProjection<2> projection(degree, m.kappa());
    EquilibriumSystem<2>          system(dof_handler, quadrature, *material);
    if (mixed)
      system.set_mixed(&projection);
    AffineConstraints<double> clamped;
    VectorTools::interpolate_boundary_values(
      mapping, dof_handler, 0, Functions::ZeroFunction<2>(2), clamped);
    clamped.close();
    system.reinit(clamped);
    const BodyForce body_force(m.mu());
    system.set_body_force(&body_force);

    Parameters::Solver p;
    p.mode = Parameters::SolutionMode::newton;
    // the problem is linear to 1e-7 at this load, so the second solve
    // leaves the state exact to ~1e-13; the tolerances only have to stop
    // the iteration above the round-off floor, which at kappa / mu = 5e5 is
    // near 1e-5 of the reactions and, for the locked plain-Q1 displacement
    // (1e-4 of the true one), near 1e-5 of its size
    p.residual_tolerance_relative = 1e-3;
    p.residual_tolerance_absolute = 0;
    p.update_tolerance            = 1e-4;
    p.max_newton_iterations       = 10;
    p.max_increment_cuts          = 0;
    LinearSolver     solver;
    Vector<double>   u(dof_handler.n_dofs());
    const StepReport report =
      solve_load_step(system, solver, clamped, clamped, p, u, nullptr);
    AssertThrow(report.converged && report.iterations >= 2,
                ExcMessage(report.failure + ", reactions " +
                           std::to_string(report.reaction_norm)));

    BenchmarkResult   r{};
    Vector<float>     cellwise(tria.n_active_cells());
    const QGauss<2>   error_quadrature(degree + 3);
    ExactDisplacement exact;
    VectorTools::integrate_difference(mapping,
                                      dof_handler,
                                      u,
                                      exact,
                                      cellwise,
                                      error_quadrature,
                                      VectorTools::L2_norm);
    const double error =
      VectorTools::compute_global_error(tria, cellwise, VectorTools::L2_norm);
    const Vector<double> zero(dof_handler.n_dofs());
    VectorTools::integrate_difference(mapping,
                                      dof_handler,
                                      zero,
                                      exact,
                                      cellwise,
                                      error_quadrature,
                                      VectorTools::L2_norm);
    r.u_error =
      error /
      VectorTools::compute_global_error(tria, cellwise, VectorTools::L2_norm);
    if (mixed)
      {
        const PressureField<2> pressure(
          projection, mapping, dof_handler, quadrature, u);
        FEValues<2>  fe_values(mapping,
                              fe,
                              error_quadrature,
                              update_quadrature_points | update_JxW_values);
        double       e2 = 0, n2 = 0;
        unsigned int n_around = 0;
        for (const auto &cell : dof_handler.active_cell_iterators())
          {
            fe_values.reinit(cell);
            for (unsigned int q = 0; q < error_quadrature.size(); ++q)
              {
                const double ph = pressure.value(cell->active_cell_index(),
                                                 error_quadrature.point(q));
                const double pe = exact_pressure(fe_values.quadrature_point(q));
                e2 += (ph - pe) * (ph - pe) * fe_values.JxW(q);
                n2 += pe * pe * fe_values.JxW(q);
              }
            // (0.5, 0.5) is a vertex: the mean of the cells around it
            const Point<2> X(0.5, 0.5);
            if (cell->point_inside(X))
              {
                r.p_at_point +=
                  pressure.value(cell->active_cell_index(),
                                 mapping.transform_real_to_unit_cell(cell, X));
                ++n_around;
              }
          }
        r.p_error = std::sqrt(e2 / n2);
        r.p_at_point /= n_around;
      }
    return r;
  }

  /** |K v - (f(u + h v) - f(u - h v)) / 2h| / |K v| for a random v */
  double
  tangent_error(const unsigned int degree, bool &bitwise)
  {
    Triangulation<2> tria;
    GridGenerator::subdivided_hyper_cube(tria, 3, 0, 0.01);
    GridTools::distort_random(0.2, tria, false, 7);
    const FESystem<2> fe(FE_Q<2>(degree), 2);
    DoFHandler<2>     dof_handler(tria);
    const QGauss<2>   quadrature(degree + 1);
    dof_handler.distribute_dofs(fe);
    Parameters::Material m                 = benchmark_material(true);
    m.youngs_modulus                       = 1e6;
    m.poissons_ratio                       = 0.49;
    const auto                    material = create_material<2>(m);
    const DilatationProjection<2> projection(degree, m.kappa());
    EquilibriumSystem<2>          system(dof_handler, quadrature, *material);
    system.set_mixed(&projection);
    AffineConstraints<double> none;
    none.close();
    system.reinit(none);

    std::mt19937                           rng(3);
    std::uniform_real_distribution<double> d(-1, 1);
    Vector<double> u(dof_handler.n_dofs()), v(dof_handler.n_dofs());
    for (unsigned int i = 0; i < u.size(); ++i)
      {
        u[i] = 3e-4 * d(rng); // up to 10% strain on 3.3 mm cells
        v[i] = d(rng);
      }
    // the threaded assembly is deterministic: one thread gives the same
    // bits as all of them (its copier adds the cells in order).  The mesh
    // is distorted: on a uniform one deal.II's FEValues reuses the mapping
    // data of translated cells when it runs on one thread only, which
    // changes the round-off.
    MultithreadInfo::set_thread_limit(1);
    system.assemble(u, none, true);
    const Vector<double> f_serial = system.internal_force;
    Vector<double>       Kv_serial(u.size());
    system.tangent.vmult(Kv_serial, v);
    MultithreadInfo::set_thread_limit();
    const StateSummary state = system.assemble(u, none, true);
    AssertThrow(state.min_det_F > 0.5, ExcInternalError());
    Vector<double> Kv(u.size());
    system.tangent.vmult(Kv, v);
    Vector<double> difference(f_serial);
    difference -= system.internal_force;
    bitwise    = difference.linfty_norm() == 0;
    difference = Kv_serial;
    difference -= Kv;
    bitwise = bitwise && difference.linfty_norm() == 0;

    const double   h = 1e-8;
    Vector<double> up(u), um(u), fd(u.size());
    up.add(h, v);
    um.add(-h, v);
    system.assemble(up, none, false);
    fd = system.internal_force;
    system.assemble(um, none, false);
    fd.add(-1, system.internal_force);
    fd /= 2 * h;
    fd -= Kv;
    return fd.l2_norm() / Kv.l2_norm();
  }
} // namespace

int
main()
{
  {
    std::mt19937                           rng(5);
    std::uniform_real_distribution<double> d(-0.5, 0.5);
    double                                 e2 = 0, e3 = 0;
    for (unsigned int n = 0; n < 20; ++n)
      {
        Tensor<2, 2> G2;
        Tensor<2, 3> G3;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            {
              G3[i][j] = d(rng);
              if (i < 2 && j < 2)
                G2[i][j] = G3[i][j];
            }
        e2 = std::max(e2,
                      std::abs(
                        volume_change(G2) -
                        (determinant(unit_symmetric_tensor<2>() + G2) - 1)));
        e3 = std::max(e3,
                      std::abs(
                        volume_change(G3) -
                        (determinant(unit_symmetric_tensor<3>() + G3) - 1)));
      }
    std::cout << "volume_change = det(I + G) - 1 in 2D and 3D (1e-14): "
              << yes(e2 < 1e-14 && e3 < 1e-14) << '\n';
  }

  for (const unsigned int degree : {1u, 2u})
    {
      bool         bitwise = false;
      const double e       = tangent_error(degree, bitwise);
      std::cout << "Q" << degree << "-P" << degree - 1
                << " mixed tangent = central differences of the internal "
                   "force (1e-6): "
                << yes(e < 1e-6) << '\n';
      std::cout << "Q" << degree << "-P" << degree - 1
                << " assembly on 1 thread = on all threads, bit for bit: "
                << yes(bitwise) << '\n';
    }

  const std::vector<unsigned int> meshes = {4, 8, 16, 32};
  for (const unsigned int degree : {1u, 2u})
    for (const bool mixed : {false, true})
      {
        const std::string name =
          "Q" + std::to_string(degree) +
          (mixed ? "-P" + std::to_string(degree - 1) : std::string(""));
        std::vector<BenchmarkResult> r;
        for (const unsigned int n : meshes)
          r.push_back(solve_benchmark(degree, mixed, n));
        std::cout << name << " (Auricchio et al. 2005, nu = 0.499999):\n";
        std::vector<double> rate(1, 0.0), p_rate(1, 0.0);
        for (unsigned int i = 0; i < r.size(); ++i)
          {
            if (i > 0)
              {
                rate.push_back(std::log2(r[i - 1].u_error / r[i].u_error));
                p_rate.push_back(std::log2(r[i - 1].p_error / r[i].p_error));
              }
            std::cout << "  " << std::setw(2) << meshes[i]
                      << " cells/side: L2 error of u " << std::setprecision(3)
                      << r[i].u_error << " (rate " << rate[i] << ")";
            if (mixed)
              std::cout << ", of p " << r[i].p_error << " (rate " << p_rate[i]
                        << "), p(0.5, 0.5) / s = "
                        << r[i].p_at_point / load_factor;
            std::cout << '\n';
          }
        const BenchmarkResult &fine = r.back();
        std::cout << name << ":\n";
        if (!mixed && degree == 1)
          {
            bool locked = true;
            for (const auto &x : r)
              locked = locked && x.u_error > 0.5;
            std::cout << "  locks: relative L2 error > 0.5 on every mesh: "
                      << yes(locked) << '\n';
          }
        if (!mixed && degree == 2)
          std::cout << "  converges below its optimal L2 rate 3 "
                       "(finest rate < 2.8): "
                    << yes(rate.back() < 2.8) << '\n';
        if (mixed)
          {
            const double min_rate  = degree == 1 ? 1.8 : 2.8;
            const double max_error = degree == 1 ? 0.02 : 1e-3;
            std::cout << "  L2 rate >= " << min_rate
                      << " on the two finest pairs: "
                      << yes(rate[rate.size() - 1] >= min_rate &&
                             rate[rate.size() - 2] >= min_rate)
                      << '\n';
            std::cout << "  relative L2 error on 32 x 32 < " << max_error
                      << ": " << yes(fine.u_error < max_error) << '\n';
          }
        if (mixed && degree == 2)
          {
            std::cout << "  pressure converges (rate >= 1.5): "
                      << yes(p_rate.back() >= 1.5) << '\n';
            std::cout << "  p(0.5, 0.5) = -0.1875 s to 2% (the mean of the "
                         "four cells at this vertex): "
                      << yes(std::abs(fine.p_at_point / load_factor + 0.1875) <
                             0.02 * 0.1875)
                      << '\n';
          }
      }
}
