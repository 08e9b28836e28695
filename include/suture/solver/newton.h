#ifndef suture_solver_newton_h
#define suture_solver_newton_h

#include <deal.II/base/mpi.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <suture/assembly/equilibrium.h>
#include <suture/solver/linear_solver.h>
#include <suture/solver/linear_solver_parameters.h>
#include <suture/solver/solver_parameters.h>
#include <suture/solver/stabilization.h>

#include <cmath>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

/**
 * The equilibrium iterations of one load step: the seed paper's single
 * incremental solve, or incremental-iterative Newton-Raphson.
 */
namespace Suture
{
  /** A run that cannot go on: the message says where and why. */
  class SolveFailure : public std::runtime_error
  {
  public:
    explicit SolveFailure(const std::string &message);
  };

  /** How one load step went. */
  struct StepReport
  {
    bool converged = false;
    /** why it did not converge, empty if it did */
    std::string failure;
    /** linear solves, the incremental (predictor) solve included */
    unsigned int iterations = 0;
    /** |r| after each solve [N/m in 2D, N in 3D] */
    std::vector<double> residuals;
    /** |du| of each solve [m] */
    std::vector<double> updates;
    /**
     * observed order of convergence log(r_k/r_k-1) / log(r_k-1/r_k-2) of
     * the last three residuals clear of round-off (above 100 times the
     * smallest one), 0 if there are fewer
     */
    double rate = 0;
    /**
     * |f| over the constrained DoFs (support and stitch reactions), the
     * force scale of the relative tolerance
     */
    double reaction_norm = 0;
    /** the quadrature points of the accepted (or the last) state */
    StateSummary state;
    /** wall time spent in assembly and in linear solves [s] */
    double assembly_time = 0, solve_time = 0;
    /** assemblies of the system (with or without tangent) */
    unsigned int assemblies = 0;
    /** Newton updates shortened because the full one inverted elements */
    unsigned int backtracks = 0;
    /** the energy the viscous stabilisation dissipated over the step
     * (ViscousDamping::dissipation()) [J/m in 2D, J in 3D]; 0 without */
    double dissipated = 0;
    /** Newton corrections shortened by the energy line search */
    unsigned int line_searches = 0;
    /** solves whose tangent the Cholesky factorisation found not positive
     * definite (a loss of stability; counted by 'Direct solver = cholmod') */
    unsigned int indefinite_tangents = 0;
    /**
     * of a step that failed on a tangent that was not positive definite,
     * set by locate_unstable_mode() when the run gives up: the DoF where
     * its most unstable mode (LinearSolver::negative_curvature()) is
     * largest, and that mode's curvature over the diagonal (negative);
     * invalid and 0 if not known (a positive definite last tangent, or no
     * shifted Cholesky factor: AMG, UMFPACK, KLU)
     */
    dealii::types::global_dof_index unstable_mode_dof =
      dealii::numbers::invalid_dof_index;
    double unstable_mode_curvature = 0;

    /** the out-of-balance force left at the end of the step */
    double
    residual() const;
  };

  /**
   * |f| over the DoFs @p reaction_dofs marks, or else over those
   * @p constraints constrain (over all ranks): the reactions, the force
   * scale of a load step's relative tolerance.
   */
  template <class VectorType>
  double
  reaction_force_norm(const VectorType                        &f,
                      const dealii::AffineConstraints<double> &constraints,
                      const std::vector<bool>                 *reaction_dofs,
                      const MPI_Comm                           comm)
  {
    const dealii::IndexSet owned = f.locally_owned_elements();
    double                 s     = 0;
    if (reaction_dofs != nullptr)
      {
        for (const auto i : owned)
          if ((*reaction_dofs)[i])
            s += f[i] * f[i];
      }
    else
      for (const auto &line : constraints.get_lines())
        if (owned.is_element(line.index))
          s += f[line.index] * f[line.index];
    return std::sqrt(dealii::Utilities::MPI::sum(s, comm));
  }

  /**
   * One load step from the converged state @p u.  The first solve uses
   * @p step_constraints, whose inhomogeneities are the increments the step
   * prescribes (stitch gaps), on the tangent at @p u; in 'incremental' mode
   * this is all (right-hand side from the inhomogeneities alone, eq. 7) and
   * the out-of-balance it leaves is measured.  In 'newton' mode the step then
   * iterates with the homogeneous @p correction_constraints until
   * |r| <= max(absolute, relative * |reactions|) and |du| <= update
   * tolerance * |u|.  In 'newton' mode an update that leaves det F <= 0 at a
   * quadrature point is backtracked: its unconstrained part is halved (the
   * constrained DoFs still take the prescribed increments), at most 10
   * times, and the iteration goes on from the first admissible state; an
   * iterate that stays inverted is rejected (the step fails), as is every
   * inverted iterate of 'incremental' mode.  A state that meets the
   * tolerances but whose smallest principal stretch lies below the
   * parameters' 'Min admissible stretch' fails too, as does a Newton
   * iteration whose residual has not halved in 8 iterations (stagnation).
   * On failure @p u holds the last iterate; the caller restores the
   * converged state.  Each iteration is printed to
   * @p log (iteration, residual, update, rate) when it is given.  The force
   * scale |reactions| is |f| over @p reaction_dofs when given, else over
   * every constrained DoF (right without hanging nodes).
   *
   * With @p held_residual r0 (condensed, zero at constrained DoFs) the step
   * solves r(u) = r0 instead of r(u) = 0: a pseudo load that a homotopy
   * lowers to zero.  The re-equilibration after a mesh change holds
   * (1 - b) r(u_0) of the transferred state u_0 at its pseudo load b, so
   * that a shorter step is a smaller problem.  The energy line search then
   * measures W(u) + r0 . u.
   *
   * With @p damping active, the step is stabilised (stabilization.h): its
   * residual, tangent and merit gain the damping's, and a converged
   * report's 'dissipated' is the energy the damping took.
   */
  template <int dim, class LA>
  StepReport
  solve_load_step(
    EquilibriumSystem<dim, LA>                      &system,
    LinearSolver                                    &linear_solver,
    const dealii::AffineConstraints<double>         &step_constraints,
    const dealii::AffineConstraints<double>         &correction_constraints,
    const Parameters::Solver                        &parameters,
    typename EquilibriumSystem<dim, LA>::VectorType &u,
    std::ostream                                    *log,
    const std::vector<bool>                         *reaction_dofs = nullptr,
    const typename EquilibriumSystem<dim, LA>::VectorType *held_residual =
      nullptr,
    const ViscousDamping<typename EquilibriumSystem<dim, LA>::VectorType>
      *damping = nullptr);

  /**
   * For the message of a run that gives up after the failed step
   * @p report: where the most unstable mode of its last tangent is largest
   * (inverse iteration, 30 back-solves on the shifted factor that
   * @p linear_solver still holds, with the step's homogeneous
   * @p correction constraints), in report.unstable_mode_dof and
   * unstable_mode_curvature.  Nothing if that tangent was positive
   * definite or no shifted factor exists.  Only at the end: on every
   * failed step it would cost each cut a refactorisation's worth.
   */
  template <int dim, class LA>
  void
  locate_unstable_mode(const EquilibriumSystem<dim, LA>        &system,
                       const LinearSolver                      &linear_solver,
                       const dealii::AffineConstraints<double> &correction,
                       StepReport                              &report);

  /**
   * What a run's load steps have cost, in the sub-steps that converged and
   * in those that failed (and were cut): linear solves, and their wall
   * time in assembly and linear solves [s], the fail-fast guard's measure.
   */
  struct StepWork
  {
    unsigned int converged = 0, failed = 0;
    double       converged_time = 0, failed_time = 0;
  };

  /**
   * Called when march_load_steps() gives up, with the last report, the
   * failed sub-step a .. b and why the march stops there; it throws.
   */
  using GiveUp = std::function<
    void(const StepReport &, double a, double b, const std::string &why)>;

  /**
   * Why a march stops instead of cutting again (empty: it cuts), by the
   * fail-fast rules of march_load_steps(): @p in_a_row failed sub-steps
   * in a row (@p cuts in all), the next would be @p next_fraction of the
   * first ("<shrinking> 0.001 <of_what>"), or the run's failed work in
   * @p work exceeds its allowance.
   */
  std::string
  cut_stop_reason(const unsigned int        in_a_row,
                  const unsigned int        cuts,
                  const double              next_fraction,
                  const std::string        &shrinking,
                  const std::string        &of_what,
                  const Parameters::Solver &parameters,
                  const StepWork           &work);

  /**
   * Go from @p a to @p b (a load, or a closure fraction) in sub-steps,
   * each solved by @p attempt, which restores the converged state when it
   * fails: the whole step first; a sub-step that fails is halved and
   * retried; after a sub-step that converged within 'Easy step iterations'
   * the next is doubled (up to the whole step).  The march gives up (calls
   * @p give_up, which throws) as soon as one of these holds (fail fast):
   * - 'Max increment cuts' sub-steps in a row have failed;
   * - the next cut would make the sub-step shorter than 'Min step
   *   fraction' of b - a (cuts that succeed once and fail again creep);
   * - the run's failed sub-steps have taken more than 'Max cut work' times
   *   the time (assembly and linear solves) of its converged ones, plus
   *   the 'Max increment cuts' + 1 failed sub-steps one step may take, of
   *   'Max Newton iterations' at their pace, once one has converged:
   *   counted in @p work, which the march adds its own sub-steps to (the
   *   reports' times).
   * Prints why each cut is made to @p out.  Returns the cuts made.
   */
  unsigned int
  march_load_steps(const double                                     a,
                   const double                                     b,
                   const std::string                               &what,
                   const Parameters::Solver                        &parameters,
                   StepWork                                        &work,
                   std::ostream                                    &out,
                   const std::function<StepReport(double, double)> &attempt,
                   const GiveUp                                    &give_up);
} // namespace Suture

#endif
