// What a run says on its console: the set-up, a progress line per
// increment, the final state with its estimates, the model's warnings.

#include <deal.II/base/mpi.h>

#include <suture/assembly/loads.h>
#include <suture/assembly/mixed.h>
#include <suture/driver/force_errors.h>
#include <suture/driver/run_quantities.h>
#include <suture/driver/run_summary.h>
#include <suture/input/parameters.h>
#include <suture/io/output.h>
#include <suture/io/run_folder.h>
#include <suture/material/material.h>
#include <suture/solver/linear_solver.h>
#include <suture/stitches/stitch_set.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  template <int dim, class LA>
  RunSummary<dim, LA>::RunSummary(const RunView<dim, LA> &view,
                                  const std::string      &directory)
    : view(view)
    , directory(directory)
    , console(view.parameters().output, MPI_COMM_WORLD)
  {}

  template <int dim, class LA>
  void
  RunSummary<dim, LA>::print_setup(const unsigned int tied,
                                   const unsigned int across,
                                   const std::size_t  remote) const
  {
    const auto &parameters = view.parameters();
    const bool  test_mode  = parameters.output.test_mode;
    auto       &pcout      = console.pcout;
    const auto &dofs       = view.dof_handler();
    const auto  comm       = dofs.get_communicator();
    const auto  owned      = dofs.locally_owned_dofs().n_elements();
    // test mode: the same output on any number of ranks (verbose: with
    // the partition's ties)
    const bool several = Utilities::MPI::n_mpi_processes(comm) > 1;
    pcout << "Finite element: " << dofs.get_fe().get_name() << ", "
          << dofs.n_dofs() << " DoFs";
    if (several && !test_mode)
      pcout << " (" << Utilities::MPI::min(owned, comm) << " .. "
            << Utilities::MPI::max(owned, comm) << " per rank)";
    pcout << ", " << view.quadrature().size()
          << " quadrature points per cell, law " << view.material().name();
    print_laws();
    if (view.linear_solver().iterative() || (LA::distributed && !test_mode))
      pcout << "Linear solver: " << view.linear_solver().name() << std::endl;
    const double b        = parameters.stitches.bite_width;
    const auto  &stitches = view.stitches();
    if (!view.scene().has_wound())
      pcout << "Stitches: none (no wound)" << std::endl;
    else
      {
        pcout << "Stitches: " << stitches.load().sequence().size() << " of "
              << stitches.n_sites() << " sites, ";
        if (stitches.all_wounds().size() > 1)
          pcout << stitches.all_wounds().size() << " wounds, ";
        if (b > 0)
          pcout << "bite " << b * 1e3 << " mm";
        else
          pcout << "node pairs";
        pcout << ", " << tied << " tied DoFs" << std::endl;
      }
    if (several && (!test_mode || parameters.output.verbosity ==
                                    Parameters::Verbosity::verbose))
      {
        pcout << "  ties across ranks: " << across
              << " with partners on another rank";
        if (remote > 0)
          pcout << "; " << remote << " hanging-node lines of partners";
        pcout << std::endl;
      }
  }

  template <int dim, class LA>
  void
  RunSummary<dim, LA>::print_laws() const
  {
    const auto &parameters = view.parameters();
    const auto &m          = parameters.material;
    const auto &regions    = parameters.scene.regions;
    auto       &pcout      = console.pcout;
    const auto *mixed      = view.mixed();
    for (unsigned int k = 0; k < regions.size(); ++k)
      {
        const auto &r = regions[k];
        pcout << (k == 0 ? " (" : ", ") << (*view.region_laws())[k + 1]->name()
              << " in '" << r.group << "': E = " << r.youngs_modulus
              << " Pa, nu = " << r.poissons_ratio
              << (k + 1 == regions.size() ? ")" : "");
      }
    if (mixed)
      {
        pcout << " with a P" << view.dof_handler().get_fe().degree - 1
              << " pressure condensed per cell"
              << " (kappa = " << mixed->bulk_modulus() << " Pa";
        for (unsigned int k = 0; k < regions.size(); ++k)
          pcout << ", " << mixed->bulk_modulus(k + 1) << " Pa in '"
                << regions[k].group << "'";
        pcout << ")";
      }
    pcout << std::endl;
    // the fibres of the fibre-reinforced law, where any part has it
    const auto angles = [](const std::vector<double> &a) {
      std::ostringstream o;
      for (unsigned int k = 0; k < a.size(); ++k)
        o << (k > 0 ? ", " : "") << a[k];
      return o.str() + " degrees";
    };
    const auto fibres = Parameters::ConstitutiveLaw::gasser_ogden_holzapfel;
    std::vector<std::string> where;
    if (m.law == fibres)
      where.push_back(angles(m.fibre_angles));
    for (const auto &r : regions)
      if (r.law == fibres)
        where.push_back(angles(r.applied_to(m).fibre_angles) + " in '" +
                        r.group + "'");
    if (!where.empty())
      {
        const std::streamsize precision = pcout.get_stream().precision();
        pcout << std::setprecision(6) << "Fibres: k1 = " << m.fibre_k1
              << " Pa, k2 = " << m.fibre_k2 << ", dispersion "
              << m.fibre_dispersion << "; families at ";
        for (unsigned int k = 0; k < where.size(); ++k)
          pcout << (k > 0 ? "; " : "") << where[k];
        if (dim == 3 || m.fibre_plane_normal[0] != 0 ||
            m.fibre_plane_normal[1] != 0)
          pcout << " (in the plane normal to (" << m.fibre_plane_normal << "))";
        pcout << std::setprecision(precision) << std::endl;
      }
    // the largest nu of the Material section's law and the regions' laws
    double nu = m.poissons_ratio;
    for (const auto &region : regions)
      nu = std::max(nu, region.poissons_ratio);
    const unsigned int degree = view.dof_handler().get_fe().degree;
    if (!mixed && nu >= 0.45 && !m.small_strain)
      console.wout << "Warning: nu = " << nu
                   << " with the displacement formulation: "
                   << (degree == 1 ? "Q1 locks" :
                                     "Q" + std::to_string(degree) + " stiffens")
                   << " as nu -> 0.5 (far too stiff a response). "
                   << "'Material/Formulation = mixed' does not lock"
                   << (regions.empty() ?
                         "." :
                         " (with neo-Hookean regions: each gets its own "
                         "bulk modulus).")
                   << std::endl;
  }

  template <int dim, class LA>
  void
  RunSummary<dim, LA>::print_progress(const unsigned int increment) const
  {
    const auto        &load    = view.stitches().load();
    const StepReport  &last    = view.last_step();
    const RunCounters &counts  = view.counters();
    auto              &pcout   = console.pcout;
    const double       elapsed = view.wall_time();
    const double       eta =
      increment == 0 ? 0.0 :
                             elapsed / increment * (load.n_increments() - increment);
    const bool newton =
      view.parameters().solver.mode == Parameters::SolutionMode::newton;
    pcout << "Increment " << std::setw(3) << increment << " of "
          << load.n_increments() << "  load " << std::fixed
          << std::setprecision(3) << load.time(increment) << std::defaultfloat;
    if (increment > 0)
      {
        pcout << (newton ? "  newton " : "  solves ")
              << counts.increment_iterations;
        if (counts.increment_cuts > 0)
          pcout << " (" << counts.increment_cuts << " cuts)";
        pcout << "  min det F " << std::setprecision(4) << last.state.min_det_F;
        if (counts.damping_factor > 0 && last.state.energy > 0)
          pcout << "  damped " << std::setprecision(2)
                << counts.increment_dissipated / last.state.energy << " of W";
        if (!newton)
          pcout << "  out-of-balance " << std::setprecision(3)
                << last.residual() / last.reaction_norm << " of the reactions";
        pcout << std::defaultfloat << std::setprecision(6);
      }
    if (!view.parameters().output.test_mode)
      pcout << "  elapsed " << format_duration(elapsed) << "  left "
            << format_duration(eta);
    pcout << std::endl;
  }

  template <int dim, class LA>
  void
  RunSummary<dim, LA>::print_final_state(const double max_overlap) const
  {
    const auto  &load  = view.stitches().load();
    const double t_end = load.time(load.n_increments());
    console.pcout << "Final state (load " << t_end << "):" << std::endl;
    const auto                      forces  = tied_stitch_forces(view);
    const std::vector<unsigned int> pushing = print_stitches(forces);
    // the other goals' estimates ('Error estimate/Energy', 'Probe
    // displacements'), by their table columns' names
    const std::vector<std::pair<std::string, GoalEstimate>> goals =
      view.errors() != nullptr ?
        view.errors()->functional_errors() :
        std::vector<std::pair<std::string, GoalEstimate>>();
    print_energy(goals);
    print_loads_and_probes(goals);
    print_deformation();
    print_model_warnings(pushing, max_overlap);
  }

  template <int dim, class LA>
  std::vector<unsigned int>
  RunSummary<dim, LA>::print_stitches(
    const std::vector<StitchForce<dim>> &forces) const
  {
    auto                            &pcout = console.pcout;
    const char                      *unit  = dim == 2 ? " N/m" : " N";
    const std::vector<GoalEstimate> *errors =
      view.errors() != nullptr ? &view.errors()->stitch_errors(forces) :
                                 nullptr;
    std::vector<unsigned int> pushing;
    for (unsigned int j = 0; j < forces.size(); ++j)
      {
        const auto &s = forces[j];
        pcout << "  stitch " << std::setw(2) << s.site << "  tension "
              << std::setprecision(6) << s.tension << unit;
        if (errors != nullptr)
          {
            pcout << ", estimated error " << std::showpos
                  << std::setprecision(3) << (*errors)[j].error
                  << std::noshowpos << unit;
            if (!(*errors)[j].asymptotic())
              pcout << " (first order " << std::showpos
                    << (*errors)[j].first_order_error << std::noshowpos << unit
                    << ": not in the asymptotic range)";
          }
        pcout << std::endl;
        if (s.tension < 0)
          pushing.push_back(s.site);
      }
    if (errors != nullptr)
      print_estimate_sum(forces, *errors);
    return pushing;
  }

  template <int dim, class LA>
  void
  RunSummary<dim, LA>::print_estimate_sum(
    const std::vector<StitchForce<dim>> &forces,
    const std::vector<GoalEstimate>     &errors) const
  {
    auto                     &pcout = console.pcout;
    auto                     &wout  = console.wout;
    const char               *unit  = dim == 2 ? " N/m" : " N";
    const GoalEstimate        sum   = view.errors()->sum_error();
    std::vector<unsigned int> outside;
    for (unsigned int j = 0; j < forces.size(); ++j)
      if (!errors[j].asymptotic())
        outside.push_back(forces[j].site);
    const EstimateCost &c          = view.errors()->cost();
    const unsigned int  degree     = view.dof_handler().get_fe().degree;
    const auto          further_of = [&](const GoalEstimate &e) {
      return e.in_degree ? e.in_degree->further_error :
                                    std::numeric_limits<double>::quiet_NaN();
    };
    pcout << "  sum of the tensions " << std::setprecision(6) << sum.value
          << unit << ", estimated error " << std::showpos
          << std::setprecision(3) << sum.error << std::noshowpos << unit
          << " (corrected " << std::setprecision(6) << sum.corrected() << unit
          << ")" << (sum.asymptotic() ? "" : ", not in the asymptotic range")
          << std::endl
          << "  error estimate: dual-weighted residual, influence "
             "functions in Q"
          << degree + 1 << " (" << c.dofs << " DoFs)";
    if (const EstimateCost *f = view.errors()->further_cost();
        f && sum.in_degree)
      {
        pcout << " and Q" << degree + 2 << " (" << f->dofs << " DoFs)";
        if (sum.in_degree->fitted)
          pcout << ", extrapolated in the degree (the sum's error falls as "
                   "p^-"
                << std::setprecision(3) << sum.in_degree->exponent
                << "; one degree higher alone " << std::showpos
                << sum.in_degree->enriched_error << std::noshowpos << unit
                << ")";
        else
          pcout << ", not extrapolated for the sum (" << sum.in_degree->note
                << "): the one-degree estimate, which underestimates the "
                   "error where the mesh does not resolve the bite ends";
      }
    else
      pcout << (c.first_order ? "; first order (the enriched Newton step "
                                "inverted an element)" :
                                "")
            << "; about half the error where the mesh does not resolve "
               "the bite ends (measured), reliable where it does";
    pcout << std::setprecision(6) << std::endl;
    // a slow order: the values of the three degrees are not in the
    // algebraic range the fit assumes (the orders where it was measured
    // right are 1.5 .. 2.6 in p; at 0.74, on the contact scene's eighth
    // goal-oriented cycle from the graded mesh, it gave 2.3 times the error)
    if (sum.in_degree && sum.in_degree->fitted && sum.in_degree->exponent > 0 &&
        sum.in_degree->exponent < 1)
      wout << "Warning: the extrapolation in the degree fits a slow order "
              "(the sum's error falls as p^-"
           << std::setprecision(3) << sum.in_degree->exponent
           << "): the three degrees' values are not in the range the fit "
              "assumes, and it may overestimate the error. The error of "
              "the sum likely lies between the estimate two degrees higher, "
           << std::showpos << sum.in_degree->further_error << unit
           << ", and the extrapolated one, " << sum.error << std::noshowpos
           << unit << std::setprecision(6) << "." << std::endl;
    if (!c.converged && !c.first_order)
      wout << "Warning: the Newton iteration on the enriched problem did "
              "not converge ("
           << c.newton_steps
           << " steps): the estimate is that of its last admissible state, "
              "short of the enriched solution"
           << std::endl;
    if (writing_rank())
      {
        std::ostringstream out;
        out << "site,tension,estimated_error,corrected,first_order_error,"
               "one_degree_error,two_degree_error"
            << std::endl
            << std::setprecision(12);
        const auto row = [&](const GoalEstimate &e) {
          out << ',' << e.value << ',' << e.error << ',' << e.corrected() << ','
              << e.first_order_error << ',' << e.one_degree_error() << ','
              << further_of(e) << std::endl;
        };
        for (unsigned int j = 0; j < forces.size(); ++j)
          {
            out << forces[j].site;
            row(errors[j]);
          }
        out << "sum";
        row(sum);
        write_run_file(
          (std::filesystem::path(directory) / "stitch_errors.csv").string(),
          out.str());
      }
    if (!outside.empty())
      {
        wout << "Warning: the error estimate of stitch";
        for (const unsigned int k : outside)
          wout << ' ' << k;
        wout << " is not in its asymptotic range: its second-order and "
                "first-order values differ by more than half, because "
                "the enriched step changes the state strongly near the "
                "bite ends or the apex. Refine the mesh there; the "
                "estimate is then reliable."
             << std::endl;
      }
    if (view.parameters().output.test_mode)
      return;
    const RunCounters &counts = view.counters();
    pcout << "  error estimate cost: set-up " << std::setprecision(3)
          << c.setup_time << " s, assembly " << c.assembly_time << " s, "
          << forces.size() + 1 << " solves on one factorisation "
          << c.solve_time << " s, " << c.newton_steps
          << (c.converged ? " Newton steps" : " Newton steps (not converged)")
          << (c.flattened_cells > 0 ?
                " from a start with " + std::to_string(c.flattened_cells) +
                  " cells made d-linear" :
                std::string());
    if (const EstimateCost *f = view.errors()->further_cost())
      pcout << "; two degrees higher: set-up " << f->setup_time
            << " s, assembly " << f->assembly_time << " s, solves "
            << f->solve_time << " s, " << f->newton_steps
            << (f->converged ? " Newton steps" :
                               " Newton steps (not converged)")
            << (f->flattened_cells > 0 ?
                  " from a start with " + std::to_string(f->flattened_cells) +
                    " cells made d-linear" :
                  std::string());
    pcout << " (the run: assembly " << counts.assembly_time
          << " s, linear solves " << counts.solve_time << " s)"
          << std::setprecision(6) << std::endl;
  }

  namespace
  {
    /** The estimate of the goal @p name among @p goals, nullptr if none. */
    const GoalEstimate *
    goal(const std::vector<std::pair<std::string, GoalEstimate>> &goals,
         const std::string                                       &name)
    {
      for (const auto &[n, e] : goals)
        if (n == name)
          return &e;
      return nullptr;
    }
  } // namespace

  template <int dim, class LA>
  void
  RunSummary<dim, LA>::print_energy(
    const std::vector<std::pair<std::string, GoalEstimate>> &goals) const
  {
    auto       &pcout = console.pcout;
    const char *unit  = dim == 2 ? " J/m" : " J";
    if (!goals.empty() && writing_rank())
      {
        std::ostringstream out;
        out << "quantity,value,estimated_error,corrected,first_order_error"
            << std::endl
            << std::setprecision(12);
        for (const auto &[n, e] : goals)
          out << n << ',' << e.value << ',' << e.error << ',' << e.corrected()
              << ',' << e.first_order_error << std::endl;
        write_run_file(
          (std::filesystem::path(directory) / "functional_errors.csv").string(),
          out.str());
      }
    pcout << "  strain energy " << std::setprecision(6) << section_energy(view)
          << unit
          << (view.scene().mirrored() ?
                " (of the whole section: twice the half's)" :
                "");
    if (const GoalEstimate *e = goal(goals, "energy"))
      pcout << ", estimated error " << std::showpos << std::setprecision(3)
            << e->error << std::noshowpos << unit << " (corrected "
            << std::setprecision(6) << e->corrected() << ")";
    pcout << std::endl;
    if (const GoalEstimate *e = goal(goals, "potential_energy"))
      pcout << "  potential energy (the strain energy and the dead loads' "
               "potential) "
            << std::setprecision(6) << e->value << unit << ", estimated error "
            << std::showpos << std::setprecision(3) << e->error
            << std::noshowpos << " (corrected " << std::setprecision(6)
            << e->corrected() << ")" << std::endl;
    for (const char *name : {"energy", "potential_energy"})
      if (const GoalEstimate *e = goal(goals, name); e && !e->asymptotic())
        console.wout
          << "Warning: the error estimate of the energy is not in its "
             "asymptotic range: its change along the enriched step ("
          << e->error << ") and the trapezoidal rule of that change ("
          << e->first_order_error
          << ") differ by more than half. Refine the mesh." << std::endl;
  }

  template <int dim, class LA>
  void
  RunSummary<dim, LA>::print_loads_and_probes(
    const std::vector<std::pair<std::string, GoalEstimate>> &goals) const
  {
    auto &pcout = console.pcout;
    if (const SceneLoads<dim> *loads = view.loads())
      {
        const std::string unit = dim == 2 ? " N/m" : " N";
        const auto        vec  = [](const Tensor<1, dim> &v) {
          std::ostringstream o;
          for (unsigned int d = 0; d < dim; ++d)
            o << (d == 0 ? "(" : ", ") << v[d];
          o << ")";
          return o.str();
        };
        const auto reactions = held_reactions(view, view.condensed_force());
        pcout << "  load factor " << loads->factor() << ", applied load "
              << vec(applied_load(view)) << unit << std::endl;
        for (const auto &[name, r] : reactions)
          pcout << "  reaction on '" << name << "' " << vec(r) << unit
                << std::endl;
      }
    const auto &probes = view.parameters().output.probe_points;
    for (std::size_t k = 0; k < probes.size(); ++k)
      {
        const Vector<double> up =
          probe_displacement(view, k, view.ghosted_solution());
        pcout << "  probe " << k + 1 << " at (";
        for (unsigned int d = 0; d < dim; ++d)
          pcout << (d > 0 ? ", " : "") << probes[k][d];
        pcout << ") moved by (";
        for (unsigned int d = 0; d < dim; ++d)
          pcout << (d > 0 ? ", " : "") << up[d];
        pcout << ") m";
        const char *axis = "xyz";
        for (unsigned int d = 0; d < dim; ++d)
          if (const GoalEstimate *e =
                goal(goals, "probe_" + std::to_string(k + 1) + "_u" + axis[d]))
            pcout << (d == 0 ? ", estimated error (" : ", ")
                  << std::setprecision(3) << e->error
                  << (d + 1 == dim ? ") m" : "") << std::setprecision(6);
        pcout << std::endl;
      }
  }

  template <int dim, class LA>
  void
  RunSummary<dim, LA>::print_deformation() const
  {
    auto                 &pcout = console.pcout;
    const Scene<dim>     &scene = view.scene();
    const StateSummary   &q     = view.last_step().state;
    const Vector<double> &all   = view.localized_solution();
    if (scene.has_wound())
      {
        const Tensor<1, dim> corner = corner_displacement(view, all);
        pcout << "  " << scene.corner_name() << " moved by (" << corner[0]
              << ", " << corner[1] << ") m" << std::endl;
      }
    pcout << "  min det F " << q.min_det_F << ", principal stretches "
          << q.min_stretch << " .. " << q.max_stretch << std::endl;
    const std::optional<double> plane = scene.mirror_plane();
    const double                defect =
      plane ? view.nodes().symmetry_defect(all, *plane) : -1;
    if (scene.mirrored())
      pcout << "  mirror symmetry about x = " << *plane
            << ": imposed (left half modelled)" << std::endl;
    else if (defect >= 0 && scene.symmetric_opening())
      {
        pcout << "  mirror symmetry about x = " << *plane << ": defect ";
        if (view.parameters().output.test_mode)
          pcout << (defect < 1e-10 ? "below" : "ABOVE") << " 1e-10";
        else
          pcout << std::setprecision(2) << std::scientific << defect
                << std::defaultfloat << std::setprecision(6);
        pcout << " of max |u|" << std::endl;
      }
    if (!view.contact_active())
      return;
    const auto &f    = q.contact_on_first;
    const char *unit = dim == 2 ? "N/m" : "N";
    // a component below 1e-12 of |F| is round-off (e.g. where the mirror
    // symmetry holds it at 0): written as 0
    const double F = std::hypot(f[0], f[1], f[2]);
    pcout << "  contact between the flanks: " << q.contact_points << " points"
          << (q.fold_points > 0 ? " (" + std::to_string(q.fold_points) +
                                    " of them where a face folds onto itself)" :
                                  std::string())
          << ", force on the left flank (" << std::setprecision(6);
    for (unsigned int d = 0; d < dim; ++d)
      pcout << (d > 0 ? ", " : "") << (std::abs(f[d]) < 1e-12 * F ? 0. : f[d]);
    pcout << ") " << unit << ", |F| " << F << " " << unit
          << "; deepest penetration " << std::setprecision(3)
          << q.max_penetration * 1e3 << " mm (" << q.max_relative_penetration
          << " of a face)" << std::setprecision(6) << std::endl;
  }

  template <int dim, class LA>
  void
  RunSummary<dim, LA>::print_model_warnings(
    const std::vector<unsigned int> &pushing,
    const double                     max_overlap) const
  {
    auto       &wout     = console.wout;
    const bool  contact  = view.contact_active();
    const auto &q        = view.last_step().state;
    const auto &stitches = view.stitches();
    if (max_overlap > 1e3 * stitches.faces().tolerance() && !contact)
      wout << "Warning: the deformed flanks cross each other by up to "
           << std::setprecision(3) << max_overlap * 1e3
           << " mm: tissue passes through tissue. 'Contact/Mode = on' (or "
              "auto) keeps the wound faces apart."
           << std::setprecision(6) << std::endl;
    if (!pushing.empty())
      {
        wout << (contact ? "Note" : "Warning") << ": stitch";
        for (const unsigned int k : pushing)
          wout << ' ' << k;
        if (contact)
          wout << " carr" << (pushing.size() == 1 ? "ies" : "y")
               << " compression with contact on: its tie lies in the "
                  "contact zone and, being rigid, takes a share of the "
                  "contact pressure from the penalty; a suture would go "
                  "slack there.";
        else
          wout << " push" << (pushing.size() == 1 ? "es" : "")
               << " (negative tension): " << view.scene().pushing_cause()
               << ", which a suture cannot do; the scene needs contact "
                  "between the wound faces.";
        wout << std::endl;
      }
    if (const unsigned int unstable = view.counters().unstable_steps;
        unstable > 0)
      wout << "Warning: " << unstable
           << " load steps ended in a state whose tangent is not positive "
              "definite (the last one "
           << indefinite_location(view)
           << "): an equilibrium, but not a stable one (a buckling or "
              "creasing mode; at a re-entrant corner such as the apex, the "
              "compressed tissue folds)."
           << std::endl;
    if (view.parameters().stitches.bite_width == 0 &&
        !stitches.load().sequence().empty())
      wout << "Note: 'Bite width = 0' ties single node pairs; "
           << (dim == 2 ? "in 2D such a point tie" :
                          "in 3D such a tie (a point per interrupted suture, "
                          "a line for a continuous one)")
           << " has no mesh-converged force (it keeps changing under "
              "refinement). A bite width > 0 converges."
           << std::endl;
    if (view.material().name() == "st_venant_kirchhoff" &&
        (q.min_stretch < 0.8 || q.max_strain > 0.2))
      wout << "Warning: St. Venant-Kirchhoff used at principal stretch "
           << std::setprecision(3) << q.min_stretch << " / strain "
           << q.max_strain
           << ", beyond its trustworthy range (stretch >= 0.8, strain <= "
              "0.2): it softens in compression. 'Constitutive law = "
              "neo_hookean' is the remedy."
           << std::setprecision(6) << std::endl;
  }

  template class RunSummary<2, SerialAlgebra>;
  template class RunSummary<3, SerialAlgebra>;
  template class RunSummary<2, DistributedAlgebra>;
  template class RunSummary<3, DistributedAlgebra>;
} // namespace Suture
