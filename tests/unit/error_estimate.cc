// Effectivity of the dual-weighted-residual estimate of reaction errors
// (source/adaptivity/error_estimate.cc), eta / (Q - Q_h), on two problems whose
// Q is known independently of the estimate:
//  - manufactured (smooth, large strain): the field of manufactured.h on the
//    unit square, neo-Hookean, plane strain, E = 1 MPa, nu = 0.4, the exact
//    displacement on the whole boundary.  Q = the x reaction on the left
//    edge weighted with y (1 - y), exactly the integral of -P_xx y (1 - y)
//    over that edge of the closed-form P (20-point Gauss).  Q2 on 2 .. 16
//    cells per side: Q_h converges at the rate 2p = 4 of a reaction
//    functional (+- 0.3), the effectivity on the three finest meshes lies
//    in [0.8, 1.25], and the corrected value Q_h + eta is at least 10 times
//    closer to Q than Q_h on the finest.  On the same meshes the goals
//    that need no dual problem: the potential energy int W(F) - b0 . u
//    (exact: a 40-point Gauss rule per side of the closed-form field) and
//    the displacement at (0.3, 0.6), inside a cell of every mesh.  Their
//    effectivity lies in [0.8, 1.25] (the energy's from 4 cells on, the
//    point's from 8: its error is O(h^3) against the enriched one's
//    O(h^4)), and the energy's change along the enriched step agrees with
//    its trapezoidal rule to 10%.
//  - a bite (singular, linear): small strain on the unit square, rollers
//    on the left (x) and bottom (y) edges, whose corners are mirror planes
//    and not singular, the top segment 3/8 <= x <= 5/8 pulled up by 0.01
//    (a stitch's bite; the stress is singular at its ends).  Q = the y
//    reaction on the segment, the sum of the nodal forces there as the
//    program sums a stitch's.  The reference is the Richardson
//    extrapolation of Q2 runs on meshes graded toward the ends, 2 and 3
//    levels finer than any tested one (its rate from three of them).
//    On meshes graded toward the ends (2r extra levels at 2^r cells per
//    side) the effectivity lies in [0.8, 1.25] from 8 to 32 cells per
//    side.  On uniform meshes it stays near 0.49, in [0.4, 0.6]: the Q3
//    dual on the same mesh captures half of an unresolved singular error.
//    That is a property of the estimate the documentation states, checked
//    here so that a change to it is seen.  Extrapolated in the degree
//    (degree_extrapolation.h: the estimates in Q3 and Q4 and the fit
//    Q = Q* + C q^-g through Q2, Q3, Q4) the effectivity lies in
//    [0.8, 1.25] on the uniform meshes and stays there on the graded ones.
// The numbers go to error_estimate.txt in the test's folder (the harness
// compares stdout and stderr with the .output).

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_tools.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/numerics/vector_tools.h>
#include <deal.II/physics/elasticity/standard_tensors.h>

#include <suture/adaptivity/degree_extrapolation.h>
#include <suture/adaptivity/error_estimate.h>
#include <suture/assembly/equilibrium.h>
#include <suture/material/material.h>
#include <suture/solver/linear_solver.h>
#include <suture/studies/manufactured.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "common.h"

using namespace dealii;
using namespace Suture;
using suture_tests::yes;

namespace
{
  /** The weight of the manufactured reaction: (y (1 - y) (1 - x), 0),
   * zero on every edge but the left one; in Q2. */
  class Weight : public Function<2>
  {
  public:
    Weight()
      : Function<2>(2)
    {}
    double
    value(const Point<2> &p, const unsigned int c) const override
    {
      return c == 0 ? p[1] * (1 - p[1]) * (1 - p[0]) : 0.0;
    }
  };

  /** Q of the exact field: int_0^1 -P_xx(0, y) y (1 - y) dy. */
  double
  manufactured_reaction(const Material<2> &material)
  {
    const ManufacturedDisplacement u;
    const QGauss<1>                gauss(20);
    double                         Q = 0;
    for (unsigned int q = 0; q < gauss.size(); ++q)
      {
        const double       y = gauss.point(q)[0];
        const Tensor<2, 2> F = Physics::Elasticity::StandardTensors<2>::I +
                               u.gradient(Point<2>(0, y));
        const Tensor<2, 2> P = F * Tensor<2, 2>(material.evaluate(F).S);
        Q += -P[0][0] * y * (1 - y) * gauss.weight(q);
      }
    return Q;
  }

  /** The potential energy of the exact field over the unit square:
   * int W(F) - b0 . u. */
  double
  manufactured_energy(const Material<2> &material)
  {
    const ManufacturedDisplacement u;
    const QIterated<2>             quadrature(QGauss<1>(10), 4);
    double                         energy = 0;
    for (unsigned int q = 0; q < quadrature.size(); ++q)
      {
        const Point<2> &X = quadrature.point(q);
        energy += (material
                     .evaluate(Physics::Elasticity::StandardTensors<2>::I +
                               u.gradient(X))
                     .energy -
                   u.body_force(material, X) * u.value(X)) *
                  quadrature.weight(q);
      }
    return energy;
  }

  /** The point of the displacement goals: inside a cell of every mesh */
  const Point<2> probe(0.3, 0.6);

  struct Sample
  {
    double Q_h, eta;
    /** the other goals, the potential energy and the displacement
     * components at the probe: value, estimate, and the energy's
     * trapezoidal estimate */
    double                energy_h = 0, energy_eta = 0, energy_trapezoid = 0;
    std::array<double, 2> u_h{}, u_eta{};
    /** the bite's estimate extrapolated in the degree
     * (degree_extrapolation.h) */
    double eta_in_degree = 0;
  };

  /** Q_h and eta of the manufactured reaction at 2^r cells per side. */
  Sample
  manufactured(const Material<2> &material, const unsigned int r)
  {
    Triangulation<2> tria;
    GridGenerator::hyper_cube(tria, 0, 1);
    tria.refine_global(r);
    const FESystem<2> fe(FE_Q<2>(2), 2);
    DoFHandler<2>     dof_handler(tria);
    dof_handler.distribute_dofs(fe);
    Vector<double> u;
    solve_manufactured_field(dof_handler, 3, material, 4, 1.0, u);

    const MappingQ1<2>          mapping;
    const ManufacturedBodyForce b0(material, 1.0);
    const auto                  clamped = [&](const DoFHandler<2> &dofs) {
      AffineConstraints<double> c;
      VectorTools::interpolate_boundary_values(
        mapping, dofs, 0, Functions::ZeroFunction<2>(2), c);
      c.close();
      return c;
    };
    // Q_h: the internal force (reactions on the boundary) weighted
    const QGauss<2>      quadrature(3);
    EquilibriumSystem<2> system(dof_handler, quadrature, material);
    system.set_body_force(&b0);
    const AffineConstraints<double> c = clamped(dof_handler);
    system.reinit(c);
    const StateSummary at_u_h   = system.assemble(u, c, false);
    const double       energy_h = at_u_h.energy + at_u_h.load_potential;
    Vector<double>     weight(dof_handler.n_dofs());
    VectorTools::interpolate(mapping, dof_handler, Weight(), weight);
    const double Q_h = system.internal_force * weight;

    ReactionErrorEstimator<2> estimator(
      dof_handler, material, false, Parameters::LinearSolver(), &b0);
    estimator.reinit();
    const DoFHandler<2> &enriched = estimator.enriched();
    Vector<double>       lift(enriched.n_dofs());
    VectorTools::interpolate(mapping, enriched, Weight(), lift);
    // the enriched space interpolates the boundary data more closely
    Vector<double> u_enriched(enriched.n_dofs()), data(enriched.n_dofs());
    FETools::interpolate(dof_handler, u, enriched, u_enriched);
    AffineConstraints<double> exact;
    VectorTools::interpolate_boundary_values(
      mapping, enriched, 0, ManufacturedFunction(), exact);
    exact.close();
    for (const auto &line : exact.get_lines())
      data(line.index) = line.inhomogeneity - u_enriched(line.index);
    // the displacement at the probe, of any of the spaces
    const auto at_probe = [&](const DoFHandler<2>  &dofs,
                              const Vector<double> &v,
                              const unsigned int    component) {
      Vector<double> value(2);
      VectorTools::point_value(mapping, dofs, v, probe, value);
      return value[component];
    };
    std::vector<ReactionErrorEstimator<2>::StateFunctional> functionals;
    for (const unsigned int d : {0u, 1u})
      functionals.emplace_back(
        [&at_probe, d](const DoFHandler<2> &dofs, const Vector<double> &v) {
          return at_probe(dofs, v, d);
        });
    const auto e = estimator.estimate(
      u, clamped(enriched), IndexSet(), {lift}, {Q_h}, &data, functionals);
    Sample s{Q_h, e[0].error};
    s.energy_h         = energy_h;
    s.energy_eta       = estimator.energy().error;
    s.energy_trapezoid = estimator.energy().first_order_error;
    for (const unsigned int d : {0u, 1u})
      {
        s.u_h[d]   = at_probe(dof_handler, u, d);
        s.u_eta[d] = estimator.functionals()[d].error;
      }
    return s;
  }

  /** The bite's Q_h (and eta, if @p estimate) at 2^r cells per side, the
   * cells at the bite's ends refined @p graded times more. */
  Sample
  bite(const Material<2> &material,
       const unsigned int r,
       const bool         estimate,
       const unsigned int graded = 0)
  {
    Triangulation<2> tria;
    GridGenerator::hyper_cube(tria, 0, 1, true); // ids 0..3: x-, x+, y-, y+
    tria.refine_global(r);
    for (unsigned int k = 0; k < graded; ++k)
      {
        for (const auto &cell : tria.active_cell_iterators())
          for (const auto v : cell->vertex_indices())
            if (std::abs(cell->vertex(v)[1] - 1) < 1e-12 &&
                (std::abs(cell->vertex(v)[0] - 0.375) < 1e-12 ||
                 std::abs(cell->vertex(v)[0] - 0.625) < 1e-12))
              cell->set_refine_flag();
        tria.execute_coarsening_and_refinement();
      }
    const FESystem<2> fe(FE_Q<2>(2), 2);
    DoFHandler<2>     dof_handler(tria);
    dof_handler.distribute_dofs(fe);
    const MappingQ1<2> mapping;

    // the y DoFs on the bite, and the constraints of a space
    const auto on_bite = [](const Point<2> &p) {
      return std::abs(p[1] - 1) < 1e-12 && p[0] > 0.375 - 1e-12 &&
             p[0] < 0.625 + 1e-12;
    };
    const auto bite_dofs = [&](const DoFHandler<2> &dofs) {
      std::vector<types::global_dof_index> out;
      std::vector<Point<2>>                points(dofs.n_dofs());
      DoFTools::map_dofs_to_support_points(mapping, dofs, points);
      const IndexSet y =
        DoFTools::extract_dofs(dofs,
                               ComponentMask(std::vector<bool>{false, true}));
      for (const auto i : y)
        if (on_bite(points[i]))
          out.push_back(i);
      return out;
    };
    const auto constraints = [&](const DoFHandler<2> &dofs, const double lift) {
      AffineConstraints<double> c;
      DoFTools::make_hanging_node_constraints(dofs, c);
      // rollers: x on the left edge, y on the bottom (corners without
      // singularities: mirror planes)
      for (const unsigned int c_id : {0u, 1u})
        {
          std::vector<bool> mask(2, false);
          mask[c_id] = true;
          VectorTools::interpolate_boundary_values(mapping,
                                                   dofs,
                                                   c_id == 0 ? 0 : 2,
                                                   Functions::ZeroFunction<2>(
                                                     2),
                                                   c,
                                                   ComponentMask(mask));
        }
      for (const auto i : bite_dofs(dofs))
        {
          c.add_line(i);
          c.set_inhomogeneity(i, lift);
        }
      c.close();
      return c;
    };

    const QGauss<2>      quadrature(3);
    EquilibriumSystem<2> system(dof_handler, quadrature, material);
    system.set_small_strain(true);
    const AffineConstraints<double> pulled = constraints(dof_handler, 0.01);
    system.reinit(pulled);
    system.assemble(Vector<double>(dof_handler.n_dofs()), pulled, true, false);
    Vector<double> u(dof_handler.n_dofs());
    LinearSolver   solver;
    solver.solve(system.tangent, u, system.rhs);
    pulled.distribute(u);
    system.assemble(u, pulled, false);
    double Q_h = 0;
    for (const auto i : bite_dofs(dof_handler))
      Q_h += system.internal_force(i);
    if (!estimate)
      return {Q_h, 0};

    // one and two degrees higher
    std::array<std::vector<GoalEstimate>, 2> e;
    for (const unsigned int increase : {1u, 2u})
      {
        ReactionErrorEstimator<2> estimator(dof_handler,
                                            material,
                                            true,
                                            Parameters::LinearSolver(),
                                            nullptr,
                                            nullptr,
                                            increase);
        estimator.reinit();
        const DoFHandler<2> &enriched = estimator.enriched();
        Vector<double>       lift(enriched.n_dofs());
        for (const auto i : bite_dofs(enriched))
          lift(i) = 1;
        e[increase - 1] = estimator.estimate(
          u, constraints(enriched, 0), IndexSet(), {lift}, {Q_h});
      }
    Sample sample{Q_h, e[0][0].error};
    extrapolate_in_degree(e[0], e[1], 2);
    sample.eta_in_degree = e[0][0].error;
    return sample;
  }
} // namespace

int
main()
{
  const auto    material = suture_tests::plane_strain_law(false);
  std::ofstream log("error_estimate.txt");
  log << std::setprecision(10);

  // manufactured
  const double        Q = manufactured_reaction(*material);
  std::vector<double> error, effectivity;
  double              corrected_error = 0;
  log << "manufactured: Q = " << Q << std::endl;
  std::vector<Sample> samples;
  for (unsigned int r = 1; r <= 4; ++r)
    {
      samples.push_back(manufactured(*material, r));
      const Sample &s = samples.back();
      error.push_back(Q - s.Q_h);
      effectivity.push_back(s.eta / (Q - s.Q_h));
      corrected_error = std::abs(Q - s.Q_h - s.eta);
      log << "  " << (1u << r) << " cells per side: Q_h " << s.Q_h << ", error "
          << Q - s.Q_h << ", eta " << s.eta << ", effectivity "
          << effectivity.back() << ", corrected error " << corrected_error
          << std::endl;
    }
  bool rate_ok = true, effectivity_ok = true;
  for (unsigned int k = 1; k < error.size(); ++k)
    {
      const double rate = std::log2(std::abs(error[k - 1] / error[k]));
      log << "  rate " << rate << std::endl;
      rate_ok = rate_ok && std::abs(rate - 4) <= 0.3;
      effectivity_ok =
        effectivity_ok && effectivity[k] >= 0.8 && effectivity[k] <= 1.25;
    }
  // the energy and the displacement at the probe, on the same meshes
  const double       energy  = manufactured_energy(*material);
  const Tensor<1, 2> u_probe = ManufacturedDisplacement().value(probe);
  log << "manufactured: potential energy " << energy << ", u at the probe "
      << u_probe << std::endl;
  bool energy_ok = true, trapezoid_ok = true, probe_ok = true;
  for (unsigned int r = 1; r <= 4; ++r)
    {
      const Sample &s   = samples[r - 1];
      const double  eff = s.energy_eta / (energy - s.energy_h);
      log << "  " << (1u << r) << " cells per side: potential energy "
          << s.energy_h << ", error " << energy - s.energy_h << ", eta "
          << s.energy_eta << " (trapezoidal " << s.energy_trapezoid
          << "), effectivity " << eff;
      if (r >= 2)
        {
          energy_ok = energy_ok && eff >= 0.8 && eff <= 1.25;
          trapezoid_ok =
            trapezoid_ok && std::abs(s.energy_trapezoid - s.energy_eta) <=
                              0.1 * std::abs(s.energy_eta);
        }
      for (const unsigned int d : {0u, 1u})
        {
          const double eff_u = s.u_eta[d] / (u_probe[d] - s.u_h[d]);
          log << "; u_"
              << "xy"[d] << " " << s.u_h[d] << ", error "
              << u_probe[d] - s.u_h[d] << ", eta " << s.u_eta[d]
              << ", effectivity " << eff_u;
          if (r >= 3)
            probe_ok = probe_ok && eff_u >= 0.8 && eff_u <= 1.25;
        }
      log << std::endl;
    }
  std::cout
    << "manufactured: Q_h converges at rate 4 +- 0.3: " << yes(rate_ok)
    << std::endl
    << "manufactured: effectivity in [0.8, 1.25] on 4 .. 16 cells: "
    << yes(effectivity_ok) << std::endl
    << "manufactured: corrected value 10 times closer on 16 cells: "
    << yes(corrected_error * 10 <= std::abs(error.back())) << std::endl
    << "manufactured: the potential energy's effectivity in [0.8, 1.25] on 4 .. 16 "
       "cells: "
    << yes(energy_ok) << std::endl
    << "manufactured: the energy's change and its trapezoidal rule "
       "agree to 10% on 4 .. 16 cells: "
    << yes(trapezoid_ok) << std::endl
    << "manufactured: the probe displacements' effectivity in [0.8, "
       "1.25] on 8 .. 16 cells: "
    << yes(probe_ok) << std::endl;

  // the bite: Richardson reference from graded meshes 2 and 3 levels finer
  const double Q5        = bite(*material, 5, false, 10).Q_h;
  const double Q6        = bite(*material, 6, false, 12).Q_h;
  const double Q7        = bite(*material, 7, false, 14).Q_h;
  const double rate      = std::log2((Q5 - Q6) / (Q6 - Q7));
  const double reference = Q7 + (Q7 - Q6) / (std::pow(2.0, rate) - 1);
  log << "bite: Q_h graded 32, 64, 128 cells " << Q5 << ", " << Q6 << ", " << Q7
      << ", rate " << rate << ", reference " << reference << std::endl;
  bool uniform_ok = true, graded_ok = true, uniform_in_degree_ok = true,
       graded_in_degree_ok = true;
  for (unsigned int r = 3; r <= 5; ++r)
    {
      const Sample s         = bite(*material, r, true);
      const double eff       = s.eta / (reference - s.Q_h);
      const double in_degree = s.eta_in_degree / (reference - s.Q_h);
      log << "  uniform " << (1u << r) << " cells per side: Q_h " << s.Q_h
          << ", error " << reference - s.Q_h << ", eta " << s.eta
          << ", effectivity " << eff << "; extrapolated in the degree "
          << s.eta_in_degree << ", effectivity " << in_degree << std::endl;
      uniform_ok = uniform_ok && eff >= 0.4 && eff <= 0.6;
      uniform_in_degree_ok =
        uniform_in_degree_ok && in_degree >= 0.8 && in_degree <= 1.25;
    }
  for (unsigned int r = 3; r <= 5; ++r)
    {
      const Sample s         = bite(*material, r, true, 2 * r);
      const double eff       = s.eta / (reference - s.Q_h);
      const double in_degree = s.eta_in_degree / (reference - s.Q_h);
      log << "  graded " << (1u << r) << " cells per side, " << 2 * r
          << " more at the ends: Q_h " << s.Q_h << ", error "
          << reference - s.Q_h << ", eta " << s.eta << ", effectivity " << eff
          << ", corrected error " << reference - s.Q_h - s.eta
          << "; extrapolated in the degree " << s.eta_in_degree
          << ", effectivity " << in_degree << std::endl;
      graded_ok = graded_ok && eff >= 0.8 && eff <= 1.25;
      graded_in_degree_ok =
        graded_in_degree_ok && in_degree >= 0.8 && in_degree <= 1.25;
    }
  std::cout << "bite: reference rate between 0.3 and 2: "
            << yes(rate > 0.3 && rate < 2) << std::endl
            << "bite, graded toward the ends: effectivity in [0.8, 1.25] on "
               "8 .. 32 cells: "
            << yes(graded_ok) << std::endl
            << "bite, uniform: effectivity in [0.4, 0.6] on 8 .. 32 cells "
               "(the singular ends unresolved): "
            << yes(uniform_ok) << std::endl
            << "bite, uniform, extrapolated in the degree: effectivity in "
               "[0.8, 1.25] on 8 .. 32 cells: "
            << yes(uniform_in_degree_ok) << std::endl
            << "bite, graded, extrapolated in the degree: effectivity in "
               "[0.8, 1.25] on 8 .. 32 cells: "
            << yes(graded_in_degree_ok) << std::endl;
}
