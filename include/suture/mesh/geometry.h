#ifndef suture_mesh_geometry_h
#define suture_mesh_geometry_h

#include <deal.II/base/point.h>
#include <deal.II/base/types.h>
#include <deal.II/grid/tria.h>

#include <suture/input/parameters_fwd.h>
#include <suture/mesh/boundary_ids.h>
#include <suture/mesh/geometry_parameters.h>
#include <suture/mesh/mesh_parameters.h>
#include <suture/mesh/wound.h>

#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

/**
 * The V-wound: its reference geometry and the two ways of meshing it with
 * quadrilaterals (hexahedra in 3D); its boundary ids are in boundary_ids.h.
 */
namespace Suture
{
  /**
   * Reference geometry of the tissue section: the rectangle [0, L] x [0, H]
   * minus the triangle with apex (x_c, H - d) and top corners
   * (x_c - w_l, H), (x_c + w_r, H).  Stitch site k = 1..n lies on each flank
   * at height y_k = (H - d) + k d / n.
   */
  class VWound
  {
  public:
    /** From the Geometry section and the number of stitch sites per flank. */
    VWound(const Parameters::Geometry &geometry, const unsigned int n_sites);

    double       length;           ///< L [m]
    double       height;           ///< H [m]
    double       depth;            ///< d [m]
    double       centre;           ///< x_c [m]
    double       left_half_width;  ///< w_l [m]
    double       right_half_width; ///< w_r [m]
    double       wound_length;     ///< extrusion length along z in 3D [m]
    unsigned int n_sites;          ///< stitch sites per flank

    /** (x_c, H - d) */
    dealii::Point<2>
    apex() const;

    /** x of the flank at height y in [H - d, H]. */
    double
    flank_x(const Flank flank, const double y) const;

    /**
     * Half a bite of width @p bite_width (measured along the left flank)
     * as a height: a tie takes the left-flank nodes within this distance
     * in y of its site, and the mesher puts element rows there.
     */
    double
    half_bite_height(const double bite_width) const;

    /** Reference position of stitch site k = 1..n on a flank. */
    dealii::Point<2>
    stitch_site(const Flank flank, const unsigned int k) const;

    /** The two flanks from the apex as wound faces, the sites at k / n
     * (the ties' partner at the same height). */
    WoundFaces
    faces() const;

    /** L H - (w_l + w_r) d / 2 [m^2] */
    double
    area() const;

    /** Exact length of the part of the 2D boundary with this id [m]. */
    double
    boundary_length(const dealii::types::boundary_id id) const;

    /**
     * The boundary id of a boundary point of the 2D section, from its
     * position alone (tolerance relative to L).
     */
    dealii::types::boundary_id
    classify(const dealii::Point<2> &p) const;
  };

  /**
   * Heights of the mesh rows through the flanks, above the apex: @p m
   * equal rows (every stitch site on one), and with a bite width b > 0 a
   * row at both ends of every bite (b / 2 along the left flank from the
   * site), so that every refinement of the mesh ties a segment of exactly
   * b.  A plain row closer than a quarter of the spacing to a bite end is
   * moved onto it rather than leaving a sliver.
   */
  std::vector<double>
  flank_rows(const VWound      &geometry,
             const unsigned int m,
             const double       bite_width);

  /**
   * Structured coarse mesh of mapped blocks: below the apex one block over
   * the whole length, above it one block on each side with the rows of
   * flank_rows() (through every stitch site and, for a bite width > 0,
   * every bite end).  Columns are graded toward the wound.
   */
  void
  make_builtin_mesh(const VWound                &geometry,
                    const Parameters::Mesh      &mesh,
                    dealii::Triangulation<2, 2> &triangulation,
                    const double                 bite_width = 0);

  /**
   * The target edge length of the graded mesh at a point of the section:
   * the smallest of 'Graded size at flank' + growth x (distance to the
   * nearer flank), 'Graded size at bite ends' + growth x (distance to the
   * nearest bite end, or stitch site for node-pair ties), 'Graded size at
   * apex' + growth x (distance to the apex), and 'Graded size far'.
   * An edge length that grows linearly with the distance from a point makes
   * the element layers around it grow geometrically.
   */
  std::function<double(const dealii::Point<2> &)>
  graded_mesh_size(const VWound           &geometry,
                   const Parameters::Mesh &mesh,
                   const double            bite_width);

  /**
   * Unstructured coarse quadrilateral mesh (gmsh's API, the size of
   * graded_mesh_size()) with a vertex at every stitch site and, for a bite
   * width > 0, at both ends of every bite on both flanks, at the heights
   * make_tie_lines() ties.  A mirror-symmetric V is meshed on its left
   * half and mirrored.
   */
  void
  make_graded_mesh(const VWound                &geometry,
                   const Parameters::Mesh      &mesh,
                   const double                 bite_width,
                   dealii::Triangulation<2, 2> &triangulation);

  /** Boundary ids by position (VWound::classify); throws if a boundary face
   * lies on no part of the V-wound. */
  void
  assign_boundary_ids(const VWound                &geometry,
                      dealii::Triangulation<2, 2> &triangulation);

  /**
   * Coarse mesh of a gmsh .geo file meshed through the gmsh API; the
   * geometry's values override the file's DefineConstant[] entries. The
   * physical curves of the file are the boundary ids.
   */
  void
  make_gmsh_mesh(const VWound                &geometry,
                 const Parameters::Mesh      &mesh,
                 const std::string           &geo_file,
                 dealii::Triangulation<2, 2> &triangulation);

  /**
   * The coarse mesh of a scene of one's own ('Mesh/Generator = file'): the
   * gmsh .msh of 'Mesh/Mesh file', or its .geo meshed by gmsh's API (a
   * script that reaches outside the mesh is refused first), meshed in
   * @p dim dimensions.  Its physical curves (3D: surfaces) become boundary
   * ids: the two wound faces of the Scene section BoundaryIds::left_flank
   * and right_flank, the others ids from BoundaryIds::n_ids up, listed in
   * @p names; a face in no group keeps id 0 (traction free).  Its physical
   * surfaces (3D: volumes) named in 'Scene/Regions' become material ids
   * 1, 2, ...  Throws InputError for a mesh that is not all
   * quadrilaterals (hexahedra), or that lacks a group the parameters name.
   */
  template <int dim>
  void
  make_file_mesh(const Parameters::AllParameters &parameters,
                 dealii::Triangulation<dim>      &triangulation,
                 BoundaryNames                   &names);

  /**
   * Why the scene of @p parameters is not mirror-symmetric about x = x_c,
   * empty when it is: the wound must be centred (x_c = L / 2) with equal
   * half-openings, every stitch must tie mirror images, and the coarse
   * mesh must map onto itself under the mirror with no cell across the
   * centre line.  (The supports are symmetric by construction: both sides
   * share one condition, and the law is homogeneous and isotropic.)
   */
  std::string
  mirror_symmetry_defect(const Parameters::AllParameters &parameters);

  /**
   * The mesh of a run: the coarse 2D mesh of the chosen route (its half
   * x <= x_c for 'Geometry/Domain = left_half', with the centre line
   * below the apex as boundary id centre_line), extruded along z in 3D,
   * globally refined as asked.  Throws InputError when a half domain is
   * asked of a scene that is not mirror-symmetric.
   */
  template <int dim>
  void
  make_mesh(const Parameters::AllParameters &parameters,
            dealii::Triangulation<dim>      &triangulation);

  /**
   * make_mesh() before its global refinements: the coarse mesh from which a
   * parallel::distributed::Triangulation is copied (and then refined on the
   * ranks).
   */
  template <int dim>
  void
  make_coarse_mesh(const Parameters::AllParameters &parameters,
                   dealii::Triangulation<dim>      &triangulation,
                   BoundaryNames                   *names = nullptr);

  /** Mesh quality summary. */
  struct MeshStatistics
  {
    unsigned int n_active_cells;
    unsigned int n_vertices;
    double       min_aspect_ratio;
    double       max_aspect_ratio;
    /** smallest angle between two edges of a cell at a vertex [deg] */
    double min_angle;
    /** largest such angle [deg] */
    double max_angle;

    void
    print(std::ostream &out) const;
  };

  template <int dim>
  MeshStatistics
  compute_mesh_statistics(const dealii::Triangulation<dim> &triangulation);
} // namespace Suture

#endif
