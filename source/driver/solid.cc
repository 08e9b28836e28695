// The driver (Solid): the mesh, the DoFs and constraints of every rank, the
// load steps and their equilibrium iterations, adaptive refinement and the
// run.  What a converged state writes and says is in solid_output.cc, the
// checkpoints in checkpoint.cc.

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <suture/adaptivity/refinement.h>
#include <suture/driver/solid.h>
#include <suture/input/parameters.h>
#include <suture/mesh/cad_manifold.h>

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

    /** ", wound faces 'a' and 'b'" (one wound), ", 2 wounds: 'a' and 'b';
     * 'c' and 'd'" (several). */
    std::string
    wound_names(const Parameters::Scene &scene)
    {
      std::string out = scene.n_wounds() == 1 ?
                          ", wound faces" :
                          ", " + std::to_string(scene.n_wounds()) + " wounds:";
      for (unsigned int w = 0; w < scene.n_wounds(); ++w)
        out += std::string(w > 0 ? ";" : "") + " '" + scene.left_faces[w] +
               "' and '" + scene.right_faces[w] + "'";
      return out;
    }
  } // namespace

  bool
  use_trilinos(const Parameters::AllParameters &p)
  {
    const unsigned int ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    const auto         kind  = p.linear_solver.back_end;
    if (kind == Parameters::BackEnd::dealii && ranks > 1)
      throw InputError("parameter 'Linear solver/Back end' = deal.II holds "
                       "the matrix on one process, but the program runs on " +
                       std::to_string(ranks) +
                       " MPI ranks; use 'trilinos' (or 'auto'), or run "
                       "without mpirun");
    return kind == Parameters::BackEnd::trilinos ||
           (kind == Parameters::BackEnd::automatic && ranks > 1);
  }

  template <int dim, class LA>
  Solid<dim, LA>::Solid(const Parameters::AllParameters &parameters,
                        const ParameterHandler          &prm)
    : parameters(parameters)
    , prm(prm)
    , comm(MPI_COMM_WORLD)
    , test_mode(parameters.output.test_mode)
    , pcout(std::cout,
            Utilities::MPI::this_mpi_process(comm) == 0 &&
              parameters.output.verbosity != Parameters::Verbosity::quiet)
    , vout(std::cout,
           Utilities::MPI::this_mpi_process(comm) == 0 &&
             parameters.output.verbosity == Parameters::Verbosity::verbose)
    , wout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
    , timer(pcout,
            test_mode ||
                parameters.output.verbosity == Parameters::Verbosity::quiet ?
              TimerOutput::never :
              TimerOutput::summary,
            TimerOutput::wall_times)
    , geometry(parameters.geometry, parameters.stitches.n_sites)
    , stitches(parameters)
    , material(create_material<dim>(parameters.material))
    , region_materials(create_region_materials<dim>(parameters))
    , triangulation(comm)
    , fe(FE_Q<dim>(parameters.finite_element.polynomial_degree), dim)
    , dof_handler(triangulation)
    , quadrature(parameters.finite_element.n_quadrature_points_1d())
    , half_domain(parameters.geometry.domain == Parameters::Domain::left_half)
  {
    if (!region_materials.empty())
      {
        laws.push_back(material.get());
        for (const auto &law : region_materials)
          laws.push_back(law.get());
      }
  }

  template <int dim, class LA>
  const std::vector<const Material<dim> *> *
  Solid<dim, LA>::region_laws() const
  {
    return laws.empty() ? nullptr : &laws;
  }

  template <int dim, typename LA>
  void
  Solid<dim, LA>::warn_failed_projections()
  {
    static unsigned int reported = 0;
    const unsigned int  failed =
      Utilities::MPI::max(n_failed_projections(), comm);
    if (failed > reported)
      wout << "Warning: " << failed - reported
           << " new points of the mesh file's curved faces could not be "
              "projected onto them (gmsh found no closest point near "
              "them); they stay on the coarse mesh's flat facets, and "
              "refinement there does not approach the file's geometry."
           << std::endl;
    reported = failed;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::make_grid()
  {
    TimerOutput::Scope t(timer, "mesh");
    // the coarse mesh on every rank (its stitch sites checked on it: the
    // refinements keep them vertices), refined by p4est on each
    Triangulation<dim> coarse;
    make_coarse_mesh(parameters, coarse, &boundary_names);
    if (!v_scene())
      parameters.mesh.check_size(parameters, coarse.n_active_cells());
    make_scene_loads();
    check_loads_finite(parameters.scene, boundary_names, coarse);
    // every probe point must lie in the tissue
    for (const auto &x : parameters.output.probe_points)
      {
        Point<dim> p;
        for (unsigned int d = 0; d < dim; ++d)
          p[d] = x[d];
        bool inside = false;
        try
          {
            const auto found =
              GridTools::find_active_cell_around_point(mapping, coarse, p);
            inside = found.first.state() == IteratorState::valid;
          }
        catch (const std::exception &)
          {}
        if (!inside)
          {
            std::ostringstream m;
            m << "parameter 'Output/Probe points': the point " << p
              << " lies outside the mesh; give points of the tissue in the "
                 "reference configuration [m]";
            throw InputError(m.str());
          }
      }
    stitches.locate(coarse);
    fingerprint_mesh(coarse);
    triangulation.copy_triangulation(coarse);
    triangulation.refine_global(parameters.mesh.global_refinements);
    warn_failed_projections();

    const MeshStatistics statistics = compute_mesh_statistics(triangulation);
    if (pcout.is_active())
      statistics.print(pcout.get_stream());
    if (dim == 3 &&
        parameters.mesh.generator == Parameters::MeshGenerator::graded &&
        statistics.max_aspect_ratio > 10)
      {
        // the graded section's small cells through the few extrusion
        // layers: long thin hexahedra along the wound
        const double layer = parameters.geometry.wound_length /
                             parameters.mesh.elements_along_wound_length;
        wout << "Warning: the graded section ('Mesh/Graded size at bite "
                "ends' = "
             << parameters.mesh.graded_size_at_bite_ends
             << " m) is extruded through 'Mesh/Elements along wound length' "
                "= "
             << parameters.mesh.elements_along_wound_length << " layers of "
             << layer << " m: hexahedra of aspect ratio up to "
             << statistics.max_aspect_ratio
             << ", which stiffen and slow the solvers; more layers along the "
                "wound bring it down."
             << std::endl;
      }
    // test mode: the same output on any number of ranks
    const bool ranks_shown =
      Utilities::MPI::n_mpi_processes(comm) > 1 && !test_mode;
    if (ranks_shown)
      pcout << "  over " << Utilities::MPI::n_mpi_processes(comm)
            << " MPI ranks (p4est)" << std::endl;
    std::map<types::boundary_id, double> measure;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary())
            measure[face->boundary_id()] += face->measure();
    // every rank sums every id, whether its cells touch it or not
    unsigned int max_id = measure.empty() ? 0 : measure.rbegin()->first;
    max_id              = Utilities::MPI::max(max_id, comm);
    for (unsigned int id = 0; id <= max_id; ++id)
      if (const double m =
            Utilities::MPI::sum(measure.count(id) ? measure.at(id) : 0.0, comm);
          m > 0)
        vout << "  boundary " << id << " (" << boundary_name(id) << "): " << m
             << (dim == 2 ? " m" : " m^2") << std::endl;
  }

  template <int dim, class LA>
  std::map<types::global_dof_index, Entries>
  Solid<dim, LA>::make_relevant_dofs()
  {
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    // a stitch couples DoFs of different ranks: every rank reads them all
    for (const TieLine &line : stitches.ties())
      {
        relevant.add_index(line.dof);
        for (const auto &[j, w] : line.partners)
          relevant.add_index(j);
      }
    relevant.compress();
    // hanging partners of other ranks: their lines and what they hang from
    auto remote = remote_hanging_lines(dof_handler, stitches.ties(), relevant);
    for (const auto &[j, entries] : remote)
      {
        relevant.add_index(j);
        for (const auto &e : entries)
          relevant.add_index(e.first);
      }
    // any point of one wound face may meet any face of the other
    if (contact)
      relevant.add_indices(contact->surface_dof_set());
    relevant.compress();
    return remote;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::make_constraints(
    const std::map<types::global_dof_index, Entries> &remote)
  {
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
    add_supports(dof_handler, supports);
    // the supports are homogeneous: merging them keeps base open (the
    // stitches are added to copies of it)
    prescribed_dofs.clear();
    if (loads && loads->has_prescribed())
      {
        // the prescribed DoFs that no support holds and no hanging node is
        AffineConstraints<double> held(relevant);
        add_supports(dof_handler, held, false);
        for (const auto &[dof, value] :
             loads->prescribed_values(mapping, dof_handler))
          if (supports.is_constrained(dof) && !held.is_constrained(dof) &&
              !base.is_constrained(dof))
            prescribed_dofs.push_back(dof);
      }
    for (const auto &line : supports.get_lines())
      if (!base.is_constrained(line.index))
        base.add_line(line.index);
    supports.close();
    closed_base.clear();
    closed_base.copy_from(base);
    closed_base.close();
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::add_supports(const DoFHandler<dim>     &dofs,
                               AffineConstraints<double> &constraints,
                               const bool                 with_prescribed) const
  {
    const auto support = [&](const types::boundary_id      id,
                             const Parameters::SideSupport s,
                             const unsigned int            normal) {
      if (s == Parameters::SideSupport::free)
        return;
      ComponentMask mask(dim, s == Parameters::SideSupport::clamped);
      mask.set(normal, true);
      VectorTools::interpolate_boundary_values(mapping,
                                               dofs,
                                               id,
                                               Functions::ZeroFunction<dim>(
                                                 dim),
                                               constraints,
                                               mask);
    };
    if (!v_scene())
      {
        // the named boundaries of the Scene section
        for (const auto &s : parameters.scene.supports)
          {
            ComponentMask mask(dim, false);
            for (unsigned int d = 0; d < dim; ++d)
              mask.set(d, s.component[d]);
            VectorTools::interpolate_boundary_values(
              mapping,
              dofs,
              boundary_names.at(s.group),
              Functions::ZeroFunction<dim>(dim),
              constraints,
              mask);
          }
        // prescribed displacements, held like supports (the steps give
        // them their increments); a support's DoF stays the support's
        if (with_prescribed && loads && loads->has_prescribed())
          {
            AffineConstraints<double> prescribed;
            loads->add_homogeneous(mapping, dofs, prescribed);
            for (const auto &line : prescribed.get_lines())
              if (constraints.can_store_line(line.index) &&
                  !constraints.is_constrained(line.index))
                constraints.add_line(line.index);
          }
        return;
      }
    const auto &bc = parameters.boundary_conditions;
    support(BoundaryIds::bottom, bc.bottom, 1);
    support(BoundaryIds::left_side, bc.sides, 0);
    support(BoundaryIds::right_side, bc.sides, 0);
    // the half domain's symmetry line
    if (half_domain)
      support(BoundaryIds::centre_line, Parameters::SideSupport::roller, 0);
  }

  template <int dim, class LA>
  std::unique_ptr<ContactPair<dim>>
  Solid<dim, LA>::make_contact(const DoFHandler<dim> &dofs) const
  {
    const auto  &m = parameters.material;
    const double E1 =
      m.youngs_modulus / (1 - m.poissons_ratio * m.poissons_ratio);
    // the wound faces of the first wound stand for those of every one
    std::vector<types::boundary_id> first{parameters.contact.slave},
      second{parameters.contact.master};
    for (unsigned int w = 1; w < stitches.all_wounds().size(); ++w)
      for (auto *ids : {&first, &second})
        if (const int side = BoundaryIds::wound_side(ids->front()); side != 0)
          ids->push_back(BoundaryIds::wound_face(w, side == 2));
    return std::make_unique<ContactPair<dim>>(mapping,
                                              dofs,
                                              first,
                                              second,
                                              parameters.contact.penalty_factor,
                                              E1,
                                              dofs.get_fe().degree + 1);
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::setup_system()
  {
    TimerOutput::Scope t(timer, "setup");
    dof_handler.distribute_dofs(fe);
    if constexpr (!LA::distributed)
      DoFRenumbering::Cuthill_McKee(dof_handler);
    owned = dof_handler.locally_owned_dofs();

    stitches.make_ties(mapping, dof_handler);
    if (parameters.contact.mode != Parameters::ContactMode::off)
      contact = make_contact(dof_handler);
    const auto remote = make_relevant_dofs();
    make_constraints(remote);

    // the pattern must hold every stitch that will be tied
    AffineConstraints<double> all;
    all.copy_from(base);
    stitches.add_all_ties(all);
    all.close();
    // the DoFs whose force is a reaction: supports and tied stitch nodes
    // (not hanging nodes, whose force the condensation passes on)
    reaction_dofs.assign(dof_handler.n_dofs(), false);
    for (const auto &line : supports.get_lines())
      reaction_dofs[line.index] = true;
    for (const TieLine &line : stitches.ties())
      reaction_dofs[line.dof] = true;

    system = std::make_unique<EquilibriumSystem<dim, LA>>(dof_handler,
                                                          quadrature,
                                                          *material);
    system->set_small_strain(parameters.material.small_strain);
    system->set_regions(region_laws());
    if (loads && loads->has_forces())
      {
        system->set_body_force(loads->body_force());
        system->set_tractions(&loads->tractions());
        system->set_pressures(&loads->pressures());
      }
    if (parameters.material.formulation == Parameters::Formulation::mixed)
      {
        // a bulk modulus per region (material id k), the Material
        // section's for the other cells (0)
        std::vector<double> kappas = {parameters.material.kappa()};
        for (const auto &region : parameters.scene.regions)
          kappas.push_back(region.applied_to(parameters.material).kappa());
        mixed = std::make_unique<DilatationProjection<dim>>(fe.degree, kappas);
        system->set_mixed(mixed.get());
      }
    if (contact)
      {
        system->set_contact(contact.get());
        if (parameters.contact.mode == Parameters::ContactMode::on)
          contact_active = true;
        system->enable_contact(contact_active);
      }
    system->reinit(all, &closed_base, &relevant);
    if constexpr (LA::distributed)
      {
        solution.reinit(owned, comm);
        ghosted.reinit(owned, relevant, comm);
      }
    else
      solution.reinit(dof_handler.n_dofs());
    std::vector<Tensor<1, 2>> directions;
    for (const WoundFaces &wound : stitches.all_wounds())
      directions.push_back(wound.across());
    nodes =
      std::make_unique<NodalGeometry<dim>>(mapping, dof_handler, directions);
    if (parameters.error_estimate.needed(parameters.adaptivity) &&
        estimator == nullptr)
      {
        estimator = std::make_unique<ReactionErrorEstimator<dim, LA>>(
          dof_handler,
          *material,
          parameters.material.small_strain,
          parameters.linear_solver,
          loads ? loads->body_force() : nullptr,
          region_laws());
        if (contact)
          estimator->set_contact(
            [this](const DoFHandler<dim> &dofs) { return make_contact(dofs); });
      }
    // a follower pressure's tangent is not symmetric: LU (UMFPACK, KLU)
    Parameters::LinearSolver solver_settings = parameters.linear_solver;
    if (system->has_follower_loads())
      {
        solver_settings.type   = Parameters::LinearSolverType::direct;
        solver_settings.direct = Parameters::DirectSolver::umfpack;
      }
    linear_solver.configure(solver_settings,
                            mapping,
                            dof_handler,
                            LA::distributed);

    // ties whose two ends lie on different ranks (their partners are
    // ghosts of the rank that owns the tied DoF)
    unsigned int across = 0, tied = 0;
    const auto  &seq = stitches.load().sequence();
    for (const TieLine &line : stitches.ties())
      {
        if (std::find(seq.begin(), seq.end(), line.site) != seq.end())
          ++tied;
        if (owned.is_element(line.dof))
          for (const auto &[j, w] : line.partners)
            if (!owned.is_element(j))
              {
                ++across;
                break;
              }
      }
    across = Utilities::MPI::sum(across, comm);

    // test mode: the same output on any number of ranks (verbose: with
    // the partition's ties)
    const bool several = Utilities::MPI::n_mpi_processes(comm) > 1;
    pcout << "Finite element: " << fe.get_name() << ", " << dof_handler.n_dofs()
          << " DoFs";
    if (several && !test_mode)
      pcout << " (" << Utilities::MPI::min(owned.n_elements(), comm) << " .. "
            << Utilities::MPI::max(owned.n_elements(), comm) << " per rank)";
    pcout << ", " << quadrature.size() << " quadrature points per cell, law "
          << material->name();
    for (unsigned int k = 0; k < parameters.scene.regions.size(); ++k)
      {
        const auto &r = parameters.scene.regions[k];
        pcout << (k == 0 ? " (" : ", ") << region_materials[k]->name()
              << " in '" << r.group << "': E = " << r.youngs_modulus
              << " Pa, nu = " << r.poissons_ratio
              << (k + 1 == parameters.scene.regions.size() ? ")" : "");
      }
    if (mixed)
      {
        pcout << " with a P" << fe.degree - 1 << " pressure condensed per cell"
              << " (kappa = " << mixed->bulk_modulus() << " Pa";
        for (unsigned int k = 0; k < parameters.scene.regions.size(); ++k)
          pcout << ", " << mixed->bulk_modulus(k + 1) << " Pa in '"
                << parameters.scene.regions[k].group << "'";
        pcout << ")";
      }
    pcout << std::endl;
    // the fibres of the fibre-reinforced law, where any part has it
    {
      const auto &m      = parameters.material;
      const auto  angles = [](const std::vector<double> &a) {
        std::ostringstream o;
        for (unsigned int k = 0; k < a.size(); ++k)
          o << (k > 0 ? ", " : "") << a[k];
        return o.str() + " degrees";
      };
      const auto fibres = Parameters::ConstitutiveLaw::gasser_ogden_holzapfel;
      std::vector<std::string> where;
      if (m.law == fibres)
        where.push_back(angles(m.fibre_angles));
      for (const auto &r : parameters.scene.regions)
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
            pcout << " (in the plane normal to (" << m.fibre_plane_normal
                  << "))";
          pcout << std::setprecision(precision) << std::endl;
        }
    }
    // the largest nu of the Material section's law and the regions' laws
    double nu = parameters.material.poissons_ratio;
    for (const auto &region : parameters.scene.regions)
      nu = std::max(nu, region.poissons_ratio);
    if (!mixed && nu >= 0.45 && !parameters.material.small_strain)
      wout << "Warning: nu = " << nu << " with the displacement formulation: "
           << (fe.degree == 1 ? "Q1 locks" :
                                "Q" + std::to_string(fe.degree) + " stiffens")
           << " as nu -> 0.5 (far too stiff a response). "
           << "'Material/Formulation = mixed' does not lock"
           << (parameters.scene.regions.empty() ?
                 "." :
                 " (with neo-Hookean regions: each gets its own bulk "
                 "modulus).")
           << std::endl;
    if (linear_solver.iterative() || (LA::distributed && !test_mode))
      pcout << "Linear solver: " << linear_solver.name() << std::endl;
    const double b = parameters.stitches.bite_width;
    if (!has_wound())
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
        if (!remote.empty())
          pcout << "; " << remote.size() << " hanging-node lines of partners";
        pcout << std::endl;
      }
  }

  template <int dim, class LA>
  const typename Solid<dim, LA>::VectorType &
  Solid<dim, LA>::ghosted_solution()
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
  Solid<dim, LA>::localized_solution()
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

  template <int dim, class LA>
  void
  Solid<dim, LA>::make_step_constraints(const double               t_a,
                                        const double               t_b,
                                        AffineConstraints<double> &step,
                                        AffineConstraints<double> &correction)
  {
    set_load(t_b);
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
  void
  Solid<dim, LA>::make_scene_loads()
  {
    if (parameters.scene.has_loads())
      loads =
        std::make_unique<SceneLoads<dim>>(parameters.scene, boundary_names);
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::set_load(const double t)
  {
    if (loads)
      loads->set_load(t);
  }

  template <int dim, class LA>
  StepReport
  Solid<dim, LA>::solve_step(const AffineConstraints<double> &step,
                             const AffineConstraints<double> &correction,
                             const VectorType                *held_residual)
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
                               held_residual);
    }
    increment_iterations += report.iterations;
    assembly_time += report.assembly_time;
    solve_time += report.solve_time;
    assemblies += report.assemblies;
    if (report.converged)
      {
        last_step = report;
        // the tangent of the last iteration: at (nearly) the converged state
        if (linear_solver.statistics().last_indefinite)
          ++unstable_steps;
      }
    return report;
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::march(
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
        m << "increment " << increment << " of "
          << stitches.load().n_increments() << " failed at load "
          << std::setprecision(10) << b << " (load step from " << a
          << std::setprecision(6) << ", after " << cuts
          << " cuts): " << report.failure
          << ". Residual history:" << history.str()
          << "; min det F = " << report.state.min_det_F << ". Increments 0.."
          << increment - 1 << " converged and are "
          << "written" << (run_directory.empty() ? "" : " in ") << run_directory
          << ".";
        m << material_diagnosis(report);
        throw SolveFailure(m.str());
      });
  }

  template <int dim, class LA>
  std::vector<typename Solid<dim, LA>::VectorType>
  Solid<dim, LA>::carried_fields(std::vector<unsigned int> &carried_sites)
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
  void
  Solid<dim, LA>::refine_mesh(const unsigned int increment)
  {
    const double t = stitches.load().time(increment);
    // goal-oriented: the indicators of the stitch-force sum's estimate at
    // this state
    Vector<float> goal;
    if (parameters.adaptivity.indicator ==
        Parameters::RefinementIndicator::goal_oriented)
      {
        const VectorType &u = ghosted_solution();
        stitch_errors(stitch_forces<dim>(
          stitches.ties(), tied_sites(), condensed_force(), u));
        TimerOutput::Scope timer_scope(timer, "error estimate");
        goal = estimator->cell_indicators(u);
      }
    {
      TimerOutput::Scope timer_scope(timer, "refinement");
      mark_cells_for_refinement(mapping,
                                dof_handler,
                                ghosted_solution(),
                                parameters.adaptivity,
                                stitches.sites(),
                                stitches.site_spacing(),
                                stitches.load(),
                                t,
                                triangulation,
                                &goal);

      // the displacement and every stitch's insertion state move along
      std::vector<unsigned int>       carried_sites;
      const std::vector<VectorType>   in = carried_fields(carried_sites);
      std::vector<const VectorType *> in_pointers;
      for (const VectorType &v : in)
        in_pointers.push_back(&v);
      parallel::distributed::SolutionTransfer<dim, VectorType> transfer(
        dof_handler);
      triangulation.prepare_coarsening_and_refinement();
      transfer.prepare_for_coarsening_and_refinement(in_pointers);
      triangulation.execute_coarsening_and_refinement();
      warn_failed_projections();
      setup_system();
      std::vector<VectorType>   out(in.size(), solution);
      std::vector<VectorType *> out_pointers;
      for (VectorType &v : out)
        out_pointers.push_back(&v);
      transfer.interpolate(out_pointers);
      // the new hanging nodes take their parents' values (a checkpoint's
      // fields are read as they were: they satisfy the constraints of their
      // own mesh, and re-distributing would change them in the last bits)
      for (VectorType &v : out)
        hanging.distribute(v);
      take_carried_fields(out, carried_sites);
    }

    std::string failure;
    try
      {
        reequilibrate(t);
        return;
      }
    catch (const SolveFailure &e)
      {
        failure = e.what();
      }
    // cheap at adaptive sizes, and it needs no transferred state
    wout << "Warning: " << failure << " Solving increments 1.." << increment
         << " afresh on the refined mesh (" << dof_handler.n_dofs() << " DoFs)."
         << std::endl;
    try
      {
        solve_afresh(increment);
      }
    catch (const SolveFailure &e)
      {
        throw SolveFailure(failure +
                           " The fresh solve on the refined mesh failed "
                           "too: " +
                           e.what());
      }
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::reequilibrate(const double t)
  {
    // Ties the transferred field does not meet (nodes that refinement
    // brought into a bite) are pulled to their target through the tangent,
    // never by moving single nodes.  The out-of-balance force of the
    // transferred state is released along the same pseudo load: at b the
    // share 1 - b of it is held, so that the step a .. b solves a problem
    // whose size is b - a (a cut halves it).
    std::vector<double> start, target;
    stitches.reequilibration_offsets(t, ghosted_solution(), start, target);
    AffineConstraints<double> unused, correction;
    make_step_constraints(t, t, unused, correction);
    if (!prescribed_dofs.empty())
      {
        // the prescribed displacements exactly, where the transfer has
        // interpolated them (the correction steps keep them)
        const auto values = loads->prescribed_values(mapping, dof_handler);
        for (const auto dof : prescribed_dofs)
          if (owned.is_element(dof))
            solution(dof) = values.at(dof);
        solution.compress(VectorOperation::insert);
        hanging.distribute(solution);
      }
    system->assemble(solution, correction, false, true);
    const VectorType transferred_residual = system->rhs;
    VectorType       held                 = transferred_residual;
    march(
      0,
      1,
      "re-equilibration after refinement",
      [&](const double a, const double b) {
        AffineConstraints<double> step;
        stitches.reequilibration_constraints(
          t, start, target, a, b, base, step);
        held = transferred_residual;
        held *= 1 - b;
        return solve_step(step, correction, b < 1 ? &held : nullptr);
      },
      [&](const StepReport  &report,
          const double       a,
          const double       b,
          const unsigned int cuts) {
        std::ostringstream m;
        m << "re-equilibration after mesh refinement at load " << t
          << " failed on the pseudo-load step " << a << " .. " << b << " after "
          << cuts << " cuts: " << report.failure << "."
          << material_diagnosis(report);
        throw SolveFailure(m.str());
      });
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::solve_afresh(const unsigned int last)
  {
    solution = 0;
    stitches.clear_states();
    for (unsigned int i = 1; i <= last; ++i)
      advance(i, stitches.load().time(i - 1), stitches.load().time(i));
  }

  template <int dim, class LA>
  std::string
  Solid<dim, LA>::material_diagnosis(const StepReport &report) const
  {
    std::ostringstream m;
    if (report.indefinite_tangents > 0)
      m << " The tangent was not positive definite in "
        << report.indefinite_tangents << " of the step's " << report.iterations
        << " solves (the last time " << indefinite_location()
        << "): the state has lost stability there (a buckling or creasing "
           "mode, or a softening material), where equilibrium is no longer "
           "unique.";
    if (material->name() != "st_venant_kirchhoff" ||
        !(report.state.min_stretch < 0.7))
      return m.str();
    m << " The smallest principal stretch reached " << report.state.min_stretch
      << ": St. Venant-Kirchhoff softens in compression (its stress peaks at "
         "a stretch of 1/sqrt(3) = 0.577), so this is likely the material, "
         "not the solver; 'Constitutive law = neo_hookean' stays stable.";
    return m.str();
  }

  template <int dim, class LA>
  std::string
  Solid<dim, LA>::indefinite_location() const
  {
    const types::global_dof_index dof =
      linear_solver.statistics().indefinite_dof;
    std::ostringstream where;
    where << "at DoF " << dof;
    if constexpr (!LA::distributed)
      {
        // the DoF's reference position, in mm (one rank holds every cell)
        std::map<types::global_dof_index, Point<dim>> points;
        DoFTools::map_dofs_to_support_points(mapping, dof_handler, points);
        if (const auto p = points.find(dof); p != points.end())
          {
            where << ", at (" << std::setprecision(4);
            for (unsigned int d = 0; d < dim; ++d)
              where << (d > 0 ? ", " : "") << p->second[d] * 1e3;
            where << ") mm" << std::setprecision(6);
          }
      }
    return where.str();
  }

  template <int dim, class LA>
  double
  Solid<dim, LA>::section_energy() const
  {
    return (half_domain ? 2 : 1) * last_step.state.energy;
  }

  template <int dim, class LA>
  Point<dim>
  Solid<dim, LA>::left_flank_corner() const
  {
    const Point<2> end = stitches.faces().end(Flank::left);
    Point<dim>     corner;
    corner[0] = end[0];
    corner[1] = end[1];
    return corner;
  }

  template <int dim, class LA>
  double
  Solid<dim, LA>::flank_crossing(const Vector<double> &all) const
  {
    const double overlap = half_domain ?
                             nodes->mirror_overlap(all, geometry.centre) :
                             nodes->flank_overlap(all);
    return overlap < stitches.faces().tolerance() ? 0. : overlap;
  }

  template <int dim, class LA>
  Tensor<1, dim>
  Solid<dim, LA>::corner_displacement(const Vector<double> &all) const
  {
    Tensor<1, dim> u = nodes->nodal_displacement(all, left_flank_corner());
    for (unsigned int d = 0; d < dim; ++d)
      if (std::abs(u[d]) < stitches.faces().tolerance())
        u[d] = 0;
    return u;
  }

  template <int dim, class LA>
  bool
  Solid<dim, LA>::has_wound() const
  {
    return v_scene() || !parameters.scene.no_wound();
  }

  template <int dim, class LA>
  bool
  Solid<dim, LA>::v_scene() const
  {
    return parameters.mesh.generator != Parameters::MeshGenerator::file;
  }

  template <int dim, class LA>
  std::string
  Solid<dim, LA>::boundary_name(const types::boundary_id id) const
  {
    for (const auto &[name, i] : boundary_names)
      if (i == id)
        return name;
    return id == 0 ? "unnamed" : "id " + std::to_string(id);
  }

  template <int dim, class LA>
  std::string
  Solid<dim, LA>::mesh_input_file() const
  {
    const auto &m = parameters.mesh;
    return m.generator == Parameters::MeshGenerator::gmsh ?
             parameters.resolve_path(m.gmsh_file) :
           m.generator == Parameters::MeshGenerator::file ?
             parameters.resolve_path(m.mesh_file) :
             std::string();
  }

  template <int dim, class LA>
  std::vector<unsigned int>
  Solid<dim, LA>::tied_sites() const
  {
    return stitches.tied_sites();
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
    if (v_scene())
      pcout << "Suture: " << dim << "D V-wound, L = " << geometry.length
            << " m, H = " << geometry.height << " m, d = " << geometry.depth
            << " m, opening " << geometry.left_half_width << " + "
            << geometry.right_half_width << " m"
            << (half_domain ? "; left half x <= x_c modelled, mirrored" : "")
            << std::endl;
    else
      pcout
        << "Suture: " << dim << "D scene of "
        << std::filesystem::path(parameters.mesh.mesh_file).filename().string()
        << (parameters.scene.no_wound() ? std::string(", no wound") :
                                          wound_names(parameters.scene))
        << std::endl;

    run_directory = parameters.output.run_directory();
    series        = std::make_unique<OutputSeries>(run_directory, "solution");
    table         = std::make_unique<RunTable>(
      (std::filesystem::path(run_directory) / "increments.txt").string());
    // a restart takes the mesh and the state of the checkpoint (if it is
    // this run's)
    std::vector<std::pair<double, std::string>> records;
    unsigned int                                first = 1;
    if (parameters.output.restart)
      first = read_checkpoint(records) + 1;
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

    const bool no_stitches = stitches.load().sequence().empty();
    pcout << "Stitch sequence:" << (no_stitches ? " none" : "");
    for (const unsigned int k : stitches.load().sequence())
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
          << (parameters.scene.load_increments > 0 ?
                (no_stitches ? "a loading phase of " :
                               "after a loading phase of ") +
                  std::to_string(parameters.scene.load_increments) +
                  " increments, " :
                std::string())
          << stitches.load().n_increments() << " in all, "
          << (parameters.solver.mode == Parameters::SolutionMode::newton ?
                "Newton" :
                "incremental")
          << ")" << std::endl;

    const unsigned int every = parameters.output.checkpoint_every;
    if (parameters.output.restart)
      {
        // the table and the series as they were at the checkpoint
        if (writing_rank())
          {
            table->write();
            series->restore(records);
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
        output_results(0);
        print_progress(0);
      }
    for (unsigned int i = first; i <= stitches.load().n_increments(); ++i)
      {
        increment_iterations   = 0;
        increment_cuts         = 0;
        const VectorType start = solution;
        advance(i, stitches.load().time(i - 1), stitches.load().time(i));
        if (contact != nullptr && !contact_active)
          if (const double crossing = flank_crossing(localized_solution());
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
              advance(i, stitches.load().time(i - 1), stitches.load().time(i));
            }
        if (parameters.adaptivity.mode ==
              Parameters::AdaptiveRefinement::between_increments &&
            i < stitches.load().n_increments())
          refine_mesh(i);
        if (sampling && i == stitches.load().n_increments())
          record_sample(stitches.load().time(i), 0);
        if (parameters.adaptivity.mode ==
              Parameters::AdaptiveRefinement::final_state &&
            i == stitches.load().n_increments())
          for (unsigned int c = 0; c < parameters.adaptivity.cycles; ++c)
            {
              refine_mesh(i);
              if (sampling)
                record_sample(stitches.load().time(i), c + 1);
            }
        total_iterations += increment_iterations;
        output_results(i);
        print_progress(i);
        if (every > 0 &&
            (i % every == 0 || i == stitches.load().n_increments()))
          write_checkpoint(i);
      }
    print_summary();
    if (parameters.adaptivity.compare_fresh_solve &&
        parameters.adaptivity.mode != Parameters::AdaptiveRefinement::none)
      compare_with_fresh_solve();
    if (test_mode && linear_solver.iterative())
      pcout << "Linear solves: " << linear_solver.verdict() << std::endl;
    // collective: every rank measures its own
    const std::string memory = memory_summary(comm, dof_handler.n_dofs());
    if (!test_mode)
      pcout << linear_solver.cost_summary(total_iterations,
                                          assemblies,
                                          assembly_time,
                                          solve_time)
            << std::endl
            << memory << std::endl;
  }

  template <int dim, class LA>
  std::string
  Solid<dim, LA>::run_reporting_failure()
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

  template class Solid<2, SerialAlgebra>;
  template class Solid<3, SerialAlgebra>;
  template class Solid<2, DistributedAlgebra>;
  template class Solid<3, DistributedAlgebra>;
} // namespace Suture
