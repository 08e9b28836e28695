
#include <deal.II/base/utilities.h>

#include <suture/input/parameter_checks.h>
#include <suture/studies/refinement_study_parameters.h>

#include <algorithm>
#include <regex>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    std::string
    Discretisation::label() const
    {
      return "q" + std::to_string(degree) +
             (refinement == StudyRefinement::uniform ? "_uniform" :
                                                       "_adaptive");
    }

    Discretisation
    Discretisation::parse(const std::string &spec, const std::string &entry)
    {
      const std::string allowed =
        "write 'Q<degree> uniform <first>..<last>' or 'Q<degree> adaptive "
        "<level> cycles <n>', e.g. 'Q1 uniform 0..3' or 'Q2 adaptive 0 "
        "cycles 4' (degree 1..4, levels 0..8, cycles 1..12)";
      const auto       slash   = entry.find('/');
      const auto       section = entry.substr(0, slash);
      const auto       name    = entry.substr(slash + 1);
      std::smatch      m;
      const auto       quoted = "'" + spec + "'";
      const std::regex uniform(
        R"(\s*[Qq]([1-4])\s+uniform\s+([0-9]+)\s*\.\.\s*([0-9]+)\s*)");
      const std::regex adaptive(
        R"(\s*[Qq]([1-4])\s+adaptive\s+([0-9]+)\s+cycles\s+([0-9]+)\s*)");
      Discretisation d;
      if (spec.size() > 200)
        reject(section,
               name,
               "a text of " + std::to_string(spec.size()) + " characters",
               allowed);
      if (std::regex_match(spec, m, uniform))
        {
          d.refinement  = StudyRefinement::uniform;
          d.first_level = std::stoi(m[2]);
          d.last_level  = std::stoi(m[3]);
          d.cycles      = 0;
          if (d.last_level < d.first_level || d.last_level > 8)
            reject(section,
                   name,
                   quoted,
                   "the levels must satisfy first <= last <= 8");
        }
      else if (std::regex_match(spec, m, adaptive))
        {
          d.refinement  = StudyRefinement::adaptive;
          d.first_level = std::stoi(m[2]);
          d.last_level  = d.first_level;
          d.cycles      = std::stoi(m[3]);
          if (d.first_level > 8 || d.cycles < 1 || d.cycles > 12)
            reject(section, name, quoted, allowed);
        }
      else
        reject(section, name, quoted, allowed);
      d.degree = std::stoi(m[1]);
      return d;
    }

    bool
    RefinementStudy::adaptive() const
    {
      return std::any_of(discretisations.begin(),
                         discretisations.end(),
                         [](const Discretisation &d) {
                           return d.refinement == StudyRefinement::adaptive;
                         });
    }

    void
    RefinementStudy::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Refinement study");
      {
        prm.declare_entry(
          "Discretisations",
          "",
          Patterns::Anything(),
          "Discretisations to compare, separated by ';': 'Q<degree> uniform "
          "<first>..<last>' runs the scene once per level of 'Mesh/Global "
          "refinements'; 'Q<degree> adaptive <level> cycles <n>' runs it at "
          "that level and then refines the final state n times (indicator, "
          "fractions and limits from the Adaptivity section), each cycle a "
          "run of the study. Empty: no study. Runs go to <Directory>/<Run "
          "name>/<q2_uniform_3 ...>/, the table to refinement_study.csv and "
          "the report to refinement_study.txt there.");
        prm.declare_entry("Reference degree",
                          "0",
                          Patterns::Integer(0, 4),
                          "The reference values are extrapolated from the "
                          "uniform discretisation of this degree (0: the "
                          "highest degree among the uniform ones).");
        prm.declare_entry("Richardson levels",
                          "3",
                          Patterns::Integer(3, 9),
                          "How many of the reference's finest levels the "
                          "extrapolation Q(h) = Q* + C h^p is fitted to.");
        prm.declare_entry("Surface points",
                          "0.025, 0.04",
                          Patterns::List(Patterns::Double(), 0, 20),
                          "x of the points on the top surface whose "
                          "displacement is a quantity of interest [m]. The "
                          "built-in V's top surface y = H: not sampled on a "
                          "scene read from 'Mesh/Mesh file'.");
        prm.declare_entry("Stress exclusion radius",
                          "0.002",
                          Patterns::Double(0.0, 10.0),
                          "The largest first principal Cauchy stress is "
                          "taken over the quadrature points farther than "
                          "this from the notch apex and from every tied "
                          "stitch site, where the stress is singular [m].");
        prm.declare_entry("Error tolerances",
                          "0.01, 0.001",
                          Patterns::List(Patterns::Double(0.0, 1.0), 1, 10),
                          "Relative errors of the stitch-force sum for which "
                          "the report names the cheapest discretisation.");
      }
      prm.leave_subsection();
    }

    void
    RefinementStudy::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Refinement study");
      {
        discretisations.clear();
        for (const std::string &spec :
             Utilities::split_string_list(prm.get("Discretisations"), ';'))
          if (!spec.empty())
            discretisations.push_back(
              Discretisation::parse(spec, "Refinement study/Discretisations"));
        reference_degree  = prm.get_integer("Reference degree");
        richardson_levels = prm.get_integer("Richardson levels");
        surface_points    = Utilities::string_to_double(
          Utilities::split_string_list(prm.get("Surface points")));
        exclusion_radius = prm.get_double("Stress exclusion radius");
        tolerances       = Utilities::string_to_double(
          Utilities::split_string_list(prm.get("Error tolerances")));
      }
      prm.leave_subsection();
    }

    void
    RefinementStudy::validate(const Geometry          &geometry,
                              const bool               file_scene,
                              const SolutionMode       solution_mode,
                              const AdaptiveRefinement adaptivity,
                              const bool               model_reductions) const
    {
      const RefinementStudy &rs = *this;
      const Geometry        &g  = geometry;
      const double wl = g.left_half_width(), wr = g.right_half_width();
      if (!rs.discretisations.empty())
        {
          const std::string spec = "'" + rs.discretisations[0].label() + "'";
          if (solution_mode != SolutionMode::newton)
            reject("Refinement study",
                   "Discretisations",
                   spec,
                   "needs 'Solver/Solution mode = newton' (a study compares "
                   "converged equilibria)");
          if (adaptivity != AdaptiveRefinement::none)
            reject("Adaptivity",
                   "Refinement",
                   adaptivity == AdaptiveRefinement::final_state ?
                     "final_state" :
                     "between_increments",
                   "must be none in a refinement study: the study sets it "
                   "per discretisation");
          unsigned int best = 0, levels = 0;
          for (const Discretisation &d : rs.discretisations)
            if (d.refinement == StudyRefinement::uniform &&
                (rs.reference_degree == 0 ? d.degree >= best :
                                            d.degree == rs.reference_degree))
              {
                best   = d.degree;
                levels = d.last_level - d.first_level + 1;
              }
          if (best == 0)
            reject("Refinement study",
                   "Reference degree",
                   to_string(rs.reference_degree),
                   "no uniform discretisation of " +
                     std::string(rs.reference_degree == 0 ? "any degree" :
                                                            "this degree") +
                     " is listed in 'Discretisations' to extrapolate the "
                     "reference from");
          if (levels < rs.richardson_levels)
            reject("Refinement study",
                   "Discretisations",
                   "'Q" + to_string(best) + " uniform' with " +
                     to_string(levels) + " levels",
                   "the reference discretisation needs at least 'Richardson "
                   "levels' = " +
                     to_string(rs.richardson_levels) + " levels");
        }
      // both kinds of study sample the surface points
      if ((!rs.discretisations.empty() || model_reductions) && !file_scene)
        for (const double x : rs.surface_points)
          if (!(x >= 0 && x <= g.length) ||
              (x > g.wound_centre - wl && x < g.wound_centre + wr))
            reject("Refinement study",
                   "Surface points",
                   to_string(x),
                   "must lie on the top surface: in [0, Length] outside "
                   "the opening (" +
                     to_string(g.wound_centre - wl) + ", " +
                     to_string(g.wound_centre + wr) + ")");
    }
  } // namespace Parameters
} // namespace Suture
