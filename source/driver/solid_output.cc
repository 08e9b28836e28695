// What a converged state of the Solid writes and says: the VTU record and
// the table row of every increment, the progress line, the end-of-run
// summary with the model's own warnings, the samples of a study and the
// fresh-solve comparison of an adaptive run.

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>

#include <suture/driver/solid.h>
#include <suture/input/parameters.h>
#include <suture/io/postprocess.h>
#include <suture/mesh/boundary_ids.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    /** A group name as part of a column name: what is not a letter or a
     * digit becomes '_' ('left side' -> left_side). */
    std::string
    column_name(const std::string &name)
    {
      std::string c = name;
      for (char &x : c)
        if (!std::isalnum(static_cast<unsigned char>(x)))
          x = '_';
      return c;
    }

    /**
     * The displacement at the reference point @p p, evaluated by the rank
     * that owns a cell around it and shared with all (collective).  A point
     * just outside the mesh takes the nearest cell's boundary value (within
     * a quarter of a cell): a stitch end on a file's curved face (wound.h)
     * lies up to the sagitta of the mesh's chords outside them.
     */
    template <int dim, class VectorType>
    Vector<double>
    point_displacement(const Mapping<dim>    &mapping,
                       const DoFHandler<dim> &dof_handler,
                       const VectorType      &u,
                       const Point<dim>      &p)
    {
      for (const double tolerance : {1e-10, 0.25})
        {
          std::vector<double> mine;
          try
            {
              const auto found = GridTools::find_active_cell_around_point(
                mapping, dof_handler, p, {}, tolerance);
              // an invalid cell: the point is not on this rank's part
              if (found.first.state() == IteratorState::valid &&
                  found.first->is_locally_owned())
                {
                  const Quadrature<dim> at(
                    GeometryInfo<dim>::project_to_unit_cell(found.second));
                  FEValues<dim>               fe_values(mapping,
                                          dof_handler.get_fe(),
                                          at,
                                          update_values);
                  std::vector<Vector<double>> value(1, Vector<double>(dim));
                  fe_values.reinit(found.first);
                  fe_values.get_function_values(u, value);
                  mine.assign(value[0].begin(), value[0].end());
                }
            }
          catch (const std::exception &)
            {
              // not on this rank's part of the mesh
            }
          for (const auto &theirs :
               Utilities::MPI::all_gather(dof_handler.get_communicator(), mine))
            if (!theirs.empty())
              return Vector<double>(theirs.begin(), theirs.end());
        }
      AssertThrow(false, ExcMessage("a sample point lies off the mesh"));
      return {};
    }
  } // namespace

  template <int dim, class LA>
  std::vector<Point<dim>>
  Solid<dim, LA>::stitch_ends(const std::vector<StitchForce<dim>> &forces,
                              const Vector<double>                &all) const
  {
    std::vector<Point<dim>> ends;
    for (const StitchForce<dim> &f : forces)
      {
        const StitchSite &site = stitches.sites()[f.site - 1];
        for (const Point<2> &X2 : {site.left_position, site.right_position})
          {
            Point<dim> X;
            X[0] = X2[0];
            X[1] = X2[1];
            // a half domain has no right flank: its end is the mirror image
            const bool mirrored = half_domain && X2 != site.left_position;
            Point<dim> at       = X;
            if (mirrored)
              at[0] = 2 * geometry.centre - X[0];
            Tensor<1, dim> u;
            // (the same branch on every rank: the nodes are every rank's)
            if (nodes->has_node(at))
              u = nodes->nodal_displacement(all, at);
            else
              {
                const Vector<double> v =
                  point_displacement(mapping, dof_handler, all, at);
                for (unsigned int d = 0; d < dim; ++d)
                  u[d] = v[d];
              }
            if (mirrored)
              u[0] = -u[0];
            ends.push_back(X + u);
          }
      }
    return ends;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::write_stitch_forces(
    const unsigned int                   increment,
    const std::vector<StitchForce<dim>> &forces,
    const std::vector<Point<dim>>       &ends) const
  {
    const std::string file =
      (std::filesystem::path(run_directory) /
       ("stitch_forces-" + Utilities::int_to_string(increment, 4) + ".csv"))
        .string();
    std::ostringstream out;
    const char        *unit    = dim == 2 ? "N/m" : "N";
    const char        *axes[3] = {"x", "y", "z"};
    out << "site";
    for (const char *end : {"left", "right"})
      for (unsigned int d = 0; d < dim; ++d)
        out << "," << axes[d] << "_" << end;
    out << ",tension";
    for (unsigned int d = 0; d < dim; ++d)
      out << ",force_on_left_" << axes[d];
    out << ",gap\n-";
    for (unsigned int c = 0; c < 2 * dim; ++c)
      out << ",m";
    out << "," << unit;
    for (unsigned int d = 0; d < dim; ++d)
      out << "," << unit;
    out << ",m\n" << std::setprecision(10);
    // one row per tied site: its two ends deformed (the z = 0 face in 3D),
    // its tension and its force on the left flank
    for (std::size_t j = 0; j < forces.size(); ++j)
      {
        const StitchForce<dim> &f = forces[j];
        out << f.site;
        for (const Point<dim> &x : {ends[2 * j], ends[2 * j + 1]})
          for (unsigned int d = 0; d < dim; ++d)
            out << "," << x[d];
        out << "," << f.tension;
        for (unsigned int d = 0; d < dim; ++d)
          out << "," << f.on_left[d];
        out << "," << f.gap << "\n";
      }
    write_run_file(file, out.str());
  }

  template <int dim, class LA>
  Vector<double>
  Solid<dim, LA>::probe_displacement(const std::size_t      k,
                                     const VectorType      &u,
                                     const DoFHandler<dim> *dofs) const
  {
    Point<dim> p;
    for (unsigned int d = 0; d < dim; ++d)
      p[d] = parameters.output.probe_points[k][d];
    // a component below 1e-12 of the probe's displacement is round-off
    // where a symmetry holds it at 0: it is written as 0
    Vector<double> up =
      point_displacement(mapping, dofs ? *dofs : dof_handler, u, p);
    const double floor = 1e-12 * up.l2_norm();
    for (double &c : up)
      if (std::abs(c) < floor)
        c = 0;
    return up;
  }

  template <int dim, class LA>
  double
  Solid<dim, LA>::force_floor() const
  {
    Tensor<1, dim> applied;
    for (unsigned int d = 0; d < dim; ++d)
      applied[d] = last_step.state.applied_force[d];
    return 1e-9 * std::max(applied.norm(), last_step.reaction_norm);
  }

  template <int dim, class LA>
  Tensor<1, dim>
  Solid<dim, LA>::applied_load() const
  {
    Tensor<1, dim> f;
    for (unsigned int d = 0; d < dim; ++d)
      f[d] = std::abs(last_step.state.applied_force[d]) < force_floor() ?
               0.0 :
               last_step.state.applied_force[d];
    return f;
  }

  template <int dim, class LA>
  std::vector<std::pair<std::string, Tensor<1, dim>>>
  Solid<dim, LA>::held_reactions(const VectorType &force) const
  {
    // each group's own components: its support's and its prescribed ones
    std::map<std::string, std::array<bool, 3>> held;
    for (const auto &support : parameters.scene.supports)
      for (unsigned int d = 0; d < 3; ++d)
        held[support.group][d] = held[support.group][d] || support.component[d];
    for (const auto &prescribed : parameters.scene.prescribed)
      held[prescribed.group][prescribed.component] = true;
    std::vector<std::pair<std::string, Tensor<1, dim>>> reactions;
    for (const auto &[name, components] : held)
      {
        Tensor<1, dim> r = boundary_reaction(
          dof_handler, supports, force, boundary_names.at(name), components);
        for (unsigned int d = 0; d < dim; ++d)
          if (std::abs(r[d]) < force_floor())
            r[d] = 0;
        reactions.emplace_back(name, r);
      }
    return reactions;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::output_results(const unsigned int increment)
  {
    TimerOutput::Scope              t(timer, "output");
    const VectorType               &u       = ghosted_solution();
    const double                    t_now   = stitches.load().time(increment);
    const std::vector<unsigned int> by_site = tied_sites();
    // forces at hanging nodes belong to their parents
    const VectorType force = condensed_force();
    const auto forces = stitch_forces<dim>(stitches.ties(), by_site, force, u);
    const Vector<double> &all = localized_solution();
    if (parameters.output.write_vtu)
      {
        std::unique_ptr<PressureField<dim>> pressure;
        if (mixed)
          pressure = std::make_unique<PressureField<dim>>(
            *mixed, mapping, dof_handler, quadrature, u);
        const StressPostprocessor<dim> stress(*material,
                                              pressure.get(),
                                              region_laws());
        series->write(dof_handler,
                      u,
                      {&stress},
                      increment,
                      t_now,
                      parameters.finite_element.polynomial_degree,
                      &force);
        const std::vector<Point<dim>> ends = stitch_ends(forces, all);
        if (writing_rank())
          write_stitch_forces(increment, forces, ends);
      }
    double max_gap = 0, tie_balance = 0;
    for (const auto &s : forces)
      {
        if (stitches.load().progress(s.site, t_now) == 1 &&
            parameters.stitches.closure_fraction == 1)
          max_gap = std::max(max_gap, s.gap);
        // on the half domain the right end is the mirror image of the left
        Tensor<1, dim> on_right = s.on_right;
        if (half_domain)
          {
            on_right    = s.on_left;
            on_right[0] = -s.on_left[0];
          }
        if (stitches.load().progress(s.site, t_now) > 0 && s.on_left.norm() > 0)
          tie_balance =
            std::max(tie_balance,
                     (s.on_left + on_right).norm() / s.on_left.norm());
      }
    auto [net, scale] = support_reaction(dof_handler, supports, force);
    // the dead loads are balanced by the reactions too
    const StateSummary &applied = last_step.state;
    for (unsigned int d = 0; d < dim; ++d)
      {
        net[d] += applied.applied_force[d];
        scale += std::abs(applied.applied_force[d]);
      }
    // on the half domain the stitches are external forces on the body
    if (half_domain)
      for (const auto &s : forces)
        {
          net += s.on_left;
          scale += s.on_left.norm();
        }
    const double overlap = flank_crossing(all);
    max_overlap          = std::max(max_overlap, overlap);
    const Tensor<1, dim> u_corner =
      has_wound() ? corner_displacement(all) : Tensor<1, dim>();

    const StateSummary &q          = last_step.state;
    const std::string   force_unit = dim == 2 ? "N/m" : "N";
    table->add("increment", increment);
    table->add("load", t_now, 6);
    table->add("ranks", Utilities::MPI::n_mpi_processes(comm));
    table->add("cells", triangulation.n_global_active_cells());
    table->add("dofs", dof_handler.n_dofs());
    table->add("iterations", increment_iterations);
    table->add("cuts", increment_cuts);
    table->add("residual", last_step.residual(), 4, force_unit);
    table->add("reactions", last_step.reaction_norm, 6, force_unit);
    table->add("newton_rate", last_step.rate, 3);
    table->add("energy", section_energy(), 10, dim == 2 ? "J/m" : "J");
    table->add("max_displacement", solution.linfty_norm(), 8, "m");
    // to round-off, for comparisons of whole states (restart)
    table->add("displacement_norm", solution.l2_norm(), 16, "m");
    table->add("min_det_F", increment == 0 ? 1.0 : q.min_det_F, 6);
    table->add("min_stretch", increment == 0 ? 1.0 : q.min_stretch, 6);
    table->add("max_strain", q.max_strain, 6);
    table->add("flank_overlap", overlap, 6, "m");
    table->add("max_closed_gap", max_gap, 4, "m");
    table->add("support_balance", scale > 0 ? net.norm() / scale : 0.0, 4);
    table->add("tie_balance", tie_balance, 4);
    // imposed exactly on the half domain
    if (v_scene())
      table->add("symmetry_defect",
                 half_domain ? 0.0 :
                               nodes->symmetry_defect(all, geometry.centre),
                 3);
    if (has_wound())
      {
        table->add("corner_ux", u_corner[0], 8, "m");
        table->add("corner_uy", u_corner[1], 8, "m");
      }
    if (loads)
      {
        // the loads' factor and resultant, and the reaction of every named
        // support and prescribed boundary (its DoFs' forces)
        table->add("load_factor", loads->factor(), 16);
        const char          *axis      = "xyz";
        const Tensor<1, dim> f_applied = applied_load();
        for (unsigned int d = 0; d < dim; ++d)
          table->add(std::string("applied_f") + axis[d],
                     f_applied[d],
                     8,
                     force_unit);
        for (const auto &[name, r] : held_reactions(force))
          for (unsigned int d = 0; d < dim; ++d)
            table->add("reaction_" + column_name(name) + "_" + axis[d],
                       r[d],
                       8,
                       force_unit);
      }
    {
      const char *axis = "xyz";
      for (std::size_t k = 0; k < parameters.output.probe_points.size(); ++k)
        {
          const Vector<double> up = probe_displacement(k, u);
          for (unsigned int d = 0; d < dim; ++d)
            table->add("probe_" + std::to_string(k + 1) + "_u" + axis[d],
                       up[d],
                       10,
                       "m");
        }
    }
    if (contact != nullptr)
      {
        const auto  &f1 = q.contact_on_first, &f2 = q.contact_on_second;
        const double on_first = std::hypot(f1[0], f1[1], f1[2]);
        const double mismatch =
          std::hypot(f1[0] + f2[0], f1[1] + f2[1], f1[2] + f2[2]);
        table->add("contact_on", contact_active ? 1u : 0u);
        table->add("contact_points", q.contact_points);
        table->add("contact_force", on_first, 8, force_unit);
        table->add("contact_fx", f1[0], 8, force_unit);
        table->add("contact_fy", f1[1], 8, force_unit);
        if (dim == 3)
          table->add("contact_fz", f1[2], 8, force_unit);
        table->add("contact_balance",
                   on_first > 0 ? mismatch / on_first : 0.0,
                   4);
        table->add("max_penetration", q.max_penetration, 6, "m");
        table->add("relative_penetration", q.max_relative_penetration, 6);
      }
    for (const auto &s : forces)
      table->add("tension_" + std::to_string(s.site), s.tension, 8, force_unit);
    std::vector<unsigned int> all_sites;
    for (unsigned int k = 1; k <= stitches.n_sites(); ++k)
      all_sites.push_back(k);
    const auto gaps = stitch_forces<dim>(stitches.ties(), all_sites, force, u);
    for (const auto &s : gaps)
      table->add("gap_" + std::to_string(s.site), s.gap, 8, "m");
    if (writing_rank())
      table->write();

    run_history.sites = by_site;
    run_history.load.push_back(t_now);
    run_history.tension.emplace_back();
    run_history.inserted.emplace_back();
    for (const auto &s : forces)
      {
        run_history.tension.back().push_back(s.tension);
        run_history.inserted.back().push_back(
          stitches.load().progress(s.site, t_now) > 0);
      }
    run_history.gap.emplace_back();
    for (const auto &s : gaps)
      run_history.gap.back().push_back(s.gap);
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::print_progress(const unsigned int increment) const
  {
    const double elapsed = wall_clock.wall_time();
    const double eta =
      increment == 0 ?
        0.0 :
        elapsed / increment * (stitches.load().n_increments() - increment);
    const bool newton =
      parameters.solver.mode == Parameters::SolutionMode::newton;
    pcout << "Increment " << std::setw(3) << increment << " of "
          << stitches.load().n_increments() << "  load " << std::fixed
          << std::setprecision(3) << stitches.load().time(increment)
          << std::defaultfloat;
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

  template <int dim, class LA>
  void
  Solid<dim, LA>::print_summary()
  {
    const double t_end = stitches.load().time(stitches.load().n_increments());
    const std::vector<unsigned int> by_site = tied_sites();
    const VectorType               &u       = ghosted_solution();
    const auto                      forces =
      stitch_forces<dim>(stitches.ties(), by_site, condensed_force(), u);
    const char *unit = dim == 2 ? " N/m" : " N";
    pcout << "Final state (load " << t_end << "):" << std::endl;
    const std::vector<GoalEstimate> *errors =
      estimator != nullptr ? &stitch_errors(forces) : nullptr;
    std::vector<unsigned int> pushing, outside;
    GoalEstimate              sum;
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
              {
                pcout << " (first order " << std::showpos
                      << (*errors)[j].first_order_error << std::noshowpos
                      << unit << ": not in the asymptotic range)";
                outside.push_back(s.site);
              }
            sum.value += (*errors)[j].value;
            sum.error += (*errors)[j].error;
            sum.first_order_error += (*errors)[j].first_order_error;
          }
        pcout << std::endl;
        if (s.tension < 0)
          pushing.push_back(s.site);
      }
    if (errors != nullptr)
      {
        const EstimateCost &c = estimator->cost();
        pcout << "  sum of the tensions " << std::setprecision(6) << sum.value
              << unit << ", estimated error " << std::showpos
              << std::setprecision(3) << sum.error << std::noshowpos << unit
              << " (corrected " << std::setprecision(6) << sum.corrected()
              << unit << ")"
              << (sum.asymptotic() ? "" : ", not in the asymptotic range")
              << std::endl
              << "  error estimate: dual-weighted residual, influence "
                 "functions in Q"
              << fe.degree + 1 << " (" << c.dofs << " DoFs)"
              << (c.first_order ? "; first order (the enriched Newton step "
                                  "inverted an element)" :
                                  "")
              << "; about half the error where the mesh does not resolve "
                 "the bite ends (measured), reliable where it does"
              << std::endl;
        if (writing_rank())
          {
            std::ostringstream out;
            out << "site,tension,estimated_error,corrected,first_order_error"
                << std::endl
                << std::setprecision(12);
            for (unsigned int j = 0; j < forces.size(); ++j)
              out << forces[j].site << ',' << (*errors)[j].value << ','
                  << (*errors)[j].error << ',' << (*errors)[j].corrected()
                  << ',' << (*errors)[j].first_order_error << std::endl;
            out << "sum," << sum.value << ',' << sum.error << ','
                << sum.corrected() << ',' << sum.first_order_error << std::endl;
            write_run_file((std::filesystem::path(run_directory) /
                            "stitch_errors.csv")
                             .string(),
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
        if (!test_mode)
          pcout << "  error estimate cost: set-up " << std::setprecision(3)
                << c.setup_time << " s, assembly " << c.assembly_time << " s, "
                << forces.size() + 1 << " solves on one factorisation "
                << c.solve_time << " s (the run: assembly " << assembly_time
                << " s, linear solves " << solve_time << " s)"
                << std::setprecision(6) << std::endl;
      }
    // the other goals' estimates ('Error estimate/Energy', 'Probe
    // displacements'), by their table columns' names
    const std::vector<std::pair<std::string, GoalEstimate>> goals =
      errors != nullptr ? functional_errors() :
                          std::vector<std::pair<std::string, GoalEstimate>>();
    const auto goal = [&](const std::string &name) -> const GoalEstimate * {
      for (const auto &[n, e] : goals)
        if (n == name)
          return &e;
      return nullptr;
    };
    if (!goals.empty() && writing_rank())
      {
        std::ostringstream out;
        out << "quantity,value,estimated_error,corrected,first_order_error"
            << std::endl
            << std::setprecision(12);
        for (const auto &[n, e] : goals)
          out << n << ',' << e.value << ',' << e.error << ',' << e.corrected()
              << ',' << e.first_order_error << std::endl;
        write_run_file((std::filesystem::path(run_directory) /
                        "functional_errors.csv")
                         .string(),
                       out.str());
      }
    const Vector<double> &all = localized_solution();
    pcout << "  strain energy " << std::setprecision(6) << section_energy()
          << (dim == 2 ? " J/m" : " J")
          << (half_domain ? " (of the whole section: twice the half's)" : "");
    if (const GoalEstimate *e = goal("energy"))
      pcout << ", estimated error " << std::showpos << std::setprecision(3)
            << e->error << std::noshowpos << (dim == 2 ? " J/m" : " J")
            << " (corrected " << std::setprecision(6) << e->corrected() << ")";
    pcout << std::endl;
    if (const GoalEstimate *e = goal("potential_energy"))
      pcout << "  potential energy (the strain energy and the dead loads' "
               "potential) "
            << std::setprecision(6) << e->value << (dim == 2 ? " J/m" : " J")
            << ", estimated error " << std::showpos << std::setprecision(3)
            << e->error << std::noshowpos << " (corrected "
            << std::setprecision(6) << e->corrected() << ")" << std::endl;
    for (const char *name : {"energy", "potential_energy"})
      if (const GoalEstimate *e = goal(name); e && !e->asymptotic())
        wout << "Warning: the error estimate of the energy is not in its "
                "asymptotic range: its change along the enriched step ("
             << e->error << ") and the trapezoidal rule of that change ("
             << e->first_order_error
             << ") differ by more than half. Refine the mesh." << std::endl;
    if (loads)
      {
        const std::string unit = dim == 2 ? " N/m" : " N";
        const auto        vec  = [](const Tensor<1, dim> &v) {
          std::ostringstream o;
          for (unsigned int d = 0; d < dim; ++d)
            o << (d == 0 ? "(" : ", ") << v[d];
          o << ")";
          return o.str();
        };
        const auto reactions = held_reactions(condensed_force());
        pcout << "  load factor " << loads->factor() << ", applied load "
              << vec(applied_load()) << unit << std::endl;
        for (const auto &[name, r] : reactions)
          pcout << "  reaction on '" << name << "' " << vec(r) << unit
                << std::endl;
      }
    for (std::size_t k = 0; k < parameters.output.probe_points.size(); ++k)
      {
        const Vector<double> up = probe_displacement(k, ghosted_solution());
        pcout << "  probe " << k + 1 << " at (";
        for (unsigned int d = 0; d < dim; ++d)
          pcout << (d > 0 ? ", " : "") << parameters.output.probe_points[k][d];
        pcout << ") moved by (";
        for (unsigned int d = 0; d < dim; ++d)
          pcout << (d > 0 ? ", " : "") << up[d];
        pcout << ") m";
        const char *axis = "xyz";
        for (unsigned int d = 0; d < dim; ++d)
          if (const GoalEstimate *e =
                goal("probe_" + std::to_string(k + 1) + "_u" + axis[d]))
            pcout << (d == 0 ? ", estimated error (" : ", ")
                  << std::setprecision(3) << e->error
                  << (d + 1 == dim ? ") m" : "") << std::setprecision(6);
        pcout << std::endl;
      }
    if (has_wound())
      {
        const Tensor<1, dim> corner = corner_displacement(all);
        pcout << "  "
              << (v_scene() ? std::string("top corner of the left flank") :
                              "far end of the left face '" +
                                parameters.scene.left_faces.front() + "'")
              << " moved by (" << corner[0] << ", " << corner[1] << ") m"
              << std::endl;
      }
    pcout << "  min det F " << last_step.state.min_det_F
          << ", principal stretches " << last_step.state.min_stretch << " .. "
          << last_step.state.max_stretch << std::endl;
    const double defect =
      v_scene() ? nodes->symmetry_defect(all, geometry.centre) : -1;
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
    if (contact_active)
      {
        const auto &f    = last_step.state.contact_on_first;
        const auto &q    = last_step.state;
        const char *unit = dim == 2 ? "N/m" : "N";
        // a component below 1e-12 of |F| is round-off (e.g. where the
        // mirror symmetry holds it at 0): written as 0
        const double F = std::hypot(f[0], f[1], f[2]);
        pcout << "  contact between the flanks: " << q.contact_points
              << " points, force on the left flank (" << std::setprecision(6);
        for (unsigned int d = 0; d < dim; ++d)
          pcout << (d > 0 ? ", " : "")
                << (std::abs(f[d]) < 1e-12 * F ? 0. : f[d]);
        pcout << ") " << unit << ", |F| " << F << " " << unit
              << "; deepest penetration " << std::setprecision(3)
              << q.max_penetration * 1e3 << " mm ("
              << q.max_relative_penetration << " of a face)"
              << std::setprecision(6) << std::endl;
      }
    print_model_warnings(pushing);
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::print_model_warnings(const std::vector<unsigned int> &pushing)
  {
    if (max_overlap > 1e3 * stitches.faces().tolerance() && !contact_active)
      wout << "Warning: the deformed flanks cross each other by up to "
           << std::setprecision(3) << max_overlap * 1e3
           << " mm: tissue passes through tissue. 'Contact/Mode = on' (or "
              "auto) keeps the wound faces apart."
           << std::setprecision(6) << std::endl;
    if (!pushing.empty())
      {
        wout << (contact_active ? "Note" : "Warning") << ": stitch";
        for (const unsigned int k : pushing)
          wout << ' ' << k;
        if (contact_active)
          wout << " carr" << (pushing.size() == 1 ? "ies" : "y")
               << " compression with contact on: its tie lies in the "
                  "contact zone and, being rigid, takes a share of the "
                  "contact pressure from the penalty; a suture would go "
                  "slack there.";
        else
          wout << " push" << (pushing.size() == 1 ? "es" : "")
               << " (negative tension): "
               << (v_scene() ? "closing the stitches above rotates each half "
                               "about the ligament under the apex and "
                               "presses the lower flanks together" :
                               "the other stitches press the wound faces "
                               "together there")
               << ", which a suture cannot do; the scene needs contact "
                  "between the wound faces.";
        wout << std::endl;
      }
    if (unstable_steps > 0)
      wout << "Warning: " << unstable_steps
           << " load steps ended in a state whose tangent is not positive "
              "definite (the last one "
           << indefinite_location()
           << "): an equilibrium, but not a stable one (a buckling or "
              "creasing mode; at a re-entrant corner such as the apex, the "
              "compressed tissue folds)."
           << std::endl;
    if (parameters.stitches.bite_width == 0 &&
        !stitches.load().sequence().empty())
      wout << "Note: 'Bite width = 0' ties single node pairs; "
           << (dim == 2 ? "in 2D such a point tie" :
                          "in 3D such a tie (a point per interrupted suture, "
                          "a line for a continuous one)")
           << " has no mesh-converged force (it keeps changing under "
              "refinement). A bite width > 0 converges."
           << std::endl;
    if (material->name() == "st_venant_kirchhoff" &&
        (last_step.state.min_stretch < 0.8 || last_step.state.max_strain > 0.2))
      wout << "Warning: St. Venant-Kirchhoff used at principal stretch "
           << std::setprecision(3) << last_step.state.min_stretch
           << " / strain " << last_step.state.max_strain
           << ", beyond its trustworthy range (stretch >= 0.8, strain <= "
              "0.2): it softens in compression. 'Constitutive law = "
              "neo_hookean' is the remedy."
           << std::setprecision(6) << std::endl;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::compare_with_fresh_solve()
  {
    const std::vector<unsigned int> by_site     = tied_sites();
    const VectorType                transferred = solution;
    const auto                      tensions_of = [&]() {
      std::vector<double> t;
      const VectorType   &u = ghosted_solution();
      for (const auto &f :
           stitch_forces<dim>(stitches.ties(), by_site, condensed_force(), u))
        t.push_back(f.tension);
      return t;
    };
    const auto   transferred_tensions = tensions_of();
    const double reactions            = last_step.reaction_norm;

    // the same sequence from the undeformed state, on this mesh
    solve_afresh(stitches.load().n_increments());
    const auto fresh_tensions = tensions_of();
    // the residual of the transferred state in the fresh solve's system
    const VectorType fresh = solution;
    solution               = transferred;
    AffineConstraints<double> unused, correction;
    make_step_constraints(stitches.load().time(stitches.load().n_increments()),
                          stitches.load().time(stitches.load().n_increments()),
                          unused,
                          correction);
    system->assemble(solution, correction, false, true);
    const double residual = system->rhs.l2_norm();

    VectorType difference = fresh;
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

  template <int dim, class LA>
  const RunHistory &
  Solid<dim, LA>::history() const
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

  double
  StudySample::estimated_error(const std::string &name) const
  {
    for (const auto &[n, v] : estimated_errors)
      if (n == name)
        return v;
    return std::numeric_limits<double>::quiet_NaN();
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::sample_final_states(const std::vector<double> &surface_x,
                                      const double exclusion_radius)
  {
    sampling                = true;
    sample_surface_x        = surface_x;
    sample_exclusion_radius = exclusion_radius;
  }

  template <int dim, class LA>
  const std::vector<StudySample> &
  Solid<dim, LA>::samples() const
  {
    return study_samples;
  }

  template <int dim, class LA>
  std::vector<std::pair<Point<dim>, double>>
  Solid<dim, LA>::surface_profile(const std::string  &surface,
                                  const Tensor<1, 3> &normal)
  {
    std::set<types::boundary_id> ids;
    if (parameters.mesh.generator == Parameters::MeshGenerator::file)
      ids = {boundary_names.at(surface)};
    else
      ids = {BoundaryIds::top_left, BoundaryIds::top_right};
    Tensor<1, dim> n;
    for (unsigned int d = 0; d < dim; ++d)
      n[d] = normal[d] / normal.norm();
    const VectorType &u = ghosted_solution();
    // this rank's vertices as (x, y[, z], u.n) rows
    std::vector<double>    rows;
    std::set<unsigned int> seen;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && ids.count(face->boundary_id()) > 0)
            for (const unsigned int v : face->vertex_indices())
              if (seen.insert(face->vertex_index(v)).second)
                {
                  double un = 0;
                  for (unsigned int c = 0; c < dim; ++c)
                    un += n[c] * u[face->vertex_dof_index(v, c)];
                  for (unsigned int d = 0; d < dim; ++d)
                    rows.push_back(face->vertex(v)[d]);
                  rows.push_back(un);
                }
    std::vector<std::pair<Point<dim>, double>> profile;
    for (const std::vector<double> &part :
         Utilities::MPI::all_gather(comm, rows))
      for (std::size_t i = 0; i + dim < part.size(); i += dim + 1)
        {
          Point<dim> x;
          for (unsigned int d = 0; d < dim; ++d)
            x[d] = part[i + d];
          profile.emplace_back(x, part[i + dim]);
        }
    // a vertex on the border of two ranks' cells comes twice
    const auto before = [](const auto &a, const auto &b) {
      for (unsigned int d = 0; d < dim; ++d)
        if (a.first[d] != b.first[d])
          return a.first[d] < b.first[d];
      return false;
    };
    std::sort(profile.begin(), profile.end(), before);
    profile.erase(std::unique(profile.begin(),
                              profile.end(),
                              [](const auto &a, const auto &b) {
                                return a.first == b.first;
                              }),
                  profile.end());
    return profile;
  }

  template <int dim, class LA>
  double
  Solid<dim, LA>::max_strain() const
  {
    return last_step.state.max_strain;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::record_sample(const double t, const unsigned int cycle)
  {
    StudySample s;
    s.cycle             = cycle;
    s.cells             = triangulation.n_global_active_cells();
    s.dofs              = dof_handler.n_dofs();
    s.newton_iterations = total_iterations + increment_iterations;
    s.wall_time         = wall_clock.wall_time();
    s.assembly_time     = assembly_time;
    s.solve_time        = solve_time;
    const auto times    = timer.get_summary_data(TimerOutput::total_wall_time);
    s.output_time       = times.count("output") ? times.at("output") : 0.0;

    const std::vector<unsigned int> by_site     = tied_sites();
    const VectorType               &u           = ghosted_solution();
    double                          tension_sum = 0;
    const auto                      forces =
      stitch_forces<dim>(stitches.ties(), by_site, condensed_force(), u);
    for (const auto &f : forces)
      {
        s.quantities.emplace_back("tension_" + std::to_string(f.site),
                                  f.tension);
        tension_sum += f.tension;
      }
    s.quantities.emplace_back("tension_sum", tension_sum);
    if (estimator != nullptr)
      {
        const std::vector<GoalEstimate> &errors = stitch_errors(forces);
        double                           sum    = 0;
        for (unsigned int j = 0; j < forces.size(); ++j)
          {
            s.estimated_errors.emplace_back("tension_" +
                                              std::to_string(forces[j].site),
                                            errors[j].error);
            sum += errors[j].error;
          }
        s.estimated_errors.emplace_back("tension_sum", sum);
        // of the sample's quantities, the energy
        for (const auto &[name, e] : functional_errors())
          if (name == "energy")
            s.estimated_errors.emplace_back(name, e.error);
      }
    s.quantities.emplace_back("energy", section_energy());
    for (const double x : v_scene() ? sample_surface_x : std::vector<double>())
      {
        // a point right of the centre line is the mirror image of one in
        // the half domain
        const bool mirror = half_domain && x > geometry.centre;
        Point<dim> p;
        p[0] = mirror ? 2 * geometry.centre - x : x;
        p[1] = geometry.height;
        if (dim == 3)
          p[dim - 1] = 0.5 * parameters.geometry.wound_length;
        Vector<double> up = point_displacement(mapping, dof_handler, u, p);
        if (mirror)
          up[0] = -up[0];
        std::ostringstream name;
        name << "(" << x << ")";
        s.quantities.emplace_back("ux" + name.str(), up[0]);
        s.quantities.emplace_back("uy" + name.str(), up[1]);
      }
    std::vector<Point<dim>> singular;
    if (has_wound())
      {
        for (const WoundFaces &wound : stitches.all_wounds())
          {
            Point<dim> apex;
            apex[0] = wound.start(Flank::left)[0];
            apex[1] = wound.start(Flank::left)[1];
            singular.push_back(apex);
          }
      }
    for (const StitchSite &site : stitches.sites())
      if (stitches.load().progress(site.k, t) > 0)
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
        *mixed, mapping, dof_handler, quadrature, u);
    s.quantities.emplace_back(
      "max_principal_stress",
      max_first_principal_stress(mapping,
                                 dof_handler,
                                 quadrature,
                                 *material,
                                 u,
                                 singular,
                                 sample_exclusion_radius,
                                 pressure.get(),
                                 region_laws()));
    study_samples.push_back(s);
  }

  template class Solid<2, SerialAlgebra>;
  template class Solid<3, SerialAlgebra>;
  template class Solid<2, DistributedAlgebra>;
  template class Solid<3, DistributedAlgebra>;
} // namespace Suture
