// The Scene section: what the named groups of a mesh file are.

#include <deal.II/base/utilities.h>

#include <suture/parameter_checks.h>
#include <suture/parameters.h>

#include <regex>

namespace Suture
{
  namespace Parameters
  {
    using namespace dealii;

    void
    Scene::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Scene");
      {
        prm.declare_entry("Left wound face",
                          "left flank",
                          Patterns::Anything(),
                          "Generator = file: the name of the physical curve "
                          "that is the wound's left face, whose nodes the "
                          "stitches constrain.");
        prm.declare_entry("Right wound face",
                          "right flank",
                          Patterns::Anything(),
                          "Generator = file: the physical curve of the "
                          "wound's other face. The two faces are measured "
                          "from the ends where they are nearest each other "
                          "(the apex of a V).");
        prm.declare_entry("Supports",
                          "",
                          Patterns::Anything(),
                          "Generator = file: the held boundaries, as "
                          "'name: components; name: components', the "
                          "components held at zero among x, y, z or "
                          "'fixed' (all), e.g. 'bottom: fixed; left side: "
                          "x; right side: x' (the built-in V's supports). "
                          "A boundary not listed is traction free.");
        prm.declare_entry("Stitch points",
                          "",
                          Patterns::Anything(),
                          "Generator = file: each stitch's entry point on "
                          "the left face in the reference configuration, as "
                          "'x, y; x, y; ...' [m], one per site in the order "
                          "of their distance from the faces' meeting end; "
                          "the partner is the point at the same arc-length "
                          "fraction of the right face. Empty: at 'Stitches/"
                          "Site fractions'.");
      }
      prm.leave_subsection();
    }

    void
    Scene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Scene");
      {
        left_face  = Utilities::trim(prm.get("Left wound face"));
        right_face = Utilities::trim(prm.get("Right wound face"));
        supports.clear();
        const std::string all_supports = prm.get("Supports");
        for (const std::string &item :
             Utilities::split_string_list(all_supports, ';'))
          {
            const auto colon = item.rfind(':');
            if (colon == std::string::npos)
              reject("Scene",
                     "Supports",
                     "'" + all_supports + "'",
                     "'" + item +
                       "' is not 'name: components' (e.g. 'bottom: "
                       "fixed; left side: x')");
            Support s;
            s.group                = Utilities::trim(item.substr(0, colon));
            const std::string what = item.substr(colon + 1);
            for (const std::string &c : Utilities::split_string_list(
                   std::regex_replace(what, std::regex("[,\\s]+"), " "), ' '))
              {
                if (c.empty())
                  continue;
                if (c == "x" || c == "y" || c == "z")
                  s.component[c[0] - 'x'] = true;
                else if (c == "fixed")
                  s.component[0] = s.component[1] = s.component[2] = s.fixed =
                    true;
                else
                  reject("Scene",
                         "Supports",
                         "'" + all_supports + "'",
                         "'" + c + "' in '" + item +
                           "' is no component: use x, y, z or fixed");
              }
            if (s.group.empty() ||
                !(s.component[0] || s.component[1] || s.component[2]))
              reject("Scene",
                     "Supports",
                     "'" + all_supports + "'",
                     "'" + item +
                       "' needs a group name and at least one component");
            supports.push_back(s);
          }
        stitch_points.clear();
        const std::string points = prm.get("Stitch points");
        for (const std::string &item :
             Utilities::split_string_list(points, ';'))
          {
            const std::vector<std::string> xy =
              Utilities::split_string_list(item, ',');
            try
              {
                if (xy.size() != 2)
                  throw std::invalid_argument(item);
                stitch_points.emplace_back(Utilities::string_to_double(xy[0]),
                                           Utilities::string_to_double(xy[1]));
              }
            catch (...)
              {
                reject("Scene",
                       "Stitch points",
                       "'" + points + "'",
                       "'" + item + "' is not a point 'x, y' [m]");
              }
          }
      }
      prm.leave_subsection();
    }

    void
    Scene::validate(const AllParameters &all) const
    {
      if (all.mesh.generator != MeshGenerator::file)
        return;
      if (left_face.empty() || left_face == right_face)
        reject("Scene",
               "Left wound face",
               "'" + left_face + "'",
               "must name a physical curve of the mesh file, other than "
               "'Right wound face' = '" +
                 right_face + "'");
      if (right_face.empty())
        reject("Scene",
               "Right wound face",
               "''",
               "must name a physical curve of the mesh file");
      if (supports.empty())
        reject("Scene",
               "Supports",
               "''",
               "a scene read from a file needs its supports, e.g. 'bottom: "
               "fixed' (a body held nowhere moves freely)");
      for (const Support &s : supports)
        {
          if (s.group == left_face || s.group == right_face)
            reject("Scene",
                   "Supports",
                   "'" + s.group + "'",
                   "is a wound face, which the stitches move");
          if (s.component[2] && !s.fixed && all.geometry.dimension == 2)
            reject("Scene",
                   "Supports",
                   "'" + s.group + ": z'",
                   "holds z, which a 2D scene does not have");
        }
      if (!stitch_points.empty())
        {
          if (!all.stitches.site_fractions.empty())
            reject("Scene",
                   "Stitch points",
                   "'" + to_string(stitch_points[0].first) + ", " +
                     to_string(stitch_points[0].second) + "; ...'",
                   "and 'Stitches/Site fractions' both place the sites; "
                   "give one of them");
          if (stitch_points.size() != all.stitches.n_sites)
            reject("Scene",
                   "Stitch points",
                   to_string(stitch_points.size()) + " points",
                   "must give one point per site: 'Stitches/Number of "
                   "sites' = " +
                     to_string(all.stitches.n_sites));
        }
    }
  } // namespace Parameters
} // namespace Suture
