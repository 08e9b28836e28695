#ifndef suture_assembly_contact_h
#define suture_assembly_contact_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <array>
#include <optional>
#include <vector>

/**
 * Frictionless contact between two boundary surfaces of the tissue (the two
 * wound flanks), by a penalty on the penetration of the quadrature points
 * of each surface into the other -- the Gauss-point-to-segment scheme in
 * two half passes (each surface in turn is the slave, with half the
 * penalty), so that neither surface is preferred: a mirror-symmetric scene
 * stays mirror symmetric, and two blocks pressed together transmit a
 * uniform pressure.
 *
 * Why a penalty: the scene needs contact only to stop the flanks from
 * passing through each other near the apex, where the contact pressure is a
 * fraction of the stitch loads.  A penalty keeps the Newton system of
 * equilibrium.cc symmetric (the contact term is the Hessian of an energy of
 * the gap), adds no unknowns and no active-set loop, and works with both
 * linear solvers; its price is a penetration of p h / (alpha E') (contact
 * pressure p, face length h, plane-strain modulus E', factor alpha), a
 * known, reported fraction of an element.  An augmented Lagrangian would
 * remove it at the cost of an outer loop.
 *
 * The energy is Pi_c = sum over the quadrature points of both surfaces of
 * 1/2 eps <-g>^2 w, with g the signed normal distance of the deformed point
 * from its closest-point projection onto the nearest deformed face of the
 * other surface (negative inside), w the reference quadrature weight and
 * eps = alpha E' / (2 h).  The faces are the finite element's own (curved
 * for Q2), so that each half pass loads the other surface with the
 * consistent nodal forces of its pressure.  The gap's gradient per point
 * is analytic (the gap is stationary in the projection's parameters and
 * x_s - x is normal to the face: n for the point, -N_a n for node a); its
 * Hessian is the forward-AD derivative of that gradient, the projection's
 * parameters entering through one Newton step from their converged values,
 * which gives their exact first derivatives.  So the tangent is
 * consistent, geometric terms included.  In 3D the faces are the
 * hexahedra's quadrilaterals, parametrised over the unit square, h is the
 * square root of a face's area and the projection is Newton in two
 * parameters.  On a distributed mesh
 * each rank samples its own cells' faces and sees every face of the other
 * surface (gathered at construction).
 *
 * Self contact: a wound face that folds meets itself (the floor of a
 * U-shaped wound, pulled shut by stitches on its arc, creases at the
 * corners of the pockets between them, and one flank's surface is pressed
 * onto the same flank's surface).  With it, a point meets the faces of its
 * own surface too, except its own face and those that share a node with
 * it, and only where the two face each other, their outward normals within
 * 45 degrees of opposite: a part of the surface that has turned round.
 * That keeps a smooth surface (whose nearby faces point the same way) and
 * a wedge of tissue blunter than 45 degrees out of contact with
 * themselves.  A sharper wedge looks like a fold to it: near the tip of
 * the beak a tie pulls, points of one side lie behind the line of the
 * other through the tissue, and are pushed out.  Measured: on the coarse
 * contact scene of scenes/error_estimate_contact (0.5 mm bites, Q2) the
 * solution is unchanged, but the enriched error estimate, whose step moves
 * the bite ends strongly, goes from -28.7 to -190 N/m with self contact.
 * Telling the two apart needs the path (a fold's points were in front of
 * the face before they met it, a wedge's never were), so self contact is
 * off by default.  Depth alone does not tell them apart: a fold is
 * pierced deeply by a Newton predictor (6% of a face in the patch test).
 *
 * The half model ('Geometry/Domain = left_half') has one flank: its
 * contact is with the mirror image of that flank about the symmetry plane
 * x = x_c, whose node at X' = (2 x_c - X_0, X_1, ...) moves by
 * u' = (-u_0, u_1, ...) of its original node.  The second surface is then
 * the first's faces mirrored, with their DoFs and the sign of the mirror
 * component, and only the first surface's points are sampled (the second
 * pass of the full model is the mirror image of the first).  So the half
 * model's contact energy is half of the full model's in every symmetric
 * state and its forces are the full model's on the left half, to round-off:
 * the same gaps, penalty and tangent, rather than the flank against a rigid
 * plane, whose gap differs from the pair's wherever the flank is not
 * parallel to the plane (near the apex).
 */
namespace Suture
{
  /** What the contact does in one state. */
  template <int dim>
  struct ContactSummary
  {
    /** the penalty energy [J/m in 2D, J in 3D] */
    double energy = 0;
    /** the resultant of the contact forces on the first and on the second
     * surface [N/m in 2D, N in 3D]: equal and opposite */
    dealii::Tensor<1, dim> on_first, on_second;
    /** the largest penetration -g [m] and the largest -g / h */
    double max_penetration = 0, max_relative_penetration = 0;
    /** quadrature points in contact, and those of them in contact with
     * their own surface (self contact, across a fold) */
    unsigned int active_points = 0, fold_points = 0;
    /** points in contact with a face their own face is not paired with in
     * the tangent's pattern (assemble()'s @p pattern): their tangent is
     * left out, and the caller grows the pattern and assembles again */
    unsigned int outside_pattern = 0;
  };

  template <int dim>
  class ContactPair
  {
  public:
    /**
     * Contact between the faces with boundary ids @p first and
     * @p second, penalty eps = @p penalty_factor
     * @p modulus / (2 h) (h the size of the face of the point:
     * its length, or the square root of its area in 3D).  Every
     * face is sampled with @p n_points Gauss points.  With
     * @p self_contact each surface's points meet its own faces too where
     * it folds onto itself (see the class documentation).
     */
    ContactPair(const dealii::Mapping<dim>      &mapping,
                const dealii::DoFHandler<dim>   &dof_handler,
                const dealii::types::boundary_id first,
                const dealii::types::boundary_id second,
                const double                     penalty_factor,
                const double                     modulus,
                const unsigned int               n_points,
                const bool                       self_contact = false,
                const std::optional<double>      mirror       = {});

    /** Contact between the faces with any of the ids @p first and those
     * with any of @p second (the left and the right faces of several
     * wounds).  With a @p mirror plane x = *mirror, @p second is not read:
     * the faces of @p first meet their mirror images (the half model, see
     * the class documentation). */
    ContactPair(const dealii::Mapping<dim>                    &mapping,
                const dealii::DoFHandler<dim>                 &dof_handler,
                const std::vector<dealii::types::boundary_id> &first,
                const std::vector<dealii::types::boundary_id> &second,
                const double                                   penalty_factor,
                const double                                   modulus,
                const unsigned int                             n_points,
                const bool                  self_contact = false,
                const std::optional<double> mirror       = {});

    /**
     * For each face (an index into the faces of both surfaces), the sorted
     * faces its points may meet: the tangent's pattern couples the DoFs of
     * each such pair, and nothing else of the two surfaces.  Coupling every
     * DoF of both surfaces with every other (any point may meet any face)
     * is a dense block: it made a Newton iteration of the contact scene
     * 1.76 times as costly as without contact.
     */
    using FacePairs = std::vector<std::vector<unsigned int>>;

    /**
     * Add to @p pairs (sized here if empty) the faces that may meet at
     * displacement @p u (ghosted like for assemble()): those whose deformed
     * nodes' boxes, each widened by @p reach times its face's size, overlap
     * (an R-tree search: O(n log n) in the faces).  A point in contact
     * lies in its face's box and at most a face size from its foot on the
     * other face (assemble() leaves deeper points out), so that every pair
     * in contact at @p u is among them.  With self contact a face's own
     * surface is searched too.  Returns how many pairs it added.
     */
    template <class VectorType>
    std::size_t
    add_nearby_faces(const VectorType &u,
                     FacePairs        &pairs,
                     const double      reach = 1) const;

    /**
     * Couple the DoFs of each face with those of the faces @p pairs lists
     * for it, and the DoFs they are constrained to in @p constraints.
     * Distributed: the rows of @p dsp's row index set.
     */
    void
    add_couplings(dealii::DynamicSparsityPattern          &dsp,
                  const dealii::AffineConstraints<double> &constraints,
                  const FacePairs                         &pairs) const;

    /**
     * Add the contact forces at displacement @p u (distributed: with every
     * surface DoF as a ghost) to @p internal_force, and (through
     * @p constraints, like a cell) their negative to @p rhs if
     * @p with_residual and their Jacobian to @p tangent if @p with_tangent.
     * Each rank adds the points of its own cells (the vectors and the matrix
     * are compressed by the caller); the summary is over all ranks.  With
     * @p lifts (ghosted like @p u; only with the tangent), each point's
     * -K l_k is added to (*@p loads)[k] too, as
     * EquilibriumSystem::assemble_with_lifts() does for the cells.
     *
     * With @p convex each point's tangent is its penalty Hessian
     * eps w (grad g grad g^T + g H_g) with its negative eigenvalues left
     * out (in the point's dim + m dim coordinates): positive semidefinite.
     * The curvature term g H_g is negative where a penetrating point
     * slides over the other face (it is an energy of the overlap, which
     * sliding can lower): in the whole section the two flanks' relative
     * sliding, an antisymmetric motion, makes the tangent indefinite in
     * the iterations that press the faces deep into each other (measured
     * on the contact scene: 25 of 68 solves), where the half model, whose
     * flank slides with its mirror image, has none.  That is the penalty's
     * artefact, not a loss of stability, and the Newton iteration uses
     * this tangent where the exact one is not positive definite
     * (LinearSolver::solve()).
     *
     * With the tangent, @p pattern lists the face pairs @p tangent's
     * sparsity pattern couples (add_couplings()): a point in contact with
     * a face outside it adds its forces but not its tangent, and is
     * counted in the summary's outside_pattern.
     */
    template <class MatrixType, class VectorType>
    ContactSummary<dim>
    assemble(const VectorType                        &u,
             const dealii::AffineConstraints<double> &constraints,
             const bool                               with_tangent,
             const bool                               with_residual,
             MatrixType                              &tangent,
             VectorType                              &rhs,
             VectorType                              &internal_force,
             const std::vector<VectorType>           *lifts   = nullptr,
             std::vector<VectorType>                 *loads   = nullptr,
             const bool                               convex  = false,
             const FacePairs                         *pattern = nullptr) const;

    /**
     * How close the surfaces have come at @p u (ghosted like for
     * assemble()): the smallest signed gap over a point's face size, over
     * the points of every rank that see a face they could meet (the
     * faces that touch the point's own face by construction, at a shared
     * node, left out); +infinity if none does.  Below zero a point is in
     * contact.
     */
    template <class VectorType>
    double
    closest_approach(const VectorType &u) const;

    /** Every DoF of both surfaces: the ghosts a rank needs. */
    dealii::IndexSet
    surface_dof_set() const;

  private:
    /** A quadrature point of either surface. */
    struct SurfacePoint
    {
      /** the face's DoFs, their shape values and components here */
      std::vector<dealii::types::global_dof_index> dofs;
      std::vector<double>                          phi;
      std::vector<unsigned int>                    component;
      dealii::Point<dim>                           X;
      /** reference weight [m^(dim-1)], penalty eps [Pa/m] and face size
       * (length; square root of the area in 3D) */
      double weight, penalty, h;
      /** 0: the first surface, 1: the second */
      unsigned int surface;
      /** its own face (an index into faces) and, with self contact, its
       * parameters there */
      unsigned int                own_face;
      std::array<double, dim - 1> xi_own;
    };
    /** A face of a surface as the other surface's points see it. */
    struct Face
    {
      /** its nodes: their DoFs per component and reference positions; the
       * face is x(xi) = sum_a N_a(xi) x_a over xi in [0, 1]^(dim - 1),
       * N_a the tensor product of the 1D Lagrange polynomials of the
       * parameters @p grid (the unit cell's support points along an edge),
       * node a at grid[index[a][k]] in direction k */
      std::vector<std::array<dealii::types::global_dof_index, dim>> dofs;
      std::vector<dealii::Point<dim>>                               X;
      std::vector<std::array<unsigned int, dim - 1>>                index;
      std::vector<double>                                           grid;
      /** n = sign n_xi / |n_xi| points out of the body, with n_xi = R x_0
       * in 2D (R the rotation by +90 degrees) and x_0 x x_1 in 3D */
      double       sign;
      unsigned int surface;
      /** the mirror image of a face of the first surface (the half
       * model): its nodes move by the mirror image of their DoFs' values */
      bool mirrored = false;
      /** the sign a DoF of component @p c enters the node's position
       * with: -1 for the mirror component of a mirrored face */
      double
      component_sign(const unsigned int c) const
      {
        return mirrored && c == 0 ? -1. : 1.;
      }
      /** the faces of either surface that share a node with this one,
       * itself included (sorted indices into faces) */
      std::vector<unsigned int> touching;
      /** 2D: at each end node of the face shared with another face of its
       * surface, that face and the node's index there */
      struct Corner
      {
        unsigned int node, other_face, other_node;
      };
      std::vector<Corner> corners;
    };

    /** The face of the other surface (or, with self contact, of its own,
     * across a fold) nearest to a point: its signed gap and parameters. */
    struct Nearest
    {
      static constexpr unsigned int no_corner = -1;
      const Face                   *face      = nullptr;
      double                        gap       = 0;
      std::array<double, dim - 1>   xi{};
      /** the face's node whose distance is the gap (a point inside a
       * concave corner of the surface), or no_corner */
      unsigned int corner = no_corner;
      /** the deformed point, and the round-off of its coordinates */
      std::array<double, dim> xs{};
      double                  round_off = 0;
    };

    /** The nearest face to @p p at @p u (none: face is nullptr); with
     * @p proximity the faces touching the point's own face are left out
     * (closest_approach()). */
    template <class VectorType>
    Nearest
    nearest_face(const SurfacePoint &p,
                 const VectorType   &u,
                 const bool          proximity) const;

    std::vector<SurfacePoint> points;
    std::vector<Face>         faces;
    bool                      self_contact;
    /** the x of the mirror plane (the half model) */
    std::optional<double> mirror;
    /** every DoF of both surfaces */
    std::vector<dealii::types::global_dof_index> surface_dofs;
    dealii::types::global_dof_index              n_dofs;
    MPI_Comm                                     comm;
  };
} // namespace Suture

#endif
