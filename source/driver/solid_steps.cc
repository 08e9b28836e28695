// The Solid's load steps and its state: the constraints of a step, the
// equilibrium iterations and their cuts, and the vectors the state is
// read and carried in.

#include <deal.II/base/mpi.h>

#include <suture/driver/run_quantities.h>
#include <suture/driver/solid.h>
#include <suture/input/parameters.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  template <int dim, class LA>
  void
  Solid<dim, LA>::make_step_constraints(const double               t_a,
                                        const double               t_b,
                                        AffineConstraints<double> &step,
                                        AffineConstraints<double> &correction)
  {
    if (loads)
      loads->set_load(t_b);
    if (prescribed_dofs.empty())
      {
        stitches.step_constraints(
          t_a, t_b, solution, ghosted_solution(), base, step, correction);
        return;
      }
    // the prescribed displacements' increments from the current state
    AffineConstraints<double> step_base;
    step_base.copy_from(base);
    const auto        values = loads->prescribed_values(mapping, dof_handler);
    const VectorType &u      = ghosted_solution();
    for (const auto dof : prescribed_dofs)
      step_base.set_inhomogeneity(dof, values.at(dof) - u(dof));
    stitches.step_constraints(
      t_a, t_b, solution, u, base, step, correction, &step_base);
  }

  template <int dim, class LA>
  StepReport
  Solid<dim, LA>::solve_step(const AffineConstraints<double>  &step,
                             const AffineConstraints<double>  &correction,
                             const VectorType                 *held_residual,
                             const ViscousDamping<VectorType> *damping)
  {
    std::ostream *log =
      (vout.is_active() && !test_mode) ? &vout.get_stream() : nullptr;
    StepReport report;
    {
      TimerOutput::Scope t(timer, "equilibrium iterations");
      report = solve_load_step(*system,
                               linear_solver,
                               step,
                               correction,
                               parameters.solver,
                               solution,
                               log,
                               &reaction_dofs,
                               held_residual,
                               damping);
    }
    count_step(report);
    return report;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::count_step(const StepReport &report, const bool load_step)
  {
    counters.increment_iterations += report.iterations;
    counters.assembly_time += report.assembly_time;
    counters.solve_time += report.solve_time;
    counters.assemblies += report.assemblies;
    if (report.converged)
      {
        last_step = report;
        // the tangent of the last iteration: at (nearly) the converged state
        if (load_step && linear_solver.statistics().last_indefinite)
          ++counters.unstable_steps;
      }
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::march(
    const double                                     a,
    const double                                     b,
    const std::string                               &what,
    const std::function<StepReport(double, double)> &attempt,
    const GiveUp                                    &give_up)
  {
    std::ostream discard(nullptr); // quiet: the messages go nowhere
    counters.increment_cuts += march_load_steps(
      a,
      b,
      what,
      parameters.solver,
      counters.work,
      pcout.is_active() ? pcout.get_stream() : discard,
      [&](const double t_a, const double t_b) {
        const VectorType converged = solution;
        const StepReport report    = attempt(t_a, t_b);
        if (!report.converged)
          solution = converged; // never keep a state that did not converge
        return report;
      },
      give_up);
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::advance(const unsigned int increment,
                          const double       t_a,
                          const double       t_b)
  {
    // the last attempt's: a failure is diagnosed on its correction space
    AffineConstraints<double> step, correction;
    const GiveUp              give_up = [&](const StepReport  &report,
                               const double       a,
                               const double       b,
                               const std::string &why) {
      std::ostringstream history;
      for (const double r : report.residuals)
        history << ' ' << std::setprecision(3) << r;
      std::ostringstream m;
      m << "increment " << increment << " of " << stitches.load().n_increments()
        << " failed at load " << std::setprecision(10) << b
        << " (load step from " << a << std::setprecision(6) << ", " << why
        << "): " << report.failure << ". Residual history:" << history.str()
        << "; min det F = " << report.state.min_det_F << ". Increments 0.."
        << increment - 1 << " converged and are "
        << "written" << (run_directory.empty() ? "" : " in ") << run_directory
        << ".";
      StepReport located = report;
      locate_unstable_mode(*system, linear_solver, correction, located);
      m << material_diagnosis(view, located);
      throw SolveFailure(m.str());
    };
    const auto path = parameters.solver.path_following;
    if (path == Parameters::PathFollowing::arc_length)
      {
        follow_path(increment, t_a, t_b, step, correction, give_up);
        return;
      }
    const auto by_load = [&](const GiveUp &stop) {
      march(
        t_a,
        t_b,
        "increment " + std::to_string(increment),
        [&](const double a, const double b) {
          make_step_constraints(a, b, step, correction);
          if (!(counters.damping_factor > 0))
            return solve_step(step, correction);
          // stabilised: damping c M (u - u_a) / (b - a), and adaptive: from
          // the second sub-step in a row that fails, each retry (halved)
          // has 10 times the factor, and each one that converges halves
          // that multiple again (a single cut, which doubles the damping,
          // often suffices: less is dissipated)
          const VectorType                 start = solution;
          const ViscousDamping<VectorType> damping{&damping_mass,
                                                   &start,
                                                   counters.damping_factor *
                                                     counters.damping_boost /
                                                     (b - a)};
          const StepReport                 report =
            solve_step(step, correction, nullptr, &damping);
          if (report.converged)
            {
              counters.increment_dissipated += report.dissipated;
              counters.damping_boost =
                std::max(1.0, counters.damping_boost / 2);
              counters.damping_failures = 0;
            }
          else if (++counters.damping_failures > 1)
            {
              counters.damping_boost =
                std::min(1e8, 10 * counters.damping_boost);
              counters.max_damping_boost =
                std::max(counters.max_damping_boost, counters.damping_boost);
            }
          return report;
        },
        stop);
    };
    if (path == Parameters::PathFollowing::load_control)
      {
        by_load(give_up);
        return;
      }
    // 'auto': where load control gives up, arc-length from the start of
    // the increment, its cuts forgotten (another method's)
    struct Stuck
    {
      std::string why;
      double      at;
    };
    const VectorType start = solution;
    const StepWork   work  = counters.work;
    try
      {
        by_load([](const StepReport &,
                   const double,
                   const double       b,
                   const std::string &why) {
          throw Stuck{why, b};
        });
        return;
      }
    catch (const Stuck &stuck)
      {
        pcout << "  increment " << increment << ": load control stops at load "
              << std::setprecision(6) << stuck.at << " (" << stuck.why
              << "); the increment again by arc-length steps ('Path "
                 "following = auto')"
              << std::endl;
      }
    solution      = start;
    counters.work = work;
    follow_path(increment, t_a, t_b, step, correction, give_up);
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::release_damping(const unsigned int i)
  {
    // the same load without damping, from the damped state; where Newton
    // finds no equilibrium from there (the damped state lags behind the
    // path's jump past a limit point), the viscous flow goes on at the
    // fixed load (proximal steps of the potential energy, each lowering
    // it), its damping halved each step, and Newton tries again
    const auto               &load   = stitches.load();
    const double              t      = load.time(i);
    const VectorType          damped = solution;
    AffineConstraints<double> step, correction;
    constexpr unsigned int    max_relaxations = 20;
    double                    dt              = t - load.time(i - 1);
    unsigned int              relaxations = 0, relaxed_ok = 0, iterations = 0;
    StepReport                report;
    make_step_constraints(t, t, step, correction);
    for (;;)
      {
        const VectorType before = solution;
        report                  = solve_step(step, correction);
        iterations += report.iterations;
        if (report.converged)
          break;
        solution = before;
        if (relaxations == max_relaxations)
          {
            std::ostringstream m;
            m << "increment " << i << ": the stabilised state at load " << t
              << " is not near an equilibrium of the undamped problem (the "
              << "damping released after " << relaxations
              << " relaxation steps at that load, " << relaxed_ok
              << " of them converged, the last with " << std::setprecision(3)
              << counters.damping_factor / dt << " for damping coefficient"
              << std::setprecision(6) << "; Newton: " << report.failure
              << "). Increments 0.." << i - 1 << " are written"
              << (run_directory.empty() ? "" : " in ") << run_directory
              << ". To pass it: contact, a finer mesh there, or another "
                 "stitch site or insertion order.";
            throw SolveFailure(m.str());
          }
        const ViscousDamping<VectorType> damping{&damping_mass,
                                                 &before,
                                                 counters.damping_factor / dt};
        const StepReport                 relaxed =
          solve_step(step, correction, nullptr, &damping);
        iterations += relaxed.iterations;
        ++relaxations;
        if (relaxed.converged)
          {
            ++relaxed_ok;
            counters.increment_dissipated += relaxed.dissipated;
            dt *= 2;
          }
        else
          {
            solution = before;
            dt *= 0.25; // more damping
          }
      }
    VectorType change = solution;
    change -= damped;
    ++counters.releases;
    counters.relaxations += relaxations;
    counters.release_iterations += iterations;
    counters.release_change =
      std::max(counters.release_change, change.linfty_norm());
    if (relaxations > 0)
      pcout << "  increment " << i << ": the damping released after "
            << relaxations << " relaxation steps at load " << t << std::endl;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::stabilize_after(const unsigned int i, const VectorType &start)
  {
    const double f = parameters.solver.stabilization_fraction;
    if (!(f > 0))
      return;
    const auto  &load   = stitches.load();
    const double t      = load.time(i);
    const double energy = last_step.state.energy;
    if (counters.damping_factor > 0)
      {
        if (load.piece_start(t) == t || i == load.n_increments())
          release_damping(i);
        counters.dissipated += counters.increment_dissipated;
        if (energy > 0 && counters.increment_dissipated / energy >
                            counters.worst_dissipation_share)
          {
            counters.worst_dissipation_share =
              counters.increment_dissipated / energy;
            counters.worst_dissipation_increment = i;
          }
        return;
      }
    // the factor from the first increment that stored energy, undamped:
    // it would have dissipated f of that energy
    VectorType du = solution;
    du -= start;
    const double du_M2 = mass_norm_squared(damping_mass, du);
    const double dt    = t - load.time(i - 1);
    if (energy > 0 && du_M2 > 0 && dt > 0)
      counters.damping_factor = f * energy * dt / du_M2;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::follow_path(const unsigned int         increment,
                              const double               t_a,
                              const double               t_b,
                              AffineConstraints<double> &step,
                              AffineConstraints<double> &correction,
                              const GiveUp              &give_up)
  {
    std::ostream *log =
      (vout.is_active() && !test_mode) ? &vout.get_stream() : nullptr;
    // The increment's constraints once, from its start (where a stitch is
    // inserted): every arc step's are these scaled to what is left of it,
    // so that the ties stay linear in the load on both sides of the
    // increment, below its start too (the stitch then pulled less than at
    // its insertion: pushing).  A step from t prescribes (t_b - t) /
    // (t_b - t_a) of them.
    make_step_constraints(t_a, t_b, step, correction);
    VectorType whole = solution;
    whole            = 0;
    step.distribute(whole);
    const double piece = stitches.load().piece_start(t_a);
    // a whole closure back: the stitch would push the flanks apart by as
    // much as it pulls them together
    const double              lowest = std::max(0.0, piece - 1);
    AffineConstraints<double> part;
    VectorType                direction, lift, lift_ghosted;
    bool                      has_direction = false, said_below = false;
    const auto attempt = [&](const double t, const double radius) {
      const VectorType before = solution;
      const double     share  = (t_b - t) / (t_b - t_a);
      lift                    = whole;
      lift *= share;
      if constexpr (LA::distributed)
        {
          lift_ghosted.reinit(owned, relevant, comm);
          lift_ghosted = lift;
        }
      ArcStep<VectorType> arc;
      arc.lift         = &lift;
      arc.lift_ghosted = LA::distributed ? &lift_ghosted : &lift;
      arc.direction    = has_direction ? &direction : nullptr;
      arc.radius       = radius;
      if (loads && loads->has_forces())
        arc.set_load = [&, t](const double tau) {
          loads->set_load(t + tau * (t_b - t));
        };
      ArcOutcome o;
      {
        TimerOutput::Scope timing(timer, "equilibrium iterations");
        o.report = solve_arc_length_step(*system,
                                         linear_solver,
                                         correction,
                                         parameters.solver,
                                         solution,
                                         arc,
                                         log,
                                         &reaction_dofs);
      }
      o.radius = arc.radius;
      o.t_end  = t + arc.tau * (t_b - t);
      if (o.report.converged && !arc.passed_end && has_direction &&
          o.t_end < t_b)
        {
          // A step that turns back along the path it came by (its
          // displacement step against the last one's) has not passed a
          // limit point, where the path in u goes on smoothly: its
          // corrector fell back onto the branch behind (the radius too
          // long for the bend there).  It is cut like a failed step.
          VectorType step_taken = solution;
          step_taken -= before;
          const double turn = (step_taken * direction) /
                              (step_taken.l2_norm() * direction.l2_norm());
          if (!(turn > 0))
            {
              o.report.converged = false;
              std::ostringstream m;
              m << "the arc step turned back along the path it came by (at "
                << std::setprecision(3)
                << std::acos(std::max(-1.0, turn)) * 180 / numbers::PI
                << " degrees to the last step)";
              o.report.failure = m.str();
            }
        }
      count_step(o.report, false);
      if (arc.passed_end || (o.report.converged && o.t_end > t_b))
        {
          // the arc would pass the increment's end: land on it
          const StepReport arc_report = o.report;
          solution                    = before;
          part.clear();
          part.copy_from(step);
          for (const auto &line : step.get_lines())
            part.set_inhomogeneity(line.index, share * line.inhomogeneity);
          if (loads)
            loads->set_load(t_b);
          o.report = solve_step(part, correction);
          o.report.iterations += arc_report.iterations;
          o.report.assembly_time += arc_report.assembly_time;
          o.report.solve_time += arc_report.solve_time;
          o.t_end = t_b;
        }
      if (!o.report.converged)
        {
          solution = before;
          return o;
        }
      direction = solution;
      direction -= before;
      has_direction = true;
      ++arc_steps;
      if (o.t_end < piece && !said_below)
        {
          pcout << "  increment " << increment
                << ": the path goes back below load " << piece
                << ", where the stitch was inserted: beyond its limit "
                   "point the equilibrium holds with less closure (the "
                   "stitch pushing), a snap-back"
                << std::endl;
          said_below = true;
        }
      if (loads)
        loads->set_load(o.t_end);
      // CHOLMOD tells whether the last tangent was positive definite
      const int stable =
        linear_solver.name().find("CHOLMOD") == std::string::npos ?
          -1 :
          (linear_solver.statistics().last_indefinite ? 0 : 1);
      if (output)
        output->write_path_point(increment, o.t_end, stable);
      return o;
    };
    std::ostream discard(nullptr);
    counters.increment_cuts +=
      march_arc_length(t_a,
                       t_b,
                       lowest,
                       "increment " + std::to_string(increment),
                       parameters.solver,
                       counters.work,
                       pcout.is_active() ? pcout.get_stream() : discard,
                       attempt,
                       give_up,
                       limit_points);
    if (loads)
      loads->set_load(t_b);
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::solve_afresh(const unsigned int last)
  {
    solution = 0;
    stitches.clear_states();
    for (unsigned int i = 1; i <= last; ++i)
      {
        const VectorType start        = stabilization_start();
        counters.increment_dissipated = 0;
        advance(i, stitches.load().time(i - 1), stitches.load().time(i));
        stabilize_after(i, start);
      }
  }

  template <int dim, class LA>
  std::vector<typename Solid<dim, LA>::VectorType>
  Solid<dim, LA>::carried_fields(std::vector<unsigned int> &carried_sites) const
  {
    std::vector<VectorType> fields(1, ghosted_solution());
    carried_sites.clear();
    for (const auto &[k, v] : stitches.insertion_states())
      {
        if constexpr (LA::distributed)
          {
            fields.emplace_back(owned, relevant, comm);
            fields.back() = v;
          }
        else
          fields.push_back(v);
        carried_sites.push_back(k);
      }
    return fields;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::take_carried_fields(
    const std::vector<VectorType>   &fields,
    const std::vector<unsigned int> &carried_sites)
  {
    AssertDimension(fields.size(), 1 + carried_sites.size());
    solution = fields[0];
    stitches.take_states(carried_sites,
                         std::vector<VectorType>(fields.begin() + 1,
                                                 fields.end()),
                         [this](const VectorType &v) -> const VectorType & {
                           if constexpr (LA::distributed)
                             {
                               ghosted = v;
                               return ghosted;
                             }
                           else
                             return v;
                         });
  }

  template <int dim, class LA>
  const typename Solid<dim, LA>::VectorType &
  Solid<dim, LA>::ghosted_solution() const
  {
    if constexpr (LA::distributed)
      {
        ghosted = solution;
        return ghosted;
      }
    else
      return solution;
  }

  template <int dim, class LA>
  const Vector<double> &
  Solid<dim, LA>::localized_solution() const
  {
    if constexpr (LA::distributed)
      {
        // gathered with MPI itself: deal.II's localizing copy of a Trilinos
        // vector (Vector<double>(solution)) leaves the later Amesos KLU
        // solves of a 2-rank run failing (error -22)
        std::vector<double> mine;
        mine.reserve(owned.n_elements());
        for (const auto i : owned)
          mine.push_back(solution(i));
        const auto indices = Utilities::MPI::all_gather(comm, owned);
        const auto values  = Utilities::MPI::all_gather(comm, mine);
        localized.reinit(dof_handler.n_dofs());
        for (unsigned int r = 0; r < indices.size(); ++r)
          {
            unsigned int k = 0;
            for (const auto i : indices[r])
              localized(i) = values[r][k++];
          }
        return localized;
      }
    else
      return solution;
  }

  template <int dim, class LA>
  typename Solid<dim, LA>::VectorType
  Solid<dim, LA>::condensed_force() const
  {
    const VectorType &f = system->internal_force;
    if constexpr (LA::distributed)
      {
        // writable at the relevant DoFs of other ranks: a hanging node's
        // parents may be owned elsewhere
        VectorType sum;
        sum.reinit(owned, relevant, comm, true);
        std::vector<types::global_dof_index> rows;
        std::vector<double>                  values;
        for (const auto i : owned)
          if (const auto *entries = hanging.get_constraint_entries(i))
            for (const auto &[p, w] : *entries)
              {
                rows.push_back(p);
                values.push_back(w * f(i));
              }
          else
            {
              rows.push_back(i);
              values.push_back(f(i));
            }
        sum.add(rows, values);
        sum.compress(VectorOperation::add);
        VectorType out(owned, relevant, comm);
        out = sum;
        return out;
      }
    else
      {
        VectorType force = f;
        hanging.condense(force);
        return force;
      }
  }

#define SUTURE_INSTANTIATE(dim, LA)                                          \
  template void Solid<dim, LA>::make_step_constraints(                       \
    const double,                                                            \
    const double,                                                            \
    AffineConstraints<double> &,                                             \
    AffineConstraints<double> &);                                            \
  template StepReport Solid<dim, LA>::solve_step(                            \
    const AffineConstraints<double> &,                                       \
    const AffineConstraints<double> &,                                       \
    const LA::Vector *,                                                      \
    const ViscousDamping<LA::Vector> *);                                     \
  template void Solid<dim, LA>::release_damping(const unsigned int);         \
  template void Solid<dim, LA>::stabilize_after(const unsigned int,          \
                                                const LA::Vector &);         \
  template void Solid<dim, LA>::march(                                       \
    const double,                                                            \
    const double,                                                            \
    const std::string &,                                                     \
    const std::function<StepReport(double, double)> &,                       \
    const GiveUp &);                                                         \
  template void Solid<dim, LA>::advance(const unsigned int,                  \
                                        const double,                        \
                                        const double);                       \
  template void Solid<dim, LA>::count_step(const StepReport &, const bool);  \
  template void Solid<dim, LA>::follow_path(const unsigned int,              \
                                            const double,                    \
                                            const double,                    \
                                            AffineConstraints<double> &,     \
                                            AffineConstraints<double> &,     \
                                            const GiveUp &);                 \
  template void Solid<dim, LA>::solve_afresh(const unsigned int);            \
  template std::vector<LA::Vector> Solid<dim, LA>::carried_fields(           \
    std::vector<unsigned int> &) const;                                      \
  template void Solid<dim, LA>::take_carried_fields(                         \
    const std::vector<LA::Vector> &, const std::vector<unsigned int> &);     \
  template const LA::Vector     &Solid<dim, LA>::ghosted_solution() const;   \
  template const Vector<double> &Solid<dim, LA>::localized_solution() const; \
  template LA::Vector            Solid<dim, LA>::condensed_force() const;
  SUTURE_INSTANTIATE(2, SerialAlgebra)
  SUTURE_INSTANTIATE(3, SerialAlgebra)
  SUTURE_INSTANTIATE(2, DistributedAlgebra)
  SUTURE_INSTANTIATE(3, DistributedAlgebra)
#undef SUTURE_INSTANTIATE
} // namespace Suture
