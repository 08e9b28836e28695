// The Scene section: what the named groups of a mesh file are.

#include <deal.II/base/function_parser.h>
#include <deal.II/base/utilities.h>
#include <deal.II/lac/vector.h>

#include <suture/input/parameter_checks.h>
#include <suture/input/parameters.h>
#include <suture/mesh/scene_parameters.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>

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
                          "(3D: surface) that is the wound's left face, "
                          "whose nodes the stitches constrain; for several "
                          "wounds, one name per wound, as 'a; b'. Each "
                          "wound gets the Stitches section's sites, "
                          "numbered wound by wound (wound 2's first site "
                          "is n + 1 for n 'Number of sites'), and its "
                          "stitches are tied after the previous wound's, in "
                          "the order of 'Insertion order'. In 3D the "
                          "faces are walls through the skin from its "
                          "surface z = 0 down; their edges on z = 0 place "
                          "the sites, and a stitch ties the wall's nodes "
                          "within its bite through the whole depth of the "
                          "face.");
        prm.declare_entry("Right wound face",
                          "right flank",
                          Patterns::Anything(),
                          "Generator = file: the physical curve of the "
                          "wound's other face (one per wound, in the order "
                          "of 'Left wound face'). The two faces are measured "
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
                          "'x, y; x, y; ...' [m] (3D: on the skin surface "
                          "z = 0), one per site in the order "
                          "of their distance from the faces' meeting end; "
                          "the partner is the point at the same arc-length "
                          "fraction of the right face; for several wounds "
                          "wound by wound, each on its wound's left face. "
                          "Empty: at 'Stitches/Site fractions'.");
        prm.declare_entry("Partner points",
                          "",
                          Patterns::Anything(),
                          "Generator = file: each stitch's exit point on "
                          "the right face in the reference configuration, "
                          "as 'x, y; x, y; ...' [m] (3D: on z = 0), one per "
                          "site in the sites' order (wound by wound), so "
                          "that a stitch may cross the wound obliquely. A "
                          "bite's nodes then tie to the points as far along "
                          "the right face from the exit point as they are "
                          "along the left face from the entry point (scaled "
                          "by the faces' lengths). Empty: the point at the "
                          "entry point's arc-length fraction.");
        prm.declare_entry(
          "Prescribed displacements",
          "",
          Patterns::Anything(),
          "Generator = file: displacement components that follow an "
          "expression, as 'name: component = expression; ...', e.g. 'right "
          "side: x = 0.002 * lambda' [m]. The expression is one of x, y "
          "(z), the reference position [m], and lambda, the load factor "
          "('Load curve'), in muparser's syntax. A component both held by "
          "'Supports' and prescribed here is refused.");
        prm.declare_entry(
          "Tractions",
          "",
          Patterns::Anything(),
          "Generator = file: dead loads per reference area [Pa], as 'name: "
          "t_x, t_y(, t_z); ...', each component an expression of x, y (z) "
          "and lambda, e.g. 'top: 0, 1e3 * lambda'. A dead load keeps its "
          "direction and its size per reference area as the body deforms "
          "(a nominal traction).");
        prm.declare_entry(
          "Pressures",
          "",
          Patterns::Anything(),
          "Generator = file: follower pressures [Pa], as 'name: expression; "
          "...', each an expression of x, y (z) and lambda, e.g. 'inner: "
          "1e3 * lambda'. A pressure acts on the deformed boundary against "
          "its outward normal (positive pushes into the tissue), per "
          "deformed area. Its tangent is not symmetric: the linear systems "
          "are solved by LU (UMFPACK, or KLU on several ranks).");
        prm.declare_entry("Body force",
                          "",
                          Patterns::Anything(),
                          "Generator = file: a force per reference volume "
                          "[N/m^3], 'b_x, b_y(, b_z)', each an expression "
                          "of x, y (z) and lambda, e.g. '0, -1100 * 9.81 * "
                          "lambda' (gravity). Empty: none.");
        prm.declare_entry(
          "Load curve",
          "0 0; 1 1",
          Patterns::Anything(),
          "The load factor lambda of the prescribed quantities over the "
          "run's load parameter, as 'load factor; load factor; ...' with "
          "the loads increasing: piecewise linear between the points, the "
          "first value before the first point and the last beyond the last. "
          "The load parameter runs from 0 to 1 over the 'Load increments' "
          "and then (or from 0 if there are none) by 1 per stitch, as "
          "printed. The default ramps the loads up over the loading phase "
          "(or the first stitch) and holds them.");
        prm.declare_entry(
          "Regions",
          "",
          Patterns::Anything(),
          "Generator = file: tissue regions with a law of their own, as "
          "'name: law E nu; ...' with name a physical surface (3D: "
          "volume) of the mesh file, law one of st_venant_kirchhoff, neo_hookean, "
          "neo_hookean_decoupled, demiray (which "
          "takes its stiffening exponent b after nu), gasser_ogden_holzapfel "
          "(the Material section's 'Fibre k1', 'Fibre k2' and 'Fibre "
          "dispersion'; its own one or two fibre angles in degrees after "
          "nu, or the Material section's 'Fibre angles'), E [Pa] and nu, "
          "e.g. "
          "'scar: neo_hookean 5e6 0.45'. The cells of other surfaces have "
          "the Material section's law. The plane model and the kinematics "
          "are the Material section's.");
        prm.declare_entry("Load increments",
                          "0",
                          Patterns::Integer(0, 1000),
                          "Increments of a loading phase before the first "
                          "stitch (e.g. a pre-tension that opens the wound), "
                          "over the load parameter 0..1; 0: the stitches "
                          "start at once.");
      }
      prm.leave_subsection();
    }

    namespace
    {
      /** @p text split at @p separator outside parentheses, each piece
       * trimmed, empty pieces dropped. */
      std::vector<std::string>
      split_outside_parentheses(const std::string &text, const char separator)
      {
        std::vector<std::string> pieces(1);
        int                      depth = 0;
        for (const char c : text)
          {
            depth += (c == '(') - (c == ')');
            if (c == separator && depth == 0)
              pieces.emplace_back();
            else
              pieces.back() += c;
          }
        std::vector<std::string> kept;
        for (const std::string &piece : pieces)
          if (!Utilities::trim(piece).empty())
            kept.push_back(Utilities::trim(piece));
        return kept;
      }

      /** 'name: rest' of an entry's item: the name and the rest, trimmed;
       * rejects an item without a name. */
      std::pair<std::string, std::string>
      named_item(const std::string &entry,
                 const std::string &value,
                 const std::string &item,
                 const std::string &form)
      {
        const auto colon = item.find(':');
        if (colon == std::string::npos ||
            Utilities::trim(item.substr(0, colon)).empty())
          reject("Scene",
                 entry,
                 "'" + value + "'",
                 "'" + item + "' is not '" + form + "'");
        return {Utilities::trim(item.substr(0, colon)),
                Utilities::trim(item.substr(colon + 1))};
      }
    } // namespace

    void
    Scene::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Scene");
      {
        left_faces =
          Utilities::split_string_list(prm.get("Left wound face"), ';');
        right_faces =
          Utilities::split_string_list(prm.get("Right wound face"), ';');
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
            for (const std::string &c :
                 Utilities::split_string_list(squeeze(what, ", \t\n\r\f\v"),
                                              ' '))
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
        const auto read_points = [&](const std::string &entry) {
          std::vector<std::pair<double, double>> out;
          const std::string                      points = prm.get(entry);
          for (const std::string &item :
               Utilities::split_string_list(points, ';'))
            {
              const std::vector<std::string> xy =
                Utilities::split_string_list(item, ',');
              try
                {
                  if (xy.size() != 2)
                    throw std::invalid_argument(item);
                  out.emplace_back(Utilities::string_to_double(xy[0]),
                                   Utilities::string_to_double(xy[1]));
                }
              catch (...)
                {
                  reject("Scene",
                         entry,
                         "'" + points + "'",
                         "'" + item + "' is not a point 'x, y' [m]");
                }
            }
          return out;
        };
        stitch_points  = read_points("Stitch points");
        partner_points = read_points("Partner points");
        prescribed.clear();
        const std::string all_prescribed = prm.get("Prescribed displacements");
        for (const std::string &item :
             split_outside_parentheses(all_prescribed, ';'))
          {
            const auto [group, rest] =
              named_item("Prescribed displacements",
                         all_prescribed,
                         item,
                         "name: component = expression");
            const auto        equals = rest.find('=');
            const std::string c =
              Utilities::trim(rest.substr(0, std::min(equals, rest.size())));
            if (equals == std::string::npos ||
                !(c == "x" || c == "y" || c == "z") ||
                Utilities::trim(rest.substr(equals + 1)).empty())
              reject("Scene",
                     "Prescribed displacements",
                     "'" + all_prescribed + "'",
                     "'" + item +
                       "' is not 'name: component = expression' with a "
                       "component x, y or z");
            prescribed.push_back({group,
                                  static_cast<unsigned int>(c[0] - 'x'),
                                  Utilities::trim(rest.substr(equals + 1))});
          }
        tractions.clear();
        const std::string all_tractions = prm.get("Tractions");
        for (const std::string &item :
             split_outside_parentheses(all_tractions, ';'))
          {
            const auto [group, rest] = named_item("Tractions",
                                                  all_tractions,
                                                  item,
                                                  "name: t_x, t_y(, t_z)");
            tractions.push_back({group, split_outside_parentheses(rest, ',')});
          }
        pressures.clear();
        const std::string all_pressures = prm.get("Pressures");
        for (const std::string &item :
             split_outside_parentheses(all_pressures, ';'))
          {
            const auto [group, rest] =
              named_item("Pressures", all_pressures, item, "name: expression");
            pressures.push_back({group, rest});
          }
        body_force = split_outside_parentheses(prm.get("Body force"), ',');
        load_curve.clear();
        const std::string curve = prm.get("Load curve");
        for (const std::string &item : Utilities::split_string_list(curve, ';'))
          {
            const std::vector<std::string> pair =
              Utilities::split_string_list(squeeze(item, ", \t\n\r\f\v"), ' ');
            try
              {
                if (pair.size() != 2)
                  throw std::invalid_argument(item);
                load_curve.emplace_back(Utilities::string_to_double(pair[0]),
                                        Utilities::string_to_double(pair[1]));
              }
            catch (...)
              {
                reject("Scene",
                       "Load curve",
                       "'" + curve + "'",
                       "'" + item + "' is not a point 'load factor'");
              }
          }
        load_increments = prm.get_integer("Load increments");
        regions.clear();
        const std::string all_regions = prm.get("Regions");
        for (const std::string &item :
             Utilities::split_string_list(all_regions, ';'))
          {
            const auto [group, rest] =
              named_item("Regions", all_regions, item, "name: law E nu");
            const std::vector<std::string> words =
              Utilities::split_string_list(squeeze(rest, ", \t\n\r\f\v"), ' ');
            Region r;
            r.group = group;
            try
              {
                if (words.size() < 3)
                  throw std::invalid_argument(item);
                r.law            = words[0] == "st_venant_kirchhoff" ?
                                     ConstitutiveLaw::st_venant_kirchhoff :
                                   words[0] == "neo_hookean" ?
                                     ConstitutiveLaw::neo_hookean :
                                   words[0] == "demiray" ?
                                     ConstitutiveLaw::demiray :
                                   words[0] == "neo_hookean_decoupled" ?
                                     ConstitutiveLaw::neo_hookean_decoupled :
                                   words[0] == "gasser_ogden_holzapfel" ?
                                     ConstitutiveLaw::gasser_ogden_holzapfel :
                                     throw std::invalid_argument(item);
                r.youngs_modulus = Utilities::string_to_double(words[1]);
                r.poissons_ratio = Utilities::string_to_double(words[2]);
                const bool fibres =
                  r.law == ConstitutiveLaw::gasser_ogden_holzapfel;
                if (fibres ? words.size() > 5 :
                             words.size() !=
                               (r.law == ConstitutiveLaw::demiray ? 4u : 3u))
                  throw std::invalid_argument(item);
                if (r.law == ConstitutiveLaw::demiray)
                  r.stiffening_exponent = Utilities::string_to_double(words[3]);
                for (unsigned int k = 3; fibres && k < words.size(); ++k)
                  r.fibre_angles.push_back(
                    Utilities::string_to_double(words[k]));
              }
            catch (...)
              {
                reject("Scene",
                       "Regions",
                       "'" + all_regions + "'",
                       "'" + item +
                         "' is not 'name: law E nu' with a law "
                         "st_venant_kirchhoff, neo_hookean, "
                         "neo_hookean_decoupled, demiray (and "
                         "demiray's exponent b after nu) or "
                         "gasser_ogden_holzapfel (and, if not the Material "
                         "section's, one or two fibre angles in degrees "
                         "after nu)");
              }
            regions.push_back(r);
          }
      }
      prm.leave_subsection();
    }

    void
    Scene::validate(const AllParameters &all) const
    {
      const bool file      = all.mesh.generator == MeshGenerator::file;
      const auto only_file = [&](const std::string &entry, const bool given) {
        if (given && !file)
          reject("Scene",
                 entry,
                 "(given)",
                 "it applies to named boundaries, which only a scene read "
                 "from a file has ('Mesh/Generator = file')");
      };
      only_file("Prescribed displacements", !prescribed.empty());
      only_file("Tractions", !tractions.empty());
      only_file("Pressures", !pressures.empty());
      only_file("Body force", !body_force.empty());
      only_file("Load increments", load_increments > 0);
      only_file("Regions", !regions.empty());
      std::set<std::string> named;
      for (const Region &r : regions)
        {
          const std::string item = "'" + r.group + ": ... " +
                                   to_string(r.youngs_modulus) + " " +
                                   to_string(r.poissons_ratio) + "'";
          if (!named.insert(r.group).second)
            reject("Scene", "Regions", item, "names that region twice");
          if (!(r.youngs_modulus > 0 && r.youngs_modulus <= 1e10))
            reject("Scene",
                   "Regions",
                   item,
                   "E must lie in (0, 1e10] Pa (skin: 1e4 .. 1e8 Pa)");
          if (!(r.poissons_ratio > -1 && r.poissons_ratio < 0.5))
            reject("Scene", "Regions", item, "nu must lie in (-1, 0.5)");
          if (r.law == ConstitutiveLaw::demiray && !(r.stiffening_exponent > 0))
            reject("Scene",
                   "Regions",
                   item,
                   "the Demiray law needs a stiffening exponent b > 0");
          if (all.material.formulation == Formulation::mixed &&
              r.law != ConstitutiveLaw::neo_hookean &&
              r.law != ConstitutiveLaw::gasser_ogden_holzapfel)
            reject("Scene",
                   "Regions",
                   item,
                   "'Material/Formulation = mixed' needs neo_hookean in "
                   "every region, or gasser_ogden_holzapfel (their "
                   "volumetric part is what the pressure carries)");
          if (r.law == ConstitutiveLaw::gasser_ogden_holzapfel)
            r.applied_to(all.material)
              .validate(all.geometry.dimension,
                        all.solver.mode,
                        all.displacement_study());
          for (const double a : r.fibre_angles)
            if (!(std::abs(a) <= 360))
              reject("Scene",
                     "Regions",
                     item,
                     "a fibre angle must lie in [-360, 360] degrees");
        }
      validate_loads(all);
      if (!file)
        return;
      if (no_wound())
        {
          // a scene of loads alone
          if (!all.stitches.sequence().empty())
            reject("Stitches",
                   "Stitches inserted",
                   to_string(all.stitches.sequence().size()) + " stitches",
                   "a scene without wound faces ('Scene/Left wound face' "
                   "and 'Right wound face' empty) has no stitches: set 0");
          if (all.contact.mode != ContactMode::off)
            reject("Contact",
                   "Mode",
                   "(on)",
                   "contact acts between the wound faces, and 'Scene/Left "
                   "wound face' and 'Right wound face' are empty");
          if (!has_loads())
            reject("Scene",
                   "Left wound face",
                   "''",
                   "a scene without wound faces needs loads: 'Prescribed "
                   "displacements', 'Tractions', 'Pressures' or 'Body "
                   "force'");
          if (load_increments == 0)
            reject("Scene",
                   "Load increments",
                   "0",
                   "a scene without stitches applies its loads only in the "
                   "loading phase; give it at least 1 increment");
        }
      else
        {
          const auto joined = [](const std::vector<std::string> &names) {
            std::string out;
            for (const std::string &n : names)
              out += (out.empty() ? "" : "; ") + n;
            return "'" + out + "'";
          };
          if (left_faces.empty() || right_faces.empty())
            reject("Scene",
                   left_faces.empty() ? "Left wound face" : "Right wound face",
                   "''",
                   "must name a physical curve of the mesh file (both "
                   "empty: a scene without a wound)");
          if (left_faces.size() != right_faces.size())
            reject("Scene",
                   "Right wound face",
                   joined(right_faces),
                   "must name one face per wound, as many as 'Left wound "
                   "face' = " +
                     joined(left_faces) + " (" + to_string(left_faces.size()) +
                     ")");
          if (n_wounds() > 15)
            reject("Scene",
                   "Left wound face",
                   joined(left_faces),
                   "names " + to_string(n_wounds()) +
                     " wounds; a scene has at most 15");
          std::set<std::string> names;
          for (unsigned int w = 0; w < n_wounds(); ++w)
            for (const std::string &n : {left_faces[w], right_faces[w]})
              if (!names.insert(n).second)
                reject("Scene",
                       "Left wound face",
                       joined(left_faces),
                       "names the face '" + n +
                         "' twice among the wounds' faces (with 'Right "
                         "wound face' = " +
                         joined(right_faces) +
                         "); each face belongs to one wound");
        }
      if (supports.empty() && prescribed.empty())
        reject("Scene",
               "Supports",
               "''",
               "a scene read from a file needs its supports, e.g. 'bottom: "
               "fixed' (a body held nowhere moves freely)");
      for (const Support &s : supports)
        {
          if (is_wound_face(s.group))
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
      if (!partner_points.empty() &&
          partner_points.size() != all.stitches.n_sites * n_wounds())
        reject("Scene",
               "Partner points",
               to_string(partner_points.size()) + " points",
               "must give one point per site: 'Stitches/Number of sites' = " +
                 to_string(all.stitches.n_sites) +
                 (n_wounds() > 1 ? " on each of the " + to_string(n_wounds()) +
                                     " wounds, wound by wound" :
                                   std::string()));
      if (!stitch_points.empty())
        {
          if (!all.stitches.site_fractions.empty())
            reject("Scene",
                   "Stitch points",
                   "'" + to_string(stitch_points[0].first) + ", " +
                     to_string(stitch_points[0].second) + "; ...'",
                   "and 'Stitches/Site fractions' both place the sites; "
                   "give one of them");
          if (stitch_points.size() != all.stitches.n_sites * n_wounds())
            reject("Scene",
                   "Stitch points",
                   to_string(stitch_points.size()) + " points",
                   "must give one point per site: 'Stitches/Number of "
                   "sites' = " +
                     to_string(all.stitches.n_sites) +
                     (n_wounds() > 1 ?
                        " on each of the " + to_string(n_wounds()) +
                          " wounds, wound by wound" :
                        std::string()));
        }
    }

    Material
    Scene::Region::applied_to(const Material &base) const
    {
      Material m            = base;
      m.law                 = law;
      m.youngs_modulus      = youngs_modulus;
      m.poissons_ratio      = poissons_ratio;
      m.stiffening_exponent = stiffening_exponent;
      if (!fibre_angles.empty())
        m.fibre_angles = fibre_angles;
      return m;
    }
  } // namespace Parameters
} // namespace Suture
