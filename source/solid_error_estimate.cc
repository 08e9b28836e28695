#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>

#include <suture/solid.h>

/**
 * The stitch forces' error estimate of a Solid: the constraints and lifts
 * of the enriched space from the run's supports and ties, handed to
 * ReactionErrorEstimator (error_estimate.h).
 */
namespace Suture
{
  using namespace dealii;

  template <int dim, class LA>
  const std::vector<GoalEstimate> &
  Solid<dim, LA>::stitch_errors(const std::vector<StitchForce<dim>> &forces)
  {
    Assert(estimator != nullptr, ExcInternalError());
    const std::pair<unsigned int, unsigned int> state{total_iterations +
                                                        increment_iterations,
                                                      dof_handler.n_dofs()};
    if (state == estimated_state && estimates.size() == forces.size())
      return estimates;
    TimerOutput::Scope t(timer, "error estimate");

    estimator->reinit();
    estimator->enable_contact(contact_active);
    const DoFHandler<dim> &enriched = estimator->enriched();
    const double t_end = stitches.load().time(stitches.load().n_increments());

    // the ties on the enriched space; a rank reads both ends of each
    const std::vector<TieLine> lines = stitches.ties_on(mapping, enriched);
    IndexSet relevant2 = DoFTools::extract_locally_relevant_dofs(enriched);
    for (const TieLine &line : lines)
      {
        relevant2.add_index(line.dof);
        for (const auto &[j, w] : line.partners)
          relevant2.add_index(j);
      }
    // and every DoF of the contact surfaces
    relevant2.add_indices(estimator->contact_dofs());
    relevant2.compress();

    // homogeneous: hanging nodes, supports, the inserted stitches' ties
    AffineConstraints<double> constraints;
    constraints.reinit(relevant2);
    DoFTools::make_hanging_node_constraints(enriched, constraints);
    add_supports(enriched, constraints);
    add_tie_constraints(
      lines,
      [&](const TieLine &line) {
        return stitches.load().progress(line.site, t_end) > 0;
      },
      [](const TieLine &) { return 0.0; },
      constraints);
    constraints.close();

    // the lift of a stitch's tension: its direction's components at its
    // ties' DoFs (as stitch_forces() sums them)
    const IndexSet         &owned2 = enriched.locally_owned_dofs();
    std::vector<VectorType> lifts;
    std::vector<double>     values;
    for (const StitchForce<dim> &s : forces)
      {
        VectorType lift;
        if constexpr (LA::distributed)
          lift.reinit(owned2, comm);
        else
          lift.reinit(enriched.n_dofs());
        for (const TieLine &line : lines)
          if (line.site == s.site && owned2.is_element(line.dof) &&
              s.direction[line.component] != 0)
            lift(line.dof) = s.direction[line.component];
        lift.compress(VectorOperation::insert);
        lifts.push_back(lift);
        values.push_back(s.tension);
      }
    // the indicators' goal: the sum, or the stitch 'Adaptivity/Goal' names
    if (const unsigned int goal = parameters.adaptivity.goal_stitch; goal != 0)
      {
        std::vector<double> weights(forces.size(), 0.0);
        for (unsigned int k = 0; k < forces.size(); ++k)
          weights[k] = forces[k].site == goal ? 1.0 : 0.0;
        if (std::find(weights.begin(), weights.end(), 1.0) == weights.end())
          throw InputError("parameter 'Adaptivity/Goal' = 'stitch " +
                           std::to_string(goal) +
                           "' names no stitch of this scene whose force is "
                           "measured");
        estimator->set_goal_weights(weights);
      }
    estimates = estimator->estimate(
      ghosted_solution(), constraints, relevant2, lifts, values);
    estimated_state = state;
    return estimates;
  }

#define SUTURE_INSTANTIATE(dim, LA)                                        \
  template const std::vector<GoalEstimate> &Solid<dim, LA>::stitch_errors( \
    const std::vector<StitchForce<dim>> &);
  SUTURE_INSTANTIATE(2, SerialAlgebra)
  SUTURE_INSTANTIATE(3, SerialAlgebra)
  SUTURE_INSTANTIATE(2, DistributedAlgebra)
  SUTURE_INSTANTIATE(3, DistributedAlgebra)
#undef SUTURE_INSTANTIATE
} // namespace Suture
