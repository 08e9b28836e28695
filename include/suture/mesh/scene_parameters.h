#ifndef suture_mesh_scene_parameters_h
#define suture_mesh_scene_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>
#include <suture/material/material_parameters.h>

#include <string>
#include <utility>
#include <vector>

/**
 * The Scene section: a wound of one's own from a mesh file (named faces,
 * supports, loads, regions).
 */
namespace Suture
{
  namespace Parameters
  {
    struct AllParameters;

    /**
     * A scene read from a mesh file ('Mesh/Generator = file'): which of its
     * named groups (gmsh physical groups) are the wound's faces, which are
     * held and how, and where the stitches enter.
     */
    struct Scene
    {
      /** the physical curves (3D: surfaces) of the wounds' two faces,
       * wound by wound (one entry each for one wound) */
      std::vector<std::string> left_faces, right_faces;

      /** The number of wounds (0: a scene of loads alone). */
      unsigned int
      n_wounds() const
      {
        return left_faces.size();
      }

      /** Whether @p group is one of the wounds' faces. */
      bool
      is_wound_face(const std::string &group) const
      {
        for (unsigned int w = 0; w < n_wounds(); ++w)
          if (group == left_faces[w] || group == right_faces[w])
            return true;
        return false;
      }
      /** a support: the named boundary and the components held at 0 */
      struct Support
      {
        std::string group;
        bool        component[3] = {false, false, false};
        /** 'fixed': every component of the dimension */
        bool fixed = false;
      };
      std::vector<Support> supports;
      /** the stitches' entry points on the left face (x, y) [m]; empty:
       * at 'Stitches/Site fractions' */
      std::vector<std::pair<double, double>> stitch_points;
      /** each stitch's point on the right face (x, y) [m], site by site;
       * empty: at the left point's arc-length fraction */
      std::vector<std::pair<double, double>> partner_points;
      /** a prescribed displacement: a component of a named boundary's
       * DoFs follows an expression of x, y (z) and the load factor
       * 'lambda' [m] */
      struct Prescribed
      {
        std::string  group;
        unsigned int component;
        std::string  expression;
      };
      std::vector<Prescribed> prescribed;
      /** a dead traction on a named boundary per reference area [Pa]: one
       * expression of x, y (z) and lambda per component */
      struct Traction
      {
        std::string              group;
        std::vector<std::string> expressions;
      };
      std::vector<Traction> tractions;
      /** a follower pressure on a named boundary [Pa], pushing against the
       * deformed outward normal: an expression of x, y (z) and lambda */
      struct Pressure
      {
        std::string group;
        std::string expression;
      };
      std::vector<Pressure> pressures;
      /** a body force per reference volume [N/m^3], one expression per
       * component (empty: none) */
      std::vector<std::string> body_force;
      /** the load factor lambda over the run's load parameter: (load,
       * factor) points, piecewise linear, held beyond the last */
      std::vector<std::pair<double, double>> load_curve;
      /** increments of a loading phase before the stitches (0: none) */
      unsigned int load_increments;
      /** a tissue region with its own law: a physical surface of the mesh
       * file and the law, E, nu (and the Demiray exponent) that replace
       * the Material section's there */
      struct Region
      {
        std::string     group;
        ConstitutiveLaw law;
        double          youngs_modulus;
        double          poissons_ratio;
        double          stiffening_exponent = 0;
        /** a Gasser-Ogden-Holzapfel region's fibre angles [degrees]
         * (empty: the Material section's) */
        std::vector<double> fibre_angles;

        /** @p base (the Material section) with this region's law and
         * constants. */
        Material
        applied_to(const Material &base) const;
      };
      std::vector<Region> regions;

      /** No wound: both face names empty (a scene of loads alone). */
      bool
      no_wound() const
      {
        return left_faces.empty() && right_faces.empty();
      }
      /** Prescribed displacements, tractions or a body force are given. */
      bool
      has_loads() const
      {
        return !prescribed.empty() || !tractions.empty() ||
               !pressures.empty() || !body_force.empty();
      }

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const AllParameters &all) const;
      /** The loads' part of validate(). */
      void
      validate_loads(const AllParameters &all) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
