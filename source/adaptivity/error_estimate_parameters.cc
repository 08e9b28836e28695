
#include <suture/adaptivity/error_estimate_parameters.h>
#include <suture/input/parameter_checks.h>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    void
    ErrorEstimate::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Error estimate");
      {
        prm.declare_entry(
          "Stitch forces",
          "false",
          Patterns::Bool(),
          "Estimate the discretisation error of every stitch tension and of "
          "their sum at the final state (and at every sample of a study): a "
          "dual-weighted residual with the influence function of each "
          "stitch's reaction in the space one degree higher on the same "
          "mesh, one factorisation for all stitches. Printed beside each "
          "tension with the corrected value. It is reliable where the mesh "
          "resolves the bite ends and underestimates the error where it "
          "does not (doc/error_estimates.md).");
        prm.declare_entry(
          "Energy",
          "false",
          Patterns::Bool(),
          "Estimate the discretisation error of the energy at the final "
          "state (and at every sample of a study): the strain energy, with "
          "contact the penalty's too (the table's 'energy'), and with dead "
          "loads their potential (the potential energy, printed on a line "
          "of its own). Its change along the Newton step of the problem "
          "one degree higher on the same mesh, on the stitch forces' "
          "factorisation.");
        prm.declare_entry(
          "Probe displacements",
          "false",
          Patterns::Bool(),
          "Estimate the discretisation error of every displacement "
          "component at the 'Output/Probe points' at the final state, as "
          "'Energy' does the energy's.");
      }
      prm.leave_subsection();
    }

    void
    ErrorEstimate::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Error estimate");
      stitch_forces       = prm.get_bool("Stitch forces");
      energy              = prm.get_bool("Energy");
      probe_displacements = prm.get_bool("Probe displacements");
      prm.leave_subsection();
    }

    bool
    ErrorEstimate::needed(const Adaptivity &adaptivity) const
    {
      return stitch_forces || energy || probe_displacements ||
             (adaptivity.mode != AdaptiveRefinement::none &&
              adaptivity.indicator == RefinementIndicator::goal_oriented);
    }

    void
    ErrorEstimate::validate(const Adaptivity  &adaptivity,
                            const bool         probe_points,
                            const Formulation  formulation,
                            const SolutionMode solution_mode) const
    {
      if (!needed(adaptivity))
        return;
      if (probe_displacements && !probe_points)
        reject("Error estimate",
               "Probe displacements",
               "true",
               "needs at least one point in 'Output/Probe points'");
      // the entry that asked for the estimate
      const bool        asked = stitch_forces || energy || probe_displacements;
      const std::string section = asked ? "Error estimate" : "Adaptivity",
                        entry   = !asked        ? "Indicator" :
                                  stitch_forces ? "Stitch forces" :
                                  energy        ? "Energy" :
                                                  "Probe displacements",
                        value   = asked ? "true" : "goal_oriented";
      if (formulation == Formulation::mixed)
        reject(section,
               entry,
               value,
               "is available with 'Material/Formulation = displacement' "
               "only (the mixed formulation's pressure space depends on the "
               "degree, so its residual in the enriched space is not the "
               "primal one)");
      if (solution_mode != SolutionMode::newton)
        reject(section,
               entry,
               value,
               "needs 'Solver/Solution mode = newton': the estimate assumes "
               "an equilibrium state, which the incremental scheme does not "
               "reach");
    }
  } // namespace Parameters
} // namespace Suture
