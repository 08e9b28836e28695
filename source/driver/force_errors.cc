// The stitch forces' error estimate of a run: the enriched space's
// constraints and lifts from the run's supports and ties.

#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>

#include <suture/adaptivity/degree_extrapolation.h>
#include <suture/assembly/loads.h>
#include <suture/driver/force_errors.h>
#include <suture/driver/run_quantities.h>
#include <suture/input/parameters.h>
#include <suture/stitches/stitch_set.h>

#include <algorithm>

namespace Suture
{
  using namespace dealii;

  template <int dim, class LA>
  ForceErrors<dim, LA>::ForceErrors(
    const RunView<dim, LA> &view,
    const typename ReactionErrorEstimator<dim, LA>::ContactFactory
      &make_contact)
    : view(view)
    , estimator(view.dof_handler(),
                view.material(),
                view.parameters().material.small_strain,
                view.parameters().linear_solver,
                view.loads() ? view.loads()->body_force() : nullptr,
                view.region_laws())
  {
    if (view.parameters().error_estimate.extrapolate(dim))
      further = std::make_unique<ReactionErrorEstimator<dim, LA>>(
        view.dof_handler(),
        view.material(),
        view.parameters().material.small_strain,
        view.parameters().linear_solver,
        view.loads() ? view.loads()->body_force() : nullptr,
        view.region_laws(),
        2);
    if (make_contact)
      {
        estimator.set_contact(make_contact);
        if (further)
          further->set_contact(make_contact);
      }
  }

  template <int dim, class LA>
  ForceErrors<dim, LA>::~ForceErrors() = default;

  template <int dim, class LA>
  const std::vector<GoalEstimate> &
  ForceErrors<dim, LA>::stitch_errors(
    const std::vector<StitchForce<dim>> &forces,
    const bool                           values)
  {
    const std::pair<unsigned int, unsigned int> state{
      view.counters().iterations(), view.dof_handler().n_dofs()};
    if (state != estimated_state || estimates.size() != forces.size() ||
        (values && !estimated_values))
      {
        TimerOutput::Scope t(view.timer(), "error estimate");
        set_goal(forces);
        // the probes' displacement components
        std::vector<typename ReactionErrorEstimator<dim, LA>::StateFunctional>
          functionals;
        if (view.parameters().error_estimate.probe_displacements)
          for (std::size_t k = 0;
               k < view.parameters().output.probe_points.size();
               ++k)
            for (unsigned int d = 0; d < dim; ++d)
              functionals.emplace_back(
                [this, k, d](const DoFHandler<dim> &dofs, const VectorType &u) {
                  return probe_displacement(view, k, u, &dofs)[d];
                });
        estimates        = estimate_on(estimator, forces, functionals, values);
        estimated_state  = state;
        estimated_values = values;
        if (values && further)
          {
            const std::vector<GoalEstimate> two =
              estimate_on(*further, forces, {}, true);
            // a fit through a value whose Newton did not settle amplifies
            // its error (measured: order 0.3 and 5 times the error)
            extrapolate_in_degree(
              estimates,
              two,
              view.dof_handler().get_fe().degree,
              estimator.cost().converged && further->cost().converged ?
                "" :
                "the enriched Newton one or two degrees higher did not "
                "converge");
          }
      }
    return estimates;
  }

  template <int dim, class LA>
  GoalEstimate
  ForceErrors<dim, LA>::sum_error() const
  {
    return sum_of(estimates);
  }

  template <int dim, class LA>
  std::vector<GoalEstimate>
  ForceErrors<dim, LA>::estimate_on(
    ReactionErrorEstimator<dim, LA>     &on,
    const std::vector<StitchForce<dim>> &forces,
    const std::vector<typename ReactionErrorEstimator<dim, LA>::StateFunctional>
              &functionals,
    const bool converge)
  {
    on.reinit();
    on.enable_contact(view.contact_active());
    const DoFHandler<dim> &enriched = on.enriched();
    // the ties on the enriched space; a rank reads both ends of each
    std::vector<TieLine> lines =
      view.stitches().ties_on(view.mapping(), enriched);
    IndexSet                        relevant;
    const AffineConstraints<double> constraints =
      enriched_constraints(on, lines, relevant);

    // the lift of a stitch's tension: its direction's components at its
    // ties' DoFs (as stitch_forces() sums them)
    const IndexSet         &owned = enriched.locally_owned_dofs();
    std::vector<VectorType> lifts;
    std::vector<double>     values;
    for (const StitchForce<dim> &s : forces)
      {
        VectorType lift;
        if constexpr (LA::distributed)
          lift.reinit(owned, enriched.get_communicator());
        else
          lift.reinit(enriched.n_dofs());
        for (const TieLine &line : lines)
          if (line.site == s.site && owned.is_element(line.dof) &&
              s.direction[line.component] != 0)
            lift(line.dof) = s.direction[line.component];
        lift.compress(VectorOperation::insert);
        lifts.push_back(lift);
        values.push_back(s.tension);
      }
    return on.estimate(view.ghosted_solution(),
                       constraints,
                       relevant,
                       lifts,
                       values,
                       nullptr,
                       functionals,
                       converge);
  }

  template <int dim, class LA>
  AffineConstraints<double>
  ForceErrors<dim, LA>::enriched_constraints(
    const ReactionErrorEstimator<dim, LA> &on,
    std::vector<TieLine>                  &lines,
    IndexSet                              &relevant) const
  {
    const DoFHandler<dim> &enriched = on.enriched();
    const auto            &load     = view.stitches().load();
    const double           t_end    = load.time(load.n_increments());
    relevant = DoFTools::extract_locally_relevant_dofs(enriched);
    for (const TieLine &line : lines)
      {
        relevant.add_index(line.dof);
        for (const auto &[j, w] : line.partners)
          relevant.add_index(j);
      }
    // and every DoF of the contact surfaces
    relevant.add_indices(on.contact_dofs());
    relevant.compress();

    // homogeneous: hanging nodes, supports, the inserted stitches' ties
    AffineConstraints<double> constraints;
    constraints.reinit(relevant);
    DoFTools::make_hanging_node_constraints(enriched, constraints);
    view.scene().add_supports(view.mapping(),
                              enriched,
                              view.boundary_names(),
                              view.loads(),
                              constraints);
    // a tie component a support holds at both ends is the support's (as
    // on the run's space)
    drop_held_ties(lines,
                   held_tie_dofs(lines,
                                 constraints,
                                 enriched.locally_owned_dofs(),
                                 enriched.get_communicator()),
                   view.stitches().faces().tolerance());
    add_tie_constraints(
      lines,
      [&](const TieLine &line) { return load.progress(line.site, t_end) > 0; },
      [](const TieLine &) { return 0.0; },
      constraints);
    constraints.close();
    return constraints;
  }

  template <int dim, class LA>
  void
  ForceErrors<dim, LA>::set_goal(const std::vector<StitchForce<dim>> &forces)
  {
    // the indicators' goal: the sum, or the stitch 'Adaptivity/Goal' names
    if (const unsigned int goal = view.parameters().adaptivity.goal_stitch;
        goal != 0)
      {
        std::vector<double> weights(forces.size(), 0.0);
        for (unsigned int k = 0; k < forces.size(); ++k)
          weights[k] = forces[k].site == goal ? 1.0 : 0.0;
        if (std::find(weights.begin(), weights.end(), 1.0) == weights.end())
          throw InputError("parameter 'Adaptivity/Goal' = 'stitch " +
                           std::to_string(goal) +
                           "' names no stitch of this scene whose force is "
                           "measured");
        estimator.set_goal_weights(weights);
      }
  }

  template <int dim, class LA>
  std::vector<std::pair<std::string, GoalEstimate>>
  ForceErrors<dim, LA>::functional_errors() const
  {
    std::vector<std::pair<std::string, GoalEstimate>> errors;
    const StateSummary &state = view.last_step().state;
    if (view.parameters().error_estimate.energy)
      {
        // of the whole section, as the table's energy: which it is without
        // dead loads, else the potential energy (error_estimate.h)
        // The value is the run's (its quadrature), and the estimate reaches
        // from it to the enriched step's value, which approximates the
        // enriched solution's: the quadratures' difference, of higher
        // order, is part of the run's error.
        GoalEstimate e          = estimator.energy();
        const double to_section = view.scene().mirrored() ? 2 : 1;
        const double run_value  = state.energy + state.load_potential;
        e.error += e.value - run_value;
        e.first_order_error += e.value - run_value;
        e.value = run_value;
        e.value *= to_section;
        e.error *= to_section;
        e.first_order_error *= to_section;
        errors.emplace_back(state.load_potential == 0 ? "energy" :
                                                        "potential_energy",
                            e);
      }
    const char *axis = "xyz";
    for (unsigned int j = 0; j < estimator.functionals().size(); ++j)
      errors.emplace_back("probe_" + std::to_string(j / dim + 1) + "_u" +
                            axis[j % dim],
                          estimator.functionals()[j]);
    return errors;
  }

  template <int dim, class LA>
  Vector<float>
  ForceErrors<dim, LA>::cell_indicators(const VectorType &u) const
  {
    TimerOutput::Scope t(view.timer(), "error estimate");
    return estimator.cell_indicators(u);
  }

  template <int dim, class LA>
  const EstimateCost &
  ForceErrors<dim, LA>::cost() const
  {
    return estimator.cost();
  }

  template <int dim, class LA>
  const EstimateCost *
  ForceErrors<dim, LA>::further_cost() const
  {
    return further && estimated_values ? &further->cost() : nullptr;
  }

  template class ForceErrors<2, SerialAlgebra>;
  template class ForceErrors<3, SerialAlgebra>;
  template class ForceErrors<2, DistributedAlgebra>;
  template class ForceErrors<3, DistributedAlgebra>;
} // namespace Suture
