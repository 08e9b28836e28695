#ifndef suture_adaptivity_refinement_h
#define suture_adaptivity_refinement_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>

#include <suture/adaptivity/adaptivity_parameters.h>
#include <suture/mesh/wound.h>
#include <suture/stitches/stitches.h>

#include <vector>

/**
 * Adaptive refinement of the suture scene, shared by the serial and the
 * distributed mesh: where to refine (Kelly's indicator, optionally weighted
 * toward the tied stitches), the limits on the marking, and the tie
 * constraints that carry a transferred state back to equilibrium.
 */
namespace Suture
{
  /**
   * Mark the cells of @p dof_handler's mesh for refinement (and coarsening)
   * by the 'Adaptivity' section: Kelly's indicator of @p u (distributed:
   * with the locally relevant DoFs as ghosts), times
   * 1 + 9 exp(-(r / s)^2) for 'stitch_weighted' (r the in-plane distance of
   * the cell centre to the nearest site tied at load @p t, s the site
   * spacing), a fixed fraction of it refined (on a distributed mesh the
   * fraction of the global error, p4est's marking); no cell beyond 'Max
   * level', none at all once the mesh has 'Max cells'.  For
   * 'goal_oriented' the indicator is @p goal (per active cell: the
   * error estimate's, ReactionErrorEstimator::cell_indicators()).
   */
  template <int dim, class VectorType>
  void
  mark_cells_for_refinement(const dealii::Mapping<dim>    &mapping,
                            const dealii::DoFHandler<dim> &dof_handler,
                            const VectorType              &u,
                            const Parameters::Adaptivity  &adaptivity,
                            const std::vector<StitchSite> &sites,
                            const double                   spacing,
                            const LoadSequence            &load,
                            const double                   t,
                            dealii::Triangulation<dim>    &triangulation,
                            const dealii::Vector<float>   *goal = nullptr);

  /**
   * Where the tie lines of a state @p u transferred to a new mesh are
   * (@p start: their offsets) and where load @p t wants them (@p target:
   * the insertion offset plus the share of the closure pulled by t).
   * Distributed: @p u with the tied DoFs as ghosts.
   */
  template <class VectorType>
  void
  reequilibration_offsets(const std::vector<TieLine> &lines,
                          const LoadSequence         &load,
                          const double                closure_fraction,
                          const double                t,
                          const VectorType           &u,
                          std::vector<double>        &start,
                          std::vector<double>        &target)
  {
    start.resize(lines.size());
    target.resize(lines.size());
    for (unsigned int i = 0; i < lines.size(); ++i)
      {
        const TieLine &line = lines[i];
        start[i]            = line.offset(u);
        target[i]           = line.insertion_offset +
                    closure_fraction * load.progress(line.site, t) *
                      (line.reference_gap - line.insertion_offset);
      }
  }

  /**
   * The re-equilibration after a refinement: the tie lines of the stitches
   * tied at load @p t, whose offsets the transferred state has at
   * @p start and should have at @p target, moved on the pseudo load path
   * from @p a to @p b of [0, 1] by (b - a) (target - start), added to
   * @p base (open) in @p step (closed).
   */
  void
  make_reequilibration_constraints(
    const std::vector<TieLine>              &lines,
    const LoadSequence                      &load,
    const double                             t,
    const std::vector<double>               &start,
    const std::vector<double>               &target,
    const double                             a,
    const double                             b,
    const dealii::AffineConstraints<double> &base,
    dealii::AffineConstraints<double>       &step);
} // namespace Suture

#endif
