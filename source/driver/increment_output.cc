// What every converged increment writes: the VTU record, the stitch
// forces' file, the table row and the run's history.

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <suture/assembly/loads.h>
#include <suture/assembly/mixed.h>
#include <suture/driver/increment_output.h>
#include <suture/driver/run_quantities.h>
#include <suture/input/parameters.h>
#include <suture/io/postprocess.h>
#include <suture/io/run_folder.h>
#include <suture/material/material.h>
#include <suture/stitches/stitch_set.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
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

    /** <run folder>/stitch_forces-NNNN.csv's text: each tied stitch's
     * deformed @p ends, tension, force and gap, with a units row. */
    template <int dim>
    std::string
    stitch_forces_csv(const std::vector<StitchForce<dim>> &forces,
                      const std::vector<Point<dim>>       &ends)
    {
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
      // one row per tied site: its two ends deformed (the z = 0 face in
      // 3D), its tension and its force on the left flank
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
      return out.str();
    }

    /** How well the forces of a state balance: the largest gap of a
     * closed stitch, of the net force of the supports, the dead loads and
     * (on a half domain) the stitches and the contact against their size,
     * and of a tie's two ends. */
    struct Balance
    {
      double max_closed_gap = 0, supports = 0, ties = 0;
    };

    template <int dim, class LA>
    Balance
    balance_of(const RunView<dim, LA>              &view,
               const typename LA::Vector           &force,
               const std::vector<StitchForce<dim>> &forces,
               const double                         t_now)
    {
      const auto  &load     = view.stitches().load();
      const bool   mirrored = view.scene().mirrored();
      const double closure  = view.parameters().stitches.closure_fraction;
      Balance      b;
      for (const auto &s : forces)
        {
          if (load.progress(s.site, t_now) == 1 && closure == 1)
            b.max_closed_gap = std::max(b.max_closed_gap, s.gap);
          // on the half domain the right end is the mirror image of the
          // left
          Tensor<1, dim> on_right = s.on_right;
          if (mirrored)
            {
              on_right    = s.on_left;
              on_right[0] = -s.on_left[0];
            }
          if (load.progress(s.site, t_now) > 0 && s.on_left.norm() > 0)
            b.ties = std::max(b.ties,
                              (s.on_left + on_right).norm() / s.on_left.norm());
        }
      auto [net, scale] =
        support_reaction(view.dof_handler(), view.supports(), force);
      // the dead loads are balanced by the reactions too
      const StateSummary &q = view.last_step().state;
      for (unsigned int d = 0; d < dim; ++d)
        {
          net[d] += q.applied_force[d];
          scale += std::abs(q.applied_force[d]);
        }
      // on the half domain the stitches are external forces on the body,
      // and so is the contact with the flank's mirror image
      if (mirrored)
        {
          for (const auto &s : forces)
            {
              net += s.on_left;
              scale += s.on_left.norm();
            }
          if (view.contact_active())
            for (unsigned int d = 0; d < dim; ++d)
              {
                net[d] += q.contact_on_first[d];
                scale += std::abs(q.contact_on_first[d]);
              }
        }
      b.supports = scale > 0 ? net.norm() / scale : 0.0;
      return b;
    }

    /** The displacement at every probe point: columns probe_k_ux, ... */
    template <int dim, class LA>
    void
    add_probe_columns(RunTable                  &table,
                      const RunView<dim, LA>    &view,
                      const typename LA::Vector &u)
    {
      const char *axis   = "xyz";
      const auto &probes = view.parameters().output.probe_points;
      for (std::size_t k = 0; k < probes.size(); ++k)
        {
          const Vector<double> up = probe_displacement(view, k, u);
          for (unsigned int d = 0; d < dim; ++d)
            table.add("probe_" + std::to_string(k + 1) + "_u" + axis[d],
                      up[d],
                      10,
                      "m");
        }
    }
  } // namespace

  template <int dim, class LA>
  IncrementOutput<dim, LA>::IncrementOutput(const RunView<dim, LA> &view,
                                            const std::string      &directory)
    : view(view)
    , directory(directory)
    , vtu(directory, "solution")
    , rows((std::filesystem::path(directory) / "increments.txt").string())
    , path((std::filesystem::path(directory) / "path.txt").string())
  {}

  template <int dim, class LA>
  void
  IncrementOutput<dim, LA>::write_path_point(const unsigned int increment,
                                             const double       t,
                                             const int          stable)
  {
    TimerOutput::Scope  timing(view.timer(), "output");
    const VectorType   &u = view.ghosted_solution();
    const StateSummary &q = view.last_step().state;
    path.add("step", ++path_steps);
    path.add("increment", increment);
    path.add("load", t, 10);
    if (const SceneLoads<dim> *loads = view.loads())
      path.add("load_factor", loads->factor(), 10);
    add_probe_columns(path, view, u);
    path.add("energy", q.energy, 10, dim == 2 ? "J/m" : "J");
    path.add("min_det_F", q.min_det_F, 6);
    if (view.contact() != nullptr)
      {
        path.add("contact_points", q.contact_points);
        path.add("max_penetration", q.max_penetration, 6, "m");
      }
    path.add("stable", std::to_string(stable));
    path.add("iterations", view.last_step().iterations);
    if (writing_rank())
      path.write();
  }

  template <int dim, class LA>
  OutputSeries &
  IncrementOutput<dim, LA>::series()
  {
    return vtu;
  }

  template <int dim, class LA>
  RunTable &
  IncrementOutput<dim, LA>::table()
  {
    return rows;
  }

  template <int dim, class LA>
  RunHistory &
  IncrementOutput<dim, LA>::history()
  {
    return run_history;
  }

  template <int dim, class LA>
  double &
  IncrementOutput<dim, LA>::max_overlap()
  {
    return largest_overlap;
  }

  template <int dim, class LA>
  std::vector<Point<dim>>
  IncrementOutput<dim, LA>::stitch_ends(
    const std::vector<StitchForce<dim>> &forces,
    const Vector<double>                &all) const
  {
    std::vector<Point<dim>> ends;
    for (const StitchForce<dim> &f : forces)
      {
        const StitchSite &site = view.stitches().sites()[f.site - 1];
        for (const Point<2> &X2 : {site.left_position, site.right_position})
          {
            Point<dim> X;
            X[0] = X2[0];
            X[1] = X2[1];
            // a half domain has no right flank: its end is the mirror image
            bool             flipped = false;
            const Point<dim> at      = X2 == site.left_position ?
                                         X :
                                         view.scene().modelled_point(X, flipped);
            Tensor<1, dim>   u;
            // (the same branch on every rank: the nodes are every rank's)
            if (view.nodes().has_node(at))
              u = view.nodes().nodal_displacement(all, at);
            else
              {
                const Vector<double> v = point_displacement(view.mapping(),
                                                            view.dof_handler(),
                                                            all,
                                                            at);
                for (unsigned int d = 0; d < dim; ++d)
                  u[d] = v[d];
              }
            if (flipped)
              u[0] = -u[0];
            ends.push_back(X + u);
          }
      }
    return ends;
  }

  template <int dim, class LA>
  void
  IncrementOutput<dim, LA>::write_files(
    const unsigned int                   increment,
    const VectorType                    &u,
    const VectorType                    &force,
    const std::vector<StitchForce<dim>> &forces)
  {
    const auto                    &parameters = view.parameters();
    const auto                     pressure   = pressure_field(view, u);
    const StressPostprocessor<dim> stress(view.material(),
                                          pressure.get(),
                                          view.region_laws());
    vtu.write(view.dof_handler(),
              u,
              {&stress},
              increment,
              view.stitches().load().time(increment),
              parameters.finite_element.polynomial_degree,
              &force);
    const std::vector<Point<dim>> ends =
      stitch_ends(forces, view.localized_solution());
    if (writing_rank())
      write_run_file((std::filesystem::path(directory) /
                      ("stitch_forces-" +
                       Utilities::int_to_string(increment, 4) + ".csv"))
                       .string(),
                     stitch_forces_csv(forces, ends));
  }

  template <int dim, class LA>
  void
  IncrementOutput<dim, LA>::write(const unsigned int increment)
  {
    TimerOutput::Scope              t(view.timer(), "output");
    const VectorType               &u       = view.ghosted_solution();
    const std::vector<unsigned int> by_site = view.stitches().tied_sites();
    // forces at hanging nodes belong to their parents
    const VectorType force = view.condensed_force();
    const auto       forces =
      stitch_forces<dim>(view.stitches().ties(), by_site, force, u);
    if (view.parameters().output.write_vtu)
      write_files(increment, u, force, forces);
    add_state(increment, force, forces);
    add_loads_and_contact(u, force);
    add_stitches(increment, u, force, forces);
    if (writing_rank())
      rows.write();
  }

  template <int dim, class LA>
  void
  IncrementOutput<dim, LA>::add_state(
    const unsigned int                   increment,
    const VectorType                    &force,
    const std::vector<StitchForce<dim>> &forces)
  {
    const auto           &load     = view.stitches().load();
    const double          t_now    = load.time(increment);
    const bool            mirrored = view.scene().mirrored();
    const StepReport     &last     = view.last_step();
    const StateSummary   &q        = last.state;
    const Balance         balance  = balance_of(view, force, forces, t_now);
    const Vector<double> &all      = view.localized_solution();
    const double          overlap  = flank_crossing(view, all);
    largest_overlap                = std::max(largest_overlap, overlap);

    const std::string force_unit = dim == 2 ? "N/m" : "N";
    const auto       &solution   = view.solution();
    rows.add("increment", increment);
    rows.add("load", t_now, 6);
    rows.add("ranks",
             Utilities::MPI::n_mpi_processes(
               view.dof_handler().get_communicator()));
    rows.add("cells",
             view.dof_handler().get_triangulation().n_global_active_cells());
    rows.add("dofs", view.dof_handler().n_dofs());
    rows.add("iterations", view.counters().increment_iterations);
    rows.add("cuts", view.counters().increment_cuts);
    rows.add("residual", last.residual(), 4, force_unit);
    rows.add("reactions", last.reaction_norm, 6, force_unit);
    rows.add("newton_rate", last.rate, 3);
    rows.add("energy", section_energy(view), 10, dim == 2 ? "J/m" : "J");
    rows.add("max_displacement", solution.linfty_norm(), 8, "m");
    // to round-off, for comparisons of whole states (restart)
    rows.add("displacement_norm", solution.l2_norm(), 16, "m");
    rows.add("min_det_F", increment == 0 ? 1.0 : q.min_det_F, 6);
    rows.add("min_stretch", increment == 0 ? 1.0 : q.min_stretch, 6);
    rows.add("max_strain", q.max_strain, 6);
    rows.add("flank_overlap", overlap, 6, "m");
    rows.add("max_closed_gap", balance.max_closed_gap, 4, "m");
    rows.add("support_balance", balance.supports, 4);
    rows.add("tie_balance", balance.ties, 4);
    // the viscous stabilisation's dissipation in the increment: at a
    // stitch's end the damping is released (balanced to the tolerance),
    // between them the balance holds with the damping forces
    if (view.parameters().solver.stabilization_fraction > 0)
      rows.add("dissipated",
               view.counters().increment_dissipated,
               4,
               dim == 2 ? "J/m" : "J");
    // imposed exactly on the half domain
    if (const auto plane = view.scene().mirror_plane())
      rows.add("symmetry_defect",
               mirrored ? 0.0 : view.nodes().symmetry_defect(all, *plane),
               3);
    if (view.scene().has_wound())
      {
        const Tensor<1, dim> u_corner = corner_displacement(view, all);
        rows.add("corner_ux", u_corner[0], 8, "m");
        rows.add("corner_uy", u_corner[1], 8, "m");
      }
  }

  template <int dim, class LA>
  void
  IncrementOutput<dim, LA>::add_loads_and_contact(const VectorType &u,
                                                  const VectorType &force)
  {
    const std::string force_unit = dim == 2 ? "N/m" : "N";
    const char       *axis       = "xyz";
    if (const SceneLoads<dim> *loads = view.loads())
      {
        // the loads' factor and resultant, and the reaction of every named
        // support and prescribed boundary (its DoFs' forces)
        rows.add("load_factor", loads->factor(), 16);
        const Tensor<1, dim> f_applied = applied_load(view);
        for (unsigned int d = 0; d < dim; ++d)
          rows.add(std::string("applied_f") + axis[d],
                   f_applied[d],
                   8,
                   force_unit);
        for (const auto &[name, r] : held_reactions(view, force))
          for (unsigned int d = 0; d < dim; ++d)
            rows.add("reaction_" + column_name(name) + "_" + axis[d],
                     r[d],
                     8,
                     force_unit);
      }
    add_probe_columns(rows, view, u);
    if (view.contact() == nullptr)
      return;
    const StateSummary &q  = view.last_step().state;
    const auto         &f1 = q.contact_on_first, &f2 = q.contact_on_second;
    const double        on_first = std::hypot(f1[0], f1[1], f1[2]);
    const double        mismatch =
      std::hypot(f1[0] + f2[0], f1[1] + f2[1], f1[2] + f2[2]);
    rows.add("contact_on", view.contact_active() ? 1u : 0u);
    rows.add("contact_points", q.contact_points);
    rows.add("contact_force", on_first, 8, force_unit);
    rows.add("contact_fx", f1[0], 8, force_unit);
    rows.add("contact_fy", f1[1], 8, force_unit);
    if (dim == 3)
      rows.add("contact_fz", f1[2], 8, force_unit);
    rows.add("contact_balance", on_first > 0 ? mismatch / on_first : 0.0, 4);
    rows.add("max_penetration", q.max_penetration, 6, "m");
    rows.add("relative_penetration", q.max_relative_penetration, 6);
  }

  template <int dim, class LA>
  void
  IncrementOutput<dim, LA>::add_stitches(
    const unsigned int                   increment,
    const VectorType                    &u,
    const VectorType                    &force,
    const std::vector<StitchForce<dim>> &forces)
  {
    const auto       &stitches   = view.stitches();
    const std::string force_unit = dim == 2 ? "N/m" : "N";
    for (const auto &s : forces)
      rows.add("tension_" + std::to_string(s.site), s.tension, 8, force_unit);
    std::vector<unsigned int> all_sites;
    for (unsigned int k = 1; k <= stitches.n_sites(); ++k)
      all_sites.push_back(k);
    const auto gaps = stitch_forces<dim>(stitches.ties(), all_sites, force, u);
    for (const auto &s : gaps)
      rows.add("gap_" + std::to_string(s.site), s.gap, 8, "m");

    const double t_now = stitches.load().time(increment);
    run_history.sites  = stitches.tied_sites();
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

  template class IncrementOutput<2, SerialAlgebra>;
  template class IncrementOutput<3, SerialAlgebra>;
  template class IncrementOutput<2, DistributedAlgebra>;
  template class IncrementOutput<3, DistributedAlgebra>;
} // namespace Suture
