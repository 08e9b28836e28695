#ifndef suture_mesh_boundary_ids_h
#define suture_mesh_boundary_ids_h

#include <deal.II/base/types.h>

#include <map>
#include <string>

/**
 * The names of the V-wound's boundaries, without a mesh: the parameters
 * name them in their help and checks, the geometry assigns them.
 */
namespace Suture
{
  /** The boundary ids of a run's mesh by the names the parameters use
   * (for the V-wound BoundaryIds::name(); for a mesh file its physical
   * curves). */
  using BoundaryNames = std::map<std::string, dealii::types::boundary_id>;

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

    /**
     * The faces of the second and further wounds of a file scene: wound
     * w >= 1 has ids first_extra_wound + 2 (w - 1) (left face) and one
     * more (right face); wound 0 has left_flank and right_flank.
     */
    constexpr dealii::types::boundary_id first_extra_wound = 1000;

    /** The id of a face of wound @p w (0-based). */
    inline dealii::types::boundary_id
    wound_face(const unsigned int w, const bool right)
    {
      if (w == 0)
        return right ? right_flank : left_flank;
      return first_extra_wound + 2 * (w - 1) + (right ? 1 : 0);
    }

    /** Whether @p id is a wound face: 0 no, 1 a left face, 2 a right one. */
    inline int
    wound_side(const dealii::types::boundary_id id)
    {
      if (id == left_flank)
        return 1;
      if (id == right_flank)
        return 2;
      if (id >= first_extra_wound &&
          id != dealii::numbers::internal_face_boundary_id)
        return 1 + (id - first_extra_wound) % 2;
      return 0;
    }

    /** The wound (0-based) of a wound face's id. */
    inline unsigned int
    wound_of(const dealii::types::boundary_id id)
    {
      return id < first_extra_wound ? 0 : 1 + (id - first_extra_wound) / 2;
    }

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
            if (wound_side(id) != 0)
              return std::string(wound_side(id) == 1 ? "left" : "right") +
                     " face of wound " + std::to_string(wound_of(id) + 1);
            return "unassigned (" + std::to_string(id) + ")";
        }
    }
  } // namespace BoundaryIds
} // namespace Suture

#endif
