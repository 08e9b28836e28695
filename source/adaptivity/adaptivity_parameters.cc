
#include <deal.II/base/utilities.h>

#include <suture/adaptivity/adaptivity_parameters.h>
#include <suture/input/parameter_checks.h>

#include <algorithm>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    void
    Adaptivity::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Adaptivity");
      {
        prm.declare_entry("Refinement",
                          "none",
                          Patterns::Selection(
                            "none|between_increments|final_state"),
                          "'between_increments': refine after every "
                          "converged increment and re-equilibrate on the new "
                          "mesh before going on; 'final_state': refine the "
                          "last state 'Cycles' times, re-equilibrating after "
                          "each.");
        prm.declare_entry("Indicator",
                          "kelly",
                          Patterns::Selection(
                            "kelly|stitch_weighted|goal_oriented"),
                          "'kelly': the jump of the displacement gradient "
                          "across faces; 'stitch_weighted': Kelly times "
                          "1 + 9 exp(-(r / s)^2), r the distance to the "
                          "nearest tied site, s the site spacing along y; "
                          "'goal_oriented': the dual-weighted residual of "
                          "the stitch-force sum, localised to the vertices "
                          "by the Q1 partition of unity (Richter & Wick, J. "
                          "Comput. Appl. Math. 279, 2015): the cells that "
                          "matter to the stitch forces (the bite ends, the "
                          "apex), whatever their stress jumps. It has the "
                          "conditions of 'Error estimate/Stitch forces'.");
        prm.declare_entry("Goal",
                          "sum",
                          Patterns::Anything(),
                          "What 'Indicator = goal_oriented' refines for: "
                          "'sum', the stitch-force sum, or 'stitch k', the "
                          "tension of stitch k alone (one of the inserted "
                          "sites): the cells that decide that one force.");
        prm.declare_entry("Refine fraction",
                          "0.3",
                          Patterns::Double(0, 1),
                          "Share of the estimated error whose cells are "
                          "refined (fixed fraction).");
        prm.declare_entry("Coarsen fraction",
                          "0",
                          Patterns::Double(0, 1),
                          "Share of the estimated error whose cells are "
                          "coarsened (never below the initial mesh).");
        prm.declare_entry("Max level",
                          "3",
                          Patterns::Integer(0, 20),
                          "No cell is refined beyond this many levels above "
                          "the initial mesh.");
        prm.declare_entry("Max cells",
                          "200000",
                          Patterns::Integer(1),
                          "No refinement once the mesh has this many cells.");
        prm.declare_entry("Cycles",
                          "2",
                          Patterns::Integer(1, 100),
                          "Refinement cycles of 'final_state'.");
        prm.declare_entry("Compare with a fresh solve",
                          "false",
                          Patterns::Bool(),
                          "After an adaptive run, solve the whole stitch "
                          "sequence again from the undeformed state on the "
                          "final mesh and print how far the transferred, "
                          "re-equilibrated state lies from it (displacement, "
                          "stitch tensions, residual). For hyperelastic laws "
                          "with every stitch fully closed they must agree to "
                          "solver tolerance.");
      }
      prm.leave_subsection();
    }

    void
    Adaptivity::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Adaptivity");
      {
        const std::string m    = prm.get("Refinement");
        mode                   = m == "none" ? AdaptiveRefinement::none :
                                 m == "between_increments" ?
                                               AdaptiveRefinement::between_increments :
                                               AdaptiveRefinement::final_state;
        const std::string i    = prm.get("Indicator");
        indicator              = i == "kelly" ? RefinementIndicator::kelly :
                                 i == "stitch_weighted" ?
                                                RefinementIndicator::stitch_weighted :
                                                RefinementIndicator::goal_oriented;
        refine_fraction        = prm.get_double("Refine fraction");
        coarsen_fraction       = prm.get_double("Coarsen fraction");
        max_level              = prm.get_integer("Max level");
        max_cells              = prm.get_integer("Max cells");
        cycles                 = prm.get_integer("Cycles");
        compare_fresh_solve    = prm.get_bool("Compare with a fresh solve");
        const std::string goal = Utilities::trim(prm.get("Goal"));
        goal_stitch            = 0;
        if (goal != "sum")
          {
            std::istringstream in(goal);
            std::string        word, rest;
            int                k = 0;
            if (!(in >> word >> k) || word != "stitch" || k < 1 || in >> rest)
              reject("Adaptivity",
                     "Goal",
                     "'" + goal + "'",
                     "must be 'sum' or 'stitch k', k a stitch site (1 = the "
                     "lowest)");
            goal_stitch = k;
          }
      }
      prm.leave_subsection();
    }

    void
    Adaptivity::validate(const bool                       adaptive_study,
                         const std::vector<unsigned int> &inserted,
                         const SolutionMode               solution_mode) const
    {
      if (goal_stitch != 0)
        {
          const std::string value =
            "'stitch " + std::to_string(goal_stitch) + "'";
          // a refinement study sets the refinement of its adaptive
          // discretisations itself
          if ((mode == AdaptiveRefinement::none && !adaptive_study) ||
              indicator != RefinementIndicator::goal_oriented)
            reject("Adaptivity",
                   "Goal",
                   value,
                   "is the goal of 'Indicator = goal_oriented' with a "
                   "'Refinement' (or an adaptive discretisation of a "
                   "'Refinement study'); set them, or leave 'Goal = sum'");
          std::vector<unsigned int> sites = inserted;
          std::sort(sites.begin(), sites.end());
          if (!std::binary_search(sites.begin(), sites.end(), goal_stitch))
            {
              std::ostringstream listed;
              for (unsigned int k = 0; k < sites.size(); ++k)
                listed << (k > 0 ? ", " : "") << sites[k];
              reject("Adaptivity",
                     "Goal",
                     value,
                     "names a stitch that is not inserted; the inserted "
                     "sites are " +
                       listed.str());
            }
        }
      if (mode != AdaptiveRefinement::none &&
          solution_mode != SolutionMode::newton)
        reject("Adaptivity",
               "Refinement",
               mode == AdaptiveRefinement::final_state ? "final_state" :
                                                         "between_increments",
               "needs 'Solver/Solution mode = newton' (the state is "
               "re-equilibrated on the new mesh)");
    }
  } // namespace Parameters
} // namespace Suture
