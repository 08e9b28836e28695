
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
          "tension with the corrected value. On its own it is reliable "
          "where the mesh resolves the bite ends and underestimates the "
          "error where it does not; 'Extrapolation in degree' corrects "
          "that (doc/error_estimates.md).");
        prm.declare_entry(
          "Extrapolation in degree",
          "auto",
          Patterns::Selection("auto|true|false"),
          "Extrapolate the stitch forces' estimate to the limit of the "
          "degree: a second influence function two degrees higher on the "
          "same mesh, and the fit Q = Q* + C q^-g in the degree q through "
          "the run's value and the two estimated ones (extrapolation in p, "
          "Szabo & Babuska, Finite Element Analysis, 1991). Each stitch is "
          "fitted at the sum's order g. One degree higher captures only "
          "part of the error of a "
          "mesh that does not resolve the bite ends (about half on the "
          "contact scene's graded mesh), the extrapolation nearly all of "
          "it. 'auto': in 2D, except in the runs of a refinement study "
          "(whose reference is the limit of its runs); in 3D the space two "
          "degrees higher has 8 times the DoFs of Q2. Where the three "
          "values do not converge "
          "regularly the estimate stays the one-degree one, and the run "
          "says so.");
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
      stitch_forces               = prm.get_bool("Stitch forces");
      energy                      = prm.get_bool("Energy");
      probe_displacements         = prm.get_bool("Probe displacements");
      const std::string in_degree = prm.get("Extrapolation in degree");
      extrapolation               = in_degree == "auto" ? InDegree::automatic :
                                    in_degree == "true" ? InDegree::on :
                                                          InDegree::off;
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
