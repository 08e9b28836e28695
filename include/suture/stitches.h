#ifndef suture_stitches_h
#define suture_stitches_h

#include <deal.II/base/point.h>
#include <deal.II/grid/tria.h>

#include <suture/geometry.h>

#include <vector>

/**
 * Stitch sites on the two flanks of the wound: where they are in the
 * reference configuration and which mesh vertices carry them.
 */
namespace Suture
{
  /** One stitch site k: its point on each flank and the mesh vertices there. */
  struct StitchSite
  {
    /** 1 = lowest, n = top corner of the flank */
    unsigned int k;
    /** reference (x, y) of the site on each flank [m] */
    dealii::Point<2> left_position;
    dealii::Point<2> right_position;
    /**
     * Vertex indices at the site on the left and right flank faces: one in
     * 2D, one per layer along z in 3D (sorted by z).
     */
    std::vector<unsigned int> left_vertices;
    std::vector<unsigned int> right_vertices;
  };

  /**
   * Find, for every site k = 1..n, the vertices of boundary faces with id
   * left_flank / right_flank that sit at the site's (x, y).  Throws if a
   * site is not a vertex of its flank, or if the two flanks of a site carry
   * different numbers of vertices.
   */
  template <int dim>
  std::vector<StitchSite>
  locate_stitch_sites(const dealii::Triangulation<dim> &triangulation,
                      const VWound                     &geometry);
} // namespace Suture

#endif
