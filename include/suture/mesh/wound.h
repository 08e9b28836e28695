#ifndef suture_mesh_wound_h
#define suture_mesh_wound_h

#include <deal.II/base/point.h>
#include <deal.II/base/types.h>
#include <deal.II/grid/tria.h>

#include <suture/input/parameters_fwd.h>

#include <array>
#include <string>
#include <vector>

/**
 * The two faces of a wound in the reference section, whatever its shape:
 * polylines from the end where the faces meet (the apex of a V) to their
 * far ends, the stitch sites on them at fractions of their arc length, and
 * the map that ties a point of one face to the other.  The built-in V and
 * a wound read from a gmsh file are both described by it; the stitches,
 * the stitch-weighted indicator and the outputs see only this.
 */
namespace Suture
{
  /** The two faces of the wound. */
  enum class Flank
  {
    left,
    right
  };

  class WoundFaces
  {
  public:
    WoundFaces() = default;

    /**
     * @p left and @p right run from the end where the faces meet (or are
     * nearest) outward, with at least two points each; site k = 1..n lies
     * at the arc-length fraction @p site_fractions[k - 1] of both faces.
     * @p site_spacing is the length scale of the stitch pattern (the
     * stitch-weighted indicator's radius), @p tolerance the distance below
     * which two points are one [m].  @p right_fractions, if given, puts
     * site k of the right face at its own fraction instead (a stitch that
     * crosses the wound obliquely).
     */
    WoundFaces(const std::vector<dealii::Point<2>> &left,
               const std::vector<dealii::Point<2>> &right,
               const std::vector<double>           &site_fractions,
               const double                         site_spacing,
               const double                         tolerance,
               const std::vector<double>           &right_fractions = {});

    /** Number of stitch sites. */
    unsigned int
    n_sites() const;

    /** Arc length of a face [m]. */
    double
    length(const Flank flank) const;

    /** The point at arc length @p s (clamped to [0, length]) of a face. */
    dealii::Point<2>
    at(const Flank flank, const double s) const;

    /**
     * Arc length of the point of a face nearest @p p, and in @p distance
     * (if given) how far @p p is from the face.
     */
    double
    arc_length(const Flank             flank,
               const dealii::Point<2> &p,
               double                 *distance = nullptr) const;

    /** Arc length of stitch site k = 1..n on a face. */
    double
    site_arc_length(const Flank flank, const unsigned int k) const;

    /** Reference position of stitch site k = 1..n on a face. */
    dealii::Point<2>
    site(const Flank flank, const unsigned int k) const;

    /** The point of the right face at the arc-length fraction of the left
     * face's point at arc length @p s_left: where a tie moves it. */
    dealii::Point<2>
    partner(const double s_left) const;

    /** Where a tie of stitch @p k moves the left face's point at arc
     * length @p s_left: as far along the right face from site k's point
     * there as @p s_left is from site k on the left face, scaled by the
     * faces' lengths (partner(s_left) when the sites share their
     * fractions). */
    dealii::Point<2>
    partner(const unsigned int k, const double s_left) const;

    /** The end where the faces meet (the left face's; the apex of a V). */
    dealii::Point<2>
    start(const Flank flank) const;

    /** The far end of a face (the top corner of a V's flank). */
    dealii::Point<2>
    end(const Flank flank) const;

    /** The unit vector from the left to the right face across the wound:
     * the mean of the sites' site(right) - site(left), +x without sites. */
    dealii::Tensor<1, 2>
    across() const;

    /** The length scale of the stitch pattern [m]. */
    double
    site_spacing() const;

    /** Two points closer than this are one [m]. */
    double
    tolerance() const;

  private:
    std::array<std::vector<dealii::Point<2>>, 2> faces;
    /** cumulative arc length at each point of a face */
    std::array<std::vector<double>, 2> arc;
    std::vector<double>                fractions;
    /** the right face's own site fractions; empty: fractions */
    std::vector<double> right_fractions;
    double              spacing = 0;
    double              tol     = 0;
  };

  /**
   * The boundary of @p triangulation with id @p id as one polyline in the
   * (x, y) plane: its faces (in 3D the edges of its faces on the plane
   * z = 0) chained end to end; a face on a curved face of the mesh file
   * (cad_manifold.h) as 64 points of its curve, so that sites and
   * partners lie on the file's face, which refinement approaches.
   * Throws InputError naming the group
   * @p name when there are none, when they do not form one open chain
   * (a closed curve or two pieces), or when they branch.
   */
  template <int dim>
  std::vector<dealii::Point<2>>
  boundary_polyline(const dealii::Triangulation<dim> &triangulation,
                    const dealii::types::boundary_id  id,
                    const std::string                &name);

  /**
   * The wounds of the run of @p parameters, each as its two faces: for the
   * V-wound routes one, its straight flanks from the apex with the sites
   * k / n of the Stitches section; for a mesh read from a file
   * ('Mesh/Generator = file') one per pair of wound-face groups (none for
   * a scene of loads alone), the polylines of wound w's groups (ids
   * BoundaryIds::wound_face(w, ...)) on the coarse mesh @p coarse, both
   * started at the ends nearest each other, with the sites of
   * 'Stitches/Site fractions' or its share of 'Scene/Stitch points'.
   * Throws InputError for a stitch point off its face.
   */
  template <int dim>
  std::vector<WoundFaces>
  make_wound_faces(const Parameters::AllParameters  &parameters,
                   const dealii::Triangulation<dim> &coarse);
} // namespace Suture

#endif
