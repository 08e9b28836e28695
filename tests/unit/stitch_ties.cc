// Stitch ties as constraints, on the V-wound mesh of the built-in mesher
// (20 element edges per flank, Q2) with the left half refined once, so that
// the left flank has twice as many nodes as the right one and most partners
// lie between right-flank nodes:
//  - a bite of 1 mm ties every left-flank node within 0.5 mm (along the
//    flank) of the site: with 0.395 / 2 mm between the refined Q2 nodes
//    these are the site and two neighbours on each side, 5 nodes x 2
//    components per stitch;
//  - every tie's partner weights sum to 1 and interpolate the right-flank
//    node positions to the partner point (x_R(y), y) exactly (the FE space
//    reproduces linear functions);
//  - with the tie and hanging-node constraints closed together, a
//    distributed field gives each tied DoF the value of the finite element
//    field at its partner point, evaluated independently by
//    VectorTools::point_value;
//  - bite width 0 ties the site node alone (1 node x 2 components);
//  - a tie on a DoF another constraint already holds is refused with a
//    message naming the stitch.

#include <deal.II/base/parameter_handler.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/input/parameters.h>
#include <suture/mesh/geometry.h>
#include <suture/stitches/stitches.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <random>

#include "common.h"

using namespace dealii;
using namespace Suture;
using suture_tests::yes;

namespace
{} // namespace

int
main()
{
  ParameterHandler prm;
  Parameters::AllParameters::declare_parameters(prm);
  prm.parse_input_from_string("subsection Mesh\n"
                              "  set Elements along flank = 20\n"
                              "  set Global refinements = 0\n"
                              "end\n");
  Parameters::AllParameters p;
  p.parse_parameters(prm);
  const VWound geometry(p.geometry, p.stitches.n_sites);

  Triangulation<2> tria;
  make_mesh(p, tria);
  for (const auto &cell : tria.active_cell_iterators())
    if (cell->center()[0] < geometry.centre &&
        cell->center()[1] > geometry.height - geometry.depth)
      cell->set_refine_flag();
  tria.execute_coarsening_and_refinement();

  const MappingQ1<2> mapping;
  const FESystem<2>  fe(FE_Q<2>(2), 2);
  DoFHandler<2>      dof_handler(tria);
  dof_handler.distribute_dofs(fe);
  std::vector<Point<2>> X(dof_handler.n_dofs());
  DoFTools::map_dofs_to_support_points(mapping, dof_handler, X);

  const std::vector<unsigned int> sites = {1, 4, 7, 10};
  const auto                      lines =
    make_tie_lines(mapping, dof_handler, geometry.faces(), sites, 1e-3);

  std::map<unsigned int, unsigned int> per_site;
  unsigned int                         between_nodes = 0;
  double                               weight_sum = 0, position = 0;
  for (const TieLine &line : lines)
    {
      ++per_site[line.site];
      double   s = 0;
      Point<2> interpolated;
      for (const auto &[j, w] : line.partners)
        {
          s += w;
          interpolated[line.component] += w * X[j][line.component];
        }
      between_nodes += line.partners.size() > 1;
      weight_sum       = std::max(weight_sum, std::abs(s - 1));
      const double   y = X[line.dof][1];
      const Point<2> partner(geometry.flank_x(Flank::right, y), y);
      position = std::max(position,
                          std::abs(interpolated[line.component] -
                                   partner[line.component]));
      // the stored gap is the partner's offset from the tied node
      position =
        std::max(position,
                 std::abs(line.reference_gap - (partner[line.component] -
                                                X[line.dof][line.component])));
    }
  std::cout << "bite 1 mm:" << std::endl;
  for (const auto &[k, n] : per_site)
    std::cout << "  stitch " << k << ": " << n << " tied DoFs" << std::endl;
  std::cout << "  partners between right-flank nodes: "
            << yes(between_nodes > 0) << std::endl
            << "  weights sum to 1 (1e-12): " << yes(weight_sum < 1e-12)
            << std::endl
            << "  partners interpolate the flank (1e-12 of L): "
            << yes(position < 1e-12 * geometry.length) << std::endl;

  // closed together with the hanging nodes of the refined half
  AffineConstraints<double> constraints;
  DoFTools::make_hanging_node_constraints(dof_handler, constraints);
  const unsigned int n_hanging = constraints.n_constraints();
  add_tie_constraints(
    lines,
    [](const TieLine &) { return true; },
    [](const TieLine &) { return 0.0; },
    constraints);
  constraints.close();
  Vector<double>                         u(dof_handler.n_dofs());
  std::mt19937                           random(1);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (auto &v : u)
    v = uniform(random);
  constraints.distribute(u);
  double mismatch = 0;
  for (const TieLine &line : lines)
    {
      const double   y = X[line.dof][1];
      const Point<2> partner(geometry.flank_x(Flank::right, y), y);
      Vector<double> value(2);
      VectorTools::point_value(mapping, dof_handler, u, partner, value);
      mismatch =
        std::max(mismatch, std::abs(u[line.dof] - value[line.component]));
    }
  std::cout << "with hanging nodes (" << (n_hanging > 0 ? "present" : "NONE")
            << "): tied DoFs equal the field at their partners (1e-12): "
            << yes(mismatch < 1e-12) << std::endl;

  const auto pairs =
    make_tie_lines(mapping, dof_handler, geometry.faces(), sites, 0);
  std::cout << "bite 0: " << pairs.size() << " tied DoFs for " << sites.size()
            << " stitches" << std::endl;

  AffineConstraints<double> taken;
  taken.add_line(pairs.front().dof);
  try
    {
      add_tie_constraints(
        pairs,
        [](const TieLine &) { return true; },
        [](const TieLine &) { return 0.0; },
        taken);
      std::cout << "conflict: NOT detected" << std::endl;
    }
  catch (const ExceptionBase &e)
    {
      std::string what = e.what();
      std::replace(what.begin(), what.end(), '\n', ' ');
      what.erase(std::unique(what.begin(),
                             what.end(),
                             [](char a, char b) {
                               return a == ' ' && b == ' ';
                             }),
                 what.end());
      std::cout << "conflict detected, message names the stitch: "
                << yes(what.find("stitch " +
                                 std::to_string(pairs.front().site)) !=
                       std::string::npos)
                << ", says why: "
                << yes(what.find("already constrained") != std::string::npos)
                << std::endl;
    }
}
