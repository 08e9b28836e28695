#ifndef suture_assembly_equilibrium_h
#define suture_assembly_equilibrium_h

#include <deal.II/base/function.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/tensor_function.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <suture/assembly/contact.h>
#include <suture/assembly/mixed.h>
#include <suture/material/material.h>
#include <suture/solver/linear_algebra.h>

#include <array>
#include <limits>
#include <map>
#include <vector>

/**
 * The discrete equilibrium equations of the total-Lagrangian formulation
 * (seed paper eq. 7) and their consistent linearisation, assembled with
 * FEValues.  With P = F S the first Piola-Kirchhoff stress and
 * dE = sym(F^T Grad du) the increment of the Green-Lagrange strain that is
 * linear in du (eq. 2):
 *   internal force  f_i  = int S : sym(F^T Grad phi_i) dV,
 *   tangent         K_ij = int sym(F^T Grad phi_i) : D : sym(F^T Grad phi_j)
 *                        + Grad phi_i S . Grad phi_j dV,
 * the material and the geometric (initial-stress) stiffness, D = dS/dE of
 * the constitutive law (eq. 8).  The stitches and supports act through
 * constraints; a scene's dead loads (a body force, tractions per reference
 * area) enter as f_ext, and the residual is f_ext - f.
 */
namespace Suture
{
  /** What the quadrature points of a displacement field say. */
  struct StateSummary
  {
    /** strain energy [J per m of thickness in 2D, J in 3D] */
    double energy = 0;
    /** smallest det F over all quadrature points */
    double min_det_F = std::numeric_limits<double>::max();
    /** smallest and largest principal stretch (in-plane in 2D) */
    double min_stretch = std::numeric_limits<double>::max();
    double max_stretch = 0;
    /** largest |principal Green-Lagrange strain| */
    double max_strain = 0;
    /** the potential of the dead loads (tractions, body force) at the
     * state, -f_ext . u: the energy line search's merit is energy plus
     * this [as energy] */
    double load_potential = 0;
    /** resultant of the applied dead loads [N/m in 2D, N in 3D] */
    std::array<double, 3> applied_force{};
    /** contact (when on; its penalty energy is part of energy): force
     * resultants on the first and second surface, deepest penetration
     * (absolute and per face length) and points in contact */
    std::array<double, 3> contact_on_first{}, contact_on_second{};
    double                max_penetration = 0, max_relative_penetration = 0;
    unsigned int          contact_points = 0, fold_points = 0;

    /** det F <= 0 somewhere: the state is not admissible */
    bool
    inverted() const
    {
      return !(min_det_F > 0);
    }
  };

  /**
   * The system of one mesh.  With DistributedAlgebra the DoF handler lives
   * on a parallel::distributed::Triangulation: each rank assembles its
   * locally owned cells, the state summary is reduced over the ranks, and
   * the vectors and the matrix are Trilinos'.
   */
  template <int dim, class LA = SerialAlgebra>
  class EquilibriumSystem
  {
  public:
    using VectorType = typename LA::Vector;
    using MatrixType = typename LA::Matrix;

    EquilibriumSystem(const dealii::DoFHandler<dim> &dof_handler,
                      const dealii::Quadrature<dim> &quadrature,
                      const Material<dim>           &material);

    /**
     * Size the vectors and build the sparsity pattern; @p constraints (closed)
     * must hold every line any later assembly uses (e.g. all stitches): the
     * pattern fits every subset of them.  With hanging nodes, pass also the
     * closed constraints without the stitches, @p without_ties: a hanging
     * node whose parent is tied resolves to other DoFs with the tie than
     * without it.  Distributed, @p relevant holds the DoFs a rank reads
     * and writes: its locally relevant ones and every DoF of the
     * constraints (the stitch partners owned by other ranks).
     */
    void
    reinit(const dealii::AffineConstraints<double> &constraints,
           const dealii::AffineConstraints<double> *without_ties = nullptr,
           const dealii::IndexSet                  *relevant     = nullptr);

    /**
     * A body force b0 per reference volume [N/m^3] (nullptr: none, the
     * suture scenes); it enters as the external force int b0 . phi_i dV.
     * Used by the manufactured-solution verification.
     */
    void
    set_body_force(const dealii::TensorFunction<1, dim> *body_force);

    /**
     * Dead tractions per reference area [Pa] on the boundaries of the map's
     * ids (nullptr: none); the external force int t . phi_i dA.  The map
     * and its functions must outlive the system.
     */
    void
    set_tractions(
      const std::map<dealii::types::boundary_id,
                     const dealii::TensorFunction<1, dim> *> *tractions);

    /**
     * Follower pressures [Pa] on the deformed faces of the map's boundary
     * ids (nullptr: none): the nominal traction -p J F^-T N, with its
     * non-symmetric consistent tangent (solve it with LU).  The map and its
     * functions must outlive the system.
     */
    void
    set_pressures(const std::map<dealii::types::boundary_id,
                                 const dealii::Function<dim> *> *pressures);

    /** Follower pressures act: the tangent is not symmetric and the
     * loads have no potential. */
    bool
    has_follower_loads() const;

    /**
     * A law per region (nullptr: the constructor's material everywhere):
     * a cell takes (*laws)[its material id].  The vector must outlive the
     * system.
     */
    void
    set_regions(const std::vector<const Material<dim> *> *laws);

    /**
     * Small-strain linear elasticity instead of the finite-strain model:
     * stress C : eps(u) with the law's tangent C at F = I, strain
     * eps = sym Grad u, no geometric stiffness (a model reduction).
     */
    void
    set_small_strain(const bool small_strain);

    /**
     * The mixed formulation (see mixed.h; nullptr: the displacement one).
     * The material is then the isochoric part of the law.
     */
    void
    set_mixed(const DilatationProjection<dim> *projection);

    /**
     * Contact between two surfaces (nullptr: none).  Set it before reinit(),
     * whose pattern then couples the surfaces; enable_contact() switches
     * its forces on and off (contact 'auto' starts without them).
     */
    void
    set_contact(const ContactPair<dim> *contact);
    void
    enable_contact(const bool on);
    /** Whether the contact's tangent is its convex part (see
     * ContactPair::assemble()); the exact Hessian by default. */
    void
    set_convex_contact(const bool convex);
    /** whether contact forces are assembled */
    bool
    contact_enabled() const;
    /** The wall time this rank has spent in the contact's assembly (its
     * closest-point search and penalty terms), summed over the
     * assemblies: a part of the assembly time Newton reports. */
    double
    contact_time() const;
    /** How often an assembly found a point in contact with a face the
     * tangent's pattern did not couple with its own, and grew the pattern
     * (see assemble()). */
    unsigned int
    contact_pattern_growths() const;

    /**
     * Assemble at displacement @p u.  Always: the out-of-balance force
     * f = f_int - f_ext without constraints (its entries at constrained DoFs
     * are the reactions) and the state summary.  The condensed right-hand
     * side r = -C^T f (or, if @p with_residual is false, only the part the
     * inhomogeneities of @p constraints put there: the seed paper's
     * incremental scheme) and, with @p with_tangent, the condensed tangent,
     * so that K du = r with constraints.distribute(du) is one Newton (or
     * incremental) step.  Quadrature points with det F <= 0 are skipped
     * (their material is undefined); the summary reports them.
     *
     * With contact, the tangent's pattern couples the faces that were near
     * each other when it was built (ContactPair::add_nearby_faces()).  A
     * point that meets a face outside it grows the pattern by the faces
     * near each other at @p u (the earlier pairs kept, so that the
     * pattern only grows while the mesh stays), and the assembly runs
     * again on it.
     */
    StateSummary
    assemble(const VectorType                        &u,
             const dealii::AffineConstraints<double> &constraints,
             const bool                               with_tangent,
             const bool                               with_residual = true);

    /**
     * assemble() with the tangent, and for every lift l_k (a field with
     * its hanging nodes resolved; distributed: ghosted) the condensed load
     * -C^T K l_k of the unconstrained tangent K into @p loads[k] (resized
     * and zeroed here): the right-hand side of a problem K z = -K l_k
     * with the homogeneous @p constraints, whose l_k + z is the discrete
     * influence function of the reaction that l_k extracts (the dual
     * problems of error_estimate.h).
     */
    StateSummary
    assemble_with_lifts(const VectorType                        &u,
                        const dealii::AffineConstraints<double> &constraints,
                        const std::vector<VectorType>           &lifts,
                        std::vector<VectorType>                 &loads);

    /** The ranks of the mesh (MPI_COMM_SELF on a serial one). */
    MPI_Comm
    get_communicator() const;

    MatrixType tangent;
    VectorType rhs;
    VectorType internal_force;

  private:
    StateSummary
    assemble(const VectorType                        &u,
             const dealii::AffineConstraints<double> &constraints,
             const bool                               with_tangent,
             const bool                               with_residual,
             const std::vector<VectorType>           *lifts,
             std::vector<VectorType>                 *loads);

    const dealii::DoFHandler<dim>        &dof_handler;
    const dealii::Quadrature<dim>        &quadrature;
    const Material<dim>                  &material;
    const dealii::TensorFunction<1, dim> *body_force                  = nullptr;
    const std::map<dealii::types::boundary_id,
                   const dealii::TensorFunction<1, dim> *> *tractions = nullptr;
    const std::map<dealii::types::boundary_id, const dealii::Function<dim> *>
                                             *pressures       = nullptr;
    const std::vector<const Material<dim> *> *laws            = nullptr;
    bool                                      small_strain    = false;
    const ContactPair<dim>                   *contact         = nullptr;
    const DilatationProjection<dim>          *mixed           = nullptr;
    bool                                      contact_on      = false;
    bool                                      convex_contact  = false;
    double                                    contact_seconds = 0;
    /** The tangent's sparsity pattern from the cells, the constraints
     * reinit() was given and the contact's face pairs, and the tangent
     * sized to it. */
    void
    build_tangent_pattern();

    /** the V-wound is polygonal: a bilinear (trilinear) map is exact */
    const dealii::MappingQ1<dim> mapping;
    dealii::SparsityPattern      sparsity;
    /** what the pattern is built from: copies of reinit()'s arguments
     * (without_ties empty when none was given) and the faces the contact's
     * points may meet */
    dealii::AffineConstraints<double>    pattern_constraints;
    dealii::AffineConstraints<double>    pattern_without_ties;
    dealii::IndexSet                     relevant;
    typename ContactPair<dim>::FacePairs contact_pairs;
    unsigned int                         pattern_growths = 0;
    /** distributed: the displacement with the relevant DoFs as ghosts */
    VectorType ghosted;
  };
} // namespace Suture

#endif
