#ifndef suture_io_diagnostics_h
#define suture_io_diagnostics_h

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>

#include <suture/stitches/stitches.h>

#include <array>
#include <vector>

/**
 * What a converged state says beyond the fields: stitch forces, support
 * reactions, whether the two flanks cross, symmetry, point displacements.
 * Everything is read from the nodal values, so it can be checked against
 * the constraints and the equilibrium that produced them.
 */
namespace Suture
{
  /** The force a stitch carries, from the internal forces at its nodes. */
  template <int dim>
  struct StitchForce
  {
    unsigned int site = 0;
    /** force of the stitch on the left / right flank [N/m in 2D, N in 3D] */
    dealii::Tensor<1, dim> on_left, on_right;
    /**
     * the unit vector from the left to the right face across the site: the
     * mean of X_R - X_L over its ties (+x for faces that coincide; +x for
     * the V and the U)
     */
    dealii::Tensor<1, dim> direction;
    /**
     * tension: the force on the left flank along @p direction; positive
     * pulls the faces together, negative pushes them apart
     */
    double tension = 0;
    /** largest |u_L - sum w u_R - (X_R - X_L)| over its ties [m]: the
     * deformed gap left */
    double gap = 0;
  };

  /**
   * Stitch forces of the sites @p sites from the internal force vector @p f
   * (f = reactions where the stitch ties; equilibrium elsewhere) and the
   * gaps from @p u (distributed: both with the tied DoFs as ghosts).
   */
  template <int dim, class VectorType>
  std::vector<StitchForce<dim>>
  stitch_forces(const std::vector<TieLine>      &lines,
                const std::vector<unsigned int> &sites,
                const VectorType                &f,
                const VectorType                &u);

  /**
   * Support points of the DoFs and the nodes on the two flanks, for
   * geometric checks of the deformed state.  Every rank holds every node
   * (gathered at construction, a collective call), so the checks take the
   * whole displacement vector on every rank.
   */
  template <int dim>
  class NodalGeometry
  {
  public:
    /**
     * @p across: the unit vector in the (x, y) plane from the left to the
     * right face across the wound (+x for the V and the U).
     */
    NodalGeometry(const dealii::Mapping<dim>    &mapping,
                  const dealii::DoFHandler<dim> &dof_handler,
                  const dealii::Tensor<1, 2>    &across = {{1., 0.}});

    /** Several wounds: the direction across wound w is @p across[w], and
     * its faces have the ids BoundaryIds::wound_face(w, ...). */
    NodalGeometry(const dealii::Mapping<dim>              &mapping,
                  const dealii::DoFHandler<dim>           &dof_handler,
                  const std::vector<dealii::Tensor<1, 2>> &across);

    /**
     * Largest overlap of the deformed flanks [m]: how far a node of one
     * flank lies inside the tissue behind the other flank, measured along
     * the direction across the wound against the other flank's deformed
     * node polyline (per layer of equal z in 3D); 0 when they do not
     * cross.
     */
    double
    flank_overlap(const dealii::Vector<double> &u) const;

    /** flank_overlap() of wound @p wound alone (0-based); the above is the
     * largest over the wounds. */
    double
    flank_overlap(const dealii::Vector<double> &u,
                  const unsigned int            wound) const;

    /**
     * flank_overlap() on the half domain: the right flank is the mirror
     * image of the left across x = @p x_mirror, so a left-flank node that
     * moved past x_mirror by s lies 2 s inside the mirrored tissue.
     */
    double
    mirror_overlap(const dealii::Vector<double> &u,
                   const double                  x_mirror) const;

    /**
     * Mirror symmetry about x = @p x_mirror: the largest
     * |u_x(p) + u_x(p')|, |u_y(p) - u_y(p')| (and z) over all nodes p and
     * their mirror images p', divided by max |u|; negative if the mesh is not
     * mirror symmetric.
     */
    double
    symmetry_defect(const dealii::Vector<double> &u,
                    const double                  x_mirror) const;

    /** Whether a node of the mesh sits at @p p. */
    bool
    has_node(const dealii::Point<dim> &p) const
    {
      return find(p) != nullptr;
    }

    /** The displacement at a node at @p p (throws if there is none). */
    dealii::Tensor<1, dim>
    nodal_displacement(const dealii::Vector<double> &u,
                       const dealii::Point<dim>     &p) const;

  private:
    /** per wound, the direction across it, and the one along it
     * (+90 deg) */
    std::vector<dealii::Tensor<1, 2>> across, along;

    /** node: its reference point and its DoF per component */
    struct Node
    {
      dealii::Point<dim>                               X;
      std::array<dealii::types::global_dof_index, dim> dofs;
    };
    /** all nodes, sorted by x */
    std::vector<Node> nodes;
    /** per wound, the nodes of its left / right face, sorted by z, then
     * along the wound */
    std::vector<std::vector<Node>> left, right;
    double                         tolerance;

    const Node *
    find(const dealii::Point<dim> &p) const;
  };

  /**
   * Sum over the DoFs constrained in @p supports of the internal force:
   * the net support reaction (zero in equilibrium, the stitches being
   * internal forces), and the sum of its absolute values as a scale; over
   * all ranks on a distributed mesh.
   */
  template <int dim, class VectorType>
  std::pair<dealii::Tensor<1, dim>, double>
  support_reaction(const dealii::DoFHandler<dim>           &dof_handler,
                   const dealii::AffineConstraints<double> &supports,
                   const VectorType                        &f);

  /**
   * The reaction on boundary @p id: the sum of the force @p f over the
   * DoFs of its faces that @p supports constrains, in the components
   * @p held (those the boundary itself holds; a DoF shared with another
   * boundary that holds the same component counts for both); over all
   * ranks.
   */
  template <int dim, class VectorType>
  dealii::Tensor<1, dim>
  boundary_reaction(const dealii::DoFHandler<dim>           &dof_handler,
                    const dealii::AffineConstraints<double> &supports,
                    const VectorType                        &f,
                    const dealii::types::boundary_id         id,
                    const std::array<bool, 3>               &held);
} // namespace Suture

#endif
