#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <suture/solver/arc_length.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  template <int dim, class LA>
  StepReport
  solve_arc_length_step(
    EquilibriumSystem<dim, LA>                               &system,
    LinearSolver                                             &linear_solver,
    const AffineConstraints<double>                          &correction,
    const Parameters::Solver                                 &parameters,
    typename EquilibriumSystem<dim, LA>::VectorType          &u,
    ArcStep<typename EquilibriumSystem<dim, LA>::VectorType> &arc,
    std::ostream                                             *log,
    const std::vector<bool>                                  *reaction_dofs)
  {
    using VectorType = typename EquilibriumSystem<dim, LA>::VectorType;
    const MPI_Comm                comm = system.get_communicator();
    StepReport                    report;
    const VectorType              u0 = u;
    const std::vector<VectorType> lifts(1, *arc.lift_ghosted);
    std::vector<VectorType>       loads;
    double                        tau = 0;

    const auto assemble = [&](const double at) {
      Timer timer;
      if (arc.set_load)
        arc.set_load(at);
      report.state = system.assemble_with_lifts(u, correction, lifts, loads);
      report.assembly_time += timer.wall_time();
      ++report.assemblies;
    };

    // the change of the condensed dead loads over the sub-step, q: the
    // load part of dr/dtau (exact for loads linear in the load parameter,
    // a secant otherwise, where it costs iterations, not accuracy)
    VectorType q;
    q.reinit(system.rhs);
    if (arc.set_load)
      {
        Timer timer;
        arc.set_load(1.0);
        system.assemble(u, correction, false, true);
        q = system.rhs;
        arc.set_load(0.0);
        system.assemble(u, correction, false, true);
        q -= system.rhs;
        report.assembly_time += timer.wall_time();
        report.assemblies += 2;
      }

    // the correction of the residual, du_r, and the tangent of the path,
    // du_t = dU/dtau = lift + K^-1 (-K lift + q), on one factorisation
    VectorType  du_r = u, du_t = u;
    std::string linear_failure;
    const auto  solve = [&]() {
      Timer                   timer;
      std::vector<VectorType> x(2, system.rhs), b(1, system.rhs);
      b.push_back(loads[0]);
      b[1] += q;
      try
        {
          linear_solver.solve_many(system.tangent, x, b);
        }
      catch (const std::exception &e)
        {
          linear_failure = e.what();
        }
      if (Utilities::MPI::max(linear_failure.empty() ? 0 : 1, comm) > 0)
        {
          std::istringstream words(linear_failure);
          std::string        first;
          std::getline(words, first);
          linear_failure =
            "the linear solve of arc iteration " +
            std::to_string(report.iterations + 1) + " failed" +
            (first.empty() ? std::string(" on another rank") : ": " + first);
          return false;
        }
      report.indefinite_tangents +=
        linear_solver.statistics().last_indefinite ? 1 : 0;
      correction.distribute(x[0]);
      correction.distribute(x[1]);
      du_r = x[0];
      du_t = x[1];
      du_t += *arc.lift;
      report.solve_time += timer.wall_time();
      ++report.iterations;
      return true;
    };

    // predictor: along the path's tangent, the previous step's way
    assemble(0.0);
    if (report.state.inverted())
      {
        report.failure = "the start state has det F <= 0";
        return report;
      }
    if (!solve())
      {
        report.failure = linear_failure;
        return report;
      }
    const double length = du_t.l2_norm();
    if (!(length > 0))
      {
        report.failure = "the sub-step changes neither a load nor a "
                         "prescribed displacement: no path to follow";
        return report;
      }
    if (!(arc.radius > 0))
      arc.radius = length / parameters.arc_length_steps;
    const double sign =
      (arc.direction != nullptr && (*arc.direction) * du_t < 0) ? -1.0 : 1.0;
    tau = sign * arc.radius / length;
    u += du_r;
    u.add(tau, du_t);
    report.updates.push_back(arc.radius);

    const double s2   = arc.radius * arc.radius;
    VectorType   step = u, w = u;
    for (;;)
      {
        if (tau > 1)
          {
            report.failure = "the arc passes the end of the step";
            arc.passed_end = true;
            arc.tau        = tau;
            return report;
          }
        assemble(tau);
        report.reaction_norm = reaction_force_norm(system.internal_force,
                                                   correction,
                                                   reaction_dofs,
                                                   comm);
        const double r       = system.rhs.l2_norm();
        report.residuals.push_back(r);
        if (log != nullptr)
          *log << "    arc iteration " << std::setw(2)
               << report.residuals.size() << "  residual " << std::scientific
               << std::setprecision(3) << r << "  update "
               << report.updates.back() << "  tau " << std::defaultfloat
               << std::setprecision(8) << tau << std::endl;
        std::ostringstream m;
        if (report.state.inverted())
          m << "det F = " << report.state.min_det_F
            << " <= 0 at a quadrature point after arc iteration "
            << report.iterations << " (an inverted element)";
        else if (!std::isfinite(r))
          m << "the residual is not finite";
        else if (r <= std::max(parameters.residual_tolerance_absolute,
                               parameters.residual_tolerance_relative *
                                 report.reaction_norm) &&
                 report.updates.back() <=
                   parameters.update_tolerance * u.l2_norm())
          {
            if (report.state.min_stretch < parameters.min_admissible_stretch)
              m << "the smallest principal stretch reached "
                << report.state.min_stretch
                << ", below 'Min admissible stretch' = "
                << parameters.min_admissible_stretch;
            else
              {
                report.converged = true;
                arc.tau          = tau;
                return report;
              }
          }
        else if (report.iterations >= parameters.max_newton_iterations)
          m << "the arc step did not converge in " << report.iterations
            << " iterations (residual " << r << ", reactions "
            << report.reaction_norm << ")";
        else if (report.residuals.size() > 3 &&
                 r > 1e3 * report.residuals.front() &&
                 r > 1e-13 * report.reaction_norm)
          m << "the arc step diverges (residual grew by 1e3)";
        else if (!solve())
          m << linear_failure;
        if (!m.str().empty())
          {
            report.failure = m.str();
            arc.tau        = tau;
            return report;
          }

        // |u + du_r + dtau du_t - u0|^2 = s^2, a quadratic in dtau; the
        // root whose step turns least from the step so far (Crisfield)
        step = u;
        step -= u0;
        w = step;
        w += du_r;
        const double a = du_t * du_t, b = 2 * (du_t * w), c = w * w - s2;
        const double discriminant = b * b - 4 * a * c;
        double       dtau         = -b / (2 * a); // nearest the sphere
        if (discriminant >= 0)
          {
            const double root = std::sqrt(discriminant);
            const double d1 = (-b + root) / (2 * a), d2 = (-b - root) / (2 * a);
            // (w + d du_t) . step, the turn of each root's step
            const double base = w * step, along = du_t * step;
            dtau = base + d1 * along >= base + d2 * along ? d1 : d2;
          }
        else if (log != nullptr)
          *log << "    arc iteration " << report.iterations
               << ": no point of the arc; the nearest taken" << std::endl;
        u += du_r;
        u.add(dtau, du_t);
        tau += dtau;
        w.add(dtau, du_t);
        w -= step;
        report.updates.push_back(w.l2_norm());
      }
  }

  unsigned int
  march_arc_length(const double                                     a,
                   const double                                     b,
                   const double                                     lowest,
                   const std::string                               &what,
                   const Parameters::Solver                        &p,
                   StepWork                                        &work,
                   std::ostream                                    &out,
                   const std::function<ArcOutcome(double, double)> &attempt,
                   const GiveUp                                    &give_up,
                   std::vector<double> &limit_points)
  {
    // loads to 4 digits: where a limit point lies, not the arc's round-off
    const auto at = [](const double x) {
      std::ostringstream s;
      s << std::setprecision(4) << x;
      return s.str();
    };
    double             t = a, radius = 0, first = 0;
    int                rising   = 1;
    unsigned int       in_a_row = 0, cuts = 0, steps = 0;
    const unsigned int max_steps = 100 * p.arc_length_steps;
    while (t < b)
      {
        const ArcOutcome o = attempt(t, radius);
        if (first == 0)
          first = o.radius;
        if (o.report.converged)
          {
            work.converged += o.report.iterations;
            work.converged_time += o.report.assembly_time + o.report.solve_time;
            in_a_row = 0;
            ++steps;
            if (o.t_end <= lowest + 1e-9 * (b - a))
              {
                StepReport back = o.report;
                back.failure = "the arc step converged at load " + at(o.t_end) +
                               ", back past " + at(lowest);
                give_up(back,
                        t,
                        o.t_end,
                        "the path turns back below load " + at(lowest) +
                          " (the start of the run, or a whole closure "
                          "below the stitch's insertion): past its limit "
                          "point the equilibrium path does not come back "
                          "within reach; try contact, another site or a "
                          "finer mesh there");
              }
            const int way = o.t_end > t ? 1 : (o.t_end < t ? -1 : rising);
            if (way != rising)
              {
                out << "  " << what << ": limit point near load " << at(t)
                    << ", the load " << (way < 0 ? "falls" : "rises")
                    << " beyond it" << std::endl;
                limit_points.push_back(t);
                rising = way;
              }
            t      = o.t_end;
            radius = o.radius;
            if (p.easy_step_iterations > 0 &&
                o.report.iterations <= p.easy_step_iterations)
              radius = std::min(2 * radius, first);
            if (t < b && steps >= max_steps)
              give_up(o.report,
                      t,
                      b,
                      "the path has not reached load " + at(b) + " in " +
                        std::to_string(steps) +
                        " arc steps (100 times 'Arc-length steps')");
            continue;
          }
        work.failed += o.report.iterations;
        work.failed_time += o.report.assembly_time + o.report.solve_time;
        const double      half = 0.5 * o.radius;
        const std::string why  = cut_stop_reason(in_a_row,
                                                cuts,
                                                first > 0 ? half / first : 1.0,
                                                "the arc radius",
                                                "of the first",
                                                p,
                                                work);
        if (!why.empty() || !(half > 0))
          give_up(o.report, t, b, why.empty() ? "no arc radius" : why);
        ++in_a_row;
        ++cuts;
        out << "  " << what << ": " << o.report.failure
            << "; halving the arc radius from load " << at(t) << std::endl;
        radius = half;
      }
    return cuts;
  }

#define SUTURE_INSTANTIATE(dim, LA)                             \
  template StepReport solve_arc_length_step(                    \
    EquilibriumSystem<dim, LA> &,                               \
    LinearSolver &,                                             \
    const AffineConstraints<double> &,                          \
    const Parameters::Solver &,                                 \
    typename EquilibriumSystem<dim, LA>::VectorType &,          \
    ArcStep<typename EquilibriumSystem<dim, LA>::VectorType> &, \
    std::ostream *,                                             \
    const std::vector<bool> *);
  SUTURE_INSTANTIATE(2, SerialAlgebra)
  SUTURE_INSTANTIATE(3, SerialAlgebra)
  SUTURE_INSTANTIATE(2, DistributedAlgebra)
  SUTURE_INSTANTIATE(3, DistributedAlgebra)
#undef SUTURE_INSTANTIATE
} // namespace Suture
