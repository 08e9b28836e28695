// The load stepping's cuts and its fail-fast guard (march_load_steps), on
// model steps whose outcome and cost are known in advance: a converged
// sub-step takes 3 linear solves of 0.1 s, a failed one 10 of 0.3 s (a
// failed solve on an indefinite tangent is the dearer one).
//  - A wall: a sub-step fails when it goes past 0.5.  The march stops
//    after 'Max increment
//    cuts' = 4 cuts in a row, at the failed sub-step 0.5 .. 0.53125 (the
//    step 0.5 .. 1 halved four times).
//  - A limit point: the load 0.5 is approached, never passed; a sub-step
//    converges only if it covers at most half the distance left to 0.5,
//    so each success is followed by a cut and the sub-steps shrink
//    geometrically while every cut succeeds (the creep of a run that meets
//    a limit point).  With 'Min step fraction' = 1e-4 the march stops
//    before it tries a sub-step shorter than 1e-4 of the step; with 'Max
//    cut work' = 2 it stops as soon as the failed sub-steps have taken more
//    than twice the time of the converged ones plus 'Max increment cuts'
//    + 1 = 5 steps of 'Max Newton iterations' = 25 at their pace (12.5 s),
//    that is within one failed sub-step (3 s) of that bound.  Either way it
//    stops short of 0.5; with neither guard it would never stop.
//  - A step that fails once and then converges in halves is not stopped,
//    and reaches the end exactly.
// And the arc-length march (march_arc_length) on a model path whose load
// is t(s) = 4 s^3 - 6 s^2 + 2.5 s along its arc length s: the load rises
// to a limit point t = 0.3180 at s = 0.2959, falls to 0.1820 at 0.7041
// and rises again to the end t = 1; an arc step of radius ds goes from s
// to s + ds, the first radius is 0.05.
//  - Every step converges: both limit points are reported, within one
//    step of the exact ones (the steps sample the path), and the march
//    lands on 1 exactly, without a cut.
//  - Steps longer than 0.02 fail: each is halved, and the march still
//    lands on 1.
//  - A path t(s) = 2.5 s - 6 s^2 that turns back below the lowest load 0
//    stops the march, saying so.

#include <suture/solver/arc_length.h>
#include <suture/solver/newton.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include "common.h"

using namespace Suture;
using suture_tests::yes;

namespace
{
  /** Where and why a march stopped (or that it did not). */
  struct Outcome
  {
    bool         stopped = false;
    std::string  why;
    double       a = 0, b = 0, reached = 0;
    unsigned int cuts = 0, attempts = 0;
    StepWork     work;
  };

  Parameters::Solver
  solver(const double min_step_fraction, const double max_cut_work)
  {
    Parameters::Solver p;
    p.mode                  = Parameters::SolutionMode::newton;
    p.max_newton_iterations = 25;
    p.max_increment_cuts    = 4;
    p.easy_step_iterations  = 5;
    p.min_step_fraction     = min_step_fraction;
    p.max_cut_work          = max_cut_work;
    return p;
  }

  /** @p converges(a, b): whether the sub-step a .. b converges. */
  template <class Rule>
  Outcome
  march(const Parameters::Solver &p, const Rule &converges)
  {
    Outcome      o;
    std::ostream quiet(nullptr);
    struct Stop
    {};
    try
      {
        o.cuts = march_load_steps(
          0,
          1,
          "step",
          p,
          o.work,
          quiet,
          [&](const double a, const double b) {
            StepReport r;
            ++o.attempts;
            r.converged     = converges(a, b);
            r.iterations    = r.converged ? 3 : 10;
            r.assembly_time = r.converged ? 0.1 : 1;
            r.solve_time    = r.converged ? 0.2 : 2;
            if (r.converged)
              o.reached = b;
            else
              r.failure = "no equilibrium";
            // a runaway march would loop for ever: the test stops it
            if (o.attempts > 100000)
              throw Stop();
            return r;
          },
          [&](const StepReport &, double a, double b, const std::string &why) {
            o.stopped = true;
            o.why     = why;
            o.a       = a;
            o.b       = b;
            throw Stop();
          });
      }
    catch (const Stop &)
      {}
    return o;
  }

  /** The arc-length march along the model path @p t(s), whose steps
   * converge up to the radius @p largest. */
  template <class Path>
  Outcome
  follow(const Path &t_of, const double largest, std::vector<double> &limits)
  {
    Outcome                  o;
    std::ostream             quiet(nullptr);
    const Parameters::Solver p = solver(1e-4, 0);
    double                   s = 0;
    struct Stop
    {};
    try
      {
        o.cuts = march_arc_length(
          0,
          1,
          0,
          "step",
          p,
          o.work,
          quiet,
          [&](const double, const double radius) {
            ArcOutcome a;
            ++o.attempts;
            a.radius               = radius > 0 ? radius : 0.05;
            a.report.converged     = a.radius <= largest;
            a.report.iterations    = a.report.converged ? 3 : 10;
            a.report.assembly_time = 0.1;
            if (!a.report.converged)
              {
                a.report.failure = "no equilibrium";
                return a;
              }
            s += a.radius;
            a.t_end   = std::min(1.0, t_of(s));
            o.reached = a.t_end;
            if (o.attempts > 100000)
              throw Stop();
            return a;
          },
          [&](const StepReport &, double a, double b, const std::string &why) {
            o.stopped = true;
            o.why     = why;
            o.a       = a;
            o.b       = b;
            throw Stop();
          },
          limits);
      }
    catch (const Stop &)
      {}
    return o;
  }

  bool
  says(const Outcome &o, const std::string &what)
  {
    return o.why.find(what) != std::string::npos;
  }
} // namespace

int
main()
{
  const auto wall  = [](const double, const double b) { return b <= 0.5; };
  const auto limit = [](const double a, const double b) {
    return b < 0.5 && b - a <= 0.5 * (0.5 - a);
  };

  const Outcome w = march(solver(1e-4, 0), wall);
  std::cout << "wall: stopped " << yes(w.stopped) << ", after 4 cuts in a row "
            << yes(says(w, "after 4 cuts") && !says(w, "Min step")) << " at "
            << w.a << " .. " << w.b << std::endl;

  const Outcome s    = march(solver(1e-4, 0), limit);
  const double  last = s.b - s.a;
  std::cout << "limit point, 'Min step fraction' = 1e-4: stopped "
            << yes(s.stopped) << " by it " << yes(says(s, "Min step fraction"))
            << ", short of 0.5 " << yes(s.reached < 0.5)
            << ", its shortest sub-step tried >= 1e-4 "
            << yes(last >= 1e-4 && last < 4e-4) << std::endl;

  const Outcome c = march(solver(0, 2), limit);
  std::cout << "limit point, 'Max cut work' = 2: stopped " << yes(c.stopped)
            << " by it " << yes(says(c, "Max cut work"))
            << ", its failed time beyond twice the converged plus 12.5 s "
            << yes(c.work.failed_time > 2 * c.work.converged_time + 12.5)
            << " by at most one failed sub-step "
            << yes(c.work.failed_time <= 2 * c.work.converged_time + 12.5 + 3)
            << ", solves counted "
            << yes(c.work.failed == 10 * (c.attempts - c.work.converged / 3) &&
                   c.work.converged % 3 == 0)
            << std::endl;

  const Outcome r = march(solver(1e-4, 2), [](const double a, const double b) {
    return b - a <= 0.5;
  });
  std::cout << "fails once: not stopped " << yes(!r.stopped) << ", 1 cut "
            << yes(r.cuts == 1) << ", reached 1 exactly " << yes(r.reached == 1)
            << std::endl;

  const auto cubic = [](const double x) {
    return 4 * x * x * x - 6 * x * x + 2.5 * x;
  };
  // one step of 0.05 moves the load by at most |t'| 0.05 = 0.125 near s = 0
  // and by 0.05^2 |t''| / 2 ~ 0.02 near a limit point
  std::vector<double> limits;
  const Outcome       f = follow(cubic, 1, limits);
  std::cout << "arc-length, every step converges: 2 limit points "
            << yes(limits.size() == 2) << " near 0.3180 and 0.1820 "
            << yes(limits.size() == 2 && std::abs(limits[0] - 0.3180) < 0.01 &&
                   std::abs(limits[1] - 0.1820) < 0.01)
            << ", not stopped " << yes(!f.stopped) << ", no cut "
            << yes(f.cuts == 0) << ", reached 1 exactly " << yes(f.reached == 1)
            << std::endl;

  limits.clear();
  const Outcome h = follow(cubic, 0.02, limits);
  std::cout << "arc-length, steps beyond 0.02 fail: cut " << yes(h.cuts >= 2)
            << ", not stopped " << yes(!h.stopped) << ", 2 limit points "
            << yes(limits.size() == 2) << ", reached 1 exactly "
            << yes(h.reached == 1) << std::endl;

  limits.clear();
  const Outcome b =
    follow([](const double x) { return 2.5 * x - 6 * x * x; }, 1, limits);
  std::cout << "arc-length, a path back below the lowest load: stopped "
            << yes(b.stopped) << " saying so "
            << yes(says(b, "turns back below load 0")) << ", after its limit "
            << "point " << yes(limits.size() == 1) << std::endl;
}
