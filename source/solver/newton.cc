#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <suture/solver/newton.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  SolveFailure::SolveFailure(const std::string &message)
    : std::runtime_error(message)
  {}

  double
  StepReport::residual() const
  {
    return residuals.empty() ? 0.0 : residuals.back();
  }

  namespace
  {
    /**
     * The relative tolerance of the next correction solve: the configured
     * one, or with Eisenstat-Walker eta = min(0.1, 0.9 (r_k / r_k-1)^2),
     * no tighter than the Krylov tolerance nor than half the Newton target
     * over the current residual (a solve need not beat what Newton asks).
     */
    double
    forcing_term(const LinearSolver        &solver,
                 const std::vector<double> &residuals,
                 const double               target)
    {
      const auto &p = solver.parameters();
      if (!solver.iterative() || !p.eisenstat_walker)
        return 0.0; // the configured tolerance
      double eta = 0.1;
      if (residuals.size() >= 2 && residuals[residuals.size() - 2] > 0)
        {
          const double q = residuals.back() / residuals[residuals.size() - 2];
          eta            = std::min(eta, 0.9 * q * q);
        }
      if (residuals.back() > 0)
        eta = std::max(eta, 0.5 * target / residuals.back());
      return std::min(0.1, std::max(eta, p.krylov_tolerance));
    }

    /**
     * log(r_k / r_k-1) / log(r_k-1 / r_k-2) of the last three residuals
     * above the round-off floor @p floor
     */
    double
    observed_rate(const std::vector<double> &r, const double floor)
    {
      for (int k = int(r.size()) - 1; k >= 2; --k)
        if (r[k] > floor && r[k] < r[k - 1] && r[k - 1] < r[k - 2])
          return std::log(r[k] / r[k - 1]) / std::log(r[k - 1] / r[k - 2]);
      return 0;
    }

    void
    print_iteration(std::ostream     *log,
                    const StepReport &report,
                    const double      floor)
    {
      if (log == nullptr)
        return;
      const unsigned int k = report.residuals.size();
      *log << "    iteration " << std::setw(2) << k << "  residual "
           << std::scientific << std::setprecision(3) << report.residuals.back()
           << "  update " << report.updates.back() << std::defaultfloat;
      const double q = observed_rate(report.residuals, floor);
      if (k >= 3 && q > 0)
        *log << "  rate " << std::fixed << std::setprecision(2) << q
             << std::defaultfloat;
      *log << std::endl;
    }
  } // namespace

  namespace
  {
    /**
     * The state of one load step while it iterates: the displacement, the
     * last update and the state before it, and what the report collects.
     * solve_load_step() drives it.
     */
    /** A linear solver's exception in one line: deal.II's message
     * without its stack trace (the UMFPACK status and its meaning). */
    std::string
    solver_reason(const std::exception &e)
    {
      std::ostringstream info;
      if (const auto *d = dynamic_cast<const ExceptionBase *>(&e))
        d->print_info(info);
      else
        info << e.what();
      std::string text = info.str(), line;
      for (char &c : text)
        if (c == '\n')
          c = ' ';
      std::istringstream words(text);
      for (std::string w; words >> w;)
        line += (line.empty() ? "" : " ") + w;
      // the first sentence (UMFPACK's goes on with a page of advice)
      const bool singular = line.find("umfpack") != std::string::npos &&
                            line.find("error status 1.") != std::string::npos;
      if (const auto end = line.find(". "); end != std::string::npos)
        line.resize(end + 1);
      if (singular)
        line += " The tangent is singular: a missing support, or a "
                "material without stiffness";
      return line;
    }

    template <int dim, class LA>
    class NewtonStep
    {
    public:
      using VectorType = typename EquilibriumSystem<dim, LA>::VectorType;

      NewtonStep(EquilibriumSystem<dim, LA>       &system,
                 LinearSolver                     &linear_solver,
                 const AffineConstraints<double>  &correction_constraints,
                 const Parameters::Solver         &parameters,
                 VectorType                       &u,
                 std::ostream                     *log,
                 const VectorType                 *held_residual,
                 const ViscousDamping<VectorType> *damping)
        : system(system)
        , linear_solver(linear_solver)
        , correction_constraints(correction_constraints)
        , parameters(parameters)
        , u(u)
        , log(log)
        , held_residual(held_residual)
        , damping(damping != nullptr && damping->active() ? damping : nullptr)
      {
        du.reinit(u);
        u_before.reinit(u);
        trial.reinit(u);
      }

      /** Assemble at u, constrained by @p c. */
      void
      assemble(const AffineConstraints<double> &c,
               const bool                       with_tangent,
               const bool                       with_residual)
      {
        Timer t;
        last_with_residual = with_residual;
        system.set_convex_contact(convex_contact);
        report.state = system.assemble(u, c, with_tangent, with_residual);
        system.set_convex_contact(false);
        if (held_residual != nullptr && with_residual)
          {
            // r(u) - r0 with r = -dW/du: the merit of the held pseudo load
            // is W + r0 . u
            system.rhs -= *held_residual;
            merit_offset = (*held_residual) * u;
          }
        // the viscous stabilisation's forces, tangent and potential
        if (damping != nullptr)
          damping_potential = damping->add_to(
            u, c, system.rhs, with_tangent ? &system.tangent : nullptr);
        report.assembly_time += t.wall_time();
        ++report.assemblies;
      }

      /** One linear solve on the assembled system, constrained by @p c,
       * and the update of u. */
      void
      solve_and_update(const AffineConstraints<double> &c,
                       const double                     forcing = 0)
      {
        Timer              t;
        const unsigned int indefinite = linear_solver.statistics().indefinite;
        // where the tangent is not positive definite: the same state's
        // tangent with the contact's convex part only (the penalty's
        // curvature makes the sliding of one face over the other look
        // unstable: ContactPair::assemble()), and so for the rest of the
        // step (iterations that alternated between the two tangents were
        // measured to cycle)
        const auto convexify = [&]() {
          if (!system.contact_enabled() || convex_contact)
            return false;
          convex_contact = true;
          assemble(c, true, last_with_residual);
          return true;
        };
        try
          {
            linear_solver.solve(system.tangent,
                                du,
                                system.rhs,
                                forcing,
                                parameters.mode ==
                                    Parameters::SolutionMode::newton &&
                                  parameters.shift_indefinite,
                                convexify);
          }
        catch (const std::exception &e)
          {
            // a singular tangent (UMFPACK, KLU) or a solver breakdown: the
            // step fails with the solver's reason, u stays where it was
            linear_failure = "the linear solve of iteration " +
                             std::to_string(report.iterations + 1) +
                             " failed: " + solver_reason(e);
          }
        // every rank fails the step if one rank's solver did
        if (Utilities::MPI::max(linear_failure.empty() ? 0 : 1,
                                system.get_communicator()) > 0)
          {
            if (linear_failure.empty())
              linear_failure = "the linear solve of iteration " +
                               std::to_string(report.iterations + 1) +
                               " failed on another MPI rank";
            du = 0;
            return;
          }
        report.solve_time += t.wall_time();
        report.indefinite_tangents +=
          linear_solver.statistics().indefinite - indefinite;
        c.distribute(du);
        u_before = u;
        u += du;
        du_constraints = &c;
        report.updates.push_back(du.l2_norm());
        ++report.iterations;
      }

      /**
       * Shorten the last update until no quadrature point is inverted: by
       * 1/2, 1/4, ...  Returns the factor, or 0.
       */
      double
      backtrack(const bool with_tangent)
      {
        double alpha = 1;
        for (unsigned int k = 0; k < 10 && report.state.inverted(); ++k)
          {
            alpha *= 0.5;
            shorten(alpha, with_tangent);
          }
        if (report.state.inverted())
          return 0.0;
        report.updates.back() = trial.l2_norm();
        ++report.backtracks;
        return alpha;
      }

      /**
       * Energy line search on a Newton correction.  With the constraints
       * of a correction homogeneous, the strain energy W is the merit
       * function of the step and the Newton direction a descent direction
       * (slope dW/dalpha = -rhs . du < 0 for a positive definite tangent).
       * A correction with W(1) > W(0) + 1e-4 slope is shortened: its free
       * part scaled by 1/2, 1/4, ... (at most 'Line search steps' times,
       * the constraints recomputed) until the Armijo condition holds; if
       * none does, the lowest-energy trial is kept.
       */
      void
      line_search()
      {
        const double w_full     = merit();
        const double sufficient = 1e-4 * slope;
        // below round-off of the energy the comparison means nothing
        if (!(slope < -1e-12 * std::abs(energy_before)) ||
            w_full <= energy_before + sufficient)
          return;
        VectorType best;
        best.reinit(u);
        double alpha = 1, best_alpha = 1, best_w = w_full;
        bool   best_is_last = true;
        if (report.state.inverted())
          best_w = std::numeric_limits<double>::infinity();
        for (unsigned int k = 0; k < parameters.line_search_steps; ++k)
          {
            alpha *= 0.5;
            shorten(alpha, true);
            const double w = merit();
            best_is_last   = false;
            if (!report.state.inverted() && std::isfinite(w) && w < best_w)
              {
                best_w       = w;
                best_alpha   = alpha;
                best         = trial;
                best_is_last = true;
              }
            if (best_is_last && w <= energy_before + alpha * sufficient)
              break;
          }
        u = u_before;
        if (best_alpha == 1)
          u += du;
        else
          {
            u += best;
            report.updates.back() = best.l2_norm();
          }
        if (!best_is_last)
          assemble(correction_constraints, true, true);
        ++report.line_searches;
        if (log != nullptr)
          *log << "    update " << report.iterations << " raised the energy by "
               << std::setprecision(3) << w_full - energy_before
               << ": line search kept " << best_alpha << " of it" << std::endl;
      }

      /** A converged state below 'Min admissible stretch' is rejected. */
      bool
      admissible()
      {
        if (!(report.state.min_stretch < parameters.min_admissible_stretch))
          return true;
        std::ostringstream m;
        m << "the smallest principal stretch reached "
          << report.state.min_stretch << ", below 'Min admissible stretch' = "
          << parameters.min_admissible_stretch;
        report.failure = m.str();
        return false;
      }

      /**
       * After the residual of iteration k is known: true if the step ends
       * here (converged, or failed with report.failure saying why).
       */
      bool
      finished(const bool newton, const double floor)
      {
        const double       r = report.residuals.back();
        std::ostringstream m;
        if (!linear_failure.empty())
          m << linear_failure;
        else if (report.state.inverted())
          m << "det F = " << report.state.min_det_F
            << " <= 0 at a quadrature point after iteration "
            << report.iterations << " (an inverted element)";
        else if (!std::isfinite(r))
          m << "the residual is not finite";
        else if (!newton)
          {
            // one solve is the whole scheme
            report.converged = admissible();
            return true;
          }
        else if (converged(r, floor))
          return true;
        else if (report.iterations >= parameters.max_newton_iterations)
          m << "Newton did not converge in " << report.iterations
            << " iterations (residual " << r << ", reactions "
            << report.reaction_norm << ")";
        else if (report.residuals.size() > 3 &&
                 r > 1e3 * report.residuals.front() && r > floor)
          m << "Newton diverges (residual grew by 1e3)";
        else if (stagnates(r, floor) && !escape_saddle())
          m << "Newton stagnates (the residual did not halve in " << window
            << " iterations)";
        else
          return false;
        report.failure = m.str();
        return true;
      }

      /** Energy and slope of the correction just solved, for the line
       * search of the next iteration. */
      void
      correct(const AffineConstraints<double> &c, const double forcing)
      {
        energy_before = merit();
        solve_and_update(c, forcing);
        // rhs = -dW/du on the free DoFs (zero on the constrained ones)
        slope = -(system.rhs * du);
      }

      /** whether the contact's tangent is its convex part */
      bool
      convex_contact_tangent() const
      {
        return convex_contact;
      }

      StepReport report;

    private:
      /** whether the last assembly had the residual */
      bool last_with_residual = true;
      /** whether the contact's tangent is its convex part (from the
       * first tangent of the step that was not positive definite) */
      bool convex_contact = false;
      /** The energy of the last assembled state, with the potential of
       * the dead loads and of a held residual: the line search's merit
       * function. */
      double
      merit() const
      {
        return report.state.energy + report.state.load_potential +
               merit_offset + damping_potential;
      }

      /** Newton converges quadratically near a solution; a residual that
       * has not halved in this many iterations is not approaching one. */
      static constexpr unsigned int window = 8;
      /** After a step off a saddle Newton starts far from the stable
       * equilibrium, and its first (shifted) steps travel before they
       * converge: 15 iterations for the buckling column of
       * unit/saddle_escape, whose residual rises over the first 7. */
      static constexpr unsigned int window_after_escape = 4 * window;

      /**
       * u = u_before + the last update with its free part scaled by
       * alpha, the constrained DoFs recomputed (so prescribed increments
       * stay whole), assembled; the shortened update is left in trial.
       */
      void
      shorten(const double alpha, const bool with_tangent)
      {
        trial = du;
        trial *= alpha;
        du_constraints->distribute(trial);
        u = u_before;
        u += trial;
        assemble(correction_constraints, with_tangent, true);
      }

      /** Both tolerances met and the state admissible (an inadmissible
       * state ends the step too, with its failure). */
      bool
      converged(const double r, const double floor)
      {
        const bool residual_ok =
          r <= std::max(parameters.residual_tolerance_absolute,
                        parameters.residual_tolerance_relative *
                          report.reaction_norm);
        const bool update_ok =
          report.updates.back() <= parameters.update_tolerance * u.l2_norm();
        if (!(residual_ok && update_ok))
          return false;
        if (!admissible())
          return true;
        report.converged = true;
        // the rate near convergence, from residuals clear of the round-off
        // floor the last iterations reach
        const double r_min =
          *std::min_element(report.residuals.begin(), report.residuals.end());
        report.rate =
          observed_rate(report.residuals, std::max(floor, 1e2 * r_min));
        return true;
      }

      bool
      stagnates(const double r, const double floor) const
      {
        const std::size_t n = report.residuals.size();
        return n > escaped_at + (escapes > 0 ? window_after_escape : window) &&
               r > floor && r > 0.5 * report.residuals[n - 1 - window];
      }

      /**
       * A Newton iteration that stagnates on a tangent that is not
       * positive definite sits near a saddle of the energy: an equilibrium
       * that has lost stability (a bifurcation), which the descent steps
       * of the shifted tangent leave only slowly, their updates growing
       * along the unstable mode.  Step off it along the direction of most
       * negative curvature (LinearSolver::negative_curvature(), from the
       * last update), downhill, as far as the energy keeps falling: the
       * step lengths 1e-9 m, 2e-9 m, ... are tried until the energy rises
       * (or an element inverts) and the lowest is kept; Newton goes on
       * from there toward the stable branch, with a fresh stagnation
       * window of 'window_after_escape' iterations.  At most 'max_escapes' per
       * step; false if none is possible (the last tangent was positive
       * definite, or no shifted Cholesky factor exists: AMG, UMFPACK, KLU,
       * 'Indefinite tangent = exact').
       */
      bool
      escape_saddle()
      {
        if (escapes >= max_escapes || !parameters.shift_indefinite)
          return false;
        VectorType   v = du;
        const double theta =
          linear_solver.negative_curvature(system.tangent,
                                           v,
                                           correction_constraints);
        if (!(theta < 0))
          return false;
        // rhs = -dW/du: the energy falls along v if rhs . v > 0
        if (system.rhs * v < 0)
          v *= -1.0;
        const VectorType start = u;
        const double     w0 = merit(), noise = 1e-12 * std::abs(w0);
        double           best_w = w0, best_alpha = 0;
        for (double alpha = 1e-9; alpha < 1; alpha *= 2)
          {
            u = start;
            u.add(alpha, v);
            assemble(correction_constraints, false, true);
            const double w = merit();
            if (report.state.inverted() || !std::isfinite(w) ||
                w > best_w + noise)
              break;
            if (w < best_w)
              {
                best_w     = w;
                best_alpha = alpha;
              }
          }
        u = start;
        u.add(best_alpha, v);
        assemble(correction_constraints, true, true);
        if (best_alpha == 0 || report.state.inverted())
          {
            u = start;
            assemble(correction_constraints, true, true);
            return false;
          }
        ++escapes;
        report.updates.push_back(best_alpha * v.l2_norm());
        report.residuals.push_back(system.rhs.l2_norm());
        escaped_at = report.residuals.size() - 1;
        if (log != nullptr)
          *log << "    saddle: negative curvature " << std::setprecision(3)
               << theta << " of the diagonal; stepped " << best_alpha
               << " m along it, the energy fell by " << w0 - best_w
               << std::endl;
        return true;
      }

      EquilibriumSystem<dim, LA>      &system;
      LinearSolver                    &linear_solver;
      const AffineConstraints<double> &correction_constraints;
      const Parameters::Solver        &parameters;
      VectorType                      &u;
      std::ostream                    *log;
      /** the last update, the state before it and its constraints */
      VectorType                       du, u_before, trial;
      const AffineConstraints<double> *du_constraints = nullptr;
      double                           energy_before = 0, slope = 0;
      /** why the last linear solve failed, or empty */
      std::string linear_failure;
      /** saddle escapes made, and the residual count at the last one */
      static constexpr unsigned int max_escapes = 3;
      unsigned int                  escapes     = 0;
      std::size_t                   escaped_at  = 0;
      /** the pseudo load the step holds (nullptr: none) and r0 . u */
      const VectorType *held_residual = nullptr;
      double            merit_offset  = 0;
      /** the viscous stabilisation (nullptr: none) and its potential */
      const ViscousDamping<VectorType> *damping           = nullptr;
      double                            damping_potential = 0;
    };
  } // namespace

  template <int dim, class LA>
  StepReport
  solve_load_step(
    EquilibriumSystem<dim, LA>                      &system,
    LinearSolver                                    &linear_solver,
    const AffineConstraints<double>                 &step_constraints,
    const AffineConstraints<double>                 &correction_constraints,
    const Parameters::Solver                        &parameters,
    typename EquilibriumSystem<dim, LA>::VectorType &u,
    std::ostream                                    *log,
    const std::vector<bool>                         *reaction_dofs,
    const typename EquilibriumSystem<dim, LA>::VectorType *held_residual,
    const ViscousDamping<typename EquilibriumSystem<dim, LA>::VectorType>
      *damping)
  {
    const bool newton = parameters.mode == Parameters::SolutionMode::newton;
    NewtonStep<dim, LA> step(system,
                             linear_solver,
                             correction_constraints,
                             parameters,
                             u,
                             log,
                             held_residual,
                             damping);
    StepReport         &report = step.report;

    // The step's prescribed increments, on the tangent at the converged
    // state; in Newton mode with the (round-off) residual left there.
    step.assemble(step_constraints, true, newton);
    if (report.state.inverted())
      {
        report.failure = "the start state has det F <= 0";
        return report;
      }
    step.solve_and_update(step_constraints);

    for (;;)
      {
        step.assemble(correction_constraints, newton, true);
        if (newton && report.state.inverted())
          if (const double alpha = step.backtrack(newton);
              alpha > 0 && log != nullptr)
            *log << "    update " << report.iterations
                 << " inverted elements: backtracked to " << alpha << " of it"
                 << std::endl;
        // (follower pressures have no potential: no energy to search on)
        // (and on the contact's convex tangent, a descent direction whose
        // full steps were measured to cycle, a point in and out of contact
        // each iteration, where the shifted ones did not)
        using LineSearch = Parameters::Solver::LineSearch;
        const bool search =
          parameters.line_search == LineSearch::on ||
          (parameters.line_search == LineSearch::with_contact &&
           system.contact_enabled()) ||
          step.convex_contact_tangent();
        if (newton && search && !report.residuals.empty() &&
            !system.has_follower_loads())
          step.line_search();
        report.reaction_norm = reaction_force_norm(system.internal_force,
                                                   correction_constraints,
                                                   reaction_dofs,
                                                   system.get_communicator());
        report.residuals.push_back(system.rhs.l2_norm());
        const double floor = 1e-13 * report.reaction_norm;
        if (newton)
          print_iteration(log, report, floor);
        report.rate = observed_rate(report.residuals, floor);
        if (step.finished(newton, floor))
          {
            if (report.converged && damping != nullptr && damping->active())
              report.dissipated = damping->dissipation(u);
            return report;
          }
        step.correct(correction_constraints,
                     forcing_term(linear_solver,
                                  report.residuals,
                                  parameters.residual_tolerance_relative *
                                    report.reaction_norm));
      }
  }

  template <int dim, class LA>
  void
  locate_unstable_mode(const EquilibriumSystem<dim, LA> &system,
                       const LinearSolver               &linear_solver,
                       const AffineConstraints<double>  &correction,
                       StepReport                       &report)
  {
    if (report.indefinite_tangents == 0 ||
        !linear_solver.statistics().last_indefinite)
      return;
    Timer timer;
    auto  v = system.rhs;
    v       = 0; // the search starts from all ones
    const double theta =
      linear_solver.negative_curvature(system.tangent, v, correction);
    report.solve_time += timer.wall_time();
    if (!(theta < 0))
      return;
    // the largest entry over all ranks, and the lowest DoF holding it
    const double            largest = v.linfty_norm();
    types::global_dof_index at      = numbers::invalid_dof_index;
    for (const auto i : v.locally_owned_elements())
      if (std::abs(v(i)) >= largest * (1 - 1e-12))
        {
          at = i;
          break;
        }
    report.unstable_mode_dof =
      Utilities::MPI::min(at, system.get_communicator());
    report.unstable_mode_curvature = theta;
  }

  std::string
  cut_stop_reason(const unsigned int        in_a_row,
                  const unsigned int        cuts,
                  const double              next_fraction,
                  const std::string        &shrinking,
                  const std::string        &of_what,
                  const Parameters::Solver &p,
                  const StepWork           &work)
  {
    const std::string after =
      "after " + std::to_string(in_a_row) + " cuts" +
      (cuts > in_a_row ? " in a row, " + std::to_string(cuts) + " in all" :
                         std::string());
    std::ostringstream why;
    if (in_a_row >= p.max_increment_cuts)
      why << after;
    else if (next_fraction < p.min_step_fraction)
      why << after << "; the next would make " << shrinking << " "
          << std::setprecision(3) << next_fraction << " " << of_what
          << ", below 'Min step fraction' = " << p.min_step_fraction;
    // beyond the multiple: the cuts one step may make, each of 'Max
    // Newton iterations' at the pace of the converged solves
    else if (p.max_cut_work > 0 && work.converged > 0 &&
             work.failed_time > p.max_cut_work * work.converged_time +
                                  (p.max_increment_cuts + 1.0) *
                                    p.max_newton_iterations *
                                    work.converged_time / work.converged)
      why << after << std::setprecision(3)
          << "; the run's failed sub-steps have taken " << work.failed_time
          << " s (" << work.failed
          << " linear solves), more than 'Max cut work' = " << p.max_cut_work
          << " times the " << work.converged_time
          << " s of its converged ones (" << work.converged
          << "), plus 'Max increment cuts' + 1 = " << p.max_increment_cuts + 1
          << " steps of 'Max Newton iterations' = " << p.max_newton_iterations
          << " at their pace";
    return why.str();
  }

  unsigned int
  march_load_steps(const double                                     a,
                   const double                                     b,
                   const std::string                               &what,
                   const Parameters::Solver                        &p,
                   StepWork                                        &work,
                   std::ostream                                    &out,
                   const std::function<StepReport(double, double)> &attempt,
                   const GiveUp                                    &give_up)
  {
    const double whole = b - a;
    // loads to 10 digits: a step cut many times is short
    const auto at = [](const double x) {
      std::ostringstream s;
      s << std::setprecision(10) << x;
      return s.str();
    };
    double       t = a, dt = whole;
    unsigned int in_a_row = 0, cuts = 0;
    while (t < b)
      {
        // the last sub-step ends exactly at b
        const double     t_next = (b - t <= dt * (1 + 1e-9)) ? b : t + dt;
        const StepReport report = attempt(t, t_next);
        if (report.converged)
          {
            work.converged += report.iterations;
            work.converged_time += report.assembly_time + report.solve_time;
            in_a_row = 0;
            // grow only where the rest of the step needs more than dt
            if (dt < whole && b - t_next > dt * (1 + 1e-9) &&
                p.easy_step_iterations > 0 &&
                report.iterations <= p.easy_step_iterations)
              {
                dt = std::min(2 * dt, whole);
                out << "  " << what << ": the step " << at(t) << " .. "
                    << at(t_next) << " took " << report.iterations
                    << " iterations; doubling the next to " << at(dt)
                    << std::endl;
              }
            t = t_next;
            continue;
          }
        work.failed += report.iterations;
        work.failed_time += report.assembly_time + report.solve_time;
        const double      half = 0.5 * (t_next - t);
        const std::string why  = cut_stop_reason(
          in_a_row, cuts, half / whole, "the sub-step", "of the step", p, work);
        if (!why.empty())
          give_up(report, t, t_next, why); // throws
        ++in_a_row;
        ++cuts;
        out << "  " << what << ": " << report.failure << "; cutting the step "
            << at(t) << " .. " << at(t_next) << " in half" << std::endl;
        dt = half;
      }
    return cuts;
  }

#define SUTURE_INSTANTIATE(dim, LA)                                           \
  template StepReport solve_load_step(                                        \
    EquilibriumSystem<dim, LA> &,                                             \
    LinearSolver &,                                                           \
    const AffineConstraints<double> &,                                        \
    const AffineConstraints<double> &,                                        \
    const Parameters::Solver &,                                               \
    typename EquilibriumSystem<dim, LA>::VectorType &,                        \
    std::ostream *,                                                           \
    const std::vector<bool> *,                                                \
    const typename EquilibriumSystem<dim, LA>::VectorType *,                  \
    const ViscousDamping<typename EquilibriumSystem<dim, LA>::VectorType> *); \
  template void locate_unstable_mode(const EquilibriumSystem<dim, LA> &,      \
                                     const LinearSolver &,                    \
                                     const AffineConstraints<double> &,       \
                                     StepReport &);
  SUTURE_INSTANTIATE(2, SerialAlgebra)
  SUTURE_INSTANTIATE(3, SerialAlgebra)
  SUTURE_INSTANTIATE(2, DistributedAlgebra)
  SUTURE_INSTANTIATE(3, DistributedAlgebra)
#undef SUTURE_INSTANTIATE
} // namespace Suture
