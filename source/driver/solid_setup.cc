// The Solid's mesh and system: the coarse mesh refined by p4est, the DoFs
// and constraints of every rank, the equilibrium system and its solver.

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/grid/grid_tools.h>

#include <suture/driver/solid.h>
#include <suture/input/parameters.h>
#include <suture/mesh/cad_manifold.h>
#include <suture/mesh/geometry.h>

#include <algorithm>
#include <array>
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

    /** Throws InputError when a probe point of @p probes lies outside
     * the @p coarse mesh. */
    template <int dim>
    void
    check_probe_points(const std::vector<std::array<double, 3>> &probes,
                       const Mapping<dim>                       &mapping,
                       const Triangulation<dim>                 &coarse)
    {
      for (const auto &x : probes)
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
                << " lies outside the mesh; give points of the tissue in "
                   "the reference configuration [m]";
              throw InputError(m.str());
            }
        }
    }

    /** The name of boundary id @p id of a mesh with @p names. */
    std::string
    boundary_name(const BoundaryNames &names, const types::boundary_id id)
    {
      for (const auto &[name, i] : names)
        if (i == id)
          return name;
      return id == 0 ? "unnamed" : "id " + std::to_string(id);
    }

    /** The measure of every boundary id of @p mesh, by name, into
     * @p out (collective: every rank sums every id). */
    template <int dim>
    void
    report_boundaries(const parallel::distributed::Triangulation<dim> &mesh,
                      const BoundaryNames                             &names,
                      ConditionalOStream                              &out)
    {
      const MPI_Comm                       comm = mesh.get_communicator();
      std::map<types::boundary_id, double> measure;
      for (const auto &cell : mesh.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary())
              measure[face->boundary_id()] += face->measure();
      unsigned int max_id = measure.empty() ? 0 : measure.rbegin()->first;
      max_id              = Utilities::MPI::max(max_id, comm);
      for (unsigned int id = 0; id <= max_id; ++id)
        if (const double m =
              Utilities::MPI::sum(measure.count(id) ? measure.at(id) : 0.0,
                                  comm);
            m > 0)
          out << "  boundary " << id << " (" << boundary_name(names, id)
              << "): " << m << (dim == 2 ? " m" : " m^2") << std::endl;
    }

    /**
     * Why the tie @p line and a support contradict (it ties a component a
     * support holds, to a point it does not hold or across a gap it keeps
     * open), for the InputError: the stitch, the component, the node's
     * reference position and the supports that hold it (collective).
     */
    template <int dim>
    std::string
    tie_support_conflict(const TieLine                           &line,
                         const std::set<types::global_dof_index> &held,
                         const Mapping<dim>                      &mapping,
                         const DoFHandler<dim>                   &dofs,
                         const Parameters::AllParameters         &parameters,
                         const BoundaryNames                     &names)
    {
      const char        *axis = "xyz";
      std::ostringstream mine;
      if (dofs.locally_owned_dofs().is_element(line.dof))
        {
          std::map<types::global_dof_index, Point<dim>> points;
          DoFTools::map_dofs_to_support_points(mapping, dofs, points);
          const Point<dim> &x = points.at(line.dof);
          mine << "(" << std::setprecision(4);
          for (unsigned int d = 0; d < dim; ++d)
            mine << (d > 0 ? ", " : "") << x[d] * 1e3;
          mine << ") mm";
          std::string groups;
          for (const auto &s : parameters.scene.supports)
            if (s.component[line.component])
              {
                ComponentMask mask(dim, false);
                mask.set(line.component, true);
                if (DoFTools::extract_boundary_dofs(dofs,
                                                    mask,
                                                    {names.at(s.group)})
                      .is_element(line.dof))
                  groups += (groups.empty() ? "'" : ", '") + s.group + "'";
              }
          mine << ", which the support of " << axis[line.component] << " on "
               << (groups.empty() ? std::string("the boundary") : groups)
               << " holds";
        }
      std::string where;
      for (const std::string &theirs :
           Utilities::MPI::all_gather(dofs.get_communicator(), mine.str()))
        where += theirs;
      std::ostringstream m;
      m << "stitch " << line.site << " ties the " << axis[line.component]
        << " displacement of the left wound face's node at " << where << ", ";
      if (partners_held(line, held))
        m << "across a gap of " << std::setprecision(3)
          << std::abs(line.reference_gap) * 1e3 << " mm in "
          << axis[line.component] << " that the support keeps open";
      else
        m << "to a point of the right wound face that the support does not "
             "hold";
      m << ": the stitch and the support contradict there. Move the stitch "
           "('Scene/Stitch points', 'Stitches/Site fractions', "
           "'Stitches/Bite width') so that its ties miss the support, or "
           "free that component of the support ('Scene/Supports')";
      return m.str();
    }
  } // namespace

  template <int dim, class LA>
  void
  Solid<dim, LA>::make_grid()
  {
    TimerOutput::Scope t(timer, "mesh");
    // the coarse mesh on every rank (its stitch sites checked on it: the
    // refinements keep them vertices), refined by p4est on each
    Triangulation<dim> coarse;
    scene->make_coarse_mesh(coarse, boundary_names);
    if (parameters.scene.has_loads())
      loads =
        std::make_unique<SceneLoads<dim>>(parameters.scene, boundary_names);
    check_loads_finite(parameters.scene, boundary_names, coarse);
    // every probe point must lie in the tissue
    check_probe_points(parameters.output.probe_points, mapping, coarse);
    stitches.locate(coarse);
    checkpoint.fingerprint(coarse);
    triangulation.copy_triangulation(coarse);
    triangulation.refine_global(parameters.mesh.global_refinements);
    if (const std::string w = failed_projections_warning(comm); !w.empty())
      wout << w << std::endl;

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
    if (Utilities::MPI::n_mpi_processes(comm) > 1 && !test_mode)
      pcout << "  over " << Utilities::MPI::n_mpi_processes(comm)
            << " MPI ranks (p4est)" << std::endl;
    report_boundaries(triangulation, boundary_names, vout);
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
    scene->add_supports(
      mapping, dof_handler, boundary_names, loads.get(), supports);
    // the supports are homogeneous: merging them keeps base open (the
    // stitches are added to copies of it)
    prescribed_dofs.clear();
    if (loads && loads->has_prescribed())
      {
        // the prescribed DoFs that no support holds and no hanging node is
        AffineConstraints<double> held(relevant);
        scene->add_supports(
          mapping, dof_handler, boundary_names, loads.get(), held, false);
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
    // the half model: its flank meets its own mirror image (the validation
    // has checked that the surfaces are the two flanks)
    std::optional<double> mirror;
    if (scene->mirrored())
      {
        mirror = scene->mirror_plane();
        first  = {BoundaryIds::left_flank};
        second.clear();
      }
    return std::make_unique<ContactPair<dim>>(mapping,
                                              dofs,
                                              first,
                                              second,
                                              parameters.contact.penalty_factor,
                                              E1,
                                              dofs.get_fe().degree + 1,
                                              parameters.contact.self_contact,
                                              mirror);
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
    // a tie component a support holds at both ends is the support's; one
    // the support contradicts is refused
    {
      const auto held = held_tie_dofs(stitches.ties(), supports, owned, comm);
      const std::vector<TieLine> contradicted = stitches.drop_held_ties(held);
      if (!contradicted.empty())
        throw InputError(tie_support_conflict(contradicted.front(),
                                              held,
                                              mapping,
                                              dof_handler,
                                              parameters,
                                              boundary_names));
    }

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
    make_system(all);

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
    summary.print_setup(tied, across, remote.size());
  }

  template <int dim, class LA>
  void
  Solid<dim, LA>::make_system(const AffineConstraints<double> &all)
  {
    system = std::make_unique<EquilibriumSystem<dim, LA>>(dof_handler,
                                                          quadrature,
                                                          *material);
    system->set_small_strain(parameters.material.small_strain);
    system->set_regions(view.region_laws());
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
    if (parameters.solver.stabilization_fraction > 0)
      {
        damping_mass.reinit(solution);
        diagonal_mass(mapping, dof_handler, quadrature, damping_mass);
      }
    std::vector<Tensor<1, 2>> directions;
    for (const WoundFaces &wound : stitches.all_wounds())
      directions.push_back(wound.across());
    nodes =
      std::make_unique<NodalGeometry<dim>>(mapping, dof_handler, directions);
    if (parameters.error_estimate.needed(parameters.adaptivity) && !errors)
      {
        typename ReactionErrorEstimator<dim, LA>::ContactFactory factory;
        if (contact)
          factory = [this](const DoFHandler<dim> &dofs) {
            return make_contact(dofs);
          };
        errors = std::make_unique<ForceErrors<dim, LA>>(view, factory);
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
  }

#define SUTURE_INSTANTIATE(dim, LA)                                        \
  template void Solid<dim, LA>::make_grid();                               \
  template void Solid<dim, LA>::setup_system();                            \
  template void Solid<dim, LA>::make_system(                               \
    const AffineConstraints<double> &);                                    \
  template std::map<types::global_dof_index, Entries>                      \
                Solid<dim, LA>::make_relevant_dofs();                      \
  template void Solid<dim, LA>::make_constraints(                          \
    const std::map<types::global_dof_index, Entries> &);                   \
  template std::unique_ptr<ContactPair<dim>> Solid<dim, LA>::make_contact( \
    const DoFHandler<dim> &) const;
  SUTURE_INSTANTIATE(2, SerialAlgebra)
  SUTURE_INSTANTIATE(3, SerialAlgebra)
  SUTURE_INSTANTIATE(2, DistributedAlgebra)
  SUTURE_INSTANTIATE(3, DistributedAlgebra)
#undef SUTURE_INSTANTIATE
} // namespace Suture
