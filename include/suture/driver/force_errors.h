#ifndef suture_driver_force_errors_h
#define suture_driver_force_errors_h

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>

#include <suture/adaptivity/error_estimate.h>
#include <suture/driver/run_view.h>

#include <string>
#include <utility>
#include <vector>

namespace Suture
{
  /**
   * The stitch forces' error estimate of a run ('Error estimate/Stitch
   * forces', and goal-oriented refinement): the constraints and lifts of
   * the enriched space from the run's supports and ties, handed to
   * ReactionErrorEstimator (error_estimate.h).  A state is estimated once:
   * the estimates are kept until the run has solved again or the mesh
   * changed.
   */
  template <int dim, class LA>
  class ForceErrors
  {
  public:
    using VectorType = typename LA::Vector;

    /** Made once the run's mesh and loads exist; @p make_contact builds
     * the run's contact pair on the enriched space (nullptr: no
     * contact). */
    ForceErrors(const RunView<dim, LA> &view,
                const typename ReactionErrorEstimator<dim, LA>::ContactFactory
                  &make_contact);

    /**
     * The estimated discretisation error of the tension of each stitch of
     * @p forces at the current state.
     */
    const std::vector<GoalEstimate> &
    stitch_errors(const std::vector<StitchForce<dim>> &forces);

    /** After stitch_errors(): the estimates of the other goals, each with
     * its table column's name: 'energy' (of the whole section) with
     * 'Error estimate/Energy', probe_k_ux, .. with 'Probe displacements'. */
    std::vector<std::pair<std::string, GoalEstimate>>
    functional_errors() const;

    /** After stitch_errors(): the goal's error indicator of each cell. */
    dealii::Vector<float>
    cell_indicators(const VectorType &u) const;

    /** What the last estimate cost. */
    const EstimateCost &
    cost() const;

  private:
    /** The homogeneous constraints of the enriched space: hanging nodes,
     * supports and the ties @p lines of the stitches inserted at the end
     * (those a support holds at both ends dropped from @p lines);
     * @p relevant: the DoFs this rank reads (both ends of every tie, the
     * contact surfaces). */
    dealii::AffineConstraints<double>
    enriched_constraints(std::vector<TieLine> &lines,
                         dealii::IndexSet     &relevant) const;
    /** The indicators' goal: the sum of the tensions of @p forces, or the
     * stitch 'Adaptivity/Goal' names. */
    void
    set_goal(const std::vector<StitchForce<dim>> &forces);

    const RunView<dim, LA>         &view;
    ReactionErrorEstimator<dim, LA> estimator;
    std::vector<GoalEstimate>       estimates;
    /** the state estimated: linear solves so far and DoFs */
    std::pair<unsigned int, unsigned int> estimated_state{0, 0};
  };
} // namespace Suture

#endif
