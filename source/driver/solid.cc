// The driver (Solid): the run and its phases.  The mesh and system are set
// up in solid_setup.cc, the load steps solved in solid_steps.cc; what the
// run writes, says and samples is in increment_output.cc, run_summary.cc
// and study_sampler.cc, adaptation and checkpoints in mesh_adaptation.cc
// and checkpoint.cc.

#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_q.h>

#include <suture/driver/run_quantities.h>
#include <suture/driver/solid.h>
#include <suture/input/parameters.h>
#include <suture/io/output.h>
#include <suture/io/run_folder.h>

#include <iomanip>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  template <int dim, class LA>
  Solid<dim, LA>::Solid(const Parameters::AllParameters &parameters,
                        const ParameterHandler          &prm,
                        const RunRequest                &request)
    : parameters(parameters)
    , prm(prm)
    , request(request)
    , comm(MPI_COMM_WORLD)
    , test_mode(parameters.output.test_mode)
    , console(parameters.output, comm)
    , pcout(console.pcout)
    , vout(console.vout)
    , wout(console.wout)
    , timer(pcout,
            test_mode ||
                parameters.output.verbosity == Parameters::Verbosity::quiet ?
              TimerOutput::never :
              TimerOutput::summary,
            TimerOutput::wall_times)
    , run_directory(parameters.output.run_directory())
    , scene(make_scene<dim>(parameters))
    , stitches(parameters)
    , material(create_material<dim>(parameters.material))
    , region_materials(create_region_materials<dim>(parameters))
    , triangulation(comm)
    , fe(FE_Q<dim>(parameters.finite_element.polynomial_degree), dim)
    , dof_handler(triangulation)
    , quadrature(parameters.finite_element.n_quadrature_points_1d())
    , view(*this)
    , summary(view, run_directory)
    , sampler(view, request)
    , adaptation(*this)
    , checkpoint(*this)
  {
    if (!region_materials.empty())
      {
        laws.push_back(material.get());
        for (const auto &law : region_materials)
          laws.push_back(law.get());
      }
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::check()
  {
    make_grid();
    setup_system();
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::run()
  {
    wall_clock.start();
    pcout << "Suture: " << scene->description() << std::endl;
    const unsigned int first = start();
    for (unsigned int i = first; i <= stitches.load().n_increments(); ++i)
      solve_increment(i);
    finish();
  }

  template <int dim, class LA>
  unsigned int
  Solid<dim, LA>::start()
  {
    output = std::make_unique<IncrementOutput<dim, LA>>(view, run_directory);
    // a restart takes the mesh and the state of the checkpoint (if it is
    // this run's)
    std::vector<std::pair<double, std::string>> records;
    unsigned int                                first = 1;
    if (parameters.output.restart)
      first = checkpoint.read(records) + 1;
    else
      {
        make_grid();
        setup_system();
        // Everything the run could reject is checked: now it may write.
        // collective: no rank writes before the folder exists, and all
        // stop if it cannot be made
        prepare_run_directory(run_directory, true);
      }
    write_resolved_parameters(prm, run_directory);
    if (!test_mode)
      pcout << "Writing to " << run_directory << "/" << std::endl;
    print_sequence();
    if (parameters.output.restart)
      {
        // the table and the series as they were at the checkpoint
        if (writing_rank())
          {
            output->table().write();
            output->series().restore(records);
          }
        const unsigned int ranks = Utilities::MPI::n_mpi_processes(comm);
        pcout << "Restarted from the checkpoint of increment " << first - 1
              << " (load " << stitches.load().time(first - 1) << ") on "
              << ranks << (ranks == 1 ? " MPI rank" : " MPI ranks")
              << std::endl;
      }
    else
      {
        // the reference state: its internal force (zero) and quadrature
        // summary
        last_step.state = system->assemble(solution, supports, false, true);
        output->write(0);
        summary.print_progress(0);
      }
    return first;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::print_sequence() const
  {
    const auto &load        = stitches.load();
    const bool  no_stitches = load.sequence().empty();
    const auto  phase       = parameters.scene.load_increments;
    pcout << "Stitch sequence:" << (no_stitches ? " none" : "");
    for (const unsigned int k : load.sequence())
      pcout << ' ' << k;
    pcout << " ("
          << (parameters.stitches.mode ==
                  Parameters::InsertionMode::simultaneous ?
                "simultaneously, " :
                "")
          << (no_stitches ?
                std::string() :
                std::to_string(parameters.stitches.increments_per_stitch) +
                  " increments each, ")
          << (phase > 0 ? (no_stitches ? "a loading phase of " :
                                         "after a loading phase of ") +
                            std::to_string(phase) + " increments, " :
                          std::string())
          << load.n_increments() << " in all, "
          << (parameters.solver.mode == Parameters::SolutionMode::newton ?
                "Newton" :
                "incremental")
          << ")" << std::endl;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::solve_increment(const unsigned int i)
  {
    const auto        &load       = stitches.load();
    const auto        &adaptivity = parameters.adaptivity;
    const unsigned int n          = load.n_increments();
    counters.increment_iterations = 0;
    counters.increment_cuts       = 0;
    counters.increment_dissipated = 0;
    const VectorType start        = stabilization_start();
    if (contact == nullptr || contact_active)
      advance(i, load.time(i - 1), load.time(i));
    else
      advance_until_contact(i);
    stabilize_after(i, start);
    if (adaptivity.mode == Parameters::AdaptiveRefinement::between_increments &&
        i < n)
      adaptation.refine(i);
    if (request.sample && i == n)
      sampler.record(load.time(i), 0);
    if (adaptivity.mode == Parameters::AdaptiveRefinement::final_state &&
        i == n)
      for (unsigned int c = 0; c < adaptivity.cycles; ++c)
        {
          adaptation.refine(i);
          if (request.sample)
            sampler.record(load.time(i), c + 1);
        }
    counters.total_iterations += counters.increment_iterations;
    output->write(i);
    summary.print_progress(i);
    const unsigned int every = parameters.output.checkpoint_every;
    if (every > 0 && (i % every == 0 || i == n))
      checkpoint.write(i);
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::advance_until_contact(const unsigned int i)
  {
    const auto        &load  = stitches.load();
    const VectorType   start = solution;
    const StepWork     work  = counters.work;
    std::ostringstream why;
    bool               again = false;
    try
      {
        advance(i, load.time(i - 1), load.time(i));
        if (const double crossing = flank_crossing(view, localized_solution());
            crossing > 0)
          {
            why << "the flanks cross by " << std::setprecision(3)
                << crossing * 1e3 << " mm";
            again = true;
          }
        else if (const double approach =
                   contact->closest_approach(ghosted_solution());
                 approach < 0.25)
          why << "the wound faces have come within " << std::setprecision(3)
              << std::max(approach, 0.) << " of a face of each other";
      }
    catch (const SolveFailure &)
      {
        why << "no equilibrium without contact";
        again = true;
      }
    if (why.str().empty())
      return;
    pcout << "  increment " << i << ": " << why.str()
          << "; contact on ('Contact/Mode = auto')"
          << (again ? ", solving the increment again" : " from the next one")
          << std::setprecision(6) << std::endl;
    contact_active = true;
    system->enable_contact(true);
    if (!again)
      return;
    // the model changed: its cuts start anew
    solution                      = start;
    counters.work                 = work;
    counters.increment_dissipated = 0;
    advance(i, load.time(i - 1), load.time(i));
  }

  template <int dim, class LA>
  typename Solid<dim, LA>::VectorType
  Solid<dim, LA>::stabilization_start() const
  {
    // only the increment that sets the factor reads it
    if (parameters.solver.stabilization_fraction > 0 &&
        !(counters.damping_factor > 0))
      return solution;
    return VectorType();
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::print_stabilization() const
  {
    const double f = parameters.solver.stabilization_fraction;
    if (!(f > 0))
      return;
    const RunCounters &c      = counters;
    const double       energy = last_step.state.energy;
    pcout << "Stabilization: ";
    if (!(c.damping_factor > 0))
      {
        pcout << "no damping factor (no increment stored strain energy)"
              << std::endl;
        return;
      }
    const double share = energy > 0 ? c.dissipated / energy : 0;
    pcout << "viscous, factor c = " << std::setprecision(4) << c.damping_factor
          << " from the first increment ('Stabilization fraction' = " << f
          << "), raised up to " << c.max_damping_boost
          << " times on failed sub-steps; dissipated " << c.dissipated
          << (dim == 2 ? " J/m" : " J") << " in all, " << std::setprecision(3)
          << share << " of the final strain energy, at most "
          << c.worst_dissipation_share << " of an increment's (increment "
          << c.worst_dissipation_increment << "); released " << c.releases
          << " time" << (c.releases == 1 ? "" : "s")
          << " (at the end of each stitch, or of the run, after "
          << c.relaxations
          << " relaxation steps in all): every stitch's end state is an "
             "equilibrium of the undamped problem, reached in "
          << c.release_iterations << " linear solves in all, moving "
          << c.release_change * 1e3 << " mm at most" << std::setprecision(6)
          << std::endl;
    if (share > f)
      pcout << "Warning: the stabilization dissipated " << std::setprecision(3)
            << share << " of the final strain energy, more than its fraction "
            << f
            << ": the damped path between the stitches' ends is not the "
               "quasi-static one (the written intermediate increments carry "
               "viscous forces); the stitch ends are undamped equilibria"
            << std::setprecision(6) << std::endl;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::finish()
  {
    summary.print_final_state(output->max_overlap());
    if (parameters.solver.path_following !=
          Parameters::PathFollowing::load_control &&
        (arc_steps > 0 || parameters.solver.path_following ==
                            Parameters::PathFollowing::arc_length))
      {
        pcout << "Path following: arc-length, " << arc_steps
              << " arc steps (rows of path.txt); ";
        if (limit_points.empty())
          pcout << "no limit point passed";
        else
          {
            pcout << limit_points.size() << " limit point"
                  << (limit_points.size() == 1 ? "" : "s")
                  << " passed, near load";
            for (std::size_t k = 0; k < limit_points.size(); ++k)
              pcout << (k == 0 ? " " : ", ") << std::setprecision(4)
                    << limit_points[k];
            pcout << std::setprecision(6);
          }
        pcout << std::endl;
      }
    print_stabilization();
    if (parameters.adaptivity.compare_fresh_solve &&
        parameters.adaptivity.mode != Parameters::AdaptiveRefinement::none)
      adaptation.compare_with_fresh_solve();
    if (test_mode && linear_solver.iterative())
      pcout << "Linear solves: " << linear_solver.verdict() << std::endl;
    // collective: every rank measures its own
    const std::string memory = memory_summary(comm, dof_handler.n_dofs());
    // the slowest rank's contact search and penalty, on the final mesh
    const double contact_time =
      Utilities::MPI::max(system->contact_time(), comm);
    if (!test_mode)
      {
        pcout << linear_solver.cost_summary(counters.total_iterations,
                                            counters.assemblies,
                                            counters.assembly_time,
                                            counters.solve_time)
              << std::endl;
        if (contact_time > 0)
          pcout << "Contact: search and penalty " << std::setprecision(3)
                << contact_time
                << " s of the assembly on the final mesh; growths of the "
                   "tangent's pattern (faces coming into contact): "
                << system->contact_pattern_growths() << std::endl;
        pcout << memory << std::endl;
      }
  }

  template <int dim, class LA>
  RunResult
  Solid<dim, LA>::result(const std::string &failure) const
  {
    RunResult r;
    r.failure = failure;
    if (output)
      r.history = output->history();
    r.samples    = sampler.samples();
    r.max_strain = last_step.state.max_strain;
    // a failed run's profile would not be of an equilibrium
    if (failure.empty() && !request.profile_surface.empty())
      r.profile = sampler.surface_profile();
    return r;
  }

  template class Solid<2, SerialAlgebra>;
  template class Solid<3, SerialAlgebra>;
  template class Solid<2, DistributedAlgebra>;
  template class Solid<3, DistributedAlgebra>;
} // namespace Suture
