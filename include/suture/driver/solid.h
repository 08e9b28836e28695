#ifndef suture_driver_solid_h
#define suture_driver_solid_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/index_set.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/vector.h>

#include <suture/adaptivity/error_estimate.h>
#include <suture/assembly/contact.h>
#include <suture/assembly/equilibrium.h>
#include <suture/assembly/loads.h>
#include <suture/assembly/mixed.h>
#include <suture/input/parameters.h>
#include <suture/io/diagnostics.h>
#include <suture/io/output.h>
#include <suture/material/material.h>
#include <suture/material/material_parameters.h>
#include <suture/mesh/geometry.h>
#include <suture/solver/linear_algebra.h>
#include <suture/solver/linear_solver_parameters.h>
#include <suture/solver/newton.h>
#include <suture/stitches/stitch_set.h>
#include <suture/stitches/stitches.h>

#include <functional>
#include <map>
#include <memory>
#include <vector>

namespace Suture
{
  /**
   * What a run reports per increment: the load, the tension of every
   * inserted stitch and the deformed gap of every site (open ones too).
   */
  struct RunHistory
  {
    /** the inserted sites, ascending */
    std::vector<unsigned int> sites;
    std::vector<double>       load;
    /** tension[i][j]: stitch sites[j] after increment i [N/m or N] */
    std::vector<std::vector<double>> tension;
    /** inserted[i][j]: stitch sites[j] is tied after increment i */
    std::vector<std::vector<bool>> inserted;
    /** gap[i][k - 1]: site k after increment i [m] */
    std::vector<std::vector<double>> gap;
  };

  /**
   * A final state as a refinement study sees it: the resolution, what the
   * run has cost up to it and its quantities of interest.
   */
  struct StudySample
  {
    /** 0: the final increment; c: after c cycles of final-state refinement */
    unsigned int cycle;
    unsigned int cells;
    unsigned int dofs;
    /** linear solves so far */
    unsigned int newton_iterations;
    /** wall times so far [s]: all, assembly, linear solves, output */
    double wall_time, assembly_time, solve_time, output_time;
    /** name, value: tension_k, tension_sum, energy, ux/uy at surface
     * points, max_principal_stress */
    std::vector<std::pair<std::string, double>> quantities;
    /** with 'Error estimate/Stitch forces': name (tension_k, tension_sum),
     * estimated error eta ~ Q - Q_h; else empty */
    std::vector<std::pair<std::string, double>> estimated_errors;

    /** The value of quantity @p name, NaN if there is none. */
    double
    quantity(const std::string &name) const;
    /** The estimated error of quantity @p name, NaN if there is none. */
    double
    estimated_error(const std::string &name) const;
  };

  /**
   * Whether the run of @p parameters uses Trilinos' distributed vectors and
   * matrices ('Linear solver/Back end'; 'auto': on more than one MPI rank)
   * rather than deal.II's own (one rank).  Throws InputError when deal.II's
   * are asked of more than one rank.
   */
  bool
  use_trilinos(const Parameters::AllParameters &parameters);

  /**
   * The tissue section being sutured: mesh, finite element space, supports
   * and stitch constraints, the load sequence, the equilibrium iterations
   * of every increment and what each converged increment writes.  Shaped
   * after step-44 (public run() only) and step-40 (one driver on 1..N MPI
   * ranks): the mesh is always p4est's parallel::distributed::Triangulation,
   * each rank assembling its own cells.  @p LA is the linear-algebra back
   * end (linear_algebra.h): deal.II's vectors and matrices on one rank
   * (UMFPACK), Trilinos' on any number.
   */
  template <int dim, class LA = SerialAlgebra>
  class Solid
  {
  public:
    using VectorType = typename LA::Vector;

    /**
     * @p prm holds the parsed file, written as the run's resolved
     * parameters.
     */
    Solid(const Parameters::AllParameters &parameters,
          const dealii::ParameterHandler  &prm);

    /**
     * Tie the stitches increment by increment and write every converged
     * increment.  Throws SolveFailure (after writing all converged
     * increments; on every rank) when an increment cannot be solved.
     */
    void
    run();

    /**
     * run(), but a SolveFailure is returned as its message (empty when the
     * run converged), for studies that go on with their other runs.
     */
    std::string
    run_reporting_failure();

    /**
     * Build the mesh, locate the stitch sites and set up the system, as
     * run() does, then stop without writing anything.
     */
    void
    check();

    /** The increments run so far. */
    const RunHistory &
    history() const;

    /**
     * Record a StudySample of the final state, and of every cycle of
     * final-state refinement: displacements at the top-surface points of
     * abscissae @p surface_x, and the largest first principal stress
     * farther than @p exclusion_radius from the apex and the tied sites.
     */
    void
    sample_final_states(const std::vector<double> &surface_x,
                        const double               exclusion_radius);

    /** The samples recorded so far. */
    const std::vector<StudySample> &
    samples() const;

    /**
     * The skin surface at the current state: every vertex of the boundary
     * @p surface (a physical name of the mesh file; the built-in V's is
     * its top surface, 'top') with its reference position and its
     * displacement along the unit vector of @p normal, sorted by position,
     * on every rank (collective).
     */
    std::vector<std::pair<dealii::Point<dim>, double>>
    surface_profile(const std::string          &surface,
                    const dealii::Tensor<1, 3> &normal);

    /** Largest |principal Green-Lagrange strain| of the last state. */
    double
    max_strain() const;

  private:
    /** The coarse mesh on every rank, refined by p4est; the stitch sites
     * located on it. */
    void
    make_grid();
    /** After refinement: a warning if a new point of a file's curved face
     * stayed on the coarse facets (cad_manifold.h). */
    void
    warn_failed_projections();
    /** DoFs, constraints, tie lines, the equilibrium system and the linear
     * solver of the current mesh. */
    void
    setup_system();
    /**
     * The DoFs this rank reads: its locally relevant ones, both ends of
     * every tie, the hanging-node lines of tie partners that other ranks
     * own (and what they hang from), every DoF of the contact surfaces.
     * Returns those remote hanging-node lines.
     */
    std::map<dealii::types::global_dof_index,
             std::vector<std::pair<dealii::types::global_dof_index, double>>>
    make_relevant_dofs();
    /** The supports of the boundary conditions on @p dofs (this mesh's
     * space or the error estimate's) into @p constraints, with the
     * prescribed displacements held at zero as well unless
     * @p with_prescribed is false. */
    void
    add_supports(const dealii::DoFHandler<dim>     &dofs,
                 dealii::AffineConstraints<double> &constraints,
                 const bool with_prescribed = true) const;
    /**
     * The estimated discretisation error of the tension of each stitch of
     * @p forces at the current state (ReactionErrorEstimator; the same
     * state is estimated once).
     */
    const std::vector<GoalEstimate> &
    stitch_errors(const std::vector<StitchForce<dim>> &forces);
    /** After stitch_errors(): the estimates of the other goals, each with
     * its table column's name: 'energy' (of the whole section) with
     * 'Error estimate/Energy', probe_k_ux, .. with 'Probe displacements'. */
    std::vector<std::pair<std::string, GoalEstimate>>
    functional_errors() const;
    /** hanging nodes (with @p remote lines) and supports */
    void
    make_constraints(
      const std::map<
        dealii::types::global_dof_index,
        std::vector<std::pair<dealii::types::global_dof_index, double>>>
        &remote);
    /**
     * The constraints of the step from load @p t_a to @p t_b: @p step with
     * the stitch gap increments as inhomogeneities (for the first solve),
     * @p correction homogeneous (for the Newton corrections).  Records the
     * insertion offset (and state) of every stitch inserted in this step.
     */
    void
    make_step_constraints(const double                       t_a,
                          const double                       t_b,
                          dealii::AffineConstraints<double> &step,
                          dealii::AffineConstraints<double> &correction);
    /**
     * One load step from the current solution with solve_load_step(): the
     * iterations and times are counted, and a converged report becomes
     * the state's.  On failure the solution holds the last iterate.
     */
    StepReport
    solve_step(const dealii::AffineConstraints<double> &step,
               const dealii::AffineConstraints<double> &correction,
               const VectorType *held_residual = nullptr);
    /**
     * march_load_steps() from @p a to @p b, the solution restored after
     * every failed @p attempt; the cuts are counted in the increment's.  On
     * return the solution is the converged state at @p b.
     */
    void
    march(const double                                     a,
          const double                                     b,
          const std::string                               &what,
          const std::function<StepReport(double, double)> &attempt,
          const std::function<
            void(const StepReport &, double, double, unsigned int)> &give_up);
    /** Solve the load step [t_a, t_b] of @p increment with march(). */
    void
    advance(const unsigned int increment, const double t_a, const double t_b);
    /**
     * Estimate, mark and refine (and coarsen) the mesh at the load of
     * @p increment, transfer the displacement and the stitches' insertion
     * states (p4est's SolutionTransfer), and re-equilibrate on the new mesh
     * (reequilibrate()).  If that fails, warn and solve increments
     * 1..@p increment afresh on the new mesh (solve_afresh()).
     */
    void
    refine_mesh(const unsigned int increment);
    /**
     * Re-equilibrate the transferred state at load @p t: a homotopy from
     * the transferred state (pseudo load 0, which it satisfies) to
     * equilibrium (pseudo load 1) that holds the share 1 - b of the
     * transferred state's residual and pulls the ties it does not meet to
     * their targets, so that a halved step is a smaller problem; march()
     * cuts it.  Throws SolveFailure when the cuts run out.
     */
    void
    reequilibrate(const double t);
    /** Solve increments 1..@p last from the undeformed state on the
     * current mesh (the stitches' insertion states cleared). */
    void
    solve_afresh(const unsigned int last);
    /**
     * The fields a mesh change or a checkpoint carries, ghosted: the
     * displacement, then the insertion state of each stitch of @p sites
     * (set to the inserted ones, ascending).
     */
    std::vector<VectorType>
    carried_fields(std::vector<unsigned int> &sites);
    /**
     * Take carried @p fields (in carried_fields() order for the stitches
     * @p sites) as the state on this mesh; each tie's insertion offset is
     * recomputed from its stitch's state (a new mesh or partition has
     * other tie lines).
     */
    void
    take_carried_fields(const std::vector<VectorType>   &fields,
                        const std::vector<unsigned int> &sites);
    /** The internal force with each hanging node's share moved to the DoFs
     * it hangs from (AffineConstraints::condense), with ghosts: its entries
     * at supports and ties are the reactions. */
    VectorType
    condensed_force() const;
    /** The solution with the relevant DoFs readable. */
    const VectorType &
    ghosted_solution();
    /** The solution, every entry on every rank (collective), for the
     * nodal diagnostics. */
    const dealii::Vector<double> &
    localized_solution();
    /**
     * Why a failed step likely failed, when there is evidence: tangents
     * that were not positive definite (a loss of stability), the material
     * (St. Venant-Kirchhoff below a stretch of 0.7); else empty.
     */
    std::string
    material_diagnosis(const StepReport &report) const;
    /** Where the last tangent that was not positive definite failed its
     * Cholesky factorisation: the DoF and its reference position. */
    std::string
    indefinite_location() const;
    /** The strain energy of the whole section (twice the half domain's). */
    double
    section_energy() const;
    /** Reference position of the far end of the left wound face (the top
     * corner of the V's left flank). */
    dealii::Point<dim>
    left_flank_corner() const;
    /** The displacement of the left face's far end in @p all (every
     * DoF), a component shorter than the faces' tolerance (round-off
     * where a symmetry holds it at 0) as 0. */
    dealii::Tensor<1, dim>
    corner_displacement(const dealii::Vector<double> &all) const;
    /** How far the deformed wound faces in @p all (every DoF) cross each
     * other (on the half domain: the left flank its mirror image), 0 below
     * the faces' tolerance (faces that touch, e.g. at closed ties or where
     * the two faces of a wound share an edge, cross by round-off). */
    double
    flank_crossing(const dealii::Vector<double> &all) const;
    /** The built-in V-wound (any route but 'Mesh/Generator = file'): its
     * mirror symmetry and top-surface points apply. */
    bool
    v_scene() const;
    /** The scene has wound faces (the V, or a file scene that names
     * them). */
    bool
    has_wound() const;
    /** The name of a boundary id of the mesh. */
    std::string
    boundary_name(const dealii::types::boundary_id id) const;
    /** The law per material id, or nullptr with one law. */
    const std::vector<const Material<dim> *> *
    region_laws() const;
    /** The contact between the wound faces ('Contact') on @p dofs: the
     * run's space, or the error estimate's enriched one, sampled at
     * degree + 1 Gauss points per face. */
    std::unique_ptr<ContactPair<dim>>
    make_contact(const dealii::DoFHandler<dim> &dofs) const;
    /** The scene's loads on the named boundaries (after the mesh). */
    void
    make_scene_loads();
    /** Set the load parameter @p t of the scene's loads (if any). */
    void
    set_load(const double t);
    /** The gmsh file the coarse mesh is made of (empty: none). */
    std::string
    mesh_input_file() const;
    /** The sites the sequence ties, ascending. */
    std::vector<unsigned int>
    tied_sites() const;
    /** The displacement at 'Output/Probe points' point @p k of the ghosted
     * @p u of @p dofs (nullptr: the run's space; collective). */
    dealii::Vector<double>
    probe_displacement(const std::size_t              k,
                       const VectorType              &u,
                       const dealii::DoFHandler<dim> *dofs = nullptr) const;
    /** Forces below this are round-off: 1e-9 of the larger of the applied
     * load and the reactions of the last converged step. */
    double
    force_floor() const;
    /** The resultant of the dead loads of the last converged step (its
     * round-off shown as 0). */
    dealii::Tensor<1, dim>
    applied_load() const;
    /** The reaction of every named support and prescribed boundary of a
     * file scene, by name, from the (condensed) @p force; round-off as 0.
     * Collective. */
    std::vector<std::pair<std::string, dealii::Tensor<1, dim>>>
    held_reactions(const VectorType &force) const;
    void
    record_sample(const double t, const unsigned int cycle);
    void
    output_results(const unsigned int increment);
    /** The deformed positions of the two ends (left, right; the z = 0
     * face in 3D) of each stitch of @p forces: at a node its nodal
     * displacement, elsewhere (a bite's site between nodes) the field's
     * value there (collective). */
    std::vector<dealii::Point<dim>>
    stitch_ends(const std::vector<StitchForce<dim>> &forces,
                const dealii::Vector<double>        &all) const;
    /** <run folder>/stitch_forces-NNNN.csv: each tied stitch's deformed
     * ends (@p ends, from stitch_ends()), tension, force and gap, with a
     * units row (rank 0). */
    void
    write_stitch_forces(const unsigned int                     increment,
                        const std::vector<StitchForce<dim>>   &forces,
                        const std::vector<dealii::Point<dim>> &ends) const;
    /** <run folder>/checkpoint */
    std::string
    checkpoint_file() const;
    /**
     * The converged state after @p increment: the mesh with the
     * displacement and the insertion states (triangulation.save(), p4est's
     * SolutionTransfer; any number of ranks can read it) and, from rank 0,
     * an archive with the parameters, the table and the series
     * (source/driver/checkpoint.cc).  The archive is renamed into place last
     * and names its mesh files: a run killed at any moment leaves a complete
     * checkpoint.
     */
    void
    write_checkpoint(const unsigned int increment);
    /**
     * Build the mesh and the state of the checkpoint (InputError when there
     * is none, it is not this run's, or the parameters differ); the
     * checkpointed @p records of the series.  Returns its increment.
     */
    unsigned int
    read_checkpoint(std::vector<std::pair<double, std::string>> &records);
    /** Remember what the mesh was built from (@p coarse, and the gmsh file
     * if any): a checkpoint records it, a restart compares. */
    void
    fingerprint_mesh(const dealii::Triangulation<dim> &coarse);
    /** CRC-32 of the coarse mesh and of the gmsh file (0 for builtin) */
    std::pair<std::uint32_t, std::uint32_t> mesh_source{0, 0};
    void
    print_progress(const unsigned int increment) const;
    void
    print_summary();
    /** What the model leaves out, said by the run itself (warnings that
     * reach the user whatever the verbosity). */
    void
    print_model_warnings(const std::vector<unsigned int> &pushing);
    /**
     * Solve the whole sequence again from u = 0 on the current mesh and
     * print how far the current state lies from that fresh solve.
     */
    void
    compare_with_fresh_solve();

    const Parameters::AllParameters &parameters;
    const dealii::ParameterHandler  &prm;
    const MPI_Comm                   comm;
    const bool                       test_mode;

    dealii::ConditionalOStream pcout;
    dealii::ConditionalOStream vout;
    /** the warnings: on rank 0 whatever the verbosity */
    dealii::ConditionalOStream wout;
    dealii::TimerOutput        timer;
    dealii::Timer              wall_clock;

    /** the V-wound's geometry (v_scene() only) */
    const VWound geometry;
    /** the boundary ids of the mesh by name */
    BoundaryNames boundary_names;
    /** the sites, the load sequence, the tie lines and their insertion
     * states */
    StitchSet<dim, VectorType>     stitches;
    std::unique_ptr<Material<dim>> material;
    /** the tissue regions' laws ('Scene/Regions'), and every law by
     * material id (0: material; nullptr without regions) */
    std::vector<std::unique_ptr<Material<dim>>> region_materials;
    std::vector<const Material<dim> *>          laws;
    /** a file scene's prescribed displacements and dead loads (nullptr:
     * none) */
    std::unique_ptr<SceneLoads<dim>> loads;
    /** the DoFs whose displacement 'Scene/Prescribed displacements' sets
     * (lines of base; those of a support or a hanging node excluded) */
    std::vector<dealii::types::global_dof_index> prescribed_dofs;

    dealii::parallel::distributed::Triangulation<dim> triangulation;
    const dealii::MappingQ1<dim>                      mapping;
    const dealii::FESystem<dim>                       fe;
    dealii::DoFHandler<dim>                           dof_handler;
    const dealii::QGauss<dim>                         quadrature;
    /** 'Geometry/Domain = left_half': the mirrored half is modelled */
    const bool half_domain;
    /** this rank's DoFs; and those it reads, every tied DoF among them */
    dealii::IndexSet owned, relevant;
    /** the hanging nodes (closed; with the lines of hanging stitch partners
     * that other ranks own) */
    dealii::AffineConstraints<double> hanging;
    /** the supports alone (closed), whose forces are the reactions */
    dealii::AffineConstraints<double> supports;
    /** hanging nodes and supports: open (the stitches are added per step)
     * and closed */
    dealii::AffineConstraints<double> base, closed_base;
    VectorType                        solution, ghosted;
    dealii::Vector<double>            localized;
    std::vector<bool>                 reaction_dofs;

    /** contact between the wound faces ('Contact/Mode' on or auto) */
    std::unique_ptr<ContactPair<dim>> contact;
    /** the mixed formulation's pressure projection (nullptr: displacement) */
    std::unique_ptr<DilatationProjection<dim>> mixed;
    /** its forces act (from the start with 'on', from the first crossing
     * with 'auto') */
    bool                                        contact_active = false;
    std::unique_ptr<EquilibriumSystem<dim, LA>> system;
    LinearSolver                                linear_solver;
    std::unique_ptr<NodalGeometry<dim>>         nodes;
    /** 'Error estimate/Stitch forces': the estimator, its last estimates
     * and the state they belong to (linear solves so far, DoFs) */
    std::unique_ptr<ReactionErrorEstimator<dim, LA>> estimator;
    std::vector<GoalEstimate>                        estimates;
    std::pair<unsigned int, unsigned int>            estimated_state{0, 0};

    /** of the increment being solved: its sub-steps and their reports */
    unsigned int increment_iterations = 0;
    unsigned int increment_cuts       = 0;
    /** converged load steps whose last tangent was not positive definite
     * (CHOLMOD): equilibria that are not stable */
    unsigned int unstable_steps = 0;
    StepReport   last_step;
    /** over the run */
    unsigned int total_iterations = 0;
    double       max_overlap      = 0;
    double       assembly_time = 0, solve_time = 0;
    unsigned int assemblies = 0;

    RunHistory run_history;
    /** of a study: where to sample, and the samples */
    bool                          sampling = false;
    std::vector<double>           sample_surface_x;
    double                        sample_exclusion_radius = 0;
    std::vector<StudySample>      study_samples;
    std::string                   run_directory;
    std::unique_ptr<OutputSeries> series;
    std::unique_ptr<RunTable>     table;
  };

  /**
   * Call @p action with the Solid of @p parameters' dimension and back end
   * (use_trilinos()), constructed from @p parameters and @p prm.
   */
  template <class Action>
  void
  with_solid(const Parameters::AllParameters &parameters,
             const dealii::ParameterHandler  &prm,
             const Action                    &action)
  {
    const bool trilinos = use_trilinos(parameters);
    if (parameters.geometry.dimension == 2 && !trilinos)
      {
        Solid<2, SerialAlgebra> solid(parameters, prm);
        action(solid);
      }
    else if (parameters.geometry.dimension == 2)
      {
        Solid<2, DistributedAlgebra> solid(parameters, prm);
        action(solid);
      }
    else if (!trilinos)
      {
        Solid<3, SerialAlgebra> solid(parameters, prm);
        action(solid);
      }
    else
      {
        Solid<3, DistributedAlgebra> solid(parameters, prm);
        action(solid);
      }
  }
} // namespace Suture

#endif
