#ifndef suture_mesh_cad_manifold_h
#define suture_mesh_cad_manifold_h

#include <deal.II/base/mpi.h>
#include <deal.II/grid/manifold.h>
#include <deal.II/grid/tria.h>

#include <memory>
#include <string>

/**
 * The curved faces of a gmsh file scene, followed by refinement: a new
 * point on such a face (a line's midpoint, a face's centre) is the flat
 * average of its surrounding points projected onto the gmsh entity the
 * face was meshed on, so that refining a circle, an ellipse or a spline
 * converges to it instead of keeping the coarse mesh's chords.
 */
namespace Suture
{
  /**
   * The projection onto one curve (2D) or surface (3D) of a gmsh model
   * that stays loaded (gmsh_session.h).  The projection is the gmsh
   * kernel's closest point; one that lands farther from the flat point
   * than the surrounding points are from each other (a kernel's failure)
   * keeps the flat point and is counted (n_failed_projections()).
   */
  template <int dim>
  class CadManifold : public dealii::FlatManifold<dim>
  {
  public:
    CadManifold(const std::string &model, const int entity_dim, const int tag);

    std::unique_ptr<dealii::Manifold<dim>>
    clone() const override;

    dealii::Point<dim>
    project_to_manifold(
      const dealii::ArrayView<const dealii::Point<dim>> &surrounding_points,
      const dealii::Point<dim> &candidate) const override;

  private:
    std::string model;
    int         entity_dim;
    int         tag;
  };

  /** Projections of every CadManifold that kept the flat point. */
  unsigned int
  n_failed_projections();

  /** The warning for the projections that failed since the last call
   * (the largest count over the ranks of @p comm; collective), empty when
   * there are none. */
  std::string
  failed_projections_warning(const MPI_Comm comm);

  /**
   * Give every boundary face of @p tria that gmsh meshed on a curved
   * entity of @p model (anything but a line or a plane, a discrete entity
   * of a .msh included: it has no shape beyond its facets) the manifold of
   * that entity, its lines too in 3D.  Faces are matched to gmsh's
   * boundary elements by their centres.  Returns the number of curved
   * entities found.
   */
  template <int dim>
  unsigned int
  attach_cad_manifolds(const std::string          &model,
                       dealii::Triangulation<dim> &tria);
} // namespace Suture

#endif
