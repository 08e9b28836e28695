#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>

#include <suture/driver/solid.h>
#include <suture/input/parameters.h>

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
    // the probes' displacement components
    std::vector<typename ReactionErrorEstimator<dim, LA>::StateFunctional>
      functionals;
    if (parameters.error_estimate.probe_displacements)
      for (std::size_t k = 0; k < parameters.output.probe_points.size(); ++k)
        for (unsigned int d = 0; d < dim; ++d)
          functionals.emplace_back(
            [this, k, d](const DoFHandler<dim> &dofs, const VectorType &u) {
              return probe_displacement(k, u, &dofs)[d];
            });
    estimates       = estimator->estimate(ghosted_solution(),
                                    constraints,
                                    relevant2,
                                    lifts,
                                    values,
                                    nullptr,
                                    functionals);
    estimated_state = state;
    return estimates;
  }

  template <int dim, class LA>
  std::vector<std::pair<std::string, GoalEstimate>>
  Solid<dim, LA>::functional_errors() const
  {
    Assert(estimator != nullptr, ExcInternalError());
    std::vector<std::pair<std::string, GoalEstimate>> errors;
    if (parameters.error_estimate.energy)
      {
        // of the whole section, as the table's energy: which it is without
        // dead loads, else the potential energy (error_estimate.h)
        // The value is the run's (its quadrature), and the estimate reaches
        // from it to the enriched step's value, which approximates the
        // enriched solution's: the quadratures' difference, of higher
        // order, is part of the run's error.
        GoalEstimate e          = estimator->energy();
        const double to_section = half_domain ? 2 : 1;
        const double run_value =
          last_step.state.energy + last_step.state.load_potential;
        e.error += e.value - run_value;
        e.first_order_error += e.value - run_value;
        e.value = run_value;
        e.value *= to_section;
        e.error *= to_section;
        e.first_order_error *= to_section;
        errors.emplace_back(last_step.state.load_potential == 0 ?
                              "energy" :
                              "potential_energy",
                            e);
      }
    const char *axis = "xyz";
    for (unsigned int j = 0; j < estimator->functionals().size(); ++j)
      errors.emplace_back("probe_" + std::to_string(j / dim + 1) + "_u" +
                            axis[j % dim],
                          estimator->functionals()[j]);
    return errors;
  }

#define SUTURE_INSTANTIATE(dim, LA)                                        \
  template const std::vector<GoalEstimate> &Solid<dim, LA>::stitch_errors( \
    const std::vector<StitchForce<dim>> &);                                \
  template std::vector<std::pair<std::string, GoalEstimate>>               \
  Solid<dim, LA>::functional_errors() const;
  SUTURE_INSTANTIATE(2, SerialAlgebra)
  SUTURE_INSTANTIATE(3, SerialAlgebra)
  SUTURE_INSTANTIATE(2, DistributedAlgebra)
  SUTURE_INSTANTIATE(3, DistributedAlgebra)
#undef SUTURE_INSTANTIATE
} // namespace Suture
