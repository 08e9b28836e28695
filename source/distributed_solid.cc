#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/diagnostics.h>
#include <suture/distributed_solid.h>
#include <suture/postprocess.h>
#include <suture/refinement.h>

#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <set>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    using Entries = std::vector<std::pair<types::global_dof_index, double>>;

    /**
     * The hanging-node lines of the stitch partners of @p ties that other
     * ranks own, and of the DoFs these lines hang from, found by their
     * owners: a tie through a hanging partner (3D: an edge node of a
     * refined flank face) resolves to the partner's parents on every rank
     * that assembles the tied DoF, which need not see the partner's cells.
     * Every rank gets the same lines.
     */
    template <int dim>
    std::map<types::global_dof_index, Entries>
    remote_hanging_lines(const DoFHandler<dim>      &dof_handler,
                         const std::vector<TieLine> &ties,
                         const IndexSet             &relevant)
    {
      AffineConstraints<double> local(relevant);
      DoFTools::make_hanging_node_constraints(dof_handler, local);
      const IndexSet &owned = dof_handler.locally_owned_dofs();
      std::set<types::global_dof_index> wanted, asked;
      for (const TieLine &line : ties)
        for (const auto &p : line.partners)
          wanted.insert(p.first);
      std::map<types::global_dof_index, Entries> found;
      while (!wanted.empty())
        {
          std::vector<std::pair<types::global_dof_index, Entries>> mine;
          for (const auto j : wanted)
            if (owned.is_element(j) && local.is_constrained(j))
              mine.emplace_back(j, *local.get_constraint_entries(j));
          asked.insert(wanted.begin(), wanted.end());
          wanted.clear();
          // every rank gathers the same lines: the loop ends on all at once
          for (const auto &theirs :
               Utilities::MPI::all_gather(dof_handler.get_communicator(), mine))
            for (const auto &[j, entries] : theirs)
              {
                found[j] = entries;
                for (const auto &e : entries)
                  if (!asked.count(e.first))
                    wanted.insert(e.first);
              }
        }
      return found;
    }
  } // namespace

  std::string
  distributed_restriction(const Parameters::AllParameters &p)
  {
    std::vector<std::string> asked;
    if (p.contact.mode != Parameters::ContactMode::off)
      asked.emplace_back("'Contact/Mode' is not off");
    if (p.material.formulation == Parameters::Formulation::mixed)
      asked.emplace_back("'Material/Formulation' = mixed");
    if (p.geometry.domain == Parameters::Domain::left_half)
      asked.emplace_back("'Geometry/Domain' = left_half");
    if (p.adaptivity.mode != Parameters::AdaptiveRefinement::none &&
        p.adaptivity.compare_fresh_solve)
      asked.emplace_back("'Adaptivity/Compare with a fresh solve' = true");
    if (p.verification.domain != Parameters::ManufacturedDomain::none ||
        !p.model_reductions.reductions.empty() ||
        !p.refinement_study.discretisations.empty() ||
        !p.sequence_study.orders.empty())
      asked.emplace_back("a study (manufactured solution, model reductions, "
                         "refinement or sequence study)");
    std::string out;
    for (const std::string &a : asked)
      out += (out.empty() ? "" : ", ") + a;
    return out;
  }

  bool
  use_distributed_mesh(const Parameters::AllParameters &p)
  {
    const unsigned int ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    const auto         kind  = p.mesh.triangulation;
    if (kind == Parameters::TriangulationKind::serial && ranks > 1)
      throw InputError("parameter 'Mesh/Triangulation' = serial holds the "
                       "mesh on one process, but the program runs on " +
                       std::to_string(ranks) +
                       " MPI ranks; use 'distributed' (or 'auto'), or run "
                       "without mpirun");
    const bool distributed =
      kind == Parameters::TriangulationKind::distributed ||
      (kind == Parameters::TriangulationKind::automatic && ranks > 1);
    if (!distributed)
      {
        if (p.output.checkpoint_every > 0 &&
            p.adaptivity.mode != Parameters::AdaptiveRefinement::none)
          throw InputError(
            "parameter 'Output/Checkpoint every' = " +
            std::to_string(p.output.checkpoint_every) +
            " is not allowed: on the serial mesh it needs "
            "'Adaptivity/Refinement = none' (its checkpoints do not hold a "
            "refined mesh); set it to 0, or run on the distributed mesh "
            "('Mesh/Triangulation = distributed'), whose checkpoints hold "
            "the refined p4est mesh");
        return false;
      }
    const std::string restriction = distributed_restriction(p);
    if (!restriction.empty())
      throw InputError(
        "a distributed mesh ('Mesh/Triangulation' = " +
        std::string(kind == Parameters::TriangulationKind::automatic ?
                      "auto on " + std::to_string(ranks) + " MPI ranks" :
                      "distributed") +
        ") runs single scenes without contact, the mixed formulation, the "
        "half domain and the fresh-solve comparison, but this file asks "
        "for " +
        restriction +
        "; run it on one rank with 'Mesh/Triangulation' = "
        "serial or auto");
    return true;
  }

  template <int dim>
  DistributedSolid<dim>::DistributedSolid(
    const Parameters::AllParameters &parameters,
    const ParameterHandler          &prm)
    : parameters(parameters)
    , prm(prm)
    , comm(MPI_COMM_WORLD)
    , test_mode(parameters.output.test_mode)
    , pcout(std::cout,
            Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0 &&
              parameters.output.verbosity != Parameters::Verbosity::quiet)
    , geometry(parameters.geometry, parameters.stitches.n_sites)
    , load(parameters.stitches)
    , material(create_material<dim>(parameters.material))
    , triangulation(MPI_COMM_WORLD)
    , fe(FE_Q<dim>(parameters.finite_element.polynomial_degree), dim)
    , dof_handler(triangulation)
    , quadrature(parameters.finite_element.n_quadrature_points_1d())
  {}

  template <int dim>
  void
  DistributedSolid<dim>::make_grid()
  {
    // the coarse mesh on every rank, refined by p4est on each
    Triangulation<dim> coarse;
    make_coarse_mesh(parameters, coarse);
    triangulation.copy_triangulation(coarse);
    triangulation.refine_global(parameters.mesh.global_refinements);
    pcout << "Mesh: " << triangulation.n_global_active_cells() << " cells over "
          << Utilities::MPI::n_mpi_processes(comm) << " MPI ranks (p4est)"
          << std::endl;
  }

  template <int dim>
  void
  DistributedSolid<dim>::setup_system()
  {
    dof_handler.distribute_dofs(fe);
    owned = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);

    // every site, so that the open ones' gaps are measured too
    std::vector<unsigned int> all_sites;
    for (unsigned int k = 1; k <= geometry.n_sites; ++k)
      all_sites.push_back(k);
    ties = make_tie_lines(mapping,
                          dof_handler,
                          geometry,
                          all_sites,
                          parameters.stitches.bite_width,
                          false,
                          dim == 3 ? parameters.stitches.suture_positions(
                                       parameters.geometry.wound_length) :
                                     std::vector<double>());
    // a stitch couples DoFs of different ranks: every rank reads them all
    for (const TieLine &line : ties)
      {
        relevant.add_index(line.dof);
        for (const auto &[j, w] : line.partners)
          relevant.add_index(j);
      }
    relevant.compress();

    // hanging partners of other ranks: their lines and what they hang from
    const auto remote = remote_hanging_lines(dof_handler, ties, relevant);
    for (const auto &[j, entries] : remote)
      {
        relevant.add_index(j);
        for (const auto &e : entries)
          relevant.add_index(e.first);
      }
    relevant.compress();

    base.clear();
    base.reinit(relevant);
    DoFTools::make_hanging_node_constraints(dof_handler, base);
    for (const auto &[j, entries] : remote)
      if (!base.is_constrained(j))
        {
          base.add_line(j);
          base.add_entries(j, entries);
        }
    hanging.clear();
    hanging.copy_from(base);
    hanging.close();

    supports.clear();
    supports.reinit(relevant);
    const auto support = [&](const types::boundary_id      id,
                             const Parameters::SideSupport s,
                             const unsigned int            normal) {
      if (s == Parameters::SideSupport::free)
        return;
      ComponentMask mask(dim, s == Parameters::SideSupport::clamped);
      mask.set(normal, true);
      VectorTools::interpolate_boundary_values(mapping,
                                               dof_handler,
                                               id,
                                               Functions::ZeroFunction<dim>(
                                                 dim),
                                               supports,
                                               mask);
    };
    const auto &bc = parameters.boundary_conditions;
    support(BoundaryIds::bottom, bc.bottom, 1);
    support(BoundaryIds::left_side, bc.sides, 0);
    support(BoundaryIds::right_side, bc.sides, 0);
    // the supports are homogeneous: merging them keeps base open (the
    // stitches are added to copies of it)
    for (const auto &line : supports.get_lines())
      if (!base.is_constrained(line.index))
        base.add_line(line.index);
    supports.close();
    closed_base.clear();
    closed_base.copy_from(base);
    closed_base.close();

    AffineConstraints<double> all;
    all.copy_from(base);
    add_tie_constraints(
      ties,
      [](const TieLine &) { return true; },
      [](const TieLine &) { return 0.0; },
      all);
    all.close();
    // the DoFs whose force is a reaction: supports and tied stitch nodes
    reaction_dofs.assign(dof_handler.n_dofs(), false);
    for (const auto &line : supports.get_lines())
      reaction_dofs[line.index] = true;
    for (const TieLine &line : ties)
      reaction_dofs[line.dof] = true;

    system =
      std::make_unique<EquilibriumSystem<dim, DistributedAlgebra>>(dof_handler,
                                                                   quadrature,
                                                                   *material);
    system->set_small_strain(parameters.material.small_strain);
    system->reinit(all, &closed_base, &relevant);
    solution.reinit(owned, comm);
    ghosted.reinit(owned, relevant, comm);
    linear_solver.configure(parameters.linear_solver, mapping, dof_handler);

    // ties whose two ends lie on different ranks (their partners are
    // ghosts of the rank that owns the tied DoF)
    unsigned int across = 0;
    for (const TieLine &line : ties)
      if (owned.is_element(line.dof))
        for (const auto &[j, w] : line.partners)
          if (!owned.is_element(j))
            {
              ++across;
              break;
            }
    across = Utilities::MPI::sum(across, comm);

    pcout << "Finite element: " << fe.get_name() << ", " << dof_handler.n_dofs()
          << " DoFs (" << Utilities::MPI::min(owned.n_elements(), comm)
          << " .. " << Utilities::MPI::max(owned.n_elements(), comm)
          << " per rank), law " << material->name() << std::endl
          << "Linear solver: " << linear_solver.name() << std::endl
          << "Stitches: " << load.sequence().size() << " of "
          << geometry.n_sites << " sites, "
          << (parameters.stitches.bite_width > 0 ?
                "bite " + std::to_string(parameters.stitches.bite_width * 1e3) +
                  " mm" :
                std::string("node pairs"))
          << ", " << ties.size() << " tie lines (" << across
          << " with partners on another rank";
    if (!remote.empty())
      pcout << "; " << remote.size() << " hanging-node lines of partners";
    pcout << ")" << std::endl;
  }

  template <int dim>
  const typename DistributedSolid<dim>::VectorType &
  DistributedSolid<dim>::ghosted_solution()
  {
    ghosted = solution;
    return ghosted;
  }

  template <int dim>
  void
  DistributedSolid<dim>::make_step_constraints(
    const double               t_a,
    const double               t_b,
    AffineConstraints<double> &step,
    AffineConstraints<double> &correction)
  {
    const double      f = parameters.stitches.closure_fraction;
    const VectorType &u = ghosted_solution();
    for (TieLine &line : ties)
      if (load.progress(line.site, t_a) == 0 &&
          load.progress(line.site, t_b) > 0)
        {
          line.insertion_offset = line.offset(u); // inserted now
          // kept for a refined mesh or a checkpoint (which another
          // partition may read, with other tie lines)
          if (parameters.adaptivity.mode !=
                Parameters::AdaptiveRefinement::none ||
              parameters.output.checkpoint_every > 0)
            insertion_states[line.site] = solution;
        }
    make_step_tie_constraints(ties, load, f, t_a, t_b, base, step, correction);
  }

  template <int dim>
  StepReport
  DistributedSolid<dim>::solve_step(const AffineConstraints<double> &step,
                                    const AffineConstraints<double> &correction)
  {
    std::ostream *log =
      (pcout.is_active() && !test_mode) ? &pcout.get_stream() : nullptr;
    const VectorType converged = solution;
    const StepReport report    = solve_load_step(*system,
                                              linear_solver,
                                              step,
                                              correction,
                                              parameters.solver,
                                              solution,
                                              log,
                                              &reaction_dofs);
    increment_iterations += report.iterations;
    assembly_time += report.assembly_time;
    solve_time += report.solve_time;
    assemblies += report.assemblies;
    if (report.converged)
      last_step = report;
    else
      solution = converged;
    return report;
  }

  template <int dim>
  void
  DistributedSolid<dim>::refine_mesh(const double t)
  {
    mark_cells_for_refinement(mapping,
                              dof_handler,
                              ghosted_solution(),
                              parameters.adaptivity,
                              geometry,
                              load,
                              t,
                              triangulation);

    // the displacement and every stitch's insertion state move along
    std::vector<unsigned int>       sites;
    const std::vector<VectorType>   in = carried_fields(sites);
    std::vector<const VectorType *> in_pointers;
    for (const VectorType &v : in)
      in_pointers.push_back(&v);
    parallel::distributed::SolutionTransfer<dim, VectorType> transfer(
      dof_handler);
    triangulation.prepare_coarsening_and_refinement();
    transfer.prepare_for_coarsening_and_refinement(in_pointers);
    triangulation.execute_coarsening_and_refinement();
    setup_system();
    std::vector<VectorType>   out(in.size(), VectorType(owned, comm));
    std::vector<VectorType *> out_pointers;
    for (VectorType &v : out)
      out_pointers.push_back(&v);
    transfer.interpolate(out_pointers);
    for (VectorType &v : out)
      hanging.distribute(v);
    take_carried_fields(out, sites);

    // re-equilibrate on the new mesh, as the serial Solid does
    std::vector<double> start, target;
    reequilibration_offsets(ties,
                            load,
                            parameters.stitches.closure_fraction,
                            t,
                            ghosted_solution(),
                            start,
                            target);
    AffineConstraints<double> unused, correction;
    make_step_constraints(t, t, unused, correction);
    std::ostream discard(nullptr);
    increment_cuts += march_load_steps(
      0,
      1,
      "re-equilibration after refinement",
      parameters.solver,
      pcout.is_active() ? pcout.get_stream() : discard,
      [&](const double a, const double b) {
        AffineConstraints<double> step;
        make_reequilibration_constraints(
          ties, load, t, start, target, a, b, base, step);
        return solve_step(step, correction);
      },
      [&](const StepReport  &report,
          const double       a,
          const double       b,
          const unsigned int cuts) {
        std::ostringstream m;
        m << "re-equilibration after mesh refinement at load " << t
          << " failed on the closure step " << a << " .. " << b << " after "
          << cuts << " cuts: " << report.failure << ".";
        throw SolveFailure(m.str());
      });
  }

  template <int dim>
  std::vector<typename DistributedSolid<dim>::VectorType>
  DistributedSolid<dim>::carried_fields(std::vector<unsigned int> &sites)
  {
    std::vector<VectorType> fields(1, ghosted_solution());
    sites.clear();
    for (const auto &[k, v] : insertion_states)
      {
        fields.emplace_back(owned, relevant, comm);
        fields.back() = v;
        sites.push_back(k);
      }
    return fields;
  }

  template <int dim>
  void
  DistributedSolid<dim>::take_carried_fields(
    const std::vector<VectorType>   &fields,
    const std::vector<unsigned int> &sites)
  {
    AssertDimension(fields.size(), 1 + sites.size());
    solution = fields[0];
    for (unsigned int j = 0; j < sites.size(); ++j)
      {
        insertion_states[sites[j]] = fields[j + 1];
        ghosted                    = fields[j + 1];
        for (TieLine &line : ties)
          if (line.site == sites[j])
            line.insertion_offset = line.offset(ghosted);
      }
  }

  template <int dim>
  typename DistributedSolid<dim>::VectorType
  DistributedSolid<dim>::condensed_force() const
  {
    const VectorType &f = system->internal_force;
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

  template <int dim>
  void
  DistributedSolid<dim>::advance(const unsigned int increment,
                                 const double       t_a,
                                 const double       t_b)
  {
    std::ostream discard(nullptr);
    increment_cuts += march_load_steps(
      t_a,
      t_b,
      "increment " + std::to_string(increment),
      parameters.solver,
      pcout.is_active() ? pcout.get_stream() : discard,
      [&](const double a, const double b) {
        AffineConstraints<double> step, correction;
        make_step_constraints(a, b, step, correction);
        return solve_step(step, correction);
      },
      [&](const StepReport  &report,
          const double       a,
          const double       b,
          const unsigned int cuts) {
        std::ostringstream m;
        m << "increment " << increment << " of " << load.n_increments()
          << " failed at load " << std::setprecision(10) << b
          << " (load step from " << a << std::setprecision(6) << ", after "
          << cuts << " cuts): " << report.failure
          << "; min det F = " << report.state.min_det_F << ". Increments 0.."
          << increment - 1 << " converged and are written in " << run_directory
          << ".";
        throw SolveFailure(m.str());
      });
  }

  template <int dim>
  Tensor<1, dim>
  DistributedSolid<dim>::vertex_displacement(const Point<dim> &p)
  {
    const VectorType   &u = ghosted_solution();
    std::vector<double> mine;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned() && mine.empty())
        for (const unsigned int v : cell->vertex_indices())
          if (cell->vertex(v).distance(p) < 1e-9 * geometry.length)
            {
              for (unsigned int c = 0; c < dim; ++c)
                mine.push_back(u(cell->vertex_dof_index(v, c)));
              break;
            }
    for (const auto &theirs : Utilities::MPI::all_gather(comm, mine))
      if (!theirs.empty())
        {
          Tensor<1, dim> out;
          for (unsigned int c = 0; c < dim; ++c)
            out[c] = theirs[c];
          return out;
        }
    AssertThrow(false, ExcMessage("no mesh vertex at the point asked for"));
    return {};
  }

  template <int dim>
  void
  DistributedSolid<dim>::output_results(const unsigned int increment)
  {
    const double      t_now = load.time(increment);
    const VectorType &u     = ghosted_solution();
    if (parameters.output.write_vtu)
      {
        const StressPostprocessor<dim> stress(*material);
        series->write(dof_handler,
                      u,
                      {&stress},
                      increment,
                      t_now,
                      parameters.finite_element.polynomial_degree);
      }
    const VectorType          force   = condensed_force();
    std::vector<unsigned int> by_site = load.sequence();
    std::sort(by_site.begin(), by_site.end());
    const auto forces  = stitch_forces<dim>(ties, by_site, force, u);
    double     max_gap = 0, tie_balance = 0;
    for (const auto &s : forces)
      {
        if (load.progress(s.site, t_now) == 1 &&
            parameters.stitches.closure_fraction == 1)
          max_gap = std::max(max_gap, s.gap);
        if (load.progress(s.site, t_now) > 0 && s.on_left.norm() > 0)
          tie_balance =
            std::max(tie_balance,
                     (s.on_left + s.on_right).norm() / s.on_left.norm());
      }
    const auto [net, scale] = support_reaction(dof_handler, supports, force);
    Point<dim> corner;
    corner[0]                     = geometry.centre - geometry.left_half_width;
    corner[1]                     = geometry.height;
    const Tensor<1, dim> u_corner = vertex_displacement(corner);

    const StateSummary &q = last_step.state;
    table->add("increment", increment);
    table->add("load", t_now, 6);
    table->add("ranks", Utilities::MPI::n_mpi_processes(comm));
    table->add("cells", triangulation.n_global_active_cells());
    table->add("dofs", dof_handler.n_dofs());
    table->add("iterations", increment_iterations);
    table->add("cuts", increment_cuts);
    table->add("residual", last_step.residual(), 4);
    table->add("reactions", last_step.reaction_norm, 6);
    table->add("newton_rate", last_step.rate, 3);
    table->add("energy", q.energy, 10);
    table->add("max_displacement", solution.linfty_norm(), 8);
    table->add("displacement_norm", solution.l2_norm(), 16);
    table->add("min_det_F", increment == 0 ? 1.0 : q.min_det_F, 6);
    table->add("min_stretch", increment == 0 ? 1.0 : q.min_stretch, 6);
    table->add("max_strain", q.max_strain, 6);
    table->add("max_closed_gap", max_gap, 4);
    table->add("support_balance", scale > 0 ? net.norm() / scale : 0.0, 4);
    table->add("tie_balance", tie_balance, 4);
    table->add("corner_ux", u_corner[0], 8);
    table->add("corner_uy", u_corner[1], 8);
    for (const auto &s : forces)
      table->add("tension_" + std::to_string(s.site), s.tension, 8);
    std::vector<unsigned int> all_sites;
    for (unsigned int k = 1; k <= geometry.n_sites; ++k)
      all_sites.push_back(k);
    for (const auto &s : stitch_forces<dim>(ties, all_sites, force, u))
      table->add("gap_" + std::to_string(s.site), s.gap, 8);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      table->write();
  }

  template <int dim>
  void
  DistributedSolid<dim>::print_progress(const unsigned int increment) const
  {
    pcout << "Increment " << std::setw(3) << increment << " of "
          << load.n_increments() << "  load " << std::fixed
          << std::setprecision(3) << load.time(increment) << std::defaultfloat;
    if (increment > 0)
      {
        pcout << "  newton " << increment_iterations;
        if (increment_cuts > 0)
          pcout << " (" << increment_cuts << " cuts)";
        pcout << "  min det F " << std::setprecision(4)
              << last_step.state.min_det_F << std::setprecision(6);
      }
    if (!test_mode)
      pcout << "  elapsed " << format_duration(wall_clock.wall_time());
    pcout << std::endl;
  }

  template <int dim>
  void
  DistributedSolid<dim>::check()
  {
    make_grid();
    setup_system();
  }

  template <int dim>
  void
  DistributedSolid<dim>::run()
  {
    wall_clock.start();
    pcout << "Suture: " << dim
          << "D V-wound on a distributed mesh, L = " << geometry.length
          << " m, H = " << geometry.height << " m, d = " << geometry.depth
          << " m" << std::endl;
    run_directory = parameters.output.run_directory();
    series        = std::make_unique<OutputSeries>(run_directory, "solution");
    table         = std::make_unique<RunTable>(
      (std::filesystem::path(run_directory) / "increments.txt").string());
    // a restart takes the mesh and the state of the checkpoint
    std::vector<std::pair<double, std::string>> records;
    unsigned int                                first = 1;
    if (parameters.output.restart)
      first = read_checkpoint(records) + 1;
    else
      {
        make_grid();
        setup_system();
      }
    const bool root = Utilities::MPI::this_mpi_process(comm) == 0;
    if (root)
      {
        prepare_run_directory(run_directory);
        write_resolved_parameters(prm, run_directory);
      }
    // no rank writes before the folder exists
    MPI_Barrier(comm);
    if (!test_mode)
      pcout << "Writing to " << run_directory << "/" << std::endl;

    const unsigned int every = parameters.output.checkpoint_every;
    if (parameters.output.restart)
      {
        // the table and the series as they were at the checkpoint
        if (root)
          {
            table->write();
            series->restore(records);
          }
        pcout << "Restarted from the checkpoint of increment " << first - 1
              << " (load " << load.time(first - 1) << ") on "
              << Utilities::MPI::n_mpi_processes(comm)
              << (Utilities::MPI::n_mpi_processes(comm) == 1 ? " MPI rank" :
                                                               " MPI ranks")
              << std::endl;
      }
    else
      {
        // a checkpoint of an earlier run in this folder is not this run's
        if (root)
          std::filesystem::remove(checkpoint_file());
        last_step.state = system->assemble(solution, closed_base, false, true);
        output_results(0);
        print_progress(0);
      }
    for (unsigned int i = first; i <= load.n_increments(); ++i)
      {
        increment_iterations = 0;
        increment_cuts       = 0;
        advance(i, load.time(i - 1), load.time(i));
        const auto mode = parameters.adaptivity.mode;
        if (mode == Parameters::AdaptiveRefinement::between_increments &&
            i < load.n_increments())
          refine_mesh(load.time(i));
        if (mode == Parameters::AdaptiveRefinement::final_state &&
            i == load.n_increments())
          for (unsigned int c = 0; c < parameters.adaptivity.cycles; ++c)
            refine_mesh(load.time(i));
        total_iterations += increment_iterations;
        output_results(i);
        print_progress(i);
        if (every > 0 && (i % every == 0 || i == load.n_increments()))
          write_checkpoint(i);
      }

    pcout << "Final state: strain energy " << std::setprecision(6)
          << last_step.state.energy << (dim == 2 ? " J/m" : " J")
          << ", min det F " << last_step.state.min_det_F << std::endl;
    if (test_mode && linear_solver.iterative())
      pcout << "Linear solves: " << linear_solver.verdict() << std::endl;
    if (!test_mode)
      pcout << linear_solver.cost_summary(total_iterations,
                                          assemblies,
                                          assembly_time,
                                          solve_time)
            << std::endl;
    // collective: every rank measures its own
    const std::string memory = memory_summary(comm, dof_handler.n_dofs());
    if (!test_mode)
      pcout << memory << std::endl;
  }

  template class DistributedSolid<2>;
  template class DistributedSolid<3>;
} // namespace Suture
