#ifndef suture_mesh_scene_h
#define suture_mesh_scene_h

#include <deal.II/base/point.h>
#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>

#include <suture/input/parameters_fwd.h>
#include <suture/mesh/boundary_ids.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace Suture
{
  template <int dim>
  class SceneLoads;

  /**
   * What the driver needs to know of the scene it runs: the built-in
   * V-wound of the Geometry section (whole or its mirrored left half), or
   * a scene of one's own read from a mesh file (the Scene section).  The
   * driver asks, never branches: its mesh, its supports, whether it has a
   * wound, whether it models half the section, and the words for what it
   * shows.  Made by make_scene().
   */
  template <int dim>
  class Scene
  {
  public:
    virtual ~Scene() = default;

    /** The run's first line after "Suture: ", e.g. "2D V-wound, L = ..". */
    virtual std::string
    description() const = 0;

    /**
     * The coarse mesh (before the global refinements) with the boundary
     * ids by name; throws InputError when it is refused (its size, its
     * cells, a group the parameters name and the file lacks).
     */
    virtual void
    make_coarse_mesh(dealii::Triangulation<dim> &coarse,
                     BoundaryNames              &names) const = 0;

    /** The gmsh or mesh file the coarse mesh is made of (empty: none). */
    virtual std::string
    mesh_input_file() const = 0;

    /** The scene has wound faces (the V, or a file scene that names
     * them). */
    virtual bool
    has_wound() const = 0;

    /**
     * The supports on @p dofs into @p constraints (homogeneous): the
     * V's bottom and sides (and the half domain's symmetry line), or the
     * Scene section's named supports, with @p loads' prescribed
     * displacements held at zero as well unless @p with_prescribed is
     * false.
     */
    virtual void
    add_supports(const dealii::Mapping<dim>        &mapping,
                 const dealii::DoFHandler<dim>     &dofs,
                 const BoundaryNames               &names,
                 const SceneLoads<dim>             *loads,
                 dealii::AffineConstraints<double> &constraints,
                 const bool with_prescribed = true) const = 0;

    /** Only the left half x <= mirror plane is modelled; the right half
     * is its mirror image. */
    virtual bool
    mirrored() const
    {
      return false;
    }

    /** The x of the plane the scene is mirror symmetric about (the V's
     * centre line; none for a file scene). */
    virtual std::optional<double>
    mirror_plane() const
    {
      return {};
    }

    /** Mirror symmetric in its geometry too (equal half-openings). */
    virtual bool
    symmetric_opening() const
    {
      return false;
    }

    /**
     * Where the point @p x of the whole section is in the modelled part:
     * @p x itself, or on a half domain its mirror image (@p flipped set:
     * a displacement found there has its x component reversed).
     */
    dealii::Point<dim>
    modelled_point(const dealii::Point<dim> &x, bool &flipped) const;

    /** Words for the far end of the first left wound face ("top corner of
     * the left flank"). */
    virtual std::string
    corner_name() const = 0;

    /** The boundary ids of the skin surface named @p surface (a physical
     * name of the mesh file; the V's top surface). */
    virtual std::set<dealii::types::boundary_id>
    surface(const std::string &surface, const BoundaryNames &names) const = 0;

    /** The points of the top surface at abscissae @p x (none for a file
     * scene, whose surface has no one height). */
    virtual std::vector<dealii::Point<dim>>
    top_points(const std::vector<double> &x) const
    {
      (void)x;
      return {};
    }

    /** Why stitches that push (negative tension) push, without contact. */
    virtual std::string
    pushing_cause() const = 0;
  };

  /** The scene of @p parameters ('Mesh/Generator = file' or not). */
  template <int dim>
  std::unique_ptr<Scene<dim>>
  make_scene(const Parameters::AllParameters &parameters);
} // namespace Suture

#endif
