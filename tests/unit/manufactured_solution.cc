// Verification by a manufactured solution (source/studies/manufactured.cc): on
// the unit square, u(X) = (0.1 sin(pi y) + 0.05 x^2, 0.1 sin(pi x) + 0.05 x y),
// max |Grad u| > 0.3, with the body force b0 = -Div P(u) and
// u on the whole boundary, applied in 4 load steps (u and b0 scaled
// consistently) with Newton, for St. Venant-Kirchhoff and neo-Hookean,
// plane strain, E = 1 MPa, nu = 0.4.
//  - b0 = -A : Grad Grad u (the hand derivation) against central finite
//    differences of P = F S in X, at three points, both laws (1e-6);
//  - the observed rates of the L2 and H1-seminorm errors over the finest
//    three refinement levels (Q1: 8 .. 32 cells per side, Q2: 4 .. 16) must
//    be the optimal ones, L2 p + 1 and H1 p, within 0.15.

#include <deal.II/base/convergence_table.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/vector_tools.h>
#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/assembly/equilibrium.h>
#include <suture/material/material.h>
#include <suture/solver/newton.h>
#include <suture/studies/manufactured.h>

#include <cmath>
#include <iostream>

#include "common.h"

using namespace dealii;
using namespace Suture;
using suture_tests::yes;

namespace
{

  std::unique_ptr<Material<2>>
  law(const bool svk)
  {
    return suture_tests::plane_strain_law(svk);
  }

  Tensor<2, 2>
  first_piola(const Material<2> &m, const Tensor<2, 2> &F)
  {
    return F * Tensor<2, 2>(m.evaluate(F).S);
  }

  /** L2 and H1-seminorm errors of the solution at 2^r cells per side */
  std::pair<double, double>
  errors(const Material<2> &material,
         const unsigned int degree,
         const unsigned int r)
  {
    Triangulation<2> tria;
    GridGenerator::hyper_cube(tria, 0, 1);
    tria.refine_global(r);
    const ManufacturedResult m =
      solve_manufactured(tria, degree, degree + 1, material, 4, 1.0);
    return {m.l2_error, m.h1_error};
  }
} // namespace

int
main()
{
  const ManufacturedDisplacement u;
  double                         max_grad = 0;
  for (unsigned int i = 0; i <= 20; ++i)
    for (unsigned int j = 0; j <= 20; ++j)
      max_grad =
        std::max(max_grad, u.gradient(Point<2>(i / 20., j / 20.)).norm());
  std::cout << "max |Grad u| > 0.3: " << yes(max_grad > 0.3) << std::endl;

  for (const bool svk : {true, false})
    {
      const auto  material = law(svk);
      const char *name     = svk ? "st_venant_kirchhoff" : "neo_hookean";

      // b0 against finite differences of P
      double worst = 0;
      for (const Point<2> X :
           {Point<2>(0.3, 0.7), Point<2>(0.81, 0.12), Point<2>(0.5, 0.5)})
        {
          const double h = 1e-5;
          Tensor<1, 2> div_P;
          for (unsigned int J = 0; J < 2; ++J)
            {
              Point<2> Xp = X, Xm = X;
              Xp[J] += h;
              Xm[J] -= h;
              const auto I  = Physics::Elasticity::StandardTensors<2>::I;
              const auto Pp = first_piola(*material, I + u.gradient(Xp));
              const auto Pm = first_piola(*material, I + u.gradient(Xm));
              for (unsigned int i = 0; i < 2; ++i)
                div_P[i] += (Pp[i][J] - Pm[i][J]) / (2 * h);
            }
          const Tensor<1, 2> b = u.body_force(*material, X);
          worst = std::max(worst, (b + div_P).norm() / div_P.norm());
        }
      std::cout << name << ": b0 = -Div P against finite differences (1e-6): "
                << yes(worst < 1e-6) << std::endl;

      for (const unsigned int degree : {1u, 2u})
        {
          const unsigned int  first = degree == 1 ? 2 : 1;
          std::vector<double> l2, h1;
          for (unsigned int r = first; r < first + 4; ++r)
            {
              const auto [e0, e1] = errors(*material, degree, r);
              l2.push_back(e0);
              h1.push_back(e1);
            }
          bool ok_l2 = true, ok_h1 = true;
          for (unsigned int k = 2; k < l2.size(); ++k)
            {
              const double q0 = std::log2(l2[k - 1] / l2[k]);
              const double q1 = std::log2(h1[k - 1] / h1[k]);
              ok_l2           = ok_l2 && std::abs(q0 - (degree + 1)) <= 0.15;
              ok_h1           = ok_h1 && std::abs(q1 - degree) <= 0.15;
            }
          std::cout << name << " Q" << degree << ": L2 rate " << degree + 1
                    << " +- 0.15: " << yes(ok_l2) << ", H1 rate " << degree
                    << " +- 0.15: " << yes(ok_h1) << std::endl;
        }
    }
}
