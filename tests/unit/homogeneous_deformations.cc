// The equilibrium solver (assembly of internal force and consistent tangent,
// Newton, the incremental scheme) on a block under homogeneous deformations
// driven by Dirichlet data, against closed forms for both laws, plane
// strain, with Q1 and Q2 on a 3 x 2 mesh of [0, 2] x [0, 1]:
//  - uniaxial stretch with u_y = 0 everywhere on top and bottom (lateral
//    stretch 1): P_xx = s (lambda + 2 mu)(s^2 - 1)/2 (St. Venant-Kirchhoff),
//    P_xx = mu (s - 1/s) + lambda ln s / s (neo-Hookean, from W), at
//    s = 1.5 and 0.7;
//  - uniaxial stretch with a free top (P_yy = 0): the lateral stretch t
//    solves S_yy = 0, i.e. E_yy = -lambda E_xx / (lambda + 2 mu) (SVK) or
//    mu (t^2 - 1) + lambda ln(s t) = 0 (neo-Hookean, solved by a scalar
//    Newton here), and P_xx = s S_xx;
//  - simple shear u = (g y, 0) on the whole boundary, g = 0.5: P_xy =
//    mu g + g (lambda g^2/2 + mu g^2), P_yy = lambda g^2/2 + mu g^2 (SVK),
//    P_xy = mu g, P_yy = 0 (neo-Hookean);
//  - a rigid rotation by 90 degrees in 9 increments: u = (R - I) X exactly
//    and the internal forces and the strain energy vanish to round-off.
// P is measured as the summed reaction of the face with the prescribed
// motion divided by its reference length (the side contributions cancel on
// the uniform mesh).  Newton must meet every closed form to 1e-10
// relative.  The seed paper's incremental scheme (one linear solve per
// increment, no equilibrium correction) on the free-top stretch must
// approach the closed form with first-order drift: the error halves when
// the increments double (ratio 2 within 15%).

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/assembly/equilibrium.h>
#include <suture/material/material.h>
#include <suture/solver/newton.h>

#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <set>

#include "common.h"

using namespace dealii;
using namespace Suture;
using suture_tests::yes;

namespace
{

  // boundary ids of the colorized rectangle
  constexpr types::boundary_id left = 0, right = 1, bottom = 2, top = 3;
  constexpr double             Lx = 2, Ly = 1;

  const double E = 1e6, nu = 0.4;
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
  const double mu     = E / (2 * (1 + nu));

  /** The motion prescribed on one boundary: u(X, load factor). */
  struct Support
  {
    types::boundary_id                                    id;
    std::vector<bool>                                     components;
    std::function<Tensor<1, 2>(const Point<2> &, double)> u;
  };

  class Increment : public Function<2>
  {
  public:
    Increment(const Support &s, const double a, const double b)
      : Function<2>(2)
      , s(s)
      , a(a)
      , b(b)
    {}
    double
    value(const Point<2> &p, const unsigned int c) const override
    {
      return s.u(p, b)[c] - s.u(p, a)[c];
    }

  private:
    const Support &s;
    const double   a, b;
  };

  struct Result
  {
    Vector<double> u;
    Vector<double> f;
    double         energy;
    bool           converged;
  };

  struct Block
  {
    Triangulation<2>      tria;
    FESystem<2>           fe;
    DoFHandler<2>         dof_handler;
    QGauss<2>             quadrature;
    std::vector<Point<2>> X;

    explicit Block(const unsigned int degree)
      : fe(FE_Q<2>(degree), 2)
      , quadrature(degree + 1)
    {
      GridGenerator::subdivided_hyper_rectangle(
        tria, {3, 2}, Point<2>(0, 0), Point<2>(Lx, Ly), true);
      dof_handler.reinit(tria);
      dof_handler.distribute_dofs(fe);
      X.resize(dof_handler.n_dofs());
      DoFTools::map_dofs_to_support_points(MappingQ1<2>(), dof_handler, X);
    }

    Result
    solve(const Material<2>             &material,
          const std::vector<Support>    &supports,
          const unsigned int             n_increments,
          const Parameters::SolutionMode mode)
    {
      Parameters::Solver p;
      p.mode                        = mode;
      p.residual_tolerance_relative = 1e-13;
      p.residual_tolerance_absolute = 1e-12 * mu; // for the rotation
      p.update_tolerance            = 1e-13;
      p.max_newton_iterations       = 30;
      p.max_increment_cuts          = 0;

      const auto constraints = [&](const double a, const double b) {
        AffineConstraints<double> c;
        for (const Support &s : supports)
          VectorTools::interpolate_boundary_values(MappingQ1<2>(),
                                                   dof_handler,
                                                   s.id,
                                                   Increment(s, a, b),
                                                   c,
                                                   ComponentMask(s.components));
        c.close();
        return c;
      };
      EquilibriumSystem<2> system(dof_handler, quadrature, material);
      system.reinit(constraints(0, 0));
      LinearSolver linear_solver;
      Result       r;
      r.u.reinit(dof_handler.n_dofs());
      r.converged = true;
      StepReport report;
      for (unsigned int i = 0; i < n_increments; ++i)
        {
          const double a = double(i) / n_increments;
          const double b = double(i + 1) / n_increments;
          report         = solve_load_step(system,
                                   linear_solver,
                                   constraints(a, b),
                                   constraints(b, b),
                                   p,
                                   r.u,
                                   nullptr);
          r.converged    = r.converged && report.converged;
        }
      r.f      = system.internal_force;
      r.energy = report.state.energy;
      return r;
    }

    /** sum of component c of f over the DoFs on the face y = Ly or x = Lx */
    double
    face_reaction(const Vector<double> &f,
                  const unsigned int    c,
                  const unsigned int    axis,
                  const double          where) const
    {
      double                               s = 0;
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      std::set<types::global_dof_index>    seen;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            if (fe.system_to_component_index(i).first == c &&
                std::abs(X[dofs[i]][axis] - where) < 1e-12 &&
                seen.insert(dofs[i]).second)
              s += f[dofs[i]];
        }
      return s;
    }

    /** max over nodes of |u - u_exact| / max |u_exact| */
    double
    displacement_error(
      const Vector<double>                                &u,
      const std::function<Tensor<1, 2>(const Point<2> &)> &exact) const
    {
      double                               e = 0, scale = 0;
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            {
              const unsigned int c  = fe.system_to_component_index(i).first;
              const double       ue = exact(X[dofs[i]])[c];
              e                     = std::max(e, std::abs(u[dofs[i]] - ue));
              scale                 = std::max(scale, std::abs(ue));
            }
        }
      return e / scale;
    }
  };

  Tensor<1, 2>
  vec(const double a, const double b)
  {
    Tensor<1, 2> t;
    t[0] = a;
    t[1] = b;
    return t;
  }


  /** lateral stretch t of the free-top stretch s (P_yy = 0) */
  double
  lateral_stretch(const bool svk, const double s)
  {
    if (svk)
      {
        const double Exx = 0.5 * (s * s - 1);
        return std::sqrt(1 - 2 * lambda * Exx / (lambda + 2 * mu));
      }
    double t = 1;
    for (int k = 0; k < 50; ++k) // mu (t^2 - 1) + lambda ln(s t) = 0
      t -= (mu * (t * t - 1) + lambda * std::log(s * t)) /
           (2 * mu * t + lambda / t);
    return t;
  }

  /** P_xx at F = diag(s, t) */
  double
  P_xx(const bool svk, const double s, const double t)
  {
    if (svk)
      {
        const double Exx = 0.5 * (s * s - 1), Eyy = 0.5 * (t * t - 1);
        return s * ((lambda + 2 * mu) * Exx + lambda * Eyy);
      }
    return s * (mu * (1 - 1 / (s * s)) + lambda * std::log(s * t) / (s * s));
  }

  std::unique_ptr<Material<2>>
  law(const bool svk)
  {
    return suture_tests::plane_strain_law(svk, E, nu);
  }

  const std::vector<bool> x_only = {true, false}, y_only = {false, true},
                          both = {true, true};

  std::vector<Support>
  stretch_supports(const double s, const bool free_top)
  {
    std::vector<Support> sup = {
      {left, x_only, [](const Point<2> &, double) { return vec(0, 0); }},
      {right,
       x_only,
       [s](const Point<2> &, double f) { return vec((s - 1) * Lx * f, 0); }},
      {bottom, y_only, [](const Point<2> &, double) { return vec(0, 0); }}};
    if (!free_top)
      sup.push_back(
        {top, y_only, [](const Point<2> &, double) { return vec(0, 0); }});
    return sup;
  }
} // namespace

int
main()
{
  std::cout << std::boolalpha;
  const auto newton = Parameters::SolutionMode::newton;
  for (const bool svk : {true, false})
    for (const unsigned int degree : {1u, 2u})
      {
        const auto  material = law(svk);
        const char *name     = svk ? "st_venant_kirchhoff" : "neo_hookean";
        Block       block(degree);
        std::cout << name << " Q" << degree << ":" << std::endl;

        for (const double s : {1.5, 0.7})
          for (const bool free_top : {false, true})
            {
              const double t = free_top ? lateral_stretch(svk, s) : 1.0;
              const Result r = block.solve(*material,
                                           stretch_supports(s, free_top),
                                           5,
                                           newton);
              const double eu =
                block.displacement_error(r.u, [&](const Point<2> &X) {
                  return vec((s - 1) * X[0], (t - 1) * X[1]);
                });
              const double P = block.face_reaction(r.f, 0, 0, Lx) / Ly;
              const double eP =
                std::abs(P - P_xx(svk, s, t)) / std::abs(P_xx(svk, s, t));
              std::cout << "  stretch " << s
                        << (free_top ? " free top" : " fixed top")
                        << ": converged " << r.converged
                        << ", u error < 1e-10: " << yes(eu < 1e-10)
                        << ", P_xx error < 1e-10: " << yes(eP < 1e-10)
                        << std::endl;
            }

        {
          const double         g = 0.5;
          std::vector<Support> sup;
          for (const auto id : {left, right, bottom, top})
            sup.push_back({id, both, [g](const Point<2> &X, double f) {
                             return vec(g * f * X[1], 0);
                           }});
          const Result r = block.solve(*material, sup, 5, newton);
          const double eu =
            block.displacement_error(r.u, [&](const Point<2> &X) {
              return vec(g * X[1], 0);
            });
          const double Pxy = block.face_reaction(r.f, 0, 1, Ly) / Lx;
          const double Pyy = block.face_reaction(r.f, 1, 1, Ly) / Lx;
          const double Pxy_exact =
            svk ? mu * g + g * (0.5 * lambda * g * g + mu * g * g) : mu * g;
          const double Pyy_exact =
            svk ? 0.5 * lambda * g * g + mu * g * g : 0.0;
          std::cout << "  simple shear " << g << ": converged " << r.converged
                    << ", u error < 1e-10: " << yes(eu < 1e-10)
                    << ", P_xy error < 1e-10: "
                    << yes(std::abs(Pxy - Pxy_exact) < 1e-10 * Pxy_exact)
                    << ", P_yy error < 1e-10: "
                    << yes(std::abs(Pyy - Pyy_exact) < 1e-10 * Pxy_exact)
                    << std::endl;
        }

        {
          std::vector<Support> sup;
          for (const auto id : {left, right, bottom, top})
            sup.push_back(
              {id, both, [](const Point<2> &X, double f) {
                 const double a = f * M_PI / 2;
                 return vec(std::cos(a) * X[0] - std::sin(a) * X[1] - X[0],
                            std::sin(a) * X[0] + std::cos(a) * X[1] - X[1]);
               }});
          const Result r = block.solve(*material, sup, 9, newton);
          const double eu =
            block.displacement_error(r.u, [](const Point<2> &X) {
              return vec(-X[1] - X[0], X[0] - X[1]);
            });
          // force scale: mu times the block's boundary length
          const double f_scale = mu * 2 * (Lx + Ly);
          std::cout << "  rotation by 90 degrees: converged " << r.converged
                    << ", u error < 1e-10: " << yes(eu < 1e-10)
                    << ", |f| < 1e-10 mu L: "
                    << yes(r.f.linfty_norm() < 1e-10 * f_scale)
                    << ", energy < 1e-12 mu A: "
                    << yes(std::abs(r.energy) < 1e-12 * mu * Lx * Ly)
                    << std::endl;
        }
      }

  // The paper's incremental scheme: first-order drift toward the closed form.
  for (const bool svk : {true, false})
    {
      const auto          material = law(svk);
      Block               block(1);
      const double        s = 1.5, t = lateral_stretch(svk, s);
      const double        exact = P_xx(svk, s, t);
      std::vector<double> errors;
      for (const unsigned int n : {16u, 32u, 64u, 128u})
        {
          const Result r = block.solve(*material,
                                       stretch_supports(s, true),
                                       n,
                                       Parameters::SolutionMode::incremental);
          const double P = block.face_reaction(r.f, 0, 0, Lx) / Ly;
          errors.push_back(std::abs(P - exact) / exact);
        }
      bool first_order = true;
      for (unsigned int k = 0; k + 1 < errors.size(); ++k)
        first_order =
          first_order && std::abs(errors[k] / errors[k + 1] - 2) <= 0.15 * 2;
      std::cout << (svk ? "st_venant_kirchhoff" : "neo_hookean")
                << " incremental, 16..128 increments: error decreasing "
                << yes(errors.back() < errors.front())
                << ", halves when increments double (within 15%): "
                << yes(first_order) << std::endl;
    }
}
