#ifndef suture_mesh_mesh_checks_h
#define suture_mesh_mesh_checks_h

#include <deal.II/base/types.h>
#include <deal.II/grid/tria.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

/**
 * A mesh checked before a run.  Each function throws InputError whose
 * message begins with @p who and names where the defect is (in mm).
 */
namespace Suture
{
  /**
   * Refuse a mesh whose cells are not all proper: a cell whose (d-linear)
   * Jacobian determinant is not positive at a corner or at a Gauss point of
   * order 2 (inverted, self-intersecting or degenerate), and two distinct
   * vertices at one point (a crack the mesh hides), unless they lie on a
   * left and a right wound face (a wound meshed as a slit).
   */
  template <int dim>
  void
  check_cells(const dealii::Triangulation<dim> &tria, const std::string &who);

  /**
   * Refuse a scene with a piece of tissue that nothing holds: every
   * connected piece of @p tria (cells sharing a vertex) must touch a
   * boundary of @p held, or be tied by the stitches (@p tied: a left and a
   * right wound face) to a piece that does.
   */
  template <int dim>
  void
  check_held(const dealii::Triangulation<dim>                         &tria,
             const std::set<dealii::types::boundary_id>               &held,
             const std::vector<std::pair<dealii::types::boundary_id,
                                         dealii::types::boundary_id>> &tied,
             const std::string                                        &who);
} // namespace Suture

#endif
