#ifndef suture_distributed_solid_h
#define suture_distributed_solid_h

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

#include <suture/equilibrium.h>
#include <suture/geometry.h>
#include <suture/linear_algebra.h>
#include <suture/linear_solver.h>
#include <suture/material.h>
#include <suture/newton.h>
#include <suture/output.h>
#include <suture/parameters.h>
#include <suture/stitches.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

/**
 * The suture scene over MPI ranks (step-40's layout): a p4est
 * parallel::distributed::Triangulation of the V-wound, Trilinos vectors and
 * matrices, the same cell kernel, stitch ties, Newton iterations and linear
 * solvers as the serial Solid, a parallel VTU per increment and the run
 * table written by rank 0.
 */
namespace Suture
{
  /**
   * Why the scene of @p parameters cannot run on a distributed mesh (the
   * features it leaves to the serial Solid), empty when it can.
   */
  std::string
  distributed_restriction(const Parameters::AllParameters &parameters);

  /**
   * Whether 'Mesh/Triangulation' puts this run on a distributed mesh
   * ('auto': more than one MPI rank).  Throws InputError when 'serial' is
   * asked of more than one rank, a distributed run of a scene
   * distributed_restriction() refuses, or a serial run of checkpoints
   * with adaptivity (which only p4est's checkpoints hold).
   */
  bool
  use_distributed_mesh(const Parameters::AllParameters &parameters);

  template <int dim>
  class DistributedSolid
  {
  public:
    DistributedSolid(const Parameters::AllParameters &parameters,
                     const dealii::ParameterHandler  &prm);

    /**
     * Tie the stitches increment by increment and write every converged
     * increment; throws SolveFailure (on every rank) when one fails.
     */
    void
    run();

    /** Build the mesh and the system, as run() does; write nothing. */
    void
    check();

  private:
    using VectorType = DistributedAlgebra::Vector;

    void
    make_grid();
    void
    setup_system();
    /** As Solid::make_step_constraints(). */
    void
    make_step_constraints(const double                       t_a,
                          const double                       t_b,
                          dealii::AffineConstraints<double> &step,
                          dealii::AffineConstraints<double> &correction);
    /** One load step by solve_load_step(), the converged state restored
     * when it fails. */
    StepReport
    solve_step(const dealii::AffineConstraints<double> &step,
               const dealii::AffineConstraints<double> &correction);
    /** Solve [t_a, t_b] of @p increment with march_load_steps(). */
    void
    advance(const unsigned int increment, const double t_a, const double t_b);
    /**
     * As Solid::refine_mesh(): mark by mark_cells_for_refinement(), move
     * the displacement and the insertion states to the new mesh with
     * p4est's SolutionTransfer, and re-equilibrate the ties stitched by
     * load @p t.
     */
    void
    refine_mesh(const double t);
    /**
     * The fields a mesh change or a checkpoint carries, ghosted: the
     * displacement, then the insertion state of each stitch of @p sites
     * (set to the inserted ones, ascending).
     */
    std::vector<VectorType>
    carried_fields(std::vector<unsigned int> &sites);
    /**
     * Take carried @p fields (owned, in carried_fields() order for the
     * stitches @p sites) as the state on this mesh; each tie's insertion
     * offset is recomputed from its stitch's state (a new mesh or
     * partition has other tie lines).
     */
    void
    take_carried_fields(const std::vector<VectorType>   &fields,
                        const std::vector<unsigned int> &sites);
    /** The internal force with each hanging node's share moved to the
     * DoFs it hangs from (as AffineConstraints::condense), ghosted. */
    VectorType
    condensed_force() const;
    /** The solution with the relevant DoFs as ghosts. */
    const VectorType &
    ghosted_solution();
    /** The displacement of the mesh vertex at @p p (from whichever rank
     * owns a cell there). */
    dealii::Tensor<1, dim>
    vertex_displacement(const dealii::Point<dim> &p);
    void
    output_results(const unsigned int increment);
    /** The run folder's checkpoint archive ('checkpoint'). */
    std::string
    checkpoint_file() const;
    /**
     * The converged state after @p increment: the mesh with the
     * displacement and the insertion states (triangulation.save(), p4est's
     * SolutionTransfer; any number of ranks can read it) and, from rank 0,
     * an archive with the parameters, the tie offsets, the table and the
     * series.  The archive is renamed into place last and names its mesh
     * files: a run killed at any moment leaves a complete checkpoint.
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
    void
    print_progress(const unsigned int increment) const;

    const Parameters::AllParameters &parameters;
    const dealii::ParameterHandler  &prm;
    const MPI_Comm                   comm;
    const bool                       test_mode;
    dealii::ConditionalOStream       pcout;
    dealii::Timer                    wall_clock;

    const VWound                   geometry;
    const LoadSequence             load;
    std::unique_ptr<Material<dim>> material;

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
    VectorType                        solution, ghosted;
    std::vector<TieLine>              ties;
    /** with adaptivity: the displacement at each stitch's insertion, to
     * recompute its insertion offset on a refined mesh */
    std::map<unsigned int, VectorType> insertion_states;
    std::vector<bool>                  reaction_dofs;
    std::unique_ptr<EquilibriumSystem<dim, DistributedAlgebra>> system;
    LinearSolver                                                linear_solver;

    unsigned int increment_iterations = 0, increment_cuts = 0;
    unsigned int total_iterations = 0;
    double       assembly_time = 0, solve_time = 0;
    unsigned int assemblies = 0;
    StepReport   last_step;

    std::string                   run_directory;
    std::unique_ptr<OutputSeries> series;
    std::unique_ptr<RunTable>     table;
  };
} // namespace Suture

#endif
