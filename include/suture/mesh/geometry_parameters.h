#ifndef suture_mesh_geometry_parameters_h
#define suture_mesh_geometry_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>


/**
 * The Geometry section: the V-wound's tissue section and notch.
 */
namespace Suture
{
  namespace Parameters
  {
    /** How the two flanks of the V are given. */
    enum class FlankDefinition
    {
      /** opening width w at the top surface and the left share of it */
      width,
      /** flank angles from the vertical, left and right */
      angles
    };

    /** What part of the section is modelled. */
    enum class Domain
    {
      /** the whole section */
      full,
      /** x <= x_c of a mirror-symmetric scene, mirrored across x = x_c */
      left_half
    };

    /**
     * Reference geometry of the tissue section: [0, L] x [0, H] minus a
     * V-shaped notch cut from the top surface, apex at (x_c, H - d).
     * In 3D the section is extruded along z by the wound length.
     */
    struct Geometry
    {
      unsigned int    dimension;
      double          length;
      double          height;
      double          notch_depth;
      double          wound_centre;
      FlankDefinition flank_definition;
      double          opening_width;
      double          left_share;
      double          left_flank_angle;
      double          right_flank_angle;
      double          wound_length;
      Domain          domain;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Extent of the opening left / right of the wound centre at the top
       * surface [m]: the one place the flank definition is turned into
       * sizes (the mesher, the stitch sites and the checks use it). */
      double
      left_half_width() const;
      double
      right_half_width() const;
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const bool file_scene) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
