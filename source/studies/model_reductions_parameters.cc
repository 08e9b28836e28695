
#include <deal.II/base/utilities.h>

#include <suture/input/parameter_checks.h>
#include <suture/studies/model_reductions_parameters.h>

#include <algorithm>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    void
    ModelReductions::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Model reductions");
      {
        prm.declare_entry(
          "Reductions",
          "",
          Patterns::MultipleSelection("small_strain|half_domain|incremental"),
          "Cheaper models to compare with the full one (Newton, finite "
          "strain) on this scene: 'small_strain' (linear elasticity, "
          "'Material/Kinematics = small_strain'), 'half_domain' (the left "
          "half with a symmetry condition, 'Geometry/Domain = left_half'; "
          "reported not applicable when the scene is not mirror-symmetric), "
          "'incremental' (the seed paper's scheme without equilibrium "
          "iterations, with as many increments as Newton needs linear "
          "solves: equal cost). Empty: a single run. Runs go to <Directory>/<Run name>/<full, ...>/ and "
          "the comparison to model_reductions.txt there.");
        prm.declare_entry("Tolerance",
                          "0.05",
                          Patterns::Double(0.0, 1.0),
                          "A reduction is adequate for the scene when its "
                          "error on every stitch tension (relative to the "
                          "largest), on their sum and on the strain energy "
                          "(relative) is at most this.");
      }
      prm.leave_subsection();
    }

    void
    ModelReductions::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Model reductions");
      {
        reductions = Utilities::split_string_list(prm.get("Reductions"));
        reductions.erase(std::remove(reductions.begin(), reductions.end(), ""),
                         reductions.end());
        tolerance = prm.get_double("Tolerance");
      }
      prm.leave_subsection();
    }

    void
    ModelReductions::validate(const SolutionMode       solution_mode,
                              const bool               small_strain,
                              const AdaptiveRefinement adaptivity,
                              const ContactMode        contact) const
    {
      if (!reductions.empty())
        {
          const std::string first = "'" + reductions[0] + "'";
          if (solution_mode != SolutionMode::newton || small_strain ||
              adaptivity != AdaptiveRefinement::none)
            reject("Model reductions",
                   "Reductions",
                   first,
                   "are compared with the full model: set 'Solver/Solution "
                   "mode = newton', 'Material/Kinematics = finite_strain' "
                   "and 'Adaptivity/Refinement = none'");
          for (const std::string &r : reductions)
            if (contact != ContactMode::off && r == "incremental")
              reject("Model reductions",
                     "Reductions",
                     "'" + r + "'",
                     "has no contact between the wound faces (the "
                     "incremental scheme has no Newton iterations); with "
                     "'Contact/Mode' on or auto compare small_strain and "
                     "half_domain only");
        }
    }
  } // namespace Parameters
} // namespace Suture
