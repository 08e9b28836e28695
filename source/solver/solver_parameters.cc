
#include <suture/input/parameter_checks.h>
#include <suture/solver/solver_parameters.h>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    void
    Solver::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      {
        prm.declare_entry("Solution mode",
                          "newton",
                          Patterns::Selection("newton|incremental"),
                          "'newton': Newton-Raphson equilibrium iterations "
                          "in every increment. 'incremental': the seed "
                          "paper's scheme, one linear solve of the "
                          "incremental equations (eq. 7, 8) per increment.");
        prm.declare_entry("Relative residual tolerance",
                          "1e-8",
                          Patterns::Double(0.0, 1.0),
                          "Newton stops when |r| <= this times the first "
                          "residual of the increment (or the absolute one).");
        prm.declare_entry("Absolute residual tolerance",
                          "1e-10",
                          Patterns::Double(0.0),
                          "Newton stops when |r| <= this. Units: N.");
        prm.declare_entry("Update tolerance",
                          "1e-8",
                          Patterns::Double(0.0, 1.0),
                          "Newton also needs |du| <= this times |u|.");
        prm.declare_entry("Max Newton iterations",
                          "25",
                          Patterns::Integer(1, 1000),
                          "Newton iterations per increment before the "
                          "increment fails.");
        prm.declare_entry(
          "Indefinite tangent",
          "auto",
          Patterns::Selection("auto|shift|exact"),
          "What a Newton correction does where the tangent is not positive "
          "definite (found by 'Linear solver/Direct solver = cholmod'; the "
          "other solvers solve as it is). 'shift': solve it on the tangent "
          "with its diagonal raised until it is positive definite, a "
          "direction in which the energy falls, toward a stable state (what "
          "carries the adaptive study past the apex's loss of stability). "
          "'exact': the Newton step on the tangent as it is (LU). 'auto': "
          "shift, except for St. Venant-Kirchhoff, whose energy falls "
          "toward collapse under compression, so that descent there "
          "crushes elements.");
        prm.declare_entry("Line search",
                          "auto",
                          Patterns::Selection("auto|true|false"),
                          "Energy line search on the Newton corrections: a "
                          "correction that raises the strain energy above "
                          "the Armijo bound W0 + 1e-4 alpha dW/dalpha is "
                          "halved until it does not (the prescribed stitch "
                          "increments stay whole). 'auto': while contact is "
                          "on, where the full steps of a point entering and "
                          "leaving contact were measured to cycle (the "
                          "penalty's tangent jumps at zero gap; on the "
                          "contact scene it saves 15-30% of the solves), "
                          "and off without contact, where it slows the "
                          "stitch scenes, whose full Newton steps raise the "
                          "energy transiently and still converge.");
        prm.declare_entry("Line search steps",
                          "6",
                          Patterns::Integer(1, 30),
                          "Most halvings of one correction by the line "
                          "search.");
        prm.declare_entry("Max increment cuts",
                          "4",
                          Patterns::Integer(0, 20),
                          "When Newton fails (no convergence, divergence, "
                          "stagnation, det F <= 0 at a quadrature point, or "
                          "a stretch below 'Min admissible stretch'), the "
                          "load step is halved and retried, at most this "
                          "many times in a row; then the run stops with a "
                          "message, keeping every converged increment.");
        prm.declare_entry(
          "Min step fraction",
          "1e-4",
          Patterns::Double(0, 1),
          "Fail fast: a cut that would make a sub-step shorter than this "
          "fraction of its increment is not tried; the run stops (exit 3), "
          "saying where the tangent lost definiteness and what to try. "
          "Bounds the creep of cuts that converge once and fail again "
          "(a limit point). 0: only 'Max increment cuts' bounds the cuts.");
        prm.declare_entry(
          "Max cut work",
          "2",
          Patterns::Double(0),
          "Fail fast: when the run's failed sub-steps have taken more "
          "wall time (assembly and linear solves) than this multiple of "
          "its converged ones, plus the 'Max increment cuts' + 1 failed "
          "sub-steps one step may take, each of 'Max Newton iterations' at "
          "their pace, the run stops (exit 3). Before any sub-step has "
          "converged, 'Max increment cuts' and 'Min step fraction' bound "
          "the cuts. 0: no bound.");
        prm.declare_entry("Easy step iterations",
                          "5",
                          Patterns::Integer(0, 100),
                          "After a cut, a sub-step that converged in at most "
                          "this many linear solves (the predictor included) "
                          "doubles the next sub-step, up to the whole "
                          "increment; 0 keeps the cut size.");
        prm.declare_entry(
          "Path following",
          "load control",
          Patterns::Selection("load control|arc-length|auto"),
          "'load control': each sub-step prescribes its load (the stitch "
          "closure, a scene's load factor) and Newton finds the state; "
          "where the load passes a limit point (the largest load a state "
          "nearby can bear: a snap-through, a fold) no state exists and "
          "the cuts fail. 'arc-length': Crisfield's cylindrical arc-length "
          "method, in which the load of a sub-step is an unknown and the "
          "length of its displacement step is prescribed, so that the steps "
          "follow the path round a limit point, the load falling and "
          "rising again; each increment still ends at its load, reached "
          "by a last load-controlled step. Every arc step is a row of "
          "<run folder>/path.txt, and each limit point passed is reported. "
          "Needs a direct linear solver past a limit point (the tangent is "
          "indefinite there): the shifted tangent of 'Indefinite tangent' "
          "is not used. 'auto': load control, and where an increment's "
          "cuts give up (the fail-fast rules), that increment again from "
          "its start by arc-length steps, the next ones by load control "
          "again.");
        prm.declare_entry("Arc-length steps",
                          "10",
                          Patterns::Integer(1, 100000),
                          "With 'Path following = arc-length': the first "
                          "arc step of an increment is this fraction of "
                          "its linear predictor's length; a step that "
                          "fails is halved, one that converges easily "
                          "doubles the next, up to that length.");
        prm.declare_entry(
          "Stabilization fraction",
          "0",
          Patterns::Double(0, 1),
          "Viscous stabilisation of the load steps, as Abaqus's *STATIC, "
          "STABILIZE: damping forces c M v (M the mass matrix of unit "
          "density, lumped; v the displacement's rate over the load as "
          "pseudo time) carry the path through limit points and unstable "
          "states (a fold, a crease) as a slow viscous flow. The factor c "
          "is chosen from the first increment, solved without damping, "
          "so that it would have dissipated this fraction of its strain "
          "energy (Abaqus's default 2e-4); from the second sub-step in a "
          "row that fails, each retry has 10 times the factor, and each "
          "one that converges halves that multiple again. At the end of "
          "each stitch, the damping is released and the state solved "
          "again without it, so that every stitch's end is an equilibrium "
          "of the undamped problem. Each increment reports the energy dissipated; the "
          "summary warns where the total exceeds this fraction of the "
          "strain energy. Needs 'Solution mode = newton' and 'Path "
          "following = load control'. 0: none.");
        prm.declare_entry("Min admissible stretch",
                          "0",
                          Patterns::Double(0, 1),
                          "A converged state whose smallest principal "
                          "stretch lies below this is rejected and the load "
                          "step cut, as if Newton had failed. 0: only det F "
                          "<= 0 is rejected. For St. Venant-Kirchhoff, whose "
                          "uniaxial stress peaks at a stretch of 1/sqrt(3) = "
                          "0.577, 0.6 keeps the run off the softening "
                          "branch.");
      }
      prm.leave_subsection();
    }

    void
    Solver::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      {
        mode = prm.get("Solution mode") == "newton" ? SolutionMode::newton :
                                                      SolutionMode::incremental;
        residual_tolerance_relative =
          prm.get_double("Relative residual tolerance");
        residual_tolerance_absolute =
          prm.get_double("Absolute residual tolerance");
        update_tolerance = prm.get_double("Update tolerance");
        // double precision resolves a relative change of about 2.2e-16:
        // a tolerance below a few of those is never met, Newton stagnates
        const std::string precision =
          "double precision resolves relative changes of about 2.2e-16, so "
          "a smaller tolerance is never met and Newton stagnates";
        if (update_tolerance < 1e-15)
          reject("Solver",
                 "Update tolerance",
                 to_string(update_tolerance),
                 "must be >= 1e-15: " + precision);
        if (residual_tolerance_relative < 1e-15 &&
            !(residual_tolerance_absolute > 0))
          reject("Solver",
                 "Relative residual tolerance",
                 to_string(residual_tolerance_relative),
                 "must be >= 1e-15 when 'Absolute residual tolerance' = " +
                   to_string(residual_tolerance_absolute) +
                   " (Newton stops at either): " + precision);
        max_newton_iterations    = prm.get_integer("Max Newton iterations");
        max_increment_cuts       = prm.get_integer("Max increment cuts");
        min_step_fraction        = prm.get_double("Min step fraction");
        max_cut_work             = prm.get_double("Max cut work");
        easy_step_iterations     = prm.get_integer("Easy step iterations");
        min_admissible_stretch   = prm.get_double("Min admissible stretch");
        const std::string search = prm.get("Line search");
        line_search              = search == "true"  ? LineSearch::on :
                                   search == "false" ? LineSearch::off :
                                                       LineSearch::with_contact;
        line_search_steps        = prm.get_integer("Line search steps");
        const std::string path   = prm.get("Path following");
        path_following   = path == "arc-length" ? PathFollowing::arc_length :
                           path == "auto"       ? PathFollowing::automatic :
                                                  PathFollowing::load_control;
        arc_length_steps = prm.get_integer("Arc-length steps");
        stabilization_fraction = prm.get_double("Stabilization fraction");
        if (stabilization_fraction > 0 &&
            (mode != SolutionMode::newton ||
             path_following != PathFollowing::load_control))
          reject("Solver",
                 "Stabilization fraction",
                 to_string(stabilization_fraction),
                 "needs 'Solution mode' = newton and 'Path following' = "
                 "load control (the damping acts on load-controlled "
                 "sub-steps that iterate to equilibrium); 0 turns it off");
        if (path_following != PathFollowing::load_control &&
            mode != SolutionMode::newton)
          reject("Solver",
                 "Path following",
                 path,
                 "needs 'Solution mode' = newton: the arc-length steps "
                 "iterate to equilibrium, the incremental scheme does not");
      }
      prm.leave_subsection();
    }
  } // namespace Parameters
} // namespace Suture
