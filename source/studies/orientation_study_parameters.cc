
#include <deal.II/base/utilities.h>

#include <suture/input/parameter_checks.h>
#include <suture/studies/orientation_study_parameters.h>

#include <algorithm>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    void
    OrientationStudy::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Orientation study");
      {
        prm.declare_entry(
          "Angles",
          "",
          Patterns::List(Patterns::Double(-180.0, 180.0), 0, 37),
          "The angles of the fibres to the wound's long axis to compare "
          "[degrees], e.g. '0, 15, 30, 45, 60, 75, 90'. Each run turns "
          "every fibre family of 'Constitutive law = gasser_ogden_holzapfel' "
          "to 'Wound axis' + angle + its 'Material/Fibre angles' value (so "
          "'Fibre angles = 59, -59' gives two families at +-59 degrees "
          "about the direction the angle names). Empty: a single run. Each "
          "angle runs into <Directory>/<Run name>/angle_<angle>/, and "
          "<Directory>/<Run name>/orientation_study.txt (and .csv) compares "
          "them.");
        prm.declare_entry("Wound axis",
                          "0",
                          Patterns::Double(-360.0, 360.0),
                          "The wound's long axis as an angle in the fibre "
                          "plane, measured as 'Material/Fibre angles' are "
                          "[degrees]: 0 for a wound along x in the x-y "
                          "plane; 90 for the built-in V in 2D with 'Fibre "
                          "plane normal = 0, 1, 0' (the V runs along z).");
        prm.declare_entry("Skin surface",
                          "",
                          Patterns::Anything(),
                          "The boundary whose displacement along 'Material/"
                          "Fibre plane normal' is the surface profile: "
                          "'top' for the built-in V's top surface, a "
                          "physical name of a file scene's mesh (e.g. 'top' "
                          "of parameters/elliptical_excision.geo), or empty "
                          "for none. A file scene's mesh must have the "
                          "name.");
        prm.declare_entry("Stress exclusion radius",
                          "0.002",
                          Patterns::Double(0.0, 10.0),
                          "The largest first principal Cauchy stress is "
                          "taken over the quadrature points farther than "
                          "this from the notch apex and from every tied "
                          "stitch site, where the stress is singular [m].");
      }
      prm.leave_subsection();
    }

    void
    OrientationStudy::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Orientation study");
      {
        angles.clear();
        for (const std::string &a :
             Utilities::split_string_list(prm.get("Angles")))
          angles.push_back(Utilities::string_to_double(a));
        wound_axis       = prm.get_double("Wound axis");
        skin_surface     = prm.get("Skin surface");
        exclusion_radius = prm.get_double("Stress exclusion radius");
      }
      prm.leave_subsection();
    }

    void
    OrientationStudy::validate(const bool                        file_scene,
                               const SolutionMode                solution_mode,
                               const ConstitutiveLaw             law,
                               const std::vector<Scene::Region> &regions) const
    {
      if (!skin_surface.empty() && skin_surface != "top" && !file_scene)
        reject("Orientation study",
               "Skin surface",
               "'" + skin_surface + "'",
               "names a boundary of a mesh file; the built-in V's is 'top' "
               "(or empty for none)");
      if (angles.empty())
        return;
      const auto refuse = [&](const std::string &why) {
        reject("Orientation study", "Angles", to_string(angles[0]), why);
      };
      if (solution_mode != SolutionMode::newton)
        refuse("needs 'Solver/Solution mode = newton' (a study compares "
               "converged equilibria)");
      const auto fibres = ConstitutiveLaw::gasser_ogden_holzapfel;
      bool       any    = law == fibres;
      for (const auto &r : regions)
        {
          any = any || r.law == fibres;
          if (r.law == fibres && !r.fibre_angles.empty())
            reject("Scene",
                   "Regions",
                   "'" + r.group + ": ...'",
                   "gives fibre angles of its own, which an orientation "
                   "study cannot turn; leave them out so that the region "
                   "takes the Material section's 'Fibre angles'");
        }
      if (!any)
        refuse("needs fibres to turn: 'Material/Constitutive law = "
               "gasser_ogden_holzapfel' or a region with that law");
      std::vector<double> sorted = angles;
      std::sort(sorted.begin(), sorted.end());
      if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
        refuse("lists an angle twice; each angle may be run once only");
    }
  } // namespace Parameters
} // namespace Suture
