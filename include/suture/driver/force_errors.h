#ifndef suture_driver_force_errors_h
#define suture_driver_force_errors_h

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>

#include <suture/adaptivity/error_estimate.h>
#include <suture/driver/run_view.h>

#include <memory>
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

    ~ForceErrors();

    /**
     * The estimated discretisation error of the tension of each stitch of
     * @p forces at the current state; with 'Error estimate/Extrapolation
     * in degree', extrapolated in the degree (GoalEstimate::in_degree): a
     * second estimate two degrees higher.  The refinement indicators need
     * only the influence functions (@p values false: one enriched Newton
     * step, no extrapolation; the values are then rough).
     */
    const std::vector<GoalEstimate> &
    stitch_errors(const std::vector<StitchForce<dim>> &forces,
                  const bool                           values = true);

    /** After stitch_errors(): the estimate of the tensions' sum (the
     * stitches' summed; extrapolated at the sum's own order, the sum of
     * their limits is the sum's). */
    GoalEstimate
    sum_error() const;

    /** After stitch_errors(): the estimates of the other goals, each with
     * its table column's name: 'energy' (of the whole section) with
     * 'Error estimate/Energy', probe_k_ux, .. with 'Probe displacements'. */
    std::vector<std::pair<std::string, GoalEstimate>>
    functional_errors() const;

    /** After stitch_errors(): the goal's error indicator of each cell. */
    dealii::Vector<float>
    cell_indicators(const VectorType &u) const;

    /** What the last estimate cost; of the space two degrees higher when
     * the last estimate was extrapolated (nullptr otherwise). */
    const EstimateCost &
    cost() const;
    const EstimateCost *
    further_cost() const;

  private:
    /** The homogeneous constraints of the enriched space: hanging nodes,
     * supports and the ties @p lines of the stitches inserted at the end
     * (those a support holds at both ends dropped from @p lines);
     * @p relevant: the DoFs this rank reads (both ends of every tie, the
     * contact surfaces). */
    dealii::AffineConstraints<double>
    enriched_constraints(const ReactionErrorEstimator<dim, LA> &on,
                         std::vector<TieLine>                  &lines,
                         dealii::IndexSet                      &relevant) const;
    /** The estimates of @p forces (and of @p functionals) by @p on, with
     * the enriched Newton converged (@p converge) or one step. */
    std::vector<GoalEstimate>
    estimate_on(
      ReactionErrorEstimator<dim, LA>     &on,
      const std::vector<StitchForce<dim>> &forces,
      const std::vector<
        typename ReactionErrorEstimator<dim, LA>::StateFunctional> &functionals,
      const bool                                                    converge);
    /** The indicators' goal: the sum of the tensions of @p forces, or the
     * stitch 'Adaptivity/Goal' names. */
    void
    set_goal(const std::vector<StitchForce<dim>> &forces);

    const RunView<dim, LA>         &view;
    ReactionErrorEstimator<dim, LA> estimator;
    /** two degrees higher, for the extrapolation (nullptr: none) */
    std::unique_ptr<ReactionErrorEstimator<dim, LA>> further;
    std::vector<GoalEstimate>                        estimates;
    /** the state estimated (linear solves so far and DoFs) */
    std::pair<unsigned int, unsigned int> estimated_state{0, 0};
    /** whether the estimates are values (converged, extrapolated) or only
     * the indicators' */
    bool estimated_values = false;
  };
} // namespace Suture

#endif
