#ifndef suture_solver_solver_parameters_h
#define suture_solver_solver_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>


/**
 * The Solver section: the equilibrium iterations and load stepping.
 */
namespace Suture
{
  namespace Parameters
  {
    /** Equilibrium iterations per increment. */
    enum class SolutionMode
    {
      /** one linear solve per increment, no equilibrium correction */
      incremental,
      /** incremental-iterative Newton-Raphson */
      newton
    };

    /** How a load step moves along the equilibrium path. */
    enum class PathFollowing
    {
      /** the load parameter prescribed, sub-steps cut where Newton fails */
      load_control,
      /** Crisfield's cylindrical arc-length: the load parameter an unknown,
       * the step's length in displacement prescribed (round limit points) */
      arc_length,
      /** load control, and arc-length for an increment where its march
       * gives up */
      automatic
    };

    /** Non-linear and linear solver controls. */
    struct Solver
    {
      SolutionMode mode;
      double       residual_tolerance_relative;
      double       residual_tolerance_absolute;
      double       update_tolerance;
      unsigned int max_newton_iterations;
      unsigned int max_increment_cuts;
      /**
       * fail fast: no sub-step shorter than this fraction of its step, and
       * no more time in failed sub-steps than this multiple of the
       * converged ones' (0: no bound)
       */
      double min_step_fraction = 1e-4;
      double max_cut_work      = 2;
      /** a sub-step this easy (linear solves) doubles the next; 0: never */
      unsigned int easy_step_iterations = 5;
      /** converged states below this principal stretch are rejected */
      double min_admissible_stretch = 0;
      /** energy line search on Newton corrections ('auto': where contact
       * is on), and its halvings */
      enum class LineSearch
      {
        off,
        on,
        with_contact
      };
      LineSearch   line_search       = LineSearch::with_contact;
      unsigned int line_search_steps = 6;
      /**
       * Newton corrections on a tangent that is not positive definite
       * are solved on a shifted one (a descent direction); resolved from
       * 'Indefinite tangent' (auto: not for St. Venant-Kirchhoff, whose
       * energy falls toward collapse)
       */
      bool shift_indefinite = true;
      /** 'Path following', and the arc-length steps an increment's
       * predictor is divided into */
      PathFollowing path_following   = PathFollowing::load_control;
      unsigned int  arc_length_steps = 10;
      /** 'Stabilization fraction': the viscous stabilisation's dissipation
       * over the strain energy in the first increment (stabilization.h);
       * 0: none */
      double stabilization_fraction = 0;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace Parameters
} // namespace Suture

#endif
