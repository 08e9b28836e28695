#include <deal.II/base/function.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/numerics/solution_transfer.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/postprocess.h>
#include <suture/refinement.h>
#include <suture/solid.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  // ---------------------------------------------------------------- Solid
  template <int dim>
  Solid<dim>::Solid(const Parameters::AllParameters &parameters,
                    const ParameterHandler          &prm)
    : parameters(parameters)
    , prm(prm)
    , test_mode(parameters.output.test_mode)
    , pcout(std::cout,
            parameters.output.verbosity != Parameters::Verbosity::quiet)
    , vout(std::cout,
           parameters.output.verbosity == Parameters::Verbosity::verbose)
    , timer(pcout,
            test_mode ||
                parameters.output.verbosity == Parameters::Verbosity::quiet ?
              TimerOutput::never :
              TimerOutput::summary,
            TimerOutput::wall_times)
    , geometry(parameters.geometry, parameters.stitches.n_sites)
    , load(parameters.stitches)
    , material(create_material<dim>(parameters.material))
    , fe(FE_Q<dim>(parameters.finite_element.polynomial_degree), dim)
    , dof_handler(triangulation)
    , quadrature(parameters.finite_element.n_quadrature_points_1d())
    , half_domain(parameters.geometry.domain == Parameters::Domain::left_half)
  {}

  template <int dim>
  std::string
  Solid<dim>::material_diagnosis(const StepReport &report) const
  {
    if (material->name() != "st_venant_kirchhoff" ||
        !(report.state.min_stretch < 0.7))
      return "";
    std::ostringstream m;
    m << " The smallest principal stretch reached " << report.state.min_stretch
      << ": St. Venant-Kirchhoff softens in compression (its stress peaks at "
         "a stretch of 1/sqrt(3) = 0.577), so this is likely the material, "
         "not the solver; 'Constitutive law = neo_hookean' stays stable.";
    return m.str();
  }

  template <int dim>
  double
  Solid<dim>::section_energy() const
  {
    return (half_domain ? 2 : 1) * last_step.state.energy;
  }

  template <int dim>
  void
  Solid<dim>::make_grid()
  {
    TimerOutput::Scope t(timer, "mesh");
    make_mesh(parameters, triangulation);
    sites = locate_stitch_sites(triangulation, geometry, half_domain);

    if (pcout.is_active())
      compute_mesh_statistics(triangulation).print(pcout.get_stream());
    if (vout.is_active())
      {
        std::map<types::boundary_id, double> measure;
        for (const auto &cell : triangulation.active_cell_iterators())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary())
              measure[face->boundary_id()] += face->measure();
        for (const auto &[id, m] : measure)
          vout << "  boundary " << int(id) << " (" << BoundaryIds::name(id)
               << "): " << m << (dim == 2 ? " m" : " m^2") << std::endl;
      }
  }

  template <int dim>
  void
  Solid<dim>::setup_system()
  {
    TimerOutput::Scope t(timer, "setup");
    dof_handler.distribute_dofs(fe);
    DoFRenumbering::Cuthill_McKee(dof_handler);
    solution.reinit(dof_handler.n_dofs());
    make_constraints();

    // every site, so that the open ones' gaps are measured too; only the
    // inserted ones are ever constrained
    std::vector<unsigned int> all_sites;
    for (unsigned int k = 1; k <= geometry.n_sites; ++k)
      all_sites.push_back(k);
    ties            = make_tie_lines(mapping,
                          dof_handler,
                          geometry,
                          all_sites,
                          parameters.stitches.bite_width,
                          half_domain,
                          dim == 3 ? parameters.stitches.suture_positions(
                                       parameters.geometry.wound_length) :
                                                std::vector<double>());
    const auto &seq = load.sequence();
    const auto  n_inserted =
      std::count_if(ties.begin(), ties.end(), [&](const TieLine &l) {
        return std::find(seq.begin(), seq.end(), l.site) != seq.end();
      });
    // the pattern must hold every stitch that will be tied
    AffineConstraints<double> all;
    all.copy_from(base_constraints);
    add_tie_constraints(
      ties,
      [](const TieLine &) { return true; },
      [](const TieLine &) { return 0.0; },
      all);
    all.close();
    // the DoFs whose force is a reaction: supports and tied stitch nodes
    // (not hanging nodes, whose force the condensation passes on)
    reaction_dofs.assign(dof_handler.n_dofs(), false);
    for (const auto &line : support_constraints.get_lines())
      reaction_dofs[line.index] = true;
    for (const TieLine &line : ties)
      reaction_dofs[line.dof] = true;
    system = std::make_unique<EquilibriumSystem<dim>>(dof_handler,
                                                      quadrature,
                                                      *material);
    system->set_small_strain(parameters.material.small_strain);
    if (parameters.material.formulation == Parameters::Formulation::mixed)
      {
        mixed = std::make_unique<DilatationProjection<dim>>(
          fe.degree, parameters.material.kappa());
        system->set_mixed(mixed.get());
      }
    if (parameters.contact.mode != Parameters::ContactMode::off)
      {
        const auto  &m = parameters.material;
        const double E1 =
          m.youngs_modulus / (1 - m.poissons_ratio * m.poissons_ratio);
        contact =
          std::make_unique<ContactPair<dim>>(mapping,
                                             dof_handler,
                                             parameters.contact.slave,
                                             parameters.contact.master,
                                             parameters.contact.penalty_factor,
                                             E1,
                                             fe.degree + 1);
        system->set_contact(contact.get());
        if (parameters.contact.mode == Parameters::ContactMode::on)
          contact_active = true;
        system->enable_contact(contact_active);
      }
    AffineConstraints<double> without_ties;
    without_ties.copy_from(base_constraints);
    without_ties.close();
    system->reinit(all, &without_ties);
    nodes = std::make_unique<NodalGeometry<dim>>(mapping, dof_handler);
    linear_solver.configure(parameters.linear_solver, mapping, dof_handler);

    pcout << "Finite element: " << fe.get_name() << ", " << dof_handler.n_dofs()
          << " DoFs, " << quadrature.size()
          << " quadrature points per cell, law " << material->name();
    if (mixed)
      pcout << " with a P" << fe.degree - 1 << " pressure condensed per cell"
            << " (kappa = " << mixed->bulk_modulus() << " Pa)";
    pcout << std::endl;
    if (!mixed && parameters.material.poissons_ratio >= 0.45 &&
        !parameters.material.small_strain)
      pcout << "Warning: nu = " << parameters.material.poissons_ratio
            << " with the displacement formulation: "
            << (fe.degree == 1 ? "Q1 locks" :
                                 "Q" + std::to_string(fe.degree) + " stiffens")
            << " as nu -> 0.5 (far too stiff a response). 'Material/"
               "Formulation = mixed' does not lock."
            << std::endl;
    const double b = parameters.stitches.bite_width;
    if (linear_solver.iterative())
      pcout << "Linear solver: " << linear_solver.name() << std::endl;
    pcout << "Stitches: " << load.sequence().size() << " of "
          << geometry.n_sites << " sites, ";
    if (b > 0)
      pcout << "bite " << b * 1e3 << " mm";
    else
      pcout << "node pairs";
    pcout << ", " << n_inserted << " tied DoFs" << std::endl;
  }

  template <int dim>
  void
  Solid<dim>::make_constraints()
  {
    hanging_constraints.clear();
    DoFTools::make_hanging_node_constraints(dof_handler, hanging_constraints);
    base_constraints.clear();
    base_constraints.copy_from(hanging_constraints); // still open
    hanging_constraints.close();
    support_constraints.clear();

    const FEValuesExtractors::Scalar ux(0), uy(1);
    const auto                       support = [&](const types::boundary_id         id,
                             const Parameters::SideSupport    s,
                             const FEValuesExtractors::Scalar normal) {
      if (s == Parameters::SideSupport::free)
        return;
      const ComponentMask mask = s == Parameters::SideSupport::clamped ?
                                                         ComponentMask(dim, true) :
                                                         fe.component_mask(normal);
      VectorTools::interpolate_boundary_values(mapping,
                                               dof_handler,
                                               id,
                                               Functions::ZeroFunction<dim>(
                                                 dim),
                                               support_constraints,
                                               mask);
    };
    const auto &bc = parameters.boundary_conditions;
    support(BoundaryIds::bottom, bc.bottom, uy);
    support(BoundaryIds::left_side, bc.sides, ux);
    support(BoundaryIds::right_side, bc.sides, ux);
    // the half domain's symmetry line
    if (half_domain)
      support(BoundaryIds::centre_line, Parameters::SideSupport::roller, ux);
    // the supports are homogeneous: merging them keeps base_constraints open
    for (const auto &line : support_constraints.get_lines())
      if (!base_constraints.is_constrained(line.index))
        base_constraints.add_line(line.index);
    support_constraints.close();
  }

  template <int dim>
  void
  Solid<dim>::make_step_constraints(const double               t_a,
                                    const double               t_b,
                                    AffineConstraints<double> &step,
                                    AffineConstraints<double> &correction)
  {
    const double f = parameters.stitches.closure_fraction;
    for (TieLine &line : ties)
      if (load.progress(line.site, t_a) == 0 &&
          load.progress(line.site, t_b) > 0)
        {
          line.insertion_offset = line.offset(solution); // inserted now
          if (parameters.adaptivity.mode !=
              Parameters::AdaptiveRefinement::none)
            insertion_states[line.site] = solution;
        }
    make_step_tie_constraints(
      ties, load, f, t_a, t_b, base_constraints, step, correction);
  }

  template <int dim>
  Vector<double>
  Solid<dim>::condensed_force() const
  {
    Vector<double> force = system->internal_force;
    hanging_constraints.condense(force);
    return force;
  }

  template <int dim>
  Point<dim>
  Solid<dim>::left_flank_corner() const
  {
    Point<dim> corner;
    corner[0] = geometry.centre - geometry.left_half_width;
    corner[1] = geometry.height;
    return corner;
  }

  template <int dim>
  void
  Solid<dim>::refine_mesh(const double t)
  {
    const auto &a = parameters.adaptivity;
    {
      TimerOutput::Scope timer_scope(timer, "refinement");
      mark_cells_for_refinement(
        mapping, dof_handler, solution, a, geometry, load, t, triangulation);

      // the displacement and every stitch's insertion state move along
      std::vector<Vector<double>> in = {solution};
      std::vector<unsigned int>   inserted;
      for (const auto &[k, v] : insertion_states)
        {
          in.push_back(v);
          inserted.push_back(k);
        }
      SolutionTransfer<dim, Vector<double>> transfer(dof_handler);
      triangulation.prepare_coarsening_and_refinement();
      transfer.prepare_for_coarsening_and_refinement(in);
      triangulation.execute_coarsening_and_refinement();
      setup_system();
      std::vector<Vector<double>> out(in.size(),
                                      Vector<double>(dof_handler.n_dofs()));
      transfer.interpolate(in, out);
      solution = out[0];
      for (unsigned int j = 0; j < inserted.size(); ++j)
        insertion_states[inserted[j]] = out[j + 1];
      for (TieLine &line : ties)
        if (insertion_states.count(line.site))
          line.insertion_offset = line.offset(insertion_states[line.site]);
    }

    // Re-equilibrate on the new mesh.  Ties the transferred field does not
    // meet (nodes that refinement brought into a bite) are pulled to their
    // target through the tangent, along a pseudo load path that is halved
    // when Newton fails, never by moving single nodes.
    std::vector<double> start, target;
    reequilibration_offsets(ties,
                            load,
                            parameters.stitches.closure_fraction,
                            t,
                            solution,
                            start,
                            target);
    AffineConstraints<double> unused, correction;
    make_step_constraints(t, t, unused, correction);

    march(
      0,
      1,
      "re-equilibration after refinement",
      [&](const double a, const double b) {
        AffineConstraints<double> step;
        make_reequilibration_constraints(
          ties, load, t, start, target, a, b, base_constraints, step);
        return solve_step(step, correction);
      },
      [&](const StepReport  &report,
          const double       a,
          const double       b,
          const unsigned int cuts) {
        std::ostringstream m;
        m << "re-equilibration after mesh refinement at load " << t
          << " failed on the closure step " << a << " .. " << b << " after "
          << cuts << " cuts: " << report.failure << "."
          << material_diagnosis(report);
        throw SolveFailure(m.str());
      });
  }

  template <int dim>
  StepReport
  Solid<dim>::solve_step(const AffineConstraints<double> &step,
                         const AffineConstraints<double> &correction)
  {
    std::ostream *log =
      (pcout.is_active() && !test_mode) ? &pcout.get_stream() : nullptr;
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
                               &reaction_dofs);
    }
    increment_iterations += report.iterations;
    assembly_time += report.assembly_time;
    solve_time += report.solve_time;
    assemblies += report.assemblies;
    if (report.converged)
      last_step = report;
    return report;
  }

  template <int dim>
  void
  Solid<dim>::march(
    const double                                     a,
    const double                                     b,
    const std::string                               &what,
    const std::function<StepReport(double, double)> &attempt,
    const std::function<void(const StepReport &, double, double, unsigned int)>
      &give_up)
  {
    std::ostream discard(nullptr); // quiet: the messages go nowhere
    increment_cuts += march_load_steps(
      a,
      b,
      what,
      parameters.solver,
      pcout.is_active() ? pcout.get_stream() : discard,
      [&](const double t_a, const double t_b) {
        const Vector<double> converged = solution;
        const StepReport     report    = attempt(t_a, t_b);
        if (!report.converged)
          solution = converged; // never keep a state that did not converge
        return report;
      },
      give_up);
  }

  template <int dim>
  void
  Solid<dim>::advance(const unsigned int increment,
                      const double       t_a,
                      const double       t_b)
  {
    march(
      t_a,
      t_b,
      "increment " + std::to_string(increment),
      [&](const double a, const double b) {
        AffineConstraints<double> step, correction;
        make_step_constraints(a, b, step, correction);
        return solve_step(step, correction);
      },
      [&](const StepReport  &report,
          const double       a,
          const double       b,
          const unsigned int cuts) {
        std::ostringstream history;
        for (const double r : report.residuals)
          history << ' ' << std::setprecision(3) << r;
        std::ostringstream m;
        m << "increment " << increment << " of " << load.n_increments()
          << " failed at load " << std::setprecision(10) << b
          << " (load step from " << a << std::setprecision(6) << ", after "
          << cuts << " cuts): " << report.failure
          << ". Residual history:" << history.str()
          << "; min det F = " << report.state.min_det_F << ". Increments 0.."
          << increment - 1 << " converged and are "
          << "written" << (run_directory.empty() ? "" : " in ") << run_directory
          << ".";
        m << material_diagnosis(report);
        throw SolveFailure(m.str());
      });
  }

  template <int dim>
  void
  Solid<dim>::output_results(const unsigned int increment)
  {
    TimerOutput::Scope t(timer, "output");
    if (parameters.output.write_vtu)
      {
        std::unique_ptr<PressureField<dim>> pressure;
        if (mixed)
          pressure = std::make_unique<PressureField<dim>>(
            *mixed, mapping, dof_handler, quadrature, solution);
        const StressPostprocessor<dim> stress(*material, pressure.get());
        series->write(dof_handler,
                      solution,
                      {&stress},
                      increment,
                      load.time(increment),
                      parameters.finite_element.polynomial_degree);
      }
    const double                    t_now   = load.time(increment);
    const std::vector<unsigned int> by_site = tied_sites();
    // forces at hanging nodes belong to their parents
    const Vector<double> force = condensed_force();
    const auto forces  = stitch_forces<dim>(ties, by_site, force, solution);
    double     max_gap = 0, tie_balance = 0;
    for (const auto &s : forces)
      {
        if (load.progress(s.site, t_now) == 1 &&
            parameters.stitches.closure_fraction == 1)
          max_gap = std::max(max_gap, s.gap);
        // on the half domain the right end is the mirror image of the left
        Tensor<1, dim> on_right = s.on_right;
        if (half_domain)
          {
            on_right    = s.on_left;
            on_right[0] = -s.on_left[0];
          }
        if (load.progress(s.site, t_now) > 0 && s.on_left.norm() > 0)
          tie_balance =
            std::max(tie_balance,
                     (s.on_left + on_right).norm() / s.on_left.norm());
      }
    auto [net, scale] =
      support_reaction(dof_handler, support_constraints, force);
    // on the half domain the stitches are external forces on the body
    if (half_domain)
      for (const auto &s : forces)
        {
          net += s.on_left;
          scale += s.on_left.norm();
        }
    const double overlap = half_domain ?
                             nodes->mirror_overlap(solution, geometry.centre) :
                             nodes->flank_overlap(solution);
    max_overlap          = std::max(max_overlap, overlap);
    const Tensor<1, dim> u_corner =
      nodes->nodal_displacement(solution, left_flank_corner());

    const StateSummary &q = last_step.state;
    table->add("increment", increment);
    table->add("load", t_now, 6);
    table->add("cells", triangulation.n_active_cells());
    table->add("dofs", dof_handler.n_dofs());
    table->add("iterations", increment_iterations);
    table->add("cuts", increment_cuts);
    table->add("residual", last_step.residual(), 4);
    table->add("reactions", last_step.reaction_norm, 6);
    table->add("newton_rate", last_step.rate, 3);
    table->add("energy", section_energy(), 10);
    table->add("max_displacement", solution.linfty_norm(), 8);
    // to round-off, for comparisons of whole states (restart)
    table->add("displacement_norm", solution.l2_norm(), 16);
    table->add("min_det_F", increment == 0 ? 1.0 : q.min_det_F, 6);
    table->add("min_stretch", increment == 0 ? 1.0 : q.min_stretch, 6);
    table->add("max_strain", q.max_strain, 6);
    table->add("flank_overlap", overlap, 6);
    table->add("max_closed_gap", max_gap, 4);
    table->add("support_balance", scale > 0 ? net.norm() / scale : 0.0, 4);
    table->add("tie_balance", tie_balance, 4);
    // imposed exactly on the half domain
    table->add("symmetry_defect",
               half_domain ? 0.0 :
                             nodes->symmetry_defect(solution, geometry.centre),
               3);
    table->add("corner_ux", u_corner[0], 8);
    table->add("corner_uy", u_corner[1], 8);
    if (contact != nullptr)
      {
        const auto  &f1 = q.contact_on_first, &f2 = q.contact_on_second;
        const double on_first = std::hypot(f1[0], f1[1], f1[2]);
        const double mismatch =
          std::hypot(f1[0] + f2[0], f1[1] + f2[1], f1[2] + f2[2]);
        table->add("contact_on", contact_active ? 1u : 0u);
        table->add("contact_points", q.contact_points);
        table->add("contact_force", on_first, 8);
        table->add("contact_fx", f1[0], 8);
        table->add("contact_fy", f1[1], 8);
        table->add("contact_balance",
                   on_first > 0 ? mismatch / on_first : 0.0,
                   4);
        table->add("max_penetration", q.max_penetration, 6);
        table->add("relative_penetration", q.max_relative_penetration, 6);
      }
    for (const auto &s : forces)
      table->add("tension_" + std::to_string(s.site), s.tension, 8);
    std::vector<unsigned int> all_sites;
    for (unsigned int k = 1; k <= geometry.n_sites; ++k)
      all_sites.push_back(k);
    const auto gaps = stitch_forces<dim>(ties, all_sites, force, solution);
    for (const auto &s : gaps)
      table->add("gap_" + std::to_string(s.site), s.gap, 8);
    table->write();

    run_history.sites = by_site;
    run_history.load.push_back(t_now);
    run_history.tension.emplace_back();
    run_history.inserted.emplace_back();
    for (const auto &s : forces)
      {
        run_history.tension.back().push_back(s.tension);
        run_history.inserted.back().push_back(load.progress(s.site, t_now) > 0);
      }
    run_history.gap.emplace_back();
    for (const auto &s : gaps)
      run_history.gap.back().push_back(s.gap);
  }

  template <int dim>
  void
  Solid<dim>::print_progress(const unsigned int increment) const
  {
    const double elapsed = wall_clock.wall_time();
    const double eta =
      increment == 0 ? 0.0 :
                       elapsed / increment * (load.n_increments() - increment);
    const bool newton =
      parameters.solver.mode == Parameters::SolutionMode::newton;
    pcout << "Increment " << std::setw(3) << increment << " of "
          << load.n_increments() << "  load " << std::fixed
          << std::setprecision(3) << load.time(increment) << std::defaultfloat;
    if (increment > 0)
      {
        pcout << (newton ? "  newton " : "  solves ") << increment_iterations;
        if (increment_cuts > 0)
          pcout << " (" << increment_cuts << " cuts)";
        pcout << "  min det F " << std::setprecision(4)
              << last_step.state.min_det_F;
        if (!newton)
          pcout << "  out-of-balance " << std::setprecision(3)
                << last_step.residual() / last_step.reaction_norm
                << " of the reactions";
        pcout << std::defaultfloat << std::setprecision(6);
      }
    if (!test_mode)
      pcout << "  elapsed " << format_duration(elapsed) << "  left "
            << format_duration(eta);
    pcout << std::endl;
  }

  template <int dim>
  void
  Solid<dim>::print_summary() const
  {
    const double                    t_end   = load.time(load.n_increments());
    const std::vector<unsigned int> by_site = tied_sites();
    const auto                      forces =
      stitch_forces<dim>(ties, by_site, condensed_force(), solution);
    const char *unit = dim == 2 ? " N/m" : " N";
    pcout << "Final state (load " << t_end << "):" << std::endl;
    std::vector<unsigned int> pushing;
    for (const auto &s : forces)
      {
        pcout << "  stitch " << std::setw(2) << s.site << "  tension "
              << std::setprecision(6) << s.tension << unit << std::endl;
        if (s.tension < 0)
          pushing.push_back(s.site);
      }
    const Tensor<1, dim> u =
      nodes->nodal_displacement(solution, left_flank_corner());
    pcout << "  strain energy " << std::setprecision(6) << section_energy()
          << (dim == 2 ? " J/m" : " J")
          << (half_domain ? " (of the whole section: twice the half's)" : "")
          << std::endl
          << "  top corner of the left flank moved by (" << u[0] << ", " << u[1]
          << ") m" << std::endl
          << "  min det F " << last_step.state.min_det_F
          << ", principal stretches " << last_step.state.min_stretch << " .. "
          << last_step.state.max_stretch << std::endl;
    const double defect = nodes->symmetry_defect(solution, geometry.centre);
    if (half_domain)
      pcout << "  mirror symmetry about x = " << geometry.centre
            << ": imposed (left half modelled)" << std::endl;
    else if (defect >= 0 &&
             geometry.left_half_width == geometry.right_half_width)
      {
        pcout << "  mirror symmetry about x = " << geometry.centre
              << ": defect ";
        if (test_mode)
          pcout << (defect < 1e-10 ? "below" : "ABOVE") << " 1e-10";
        else
          pcout << std::setprecision(2) << std::scientific << defect
                << std::defaultfloat << std::setprecision(6);
        pcout << " of max |u|" << std::endl;
      }

    // what the model leaves out, said by the run itself
    if (contact_active)
      {
        const auto &f = last_step.state.contact_on_first;
        const auto &q = last_step.state;
        pcout << "  contact between the flanks: " << q.contact_points
              << " points, force on the left flank (" << std::setprecision(6)
              << f[0] << ", " << f[1] << ") N/m, |F| "
              << std::hypot(f[0], f[1], f[2]) << " N/m; deepest penetration "
              << std::setprecision(3) << q.max_penetration * 1e3 << " mm ("
              << q.max_relative_penetration << " of a face)"
              << std::setprecision(6) << std::endl;
      }
    if (max_overlap > 1e-6 * geometry.length && !contact_active)
      pcout << "Warning: the deformed flanks cross each other by up to "
            << std::setprecision(3) << max_overlap * 1e3
            << " mm: tissue passes through tissue. 'Contact/Mode = on' (or "
               "auto) keeps the wound faces apart."
            << std::endl;
    if (!pushing.empty())
      {
        pcout << (contact_active ? "Note" : "Warning") << ": stitch";
        for (const unsigned int k : pushing)
          pcout << ' ' << k;
        if (contact_active)
          pcout << " carr" << (pushing.size() == 1 ? "ies" : "y")
                << " compression with contact on: its tie lies in the "
                   "contact zone and, being rigid, takes a share of the "
                   "contact pressure from the penalty; a suture would go "
                   "slack there.";
        else
          pcout << " push" << (pushing.size() == 1 ? "es" : "")
                << " (negative tension): closing the stitches above rotates "
                   "each half about the ligament under the apex and presses "
                   "the lower flanks together, which a suture cannot do; the "
                   "scene needs contact between the wound faces.";
        pcout << std::endl;
      }
    if (parameters.stitches.bite_width == 0 && !load.sequence().empty())
      pcout << "Note: 'Bite width = 0' ties single node pairs; "
            << (dim == 2 ? "in 2D such a point tie" :
                           "in 3D such a tie (a point per interrupted suture, "
                           "a line for a continuous one)")
            << " has no mesh-converged force (it keeps changing under "
               "refinement). A bite width > 0 converges."
            << std::endl;
    if (material->name() == "st_venant_kirchhoff" &&
        (last_step.state.min_stretch < 0.8 || last_step.state.max_strain > 0.2))
      pcout << "Warning: St. Venant-Kirchhoff used at principal stretch "
            << std::setprecision(3) << last_step.state.min_stretch
            << " / strain " << last_step.state.max_strain
            << ", beyond its trustworthy range (stretch >= 0.8, strain <= "
               "0.2): it softens in compression. 'Constitutive law = "
               "neo_hookean' is the remedy."
            << std::endl;
  }

  template <int dim>
  void
  Solid<dim>::compare_with_fresh_solve()
  {
    const std::vector<unsigned int> by_site     = tied_sites();
    const Vector<double>            transferred = solution;
    const auto                      tensions_of = [&]() {
      std::vector<double> t;
      for (const auto &f :
           stitch_forces<dim>(ties, by_site, condensed_force(), solution))
        t.push_back(f.tension);
      return t;
    };
    const auto   transferred_tensions = tensions_of();
    const double reactions            = last_step.reaction_norm;

    // the same sequence from the undeformed state, on this mesh
    solution = 0;
    insertion_states.clear();
    for (unsigned int i = 1; i <= load.n_increments(); ++i)
      {
        increment_iterations = 0;
        advance(i, load.time(i - 1), load.time(i));
      }
    const auto fresh_tensions = tensions_of();
    // the residual of the transferred state in the fresh solve's system
    const Vector<double> fresh = solution;
    solution                   = transferred;
    AffineConstraints<double> unused, correction;
    make_step_constraints(load.time(load.n_increments()),
                          load.time(load.n_increments()),
                          unused,
                          correction);
    system->assemble(solution, correction, false, true);
    const double residual = system->rhs.l2_norm();

    Vector<double> difference = fresh;
    difference -= transferred;
    const double du = difference.l2_norm() / transferred.l2_norm();
    double       dt = 0, scale = 0;
    for (unsigned int j = 0; j < fresh_tensions.size(); ++j)
      {
        dt =
          std::max(dt, std::abs(fresh_tensions[j] - transferred_tensions[j]));
        scale = std::max(scale, std::abs(fresh_tensions[j]));
      }
    const auto shown = [&](const double x, const double bound) {
      std::ostringstream s;
      if (test_mode)
        s << (x < bound ? "below " : "ABOVE ") << bound;
      else
        s << std::setprecision(2) << std::scientific << x;
      return s.str();
    };
    pcout << "Fresh solve on the final mesh (" << dof_handler.n_dofs()
          << " DoFs) against the transferred, re-equilibrated state: "
          << "displacement differs by " << shown(du, 1e-8)
          << " (relative), tensions by " << shown(dt / scale, 1e-8)
          << " of the largest; residual of the transferred state "
          << shown(residual / reactions, 1e-7) << " of the reactions "
          << "(fresh solve " << shown(last_step.residual() / reactions, 1e-7)
          << ")" << std::endl;
  }

  template <int dim>
  const RunHistory &
  Solid<dim>::history() const
  {
    return run_history;
  }

  double
  StudySample::quantity(const std::string &name) const
  {
    for (const auto &[n, v] : quantities)
      if (n == name)
        return v;
    return std::numeric_limits<double>::quiet_NaN();
  }

  template <int dim>
  std::vector<unsigned int>
  Solid<dim>::tied_sites() const
  {
    std::vector<unsigned int> sites = load.sequence();
    std::sort(sites.begin(), sites.end());
    return sites;
  }

  template <int dim>
  void
  Solid<dim>::sample_final_states(const std::vector<double> &surface_x,
                                  const double               exclusion_radius)
  {
    sampling                = true;
    sample_surface_x        = surface_x;
    sample_exclusion_radius = exclusion_radius;
  }

  template <int dim>
  const std::vector<StudySample> &
  Solid<dim>::samples() const
  {
    return study_samples;
  }

  template <int dim>
  double
  Solid<dim>::max_strain() const
  {
    return last_step.state.max_strain;
  }

  template <int dim>
  void
  Solid<dim>::record_sample(const double t, const unsigned int cycle)
  {
    StudySample s;
    s.cycle             = cycle;
    s.cells             = triangulation.n_active_cells();
    s.dofs              = dof_handler.n_dofs();
    s.newton_iterations = total_iterations + increment_iterations;
    s.wall_time         = wall_clock.wall_time();
    s.assembly_time     = assembly_time;
    s.solve_time        = solve_time;
    const auto times    = timer.get_summary_data(TimerOutput::total_wall_time);
    s.output_time       = times.count("output") ? times.at("output") : 0.0;

    const std::vector<unsigned int> by_site     = tied_sites();
    double                          tension_sum = 0;
    for (const auto &f :
         stitch_forces<dim>(ties, by_site, condensed_force(), solution))
      {
        s.quantities.emplace_back("tension_" + std::to_string(f.site),
                                  f.tension);
        tension_sum += f.tension;
      }
    s.quantities.emplace_back("tension_sum", tension_sum);
    s.quantities.emplace_back("energy", section_energy());
    for (const double x : sample_surface_x)
      {
        // a point right of the centre line is the mirror image of one in
        // the half domain
        const bool mirror = half_domain && x > geometry.centre;
        Point<dim> p;
        p[0] = mirror ? 2 * geometry.centre - x : x;
        p[1] = geometry.height;
        if (dim == 3)
          p[dim - 1] = 0.5 * parameters.geometry.wound_length;
        Vector<double> u(dim);
        VectorTools::point_value(mapping, dof_handler, solution, p, u);
        if (mirror)
          u[0] = -u[0];
        std::ostringstream name;
        name << "(" << x << ")";
        s.quantities.emplace_back("ux" + name.str(), u[0]);
        s.quantities.emplace_back("uy" + name.str(), u[1]);
      }
    std::vector<Point<dim>> singular;
    Point<dim>              apex;
    apex[0] = geometry.centre;
    apex[1] = geometry.height - geometry.depth;
    singular.push_back(apex);
    for (const StitchSite &site : sites)
      if (load.progress(site.k, t) > 0)
        for (const Point<2> &x : {site.left_position, site.right_position})
          {
            Point<dim> q;
            q[0] = x[0];
            q[1] = x[1];
            singular.push_back(q);
          }
    std::unique_ptr<PressureField<dim>> pressure;
    if (mixed)
      pressure = std::make_unique<PressureField<dim>>(
        *mixed, mapping, dof_handler, quadrature, solution);
    s.quantities.emplace_back(
      "max_principal_stress",
      max_first_principal_stress(mapping,
                                 dof_handler,
                                 quadrature,
                                 *material,
                                 solution,
                                 singular,
                                 sample_exclusion_radius,
                                 pressure.get()));
    study_samples.push_back(s);
  }

  template <int dim>
  void
  Solid<dim>::check()
  {
    make_grid();
    setup_system();
  }

  template <int dim>
  void
  Solid<dim>::run()
  {
    wall_clock.start();
    pcout << "Suture: " << dim << "D V-wound, L = " << geometry.length
          << " m, H = " << geometry.height << " m, d = " << geometry.depth
          << " m, opening " << geometry.left_half_width << " + "
          << geometry.right_half_width << " m"
          << (half_domain ? "; left half x <= x_c modelled, mirrored" : "")
          << std::endl;

    make_grid();
    setup_system();

    run_directory = parameters.output.run_directory();
    series        = std::make_unique<OutputSeries>(run_directory, "solution");
    table         = std::make_unique<RunTable>(
      (std::filesystem::path(run_directory) / "increments.txt").string());
    // a restart takes the state of the checkpoint (if it is this run's)
    std::vector<std::pair<double, std::string>> records;
    const unsigned int                          first =
      parameters.output.restart ? read_checkpoint(records) + 1 : 1;

    // Everything the run could reject is checked: now it may write.
    prepare_run_directory(run_directory);
    write_resolved_parameters(prm, run_directory);
    if (!test_mode)
      pcout << "Writing to " << run_directory << "/" << std::endl;

    pcout << "Stitch sequence:";
    for (const unsigned int k : load.sequence())
      pcout << ' ' << k;
    pcout << " ("
          << (parameters.stitches.mode ==
                  Parameters::InsertionMode::simultaneous ?
                "simultaneously, " :
                "")
          << parameters.stitches.increments_per_stitch << " increments each, "
          << load.n_increments() << " in all, "
          << (parameters.solver.mode == Parameters::SolutionMode::newton ?
                "Newton" :
                "incremental")
          << ")" << std::endl;

    const unsigned int every = parameters.output.checkpoint_every;
    if (parameters.output.restart)
      {
        // the table and the series as they were at the checkpoint
        table->write();
        series->restore(records);
        pcout << "Restarted from the checkpoint of increment " << first - 1
              << " (load " << load.time(first - 1) << ")" << std::endl;
      }
    else
      {
        // a checkpoint of an earlier run in this folder is not this run's
        std::filesystem::remove(checkpoint_file());
        // the reference state: its internal force (zero) and quadrature
        // summary
        last_step.state =
          system->assemble(solution, support_constraints, false, true);
        output_results(0);
        print_progress(0);
      }
    for (unsigned int i = first; i <= load.n_increments(); ++i)
      {
        increment_iterations       = 0;
        increment_cuts             = 0;
        const Vector<double> start = solution;
        advance(i, load.time(i - 1), load.time(i));
        if (contact != nullptr && !contact_active)
          if (const double crossing = nodes->flank_overlap(solution);
              crossing > 0)
            {
              pcout << "  increment " << i << ": the flanks cross by "
                    << std::setprecision(3) << crossing * 1e3
                    << " mm; contact on ('Contact/Mode = auto'), solving "
                       "the increment again"
                    << std::setprecision(6) << std::endl;
              contact_active = true;
              system->enable_contact(true);
              solution = start;
              advance(i, load.time(i - 1), load.time(i));
            }
        if (parameters.adaptivity.mode ==
              Parameters::AdaptiveRefinement::between_increments &&
            i < load.n_increments())
          refine_mesh(load.time(i));
        if (sampling && i == load.n_increments())
          record_sample(load.time(i), 0);
        if (parameters.adaptivity.mode ==
              Parameters::AdaptiveRefinement::final_state &&
            i == load.n_increments())
          for (unsigned int c = 0; c < parameters.adaptivity.cycles; ++c)
            {
              refine_mesh(load.time(i));
              if (sampling)
                record_sample(load.time(i), c + 1);
            }
        total_iterations += increment_iterations;
        output_results(i);
        print_progress(i);
        if (every > 0 && (i % every == 0 || i == load.n_increments()))
          write_checkpoint(i);
      }
    print_summary();
    if (parameters.adaptivity.compare_fresh_solve &&
        parameters.adaptivity.mode != Parameters::AdaptiveRefinement::none)
      compare_with_fresh_solve();
    if (test_mode && linear_solver.iterative())
      pcout << "Linear solves: " << linear_solver.verdict() << std::endl;
    if (!test_mode)
      pcout << linear_solver.cost_summary(total_iterations,
                                          assemblies,
                                          assembly_time,
                                          solve_time)
            << std::endl
            << memory_summary(MPI_COMM_SELF, dof_handler.n_dofs()) << std::endl;
  }

  template <int dim>
  std::string
  Solid<dim>::run_reporting_failure()
  {
    try
      {
        run();
      }
    catch (const SolveFailure &e)
      {
        return e.what();
      }
    return "";
  }

  template class Solid<2>;
  template class Solid<3>;
} // namespace Suture
