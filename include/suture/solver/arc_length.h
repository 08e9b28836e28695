#ifndef suture_solver_arc_length_h
#define suture_solver_arc_length_h

#include <suture/assembly/equilibrium.h>
#include <suture/solver/linear_solver.h>
#include <suture/solver/newton.h>
#include <suture/solver/solver_parameters.h>

#include <functional>
#include <ostream>
#include <string>
#include <vector>

/**
 * Arc-length continuation ('Solver/Path following = arc-length'): load
 * steps whose load is an unknown, so that they follow the equilibrium
 * path round a limit point, where load control finds no state.
 *
 * A sub-step runs from a converged state u0 at load t toward the end b of
 * its increment.  Its constraints prescribe the increments G of the whole
 * t .. b (the stitch gaps, a scene's prescribed displacements), its dead
 * loads change by q, and both scale with the sub-step's unknown fraction
 * tau: the state u(tau) has the constrained values u0 + tau G and solves
 * r(u, t + tau (b - t)) = 0.  Crisfield's cylindrical arc-length method
 * (Crisfield 1981, "A fast incremental/iterative solution procedure that
 * handles snap-through", Computers & Structures 13:55-62) adds the
 * constraint |u - u0| = s, the arc radius, and solves both by Newton:
 * each iteration solves the tangent K for the correction du_r of the
 * residual and for du_t = dU/dtau (the lift of G, and the response to
 * -K G + q), and takes du = du_r + dtau du_t with the root dtau of
 * |u + du - u0|^2 = s^2 whose step turns least from the step so far.
 * The predictor goes along du_t, its sign that of the previous sub-step's
 * direction: past a limit point the load falls, and the steps go on.
 */
namespace Suture
{
  /** One arc step's input and result. */
  template <class VectorType>
  struct ArcStep
  {
    /** the constrained increments G of the whole sub-step (hanging nodes
     * resolved), and the same ghosted (distributed; serial: the same) */
    const VectorType *lift = nullptr, *lift_ghosted = nullptr;
    /**
     * the previous arc step's displacement increment, whose direction the
     * predictor keeps (nullptr: the load rises)
     */
    const VectorType *direction = nullptr;
    /** set the load parameter of the sub-step's fraction tau (a scene's
     * dead loads and load factor); empty if the forces do not change */
    std::function<void(double)> set_load;
    /** in: the arc radius [m], 0 for the predictor's length over 'Arc-length
     * steps'; out: the radius used */
    double radius = 0;
    /** out: the fraction of the sub-step reached */
    double tau = 0;
    /**
     * out: the step stopped because an iterate passed the sub-step's end
     * (tau > 1), where the loads may not go on (a load curve's last
     * factor holds beyond it): the caller lands on the end instead
     */
    bool passed_end = false;
  };

  /**
   * One arc step from the converged state @p u (see above), iterated to
   * the tolerances of a load step ('Relative residual tolerance' of the
   * reactions, 'Update tolerance'); the homogeneous
   * @p correction_constraints are the sub-step's.  Each iteration is one
   * factorisation of the tangent (UMFPACK where it is not positive
   * definite) with two back-substitutions.  It fails (report.failure says
   * why, @p u holds the last iterate) on an inverted element, a stretch
   * below 'Min admissible stretch', a failed linear solve, or no
   * convergence in 'Max Newton iterations'; and it stops, not converged,
   * with arc.passed_end, as soon as an iterate passes tau = 1.
   */
  template <int dim, class LA>
  StepReport
  solve_arc_length_step(
    EquilibriumSystem<dim, LA>                      &system,
    LinearSolver                                    &linear_solver,
    const dealii::AffineConstraints<double>         &correction_constraints,
    const Parameters::Solver                        &parameters,
    typename EquilibriumSystem<dim, LA>::VectorType &u,
    ArcStep<typename EquilibriumSystem<dim, LA>::VectorType> &arc,
    std::ostream                                             *log,
    const std::vector<bool>                                  *reaction_dofs);

  /** How an arc step ended, for march_arc_length(). */
  struct ArcOutcome
  {
    StepReport report;
    /** the load reached (the increment's end b after its landing step) */
    double t_end = 0;
    /** the radius used [m] */
    double radius = 0;
  };

  /**
   * Go from @p a to @p b by arc steps: @p attempt(t, radius) tries one
   * from load t with the radius (0: its first, from the predictor), and
   * lands on b itself (a load-controlled step) where the arc would pass
   * it; it restores the converged state when it fails.  A step that fails
   * is halved, one that converged within 'Easy step iterations' doubles
   * the next (up to the first radius).  Where the load stops rising and
   * falls (or the reverse) a limit point is reported to @p out.  The march
   * gives up (calls @p give_up, which throws) on the fail-fast rules of
   * march_load_steps() (the radius in place of the sub-step), and when the
   * path leaves the increment below @p lowest or has not reached b in
   * 100 times 'Arc-length steps' steps.  Returns the cuts made; the
   * limit points' loads are appended to @p limit_points.
   */
  unsigned int
  march_arc_length(const double                                     a,
                   const double                                     b,
                   const double                                     lowest,
                   const std::string                               &what,
                   const Parameters::Solver                        &parameters,
                   StepWork                                        &work,
                   std::ostream                                    &out,
                   const std::function<ArcOutcome(double, double)> &attempt,
                   const GiveUp                                    &give_up,
                   std::vector<double> &limit_points);
} // namespace Suture

#endif
