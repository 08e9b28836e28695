#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/grid_refinement.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_refinement.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/numerics/error_estimator.h>

#include <suture/adaptivity/refinement.h>

#include <cmath>
#include <limits>

namespace Suture
{
  using namespace dealii;

  template <int dim, class VectorType>
  void
  mark_cells_for_refinement(const Mapping<dim>            &mapping,
                            const DoFHandler<dim>         &dof_handler,
                            const VectorType              &u,
                            const Parameters::Adaptivity  &a,
                            const std::vector<StitchSite> &sites,
                            const double                   spacing,
                            const LoadSequence            &load,
                            const double                   t,
                            Triangulation<dim>            &triangulation,
                            const Vector<float>           *goal)
  {
    Vector<float> indicator(triangulation.n_active_cells());
    if (a.indicator == Parameters::RefinementIndicator::goal_oriented)
      {
        Assert(goal != nullptr, ExcInternalError());
        indicator = *goal;
      }
    else
      KellyErrorEstimator<dim>::estimate(mapping,
                                         dof_handler,
                                         QGauss<dim - 1>(
                                           dof_handler.get_fe().degree + 1),
                                         {},
                                         u,
                                         indicator);
    if (a.indicator == Parameters::RefinementIndicator::stitch_weighted)
      {
        std::vector<Point<dim>> tied;
        for (const StitchSite &site : sites)
          if (load.progress(site.k, t) > 0)
            for (const Point<2> &p : {site.left_position, site.right_position})
              {
                Point<dim> q;
                q[0] = p[0];
                q[1] = p[1];
                tied.push_back(q);
              }
        if (!tied.empty())
          for (const auto &cell : triangulation.active_cell_iterators())
            if (cell->is_locally_owned())
              {
                double r = std::numeric_limits<double>::max();
                for (const auto &q : tied)
                  {
                    Point<dim> c = cell->center();
                    if (dim == 3)
                      c[dim - 1] = q[dim - 1];
                    r = std::min(r, c.distance(q));
                  }
                indicator[cell->active_cell_index()] *=
                  1 + 9 * std::exp(-(r / spacing) * (r / spacing));
              }
      }

    auto *distributed =
      dynamic_cast<parallel::distributed::Triangulation<dim> *>(&triangulation);
    if (distributed != nullptr)
      parallel::distributed::GridRefinement::refine_and_coarsen_fixed_fraction(
        *distributed, indicator, a.refine_fraction, a.coarsen_fraction);
    else
      GridRefinement::refine_and_coarsen_fixed_fraction(triangulation,
                                                        indicator,
                                                        a.refine_fraction,
                                                        a.coarsen_fraction);
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned() && cell->level() >= int(a.max_level))
        cell->clear_refine_flag();
    if (triangulation.n_global_active_cells() >= a.max_cells)
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          cell->clear_refine_flag();
  }

  void
  make_reequilibration_constraints(const std::vector<TieLine>      &lines,
                                   const LoadSequence              &load,
                                   const double                     t,
                                   const std::vector<double>       &start,
                                   const std::vector<double>       &target,
                                   const double                     a,
                                   const double                     b,
                                   const AffineConstraints<double> &base,
                                   AffineConstraints<double>       &step)
  {
    step.clear();
    step.copy_from(base);
    add_tie_constraints(
      lines,
      [&](const TieLine &line) { return load.progress(line.site, t) > 0; },
      [&](const TieLine &line) {
        const unsigned int i = &line - lines.data();
        return (b - a) * (target[i] - start[i]);
      },
      step);
    step.close();
  }

#define SUTURE_INSTANTIATE(dim, VectorType)                                \
  template void mark_cells_for_refinement(const Mapping<dim> &,            \
                                          const DoFHandler<dim> &,         \
                                          const VectorType &,              \
                                          const Parameters::Adaptivity &,  \
                                          const std::vector<StitchSite> &, \
                                          const double,                    \
                                          const LoadSequence &,            \
                                          const double,                    \
                                          Triangulation<dim> &,            \
                                          const Vector<float> *);
  SUTURE_INSTANTIATE(2, Vector<double>)
  SUTURE_INSTANTIATE(3, Vector<double>)
  SUTURE_INSTANTIATE(2, TrilinosWrappers::MPI::Vector)
  SUTURE_INSTANTIATE(3, TrilinosWrappers::MPI::Vector)
#undef SUTURE_INSTANTIATE
} // namespace Suture
