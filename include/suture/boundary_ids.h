#ifndef suture_boundary_ids_h
#define suture_boundary_ids_h

#include <deal.II/base/types.h>

#include <string>

/**
 * The names of the V-wound's boundaries, without a mesh: the parameters
 * name them in their help and checks, the geometry assigns them.
 */
namespace Suture
{
  /**
   * Boundary ids of the V-wound, the same for every mesh route.  Id 0 is
   * never used on the boundary: a face left at 0 is a meshing error.
   */
  namespace BoundaryIds
  {
    constexpr dealii::types::boundary_id bottom      = 1; ///< y = 0
    constexpr dealii::types::boundary_id left_side   = 2; ///< x = 0
    constexpr dealii::types::boundary_id right_side  = 3; ///< x = L
    constexpr dealii::types::boundary_id top_left    = 4; ///< y = H, left
    constexpr dealii::types::boundary_id top_right   = 5; ///< y = H, right
    constexpr dealii::types::boundary_id left_flank  = 6; ///< wound face
    constexpr dealii::types::boundary_id right_flank = 7; ///< wound face
    constexpr dealii::types::boundary_id front       = 8; ///< z = 0 (3D)
    constexpr dealii::types::boundary_id back        = 9; ///< z = Lz (3D)
    /** x = x_c below the apex: the symmetry line of the half domain */
    constexpr dealii::types::boundary_id centre_line = 10;
    /** One past the largest id. */
    constexpr unsigned int n_ids = 11;

    /** Human-readable name of an id ("bottom", "left flank", ...). */
    inline std::string
    name(const dealii::types::boundary_id id)
    {
      switch (id)
        {
          case bottom:
            return "bottom";
          case left_side:
            return "left side";
          case right_side:
            return "right side";
          case top_left:
            return "top left";
          case top_right:
            return "top right";
          case left_flank:
            return "left flank";
          case right_flank:
            return "right flank";
          case front:
            return "front";
          case back:
            return "back";
          case centre_line:
            return "centre line";
          default:
            return "unassigned (" + std::to_string(id) + ")";
        }
    }
  } // namespace BoundaryIds
} // namespace Suture

#endif
