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
   * asked of more than one rank, or a distributed run of a scene
   * distributed_restriction() refuses.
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
    /** Solve [t_a, t_b] of @p increment with march_load_steps(). */
    void
    advance(const unsigned int increment, const double t_a, const double t_b);
    /** The solution with the relevant DoFs as ghosts. */
    const VectorType &
    ghosted_solution();
    /** The displacement of the mesh vertex at @p p (from whichever rank
     * owns a cell there). */
    dealii::Tensor<1, dim>
    vertex_displacement(const dealii::Point<dim> &p);
    void
    output_results(const unsigned int increment);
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
    /** the supports, open (the stitches are added per step), and closed */
    dealii::AffineConstraints<double> supports, closed_supports;
    VectorType                        solution, ghosted;
    std::vector<TieLine>              ties;
    std::vector<bool>                 reaction_dofs;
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
