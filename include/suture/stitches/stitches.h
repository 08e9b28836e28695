#ifndef suture_stitches_stitches_h
#define suture_stitches_stitches_h

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/types.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>

#include <suture/mesh/boundary_ids.h>
#include <suture/mesh/wound.h>
#include <suture/stitches/stitch_parameters.h>

#include <functional>
#include <set>
#include <utility>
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
   * The sites k = 1..n of @p faces and, with @p vertices_needed, the
   * vertices of boundary faces with id left_flank / right_flank that sit
   * at each site's (x, y): then throws InputError if a site is not a
   * vertex of its flank, or if the two flanks of a site carry different
   * numbers of vertices.  On the half domain (@p half_domain) the right
   * flank is the mirror image and carries none.  The faces are those of
   * wound @p wound (ids BoundaryIds::wound_face(wound, ...)), and its
   * sites are numbered from @p first_site + 1 on.
   */
  template <int dim>
  std::vector<StitchSite>
  locate_stitch_sites(const dealii::Triangulation<dim> &triangulation,
                      const WoundFaces                 &faces,
                      const bool                        half_domain     = false,
                      const bool                        vertices_needed = true,
                      const unsigned int                wound           = 0,
                      const unsigned int                first_site      = 0);

  /**
   * When each stitch is pulled: the load parameter t runs over the
   * increments; in sequential mode stitch number p of the insertion order
   * (0-based) closes while t goes from p to p + 1, in simultaneous mode all
   * of them while t goes from 0 to 1.  A loading phase of
   * 'Scene/Load increments' comes first, over t = 0..1, and shifts the
   * stitches by 1.  Increment 0 is the reference state.
   */
  class LoadSequence
  {
  public:
    /** With @p n_wounds wounds each ties the Stitches section's sequence
     * on its own sites, wound after wound. */
    explicit LoadSequence(const Parameters::Stitches &stitches,
                          const unsigned int          load_increments = 0,
                          const unsigned int          n_wounds        = 1);

    /** Number of increments after the reference state. */
    unsigned int
    n_increments() const;

    /** Load parameter after increment i. */
    double
    time(const unsigned int increment) const;

    /** The load parameter at which the first stitch starts. */
    double
    stitch_start() const;

    /** The site indices in tying order. */
    const std::vector<unsigned int> &
    sequence() const;

    /**
     * How far stitch @p site has been pulled at load @p t: 0 (not yet
     * inserted) .. 1 (pulled by its whole closure).
     */
    double
    progress(const unsigned int site, const double t) const;

    /**
     * Where the piece of the load path holding @p t begins: the last load
     * at or before it where a stitch is inserted or finished (or the
     * loading phase ends), so that every stitch's progress is linear from
     * there to the next such load.  Arc-length steps extrapolate the
     * ties linearly, and go back no further.
     */
    double
    piece_start(const double t) const;

  private:
    std::vector<unsigned int> order;
    unsigned int              increments_per_stitch;
    bool                      simultaneous;
    /** of the loading phase before the stitches */
    unsigned int load_increments;
  };

  /**
   * One scalar tie of a stitch: the displacement component @p component of
   * the left-flank DoF @p dof follows the partner point on the right flank,
   *   u_dof = sum_j w_j u_j + c,
   * where the partner is interpolated from the right flank's DoFs j (weight
   * 1 on one DoF when the partner is a node).  c ramps from its value when
   * the stitch is inserted to the reference gap X_R - X_L, at which the two
   * points coincide in the deformed configuration.
   *
   * On the half domain the partner is the node's own mirror image across
   * x = x_c, whose x displacement is -u_dof: a mirrored line has no
   * partner DoFs, its offset is 2 u_dof, and its constraint is
   * u_dof = c / 2.  Offsets, gaps and targets mean what they mean on the
   * whole section.
   */
  struct TieLine
  {
    /** stitch site k (1-based) */
    unsigned int site;
    /** the constrained left-flank DoF and its displacement component */
    dealii::types::global_dof_index dof;
    unsigned int                    component;
    /** (right-flank DoF, interpolation weight) */
    std::vector<std::pair<dealii::types::global_dof_index, double>> partners;
    /** (X_R - X_L)[component] of the tied points [m] */
    double reference_gap;
    /** u_dof - sum_j w_j u_j when the stitch was inserted [m] */
    double insertion_offset = 0;
    /** the partner is the mirror image of the node (half domain) */
    bool mirrored = false;

    /** u_dof - sum_j w_j u_j of the displacement @p u (distributed: with
     * the tied DoFs as ghosts) */
    template <class VectorType>
    double
    offset(const VectorType &u) const
    {
      if (mirrored)
        return 2 * u(dof);
      double c = u(dof);
      for (const auto &[j, w] : partners)
        c -= w * u(j);
      return c;
    }
  };

  /**
   * The tie lines of the stitches at @p tied_sites: every left-flank node
   * whose distance from the site, measured along the flank, is at most half
   * the bite width (the site's node alone for bite width 0), tied to the
   * point at the same fraction of the right flank's arc length (for the V:
   * at its reference height), at its z.  Throws InputError if a site has
   * no node within its bite.  The left
   * flank gets the constraints, so a line's DoF never appears as another
   * line's partner.  Throws if a partner lies off the mesh.  On a distributed
   * mesh every rank gets every line: the flank nodes and the partners each rank
   * finds on its own cells are gathered. In 3D with @p suture_z (interrupted
   * sutures) only the nodes within half the bite of one of these z take part
   * (the node layer at each z for bite width 0); throws if a suture finds none.
   * With @p half_domain the lines are mirrored ones of the x
   * component alone: by symmetry the other components of a tie hold by
   * themselves and carry no force.  The faces are those of wound @p wound,
   * @p tied_sites its own site numbers 1..n, and a line's site is
   * @p first_site plus its own.
   */
  template <int dim>
  std::vector<TieLine>
  make_tie_lines(const dealii::Mapping<dim>      &mapping,
                 const dealii::DoFHandler<dim>   &dof_handler,
                 const WoundFaces                &faces,
                 const std::vector<unsigned int> &tied_sites,
                 const double                     bite_width,
                 const bool                       half_domain = false,
                 const std::vector<double>       &suture_z    = {},
                 const unsigned int               wound       = 0,
                 const unsigned int               first_site  = 0);

  /**
   * The constraints of the load step from @p t_a to @p t_b: @p base (open)
   * with the lines of every stitch inserted by @p t_b, in @p step with the
   * gap increment the step prescribes, closure_fraction * (progress(t_b) -
   * progress(t_a)) * (reference gap - insertion offset), as inhomogeneity
   * (for the first solve), in @p correction homogeneous (for the Newton
   * corrections).  Both are closed.  @p step starts from @p step_base
   * instead when given: @p base with the step's other prescribed
   * increments (a scene's prescribed displacements).
   */
  void
  make_step_tie_constraints(
    const std::vector<TieLine>              &lines,
    const LoadSequence                      &load,
    const double                             closure_fraction,
    const double                             t_a,
    const double                             t_b,
    const dealii::AffineConstraints<double> &base,
    dealii::AffineConstraints<double>       &step,
    dealii::AffineConstraints<double>       &correction,
    const dealii::AffineConstraints<double> *step_base = nullptr);

  /**
   * The DoFs among the ends of @p lines that @p supports holds (a line of
   * its own, without entries), on every rank: each rank names those of
   * its own DoFs @p owned (collective over @p comm).
   */
  std::set<dealii::types::global_dof_index>
  held_tie_dofs(const std::vector<TieLine>              &lines,
                const dealii::AffineConstraints<double> &supports,
                const dealii::IndexSet                  &owned,
                const MPI_Comm                           comm);

  /** Whether the supports hold every right-face partner of @p line
   * (@p held, from held_tie_dofs()). */
  bool
  partners_held(const TieLine                                   &line,
                const std::set<dealii::types::global_dof_index> &held);

  /**
   * A tie component whose DoF a support holds (@p held, from
   * held_tie_dofs()) is redundant where the support holds its partners too
   * and the faces are not apart in that component (|reference gap| below
   * @p tolerance): the support already keeps the two ends together, and
   * the line is removed from @p lines.  Where the support holds the DoF
   * but not the partners, or keeps the faces apart, the two contradict:
   * those lines are returned (and kept).
   */
  std::vector<TieLine>
  drop_held_ties(std::vector<TieLine>                            &lines,
                 const std::set<dealii::types::global_dof_index> &held,
                 const double                                     tolerance);

  void
  add_tie_constraints(
    const std::vector<TieLine>                   &lines,
    const std::function<bool(const TieLine &)>   &active,
    const std::function<double(const TieLine &)> &inhomogeneity,
    dealii::AffineConstraints<double>            &constraints);
} // namespace Suture

#endif
