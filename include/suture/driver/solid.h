#ifndef suture_driver_solid_h
#define suture_driver_solid_h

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

#include <suture/assembly/contact.h>
#include <suture/assembly/equilibrium.h>
#include <suture/assembly/loads.h>
#include <suture/assembly/mixed.h>
#include <suture/driver/checkpoint.h>
#include <suture/driver/force_errors.h>
#include <suture/driver/increment_output.h>
#include <suture/driver/mesh_adaptation.h>
#include <suture/driver/run_scene.h>
#include <suture/driver/run_summary.h>
#include <suture/driver/run_view.h>
#include <suture/driver/study_sampler.h>
#include <suture/input/parameters_fwd.h>
#include <suture/io/console.h>
#include <suture/io/diagnostics.h>
#include <suture/material/material.h>
#include <suture/mesh/scene.h>
#include <suture/solver/arc_length.h>
#include <suture/solver/linear_algebra.h>
#include <suture/solver/linear_solver.h>
#include <suture/solver/newton.h>
#include <suture/stitches/stitch_set.h>

#include <functional>
#include <map>
#include <memory>
#include <vector>

namespace Suture
{
  /**
   * The tissue section being sutured: mesh, finite element space, supports
   * and stitch constraints, the load sequence and the equilibrium
   * iterations of every increment.  Shaped after step-44 (a public run()
   * and little else) and step-40 (one driver on 1..N MPI ranks): the mesh
   * is always p4est's parallel::distributed::Triangulation, each rank
   * assembling its own cells.  @p LA is the linear-algebra back end
   * (linear_algebra.h): deal.II's vectors and matrices on one rank
   * (UMFPACK), Trilinos' on any number.
   *
   * The Solid drives; others report.  What a converged increment writes
   * (IncrementOutput), what the run says (RunSummary), what a study takes
   * of it (StudySampler) and the stitch forces' error estimate
   * (ForceErrors) read its state through a RunView; mesh adaptation
   * (MeshAdaptation) and checkpoints (Checkpoint) are classes of their
   * own that act on it.  The scene (Scene) says what is particular to
   * the V or to a file's wound.  Built and run by run_scene()
   * (run_scene.h).
   */
  template <int dim, class LA = SerialAlgebra>
  class Solid
  {
  public:
    using VectorType = typename LA::Vector;

    /**
     * @name The run (solid.cc)
     * @{
     */

    /** @p prm holds the parsed file, written as the run's resolved
     * parameters; @p request what a study asks of the run. */
    Solid(const Parameters::AllParameters &parameters,
          const dealii::ParameterHandler  &prm,
          const RunRequest                &request = RunRequest());

    /**
     * Tie the stitches increment by increment and write every converged
     * increment.  Throws SolveFailure (after writing all converged
     * increments; on every rank) when an increment cannot be solved.
     */
    void
    run();

    /** Build the mesh, locate the stitch sites and set up the system, as
     * run() does, then stop without writing anything. */
    void
    check();

    /** After run(), converged or with the SolveFailure @p failure: what
     * the request asked for (collective). */
    RunResult
    result(const std::string &failure) const;
    /** @} */

  private:
    friend class RunView<dim, LA>;
    friend class MeshAdaptation<dim, LA>;
    friend class Checkpoint<dim, LA>;

    /**
     * @name The run's phases (solid.cc)
     * @{
     */
    /** The mesh and system (or a checkpoint's), the folder, the
     * reference state; returns the first increment to solve. */
    unsigned int
    start();
    /** The stitch sequence's line. */
    void
    print_sequence() const;
    /** Solve, refine, sample, write and checkpoint increment @p i. */
    void
    solve_increment(const unsigned int i);
    /** Increment @p i with 'Contact/Mode = auto' before contact: contact
     * on (saying why) once the wound faces come within a quarter of a face
     * of each other, and the increment solved again with it if the flanks
     * cross or it fails without. */
    void
    advance_until_contact(const unsigned int i);
    /** The summary, the fresh-solve comparison and the costs. */
    void
    finish();
    /** @} */

    /**
     * @name Mesh and system (solid_setup.cc)
     * @{
     */
    /** The coarse mesh on every rank, refined by p4est; the stitch sites
     * located on it. */
    void
    make_grid();
    /** DoFs, constraints, tie lines, the equilibrium system and the linear
     * solver of the current mesh. */
    void
    setup_system();
    /** setup_system()'s equilibrium system, vectors, nodes, error
     * estimate and linear solver on the pattern of @p all. */
    void
    make_system(const dealii::AffineConstraints<double> &all);
    /**
     * The DoFs this rank reads: its locally relevant ones, both ends of
     * every tie, the hanging-node lines of tie partners that other ranks
     * own (and what they hang from), every DoF of the contact surfaces.
     * Returns those remote hanging-node lines.
     */
    std::map<dealii::types::global_dof_index,
             std::vector<std::pair<dealii::types::global_dof_index, double>>>
    make_relevant_dofs();
    /** hanging nodes (with @p remote lines) and supports */
    void
    make_constraints(
      const std::map<
        dealii::types::global_dof_index,
        std::vector<std::pair<dealii::types::global_dof_index, double>>>
        &remote);
    /** The contact between the wound faces ('Contact') on @p dofs: the
     * run's space, or the error estimate's enriched one, sampled at
     * degree + 1 Gauss points per face. */
    std::unique_ptr<ContactPair<dim>>
    make_contact(const dealii::DoFHandler<dim> &dofs) const;
    /** @} */

    /**
     * @name Load steps (solid_steps.cc)
     * @{
     */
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
               const VectorType                        *held_residual = nullptr,
               const ViscousDamping<VectorType>        *damping = nullptr);
    /** the state an increment starts from, where stabilize_after() will
     * read it (the increment that sets the damping factor), else empty */
    VectorType
    stabilization_start() const;
    /**
     * 'Solver/Stabilization fraction': after increment @p i from the
     * state @p start, the damping factor from the first increment that
     * stored strain energy (while none is set); and where @p i ends a
     * piece of the load path (a stitch finished) or the run, the damping
     * released: the state solved again at the same load without it.
     * Throws SolveFailure if that finds no equilibrium.
     */
    void
    stabilize_after(const unsigned int i, const VectorType &start);
    /** the damping released after increment @p i: see stabilize_after() */
    void
    release_damping(const unsigned int i);
    /** the stabilisation's line of the summary, and its warning */
    void
    print_stabilization() const;
    /**
     * march_load_steps() from @p a to @p b, the solution restored after
     * every failed @p attempt; the cuts are counted in the increment's and
     * the cost in the run's.  On return the solution is the converged
     * state at @p b.
     */
    void
    march(const double                                     a,
          const double                                     b,
          const std::string                               &what,
          const std::function<StepReport(double, double)> &attempt,
          const GiveUp                                    &give_up);
    /** Count a load step's iterations and times; a converged @p report
     * becomes the state's, and with @p load_step (not an arc step, whose
     * path crosses unstable states on purpose) an unstable end state is
     * counted. */
    void
    count_step(const StepReport &report, const bool load_step = true);
    /** Solve the load step [t_a, t_b] of @p increment with march(), or
     * with march_arc_length() ('Path following = arc-length'). */
    void
    advance(const unsigned int increment, const double t_a, const double t_b);
    /**
     * advance()'s arc-length march over [t_a, t_b], with the step's
     * constraints in @p step and @p correction (the last attempt's): each
     * converged arc step a row of the path table, a step that would pass
     * t_b replaced by a load-controlled one to t_b.
     */
    void
    follow_path(const unsigned int                 increment,
                const double                       t_a,
                const double                       t_b,
                dealii::AffineConstraints<double> &step,
                dealii::AffineConstraints<double> &correction,
                const GiveUp                      &give_up);
    /** Solve increments 1..@p last from the undeformed state on the
     * current mesh (the stitches' insertion states cleared). */
    void
    solve_afresh(const unsigned int last);
    /** @} */

    /**
     * @name The state and what it carries (solid_steps.cc)
     * @{
     */
    /**
     * The fields a mesh change or a checkpoint carries, ghosted: the
     * displacement, then the insertion state of each stitch of @p sites
     * (set to the inserted ones, ascending).
     */
    std::vector<VectorType>
    carried_fields(std::vector<unsigned int> &sites) const;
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
    ghosted_solution() const;
    /** The solution, every entry on every rank (collective), for the
     * nodal diagnostics. */
    const dealii::Vector<double> &
    localized_solution() const;
    /** @} */

    /** @name The run's input and console */
    /** @{ */
    const Parameters::AllParameters &parameters;
    const dealii::ParameterHandler  &prm;
    const RunRequest                 request;
    const MPI_Comm                   comm;
    const bool                       test_mode;
    Console                          console;
    dealii::ConditionalOStream      &pcout, &vout, &wout;
    mutable dealii::TimerOutput      timer;
    dealii::Timer                    wall_clock;
    /** <run folder> */
    const std::string run_directory;
    /** @} */

    /** @name The scene, its stitches and laws */
    /** @{ */
    const std::unique_ptr<Scene<dim>> scene;
    /** the boundary ids of the mesh by name */
    BoundaryNames boundary_names;
    /** the sites, the load sequence, the tie lines and their insertion
     * states */
    StitchSet<dim, VectorType>     stitches;
    std::unique_ptr<Material<dim>> material;
    /** the tissue regions' laws ('Scene/Regions'), and every law by
     * material id (0: material; empty without regions) */
    std::vector<std::unique_ptr<Material<dim>>> region_materials;
    std::vector<const Material<dim> *>          laws;
    /** a file scene's prescribed displacements and dead loads (nullptr:
     * none) */
    std::unique_ptr<SceneLoads<dim>> loads;
    /** the DoFs whose displacement 'Scene/Prescribed displacements' sets
     * (lines of base; those of a support or a hanging node excluded) */
    std::vector<dealii::types::global_dof_index> prescribed_dofs;
    /** @} */

    /** @name Mesh, space and constraints */
    /** @{ */
    dealii::parallel::distributed::Triangulation<dim> triangulation;
    const dealii::MappingQ1<dim>                      mapping;
    const dealii::FESystem<dim>                       fe;
    dealii::DoFHandler<dim>                           dof_handler;
    const dealii::QGauss<dim>                         quadrature;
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
    std::vector<bool>                 reaction_dofs;
    /** the diagonal of the mass matrix of unit density (the viscous
     * stabilisation's) */
    VectorType damping_mass;
    /** @} */

    /** @name The equilibrium and its state */
    /** @{ */
    VectorType                     solution;
    mutable VectorType             ghosted;
    mutable dealii::Vector<double> localized;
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
    StepReport                                  last_step;
    RunCounters                                 counters;
    /** 'Path following = arc-length': the loads of the limit points
     * passed, and the arc steps taken */
    std::vector<double> limit_points;
    unsigned int        arc_steps = 0;
    /** @} */

    /** @name The parts that report and those that act on the run */
    /** @{ */
    const RunView<dim, LA>                    view;
    RunSummary<dim, LA>                       summary;
    StudySampler<dim, LA>                     sampler;
    std::unique_ptr<IncrementOutput<dim, LA>> output;
    /** 'Error estimate/Stitch forces' (nullptr: not asked for) */
    std::unique_ptr<ForceErrors<dim, LA>> errors;
    MeshAdaptation<dim, LA>               adaptation;
    Checkpoint<dim, LA>                   checkpoint;
    /** @} */
  };
} // namespace Suture

#endif
