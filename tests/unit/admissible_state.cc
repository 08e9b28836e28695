// flatten_inverted_cells(): a Q2 displacement that folds the middle of the
// unit square, u_x = -A (x - 1/2) exp(-|x - c|^2 / s^2), A = 6, s = 0.1,
// whose det F = 1 + du_x/dx is 1 - A < 0 at the centre c and positive a
// few s away.  On a 4 x 4 mesh the fold lies in the 4 cells around the
// centre vertex; flattening them (the d-linear interpolant of their
// vertex values, about 0 there: u_x vanishes on x = 1/2 and the bump is
// 2e-3 of its peak at the other vertices) must leave every quadrature
// point with det F > 0, touch no DoF outside those cells, keep the held
// (boundary) DoFs, and give the d-linear field on them.
#include <deal.II/base/function.h>
#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/adaptivity/admissible_state.h>

#include <cmath>
#include <iostream>
#include <set>

#include "common.h"

using namespace dealii;
using Suture::flatten_inverted_cells;
using Suture::Flattening;
using suture_tests::yes;

namespace
{
  class Fold : public Function<2>
  {
  public:
    Fold()
      : Function<2>(2)
    {}
    double
    value(const Point<2> &x, const unsigned int c) const override
    {
      const Point<2> centre(0.5, 0.5);
      return c == 0 ?
               -6 * (x[0] - 0.5) * std::exp(-centre.distance_square(x) / 0.01) :
               0.;
    }
  };

  /** the smallest det F over the quadrature points of every cell */
  double
  min_det_F(const MappingQ1<2>     &mapping,
            const DoFHandler<2>    &dofs,
            const QGauss<2>        &quadrature,
            const Vector<double>   &u,
            std::set<unsigned int> *inverted = nullptr)
  {
    FEValues<2> values(mapping, dofs.get_fe(), quadrature, update_gradients);
    std::vector<Tensor<2, 2>> grad_u(quadrature.size());
    double                    smallest = 1e300;
    for (const auto &cell : dofs.active_cell_iterators())
      {
        values.reinit(cell);
        values[FEValuesExtractors::Vector(0)].get_function_gradients(u, grad_u);
        for (const auto &H : grad_u)
          {
            Tensor<2, 2> F = H;
            F[0][0] += 1;
            F[1][1] += 1;
            smallest = std::min(smallest, determinant(F));
            if (inverted != nullptr && !(determinant(F) > 0))
              inverted->insert(cell->active_cell_index());
          }
      }
    return smallest;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  Triangulation<2>                 tria;
  GridGenerator::subdivided_hyper_cube(tria, 4);
  const FESystem<2> fe(FE_Q<2>(2), 2);
  DoFHandler<2>     dofs(tria);
  dofs.distribute_dofs(fe);
  const MappingQ1<2> mapping;
  const QGauss<2>    quadrature(3);
  Vector<double>     u(dofs.n_dofs());
  VectorTools::interpolate(mapping, dofs, Fold(), u);
  // the boundary held (at 0, as the field is there to 1e-10)
  AffineConstraints<double> held, hanging;
  VectorTools::interpolate_boundary_values(
    mapping, dofs, 0, Functions::ZeroFunction<2>(2), held);
  held.close();
  hanging.close();
  for (const auto &line : held.get_lines())
    u(line.index) = 0;

  std::set<unsigned int> inverted;
  const double before = min_det_F(mapping, dofs, quadrature, u, &inverted);
  // the 4 cells that share the centre vertex
  std::set<unsigned int> around_centre;
  for (const auto &cell : dofs.active_cell_iterators())
    for (const unsigned int v : cell->vertex_indices())
      if (cell->vertex(v).distance(Point<2>(0.5, 0.5)) < 1e-12)
        around_centre.insert(cell->active_cell_index());

  // the state read is u itself (one rank)
  const auto reader  = [&]() -> const Vector<double>  &{ return u; };
  const auto flatten = [&]() {
    return flatten_inverted_cells<2, Vector<double>>(
      mapping, dofs, quadrature, held, hanging, reader, u);
  };
  const Vector<double> original = u;
  const Flattening     result   = flatten();
  const double         after    = min_det_F(mapping, dofs, quadrature, u);

  // DoFs outside the flattened cells and held DoFs unchanged; on the
  // flattened cells the field at the quadrature points is the d-linear
  // interpolant of the vertex values
  std::set<types::global_dof_index>    in_patch;
  std::vector<types::global_dof_index> local(fe.n_dofs_per_cell());
  for (const auto &cell : dofs.active_cell_iterators())
    if (around_centre.count(cell->active_cell_index()))
      {
        cell->get_dof_indices(local);
        in_patch.insert(local.begin(), local.end());
      }
  bool outside_kept = true, held_kept = true;
  for (types::global_dof_index i = 0; i < u.size(); ++i)
    {
      if (!in_patch.count(i) && u(i) != original(i))
        outside_kept = false;
      if (held.is_constrained(i) && u(i) != original(i))
        held_kept = false;
    }
  FEValues<2>                 values(mapping, fe, quadrature, update_values);
  std::vector<Vector<double>> at_q(quadrature.size(), Vector<double>(2));
  double                      d_linear_error = 0;
  for (const auto &cell : dofs.active_cell_iterators())
    if (around_centre.count(cell->active_cell_index()))
      {
        values.reinit(cell);
        values.get_function_values(u, at_q);
        cell->get_dof_indices(local);
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          for (unsigned int c = 0; c < 2; ++c)
            {
              double interpolant = 0;
              for (const unsigned int v : GeometryInfo<2>::vertex_indices())
                interpolant +=
                  GeometryInfo<2>::d_linear_shape_function(quadrature.point(q),
                                                           v) *
                  u(local[fe.component_to_system_index(c, v)]);
              d_linear_error =
                std::max(d_linear_error, std::abs(at_q[q][c] - interpolant));
            }
      }

  std::cout << "Q2 fold in the middle of a 4 x 4 mesh:" << std::endl
            << "  inverted before: the 4 cells around the centre: "
            << yes(before < 0 && inverted == around_centre) << std::endl
            << "  flattened those 4 cells in 1 round, admissible: "
            << yes(result.cells == 4 && result.rounds == 1 && result.admissible)
            << std::endl
            << "  det F > 0 at every quadrature point after: " << yes(after > 0)
            << std::endl
            << "  DoFs outside the cells and held DoFs unchanged: "
            << yes(outside_kept && held_kept) << std::endl
            << "  the field on them d-linear (1e-14): "
            << yes(d_linear_error < 1e-14) << std::endl;

  // an admissible state is left as it is
  const Vector<double> admissible = u;
  const Flattening     none       = flatten();
  Vector<double>       difference = u;
  difference -= admissible;
  std::cout << "  an admissible state untouched: "
            << yes(none.cells == 0 && none.admissible &&
                   difference.linfty_norm() == 0)
            << std::endl;
}
