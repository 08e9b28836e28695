
#include <suture/input/parameter_checks.h>
#include <suture/mesh/geometry_parameters.h>

#include <cmath>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    void
    Geometry::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      {
        prm.declare_entry("Dimension",
                          "2",
                          Patterns::Integer(2, 3),
                          "Space dimension: 2 (plane section) or 3 (section "
                          "extruded along z by the wound length).");
        prm.declare_entry("Length",
                          "0.10",
                          Patterns::Double(0.0, 10.0),
                          "L: length of the tissue section along x. Units: m.");
        prm.declare_entry("Height",
                          "0.02",
                          Patterns::Double(0.0, 10.0),
                          "H: thickness of the tissue section along y; the "
                          "bottom is y = 0, the skin surface y = H. Units: m.");
        prm.declare_entry("Notch depth",
                          "0.015",
                          Patterns::Double(0.0, 10.0),
                          "d: depth of the V-shaped wound; the apex is at "
                          "(x_c, H - d). Must be < H. Units: m.");
        prm.declare_entry("Wound centre",
                          "0.05",
                          Patterns::Double(0.0, 10.0),
                          "x_c: x coordinate of the apex of the V. Units: m.");
        prm.declare_entry("Flank definition",
                          "width",
                          Patterns::Selection("width|angles"),
                          "How the flanks are given: 'width' uses Opening "
                          "width and Left share of opening; 'angles' uses the "
                          "two flank angles.");
        prm.declare_entry("Opening width",
                          "0.01",
                          Patterns::Double(0.0, 10.0),
                          "w: width of the wound at the top surface y = H "
                          "(Flank definition = width). Units: m.");
        prm.declare_entry("Left share of opening",
                          "0.5",
                          Patterns::Double(0.0, 1.0),
                          "Fraction of w left of x_c: the left flank ends at "
                          "x_c - share w, the right at x_c + (1 - share) w. "
                          "0.5 is a symmetric V. Must be in (0, 1).");
        prm.declare_entry("Left flank angle",
                          "18.434948822922",
                          Patterns::Double(0.0, 90.0),
                          "Angle of the left flank from the vertical "
                          "(Flank definition = angles), in (0, 90). Units: "
                          "degrees.");
        prm.declare_entry("Right flank angle",
                          "18.434948822922",
                          Patterns::Double(0.0, 90.0),
                          "Angle of the right flank from the vertical "
                          "(Flank definition = angles), in (0, 90). Units: "
                          "degrees.");
        prm.declare_entry("Wound length",
                          "0.03",
                          Patterns::Double(0.0, 10.0),
                          "Extent of the wound along z (Dimension = 3 only). "
                          "Units: m.");
        prm.declare_entry(
          "Domain",
          "full",
          Patterns::Selection("full|left_half"),
          "'full': the whole section. 'left_half': only x <= x_c of a "
          "mirror-symmetric scene, with u_x = 0 on the centre line below "
          "the apex and every tied left-flank node pulled onto the centre "
          "line, where its mirror image meets it (u_y stays free: by "
          "symmetry the tie carries no force along y). The program checks "
          "that the geometry, the mesh and the stitches are mirror-"
          "symmetric and refuses otherwise. The energy and the surface "
          "displacements it reports are those of the whole section; the "
          "VTU files show the half.");
      }
      prm.leave_subsection();
    }

    void
    Geometry::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Geometry");
      {
        dimension         = prm.get_integer("Dimension");
        length            = prm.get_double("Length");
        height            = prm.get_double("Height");
        notch_depth       = prm.get_double("Notch depth");
        wound_centre      = prm.get_double("Wound centre");
        flank_definition  = prm.get("Flank definition") == "width" ?
                              FlankDefinition::width :
                              FlankDefinition::angles;
        opening_width     = prm.get_double("Opening width");
        left_share        = prm.get_double("Left share of opening");
        left_flank_angle  = prm.get_double("Left flank angle");
        right_flank_angle = prm.get_double("Right flank angle");
        wound_length      = prm.get_double("Wound length");
        domain = prm.get("Domain") == "full" ? Domain::full : Domain::left_half;
      }
      prm.leave_subsection();
    }

    double
    Geometry::left_half_width() const
    {
      return flank_definition == FlankDefinition::width ?
               left_share * opening_width :
               notch_depth * std::tan(left_flank_angle * M_PI / 180);
    }

    double
    Geometry::right_half_width() const
    {
      return flank_definition == FlankDefinition::width ?
               (1 - left_share) * opening_width :
               notch_depth * std::tan(right_flank_angle * M_PI / 180);
    }

    void
    Geometry::validate(const bool file_scene) const
    {
      const Geometry &g = *this;
      // a mesh file is its own geometry (in 3D its hexahedra): the V's
      // entries do not apply
      if (file_scene)
        return;
      if (g.dimension == 3 && !(g.wound_length > 0))
        reject("Geometry",
               "Wound length",
               to_string(g.wound_length),
               "must be > 0 in 3D");
      if (!(g.length > 0))
        reject("Geometry", "Length", to_string(g.length), "must be > 0");
      if (!(g.height > 0))
        reject("Geometry", "Height", to_string(g.height), "must be > 0");
      if (!(g.notch_depth > 0 && g.notch_depth < g.height))
        reject("Geometry",
               "Notch depth",
               to_string(g.notch_depth),
               "must lie in (0, Height = " + to_string(g.height) + ")");

      if (g.flank_definition == FlankDefinition::width)
        {
          if (!(g.opening_width > 0))
            reject("Geometry",
                   "Opening width",
                   to_string(g.opening_width),
                   "must be > 0");
          if (!(g.left_share > 0 && g.left_share < 1))
            reject("Geometry",
                   "Left share of opening",
                   to_string(g.left_share),
                   "must lie in (0, 1)");
        }
      else
        {
          for (const auto &[name, a] :
               {std::make_pair("Left flank angle", g.left_flank_angle),
                std::make_pair("Right flank angle", g.right_flank_angle)})
            if (!(a > 0 && a < 90))
              reject("Geometry", name, to_string(a), "must lie in (0, 90)");
        }
      const double wl = left_half_width(), wr = right_half_width();
      if (!(g.wound_centre - wl > 0 && g.wound_centre + wr < g.length))
        reject("Geometry",
               "Wound centre",
               to_string(g.wound_centre),
               "the opening [" + to_string(g.wound_centre - wl) + ", " +
                 to_string(g.wound_centre + wr) +
                 "] must lie inside (0, Length = " + to_string(g.length) + ")");
    }
  } // namespace Parameters
} // namespace Suture
