#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/numerics/vector_tools.h>
#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/assembly/equilibrium.h>
#include <suture/solver/newton.h>
#include <suture/studies/manufactured.h>

#include <cmath>
#include <set>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    constexpr double a = 0.1, b = 0.05;
  }

  ManufacturedDisplacement::ManufacturedDisplacement(const double length)
    : length(length)
  {}

  Tensor<1, 2>
  ManufacturedDisplacement::value(const Point<2> &X, const double s) const
  {
    const double x = X[0] / length, y = X[1] / length, p = M_PI;
    Tensor<1, 2> u;
    u[0] = a * std::sin(p * y) + b * x * x;
    u[1] = a * std::sin(p * x) + b * x * y;
    return s * length * u;
  }

  Tensor<2, 2>
  ManufacturedDisplacement::gradient(const Point<2> &X, const double s) const
  {
    const double x = X[0] / length, y = X[1] / length, p = M_PI;
    Tensor<2, 2> g;
    g[0][0] = 2 * b * x;
    g[0][1] = a * p * std::cos(p * y);
    g[1][0] = a * p * std::cos(p * x) + b * y;
    g[1][1] = b * x;
    return s * g;
  }

  Tensor<3, 2>
  ManufacturedDisplacement::hessian(const Point<2> &X, const double s) const
  {
    const double x = X[0] / length, y = X[1] / length, p2 = M_PI * M_PI;
    Tensor<3, 2> h;
    // u_x = a sin(pi y) + b x^2
    h[0][0][0] = 2 * b;
    h[0][1][1] = -a * p2 * std::sin(M_PI * y);
    // u_y = a sin(pi x) + b x y
    h[1][0][0] = -a * p2 * std::sin(M_PI * x);
    h[1][0][1] = h[1][1][0] = b;
    return s / length * h;
  }

  Tensor<1, 2>
  ManufacturedDisplacement::body_force(const Material<2> &material,
                                       const Point<2>    &X,
                                       const double       s) const
  {
    const Tensor<2, 2> F =
      Physics::Elasticity::StandardTensors<2>::I + gradient(X, s);
    const MaterialState<2> state = material.evaluate(F);
    const Tensor<3, 2>     H     = hessian(X, s);
    Tensor<1, 2>           div_P;
    for (unsigned int i = 0; i < 2; ++i)
      for (unsigned int J = 0; J < 2; ++J)
        for (unsigned int k = 0; k < 2; ++k)
          for (unsigned int L = 0; L < 2; ++L)
            {
              double A = (i == k) ? state.S[J][L] : 0.0;
              for (unsigned int M = 0; M < 2; ++M)
                for (unsigned int N = 0; N < 2; ++N)
                  A += F[i][M] * state.D[M][J][N][L] * F[k][N];
              div_P[i] += A * H[k][L][J];
            }
    return -div_P;
  }

  ManufacturedFunction::ManufacturedFunction(const double s,
                                             const double length)
    : Function<2>(2)
    , u(length)
    , s(s)
  {}

  double
  ManufacturedFunction::value(const Point<2> &p, const unsigned int c) const
  {
    return u.value(p, s)[c];
  }

  Tensor<1, 2>
  ManufacturedFunction::gradient(const Point<2> &p, const unsigned int c) const
  {
    return u.gradient(p, s)[c];
  }

  ManufacturedBodyForce::ManufacturedBodyForce(const Material<2> &material,
                                               const double       s,
                                               const double       length)
    : material(material)
    , u(length)
    , s(s)
  {}

  Tensor<1, 2>
  ManufacturedBodyForce::value(const Point<2> &p) const
  {
    return u.body_force(material, p, s);
  }

  unsigned int
  solve_manufactured_field(const DoFHandler<2> &dof_handler,
                           const unsigned int   quadrature_points,
                           const Material<2>   &material,
                           const unsigned int   n_steps,
                           const double         length,
                           Vector<double>      &u)
  {
    const QGauss<2>    quadrature(quadrature_points);
    const MappingQ1<2> mapping;

    Parameters::Solver p;
    p.mode                        = Parameters::SolutionMode::newton;
    p.residual_tolerance_relative = 1e-12;
    p.residual_tolerance_absolute =
      1e-14 * material.evaluate(unit_symmetric_tensor<2>() * 1.01).S.norm();
    p.update_tolerance      = 1e-12;
    p.max_newton_iterations = 25;
    p.max_increment_cuts    = 0;

    // every boundary id the mesh carries gets the exact displacement
    std::set<types::boundary_id> ids;
    for (const auto &face :
         dof_handler.get_triangulation().active_face_iterators())
      if (face->at_boundary())
        ids.insert(face->boundary_id());
    const auto dirichlet = [&](const Function<2> &g) {
      AffineConstraints<double> c;
      for (const auto id : ids)
        VectorTools::interpolate_boundary_values(
          mapping, dof_handler, id, g, c);
      c.close();
      return c;
    };

    EquilibriumSystem<2>            system(dof_handler, quadrature, material);
    const AffineConstraints<double> correction =
      dirichlet(Functions::ZeroFunction<2>(2));
    system.reinit(correction);
    LinearSolver solver;
    u.reinit(dof_handler.n_dofs());
    unsigned int iterations = 0;
    for (unsigned int i = 1; i <= n_steps; ++i)
      {
        const double s_a = double(i - 1) / n_steps, s_b = double(i) / n_steps;
        // the field is linear in s: its increment is the field at s_b - s_a
        const AffineConstraints<double> step =
          dirichlet(ManufacturedFunction(s_b - s_a, length));
        const ManufacturedBodyForce b0(material, s_b, length);
        system.set_body_force(&b0);
        const StepReport report =
          solve_load_step(system, solver, step, correction, p, u, nullptr);
        system.set_body_force(nullptr);
        if (!report.converged)
          throw SolveFailure("manufactured solution, load step " +
                             std::to_string(i) + ": " + report.failure);
        iterations += report.iterations;
      }
    return iterations;
  }

  ManufacturedResult
  solve_manufactured(const Triangulation<2> &tria,
                     const unsigned int      degree,
                     const unsigned int      quadrature_points,
                     const Material<2>      &material,
                     const unsigned int      n_steps,
                     const double            length)
  {
    const FESystem<2>  fe(FE_Q<2>(degree), 2);
    DoFHandler<2>      dof_handler(tria);
    const MappingQ1<2> mapping;
    dof_handler.distribute_dofs(fe);
    Vector<double>     u;
    ManufacturedResult r{};
    r.newton_iterations = solve_manufactured_field(
      dof_handler, quadrature_points, material, n_steps, length, u);

    Vector<float>              cellwise(tria.n_active_cells());
    const QGauss<2>            error_quadrature(degree + 3);
    const ManufacturedFunction exact(1, length);
    Vector<double>             zero_vector(dof_handler.n_dofs());
    const auto                 norm = [&](const Vector<double>       &v,
                          const Function<2>          &f,
                          const VectorTools::NormType type) {
      VectorTools::integrate_difference(
        mapping, dof_handler, v, f, cellwise, error_quadrature, type);
      return VectorTools::compute_global_error(tria, cellwise, type);
    };
    r.l2_error = norm(u, exact, VectorTools::L2_norm);
    r.h1_error = norm(u, exact, VectorTools::H1_seminorm);
    r.l2_norm  = norm(zero_vector, exact, VectorTools::L2_norm);
    r.h1_norm  = norm(zero_vector, exact, VectorTools::H1_seminorm);
    r.n_cells  = tria.n_active_cells();
    r.n_dofs   = dof_handler.n_dofs();
    return r;
  }
} // namespace Suture
