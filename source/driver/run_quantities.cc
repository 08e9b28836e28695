// Quantities of a run's current state, read through its RunView.

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>

#include <suture/driver/run_quantities.h>
#include <suture/input/parameters.h>
#include <suture/material/material.h>
#include <suture/solver/linear_solver.h>
#include <suture/stitches/stitch_set.h>

#include <array>
#include <iomanip>
#include <map>
#include <sstream>

namespace Suture
{
  using namespace dealii;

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

  template <int dim, class LA>
  Vector<double>
  probe_displacement(const RunView<dim, LA>    &run,
                     const std::size_t          k,
                     const typename LA::Vector &u,
                     const DoFHandler<dim>     *dofs)
  {
    Point<dim> p;
    for (unsigned int d = 0; d < dim; ++d)
      p[d] = run.parameters().output.probe_points[k][d];
    // a component below 1e-12 of the probe's displacement is round-off
    // where a symmetry holds it at 0: it is written as 0
    Vector<double> up =
      point_displacement(run.mapping(), dofs ? *dofs : run.dof_handler(), u, p);
    const double floor = 1e-12 * up.l2_norm();
    for (double &c : up)
      if (std::abs(c) < floor)
        c = 0;
    return up;
  }

  template <int dim, class LA>
  std::vector<StitchForce<dim>>
  tied_stitch_forces(const RunView<dim, LA> &run)
  {
    // one after the other: both are collective
    const typename LA::Vector  force = run.condensed_force();
    const typename LA::Vector &u     = run.ghosted_solution();
    return stitch_forces<dim>(run.stitches().ties(),
                              run.stitches().tied_sites(),
                              force,
                              u);
  }

  template <int dim, class LA>
  std::unique_ptr<PressureField<dim>>
  pressure_field(const RunView<dim, LA> &run, const typename LA::Vector &u)
  {
    if (run.mixed() == nullptr)
      return nullptr;
    return std::make_unique<PressureField<dim>>(
      *run.mixed(), run.mapping(), run.dof_handler(), run.quadrature(), u);
  }

  template <int dim, class LA>
  double
  force_floor(const RunView<dim, LA> &run)
  {
    Tensor<1, dim> applied;
    for (unsigned int d = 0; d < dim; ++d)
      applied[d] = run.last_step().state.applied_force[d];
    return 1e-9 * std::max(applied.norm(), run.last_step().reaction_norm);
  }

  template <int dim, class LA>
  Tensor<1, dim>
  applied_load(const RunView<dim, LA> &run)
  {
    const auto    &applied = run.last_step().state.applied_force;
    Tensor<1, dim> f;
    for (unsigned int d = 0; d < dim; ++d)
      f[d] = std::abs(applied[d]) < force_floor(run) ? 0.0 : applied[d];
    return f;
  }

  template <int dim, class LA>
  std::vector<std::pair<std::string, Tensor<1, dim>>>
  held_reactions(const RunView<dim, LA> &run, const typename LA::Vector &force)
  {
    // each group's own components: its support's and its prescribed ones
    const auto                                &scene = run.parameters().scene;
    std::map<std::string, std::array<bool, 3>> held;
    for (const auto &support : scene.supports)
      for (unsigned int d = 0; d < 3; ++d)
        held[support.group][d] = held[support.group][d] || support.component[d];
    for (const auto &prescribed : scene.prescribed)
      held[prescribed.group][prescribed.component] = true;
    std::vector<std::pair<std::string, Tensor<1, dim>>> reactions;
    for (const auto &[name, components] : held)
      {
        Tensor<1, dim> r = boundary_reaction(run.dof_handler(),
                                             run.supports(),
                                             force,
                                             run.boundary_names().at(name),
                                             components);
        for (unsigned int d = 0; d < dim; ++d)
          if (std::abs(r[d]) < force_floor(run))
            r[d] = 0;
        reactions.emplace_back(name, r);
      }
    return reactions;
  }

  template <int dim, class LA>
  double
  section_energy(const RunView<dim, LA> &run)
  {
    return (run.scene().mirrored() ? 2 : 1) * run.last_step().state.energy;
  }

  template <int dim, class LA>
  double
  flank_crossing(const RunView<dim, LA> &run, const Vector<double> &all)
  {
    const double overlap =
      run.scene().mirrored() ?
        run.nodes().mirror_overlap(all, *run.scene().mirror_plane()) :
        run.nodes().flank_overlap(all);
    return overlap < run.stitches().faces().tolerance() ? 0. : overlap;
  }

  template <int dim, class LA>
  Tensor<1, dim>
  corner_displacement(const RunView<dim, LA> &run, const Vector<double> &all)
  {
    const Point<2> end = run.stitches().faces().end(Flank::left);
    Point<dim>     corner;
    corner[0]        = end[0];
    corner[1]        = end[1];
    Tensor<1, dim> u = run.nodes().nodal_displacement(all, corner);
    for (unsigned int d = 0; d < dim; ++d)
      if (std::abs(u[d]) < run.stitches().faces().tolerance())
        u[d] = 0;
    return u;
  }

  template <int dim, class LA>
  std::string
  indefinite_location(const RunView<dim, LA>       &run,
                      const types::global_dof_index mode_dof)
  {
    const types::global_dof_index dof =
      mode_dof != numbers::invalid_dof_index ?
        mode_dof :
        run.linear_solver().statistics().indefinite_dof;
    std::ostringstream where;
    where << "at DoF " << dof;
    if constexpr (!LA::distributed)
      {
        // the DoF's reference position, in mm (one rank holds every cell)
        std::map<types::global_dof_index, Point<dim>> points;
        DoFTools::map_dofs_to_support_points(run.mapping(),
                                             run.dof_handler(),
                                             points);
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
  std::string
  material_diagnosis(const RunView<dim, LA> &run, const StepReport &report)
  {
    std::ostringstream m;
    if (report.indefinite_tangents > 0)
      {
        m << " The tangent was not positive definite in "
          << report.indefinite_tangents << " of the step's "
          << report.iterations << " solves (the last time "
          << indefinite_location(run)
          << "): the state has lost stability there (a buckling or creasing "
             "mode, or a softening material), where equilibrium is no "
             "longer unique.";
        if (report.unstable_mode_dof != numbers::invalid_dof_index)
          m << " Its most unstable mode (curvature " << std::setprecision(3)
            << report.unstable_mode_curvature << " of the diagonal) is "
            << "largest " << indefinite_location(run, report.unstable_mode_dof)
            << "." << std::setprecision(6);
        const auto &solver = run.parameters().solver;
        m << " To pass it: "
          << (run.contact_active() ?
                "" :
                "contact between the wound faces ('Contact/Mode = on') if "
                "they fold onto each other there, ")
          << (solver.stabilization_fraction > 0 ||
                  solver.path_following !=
                    Parameters::PathFollowing::load_control ?
                "" :
                "viscous stabilisation through the instability ('Solver/"
                "Stabilization fraction = 2e-4'), ")
          << "a finer mesh there, or another stitch site or insertion order.";
      }
    if (run.material().name() != "st_venant_kirchhoff" ||
        !(report.state.min_stretch < 0.7))
      return m.str();
    m << " The smallest principal stretch reached " << report.state.min_stretch
      << ": St. Venant-Kirchhoff softens in compression (its stress peaks at "
         "a stretch of 1/sqrt(3) = 0.577), so this is likely the material, "
         "not the solver; 'Constitutive law = neo_hookean' stays stable.";
    return m.str();
  }

#define SUTURE_INSTANTIATE(dim, LA)                                            \
  template Vector<double> point_displacement(const Mapping<dim> &,             \
                                             const DoFHandler<dim> &,          \
                                             const LA::Vector &,               \
                                             const Point<dim> &);              \
  template Vector<double> probe_displacement(const RunView<dim, LA> &,         \
                                             const std::size_t,                \
                                             const LA::Vector &,               \
                                             const DoFHandler<dim> *);         \
  template std::vector<StitchForce<dim>> tied_stitch_forces(                   \
    const RunView<dim, LA> &);                                                 \
  template std::unique_ptr<PressureField<dim>> pressure_field(                 \
    const RunView<dim, LA> &, const LA::Vector &);                             \
  template double         force_floor(const RunView<dim, LA> &);               \
  template Tensor<1, dim> applied_load(const RunView<dim, LA> &);              \
  template std::vector<std::pair<std::string, Tensor<1, dim>>> held_reactions( \
    const RunView<dim, LA> &, const LA::Vector &);                             \
  template double         section_energy(const RunView<dim, LA> &);            \
  template double         flank_crossing(const RunView<dim, LA> &,             \
                                         const Vector<double> &);              \
  template Tensor<1, dim> corner_displacement(const RunView<dim, LA> &,        \
                                              const Vector<double> &);         \
  template std::string    indefinite_location(const RunView<dim, LA> &,        \
                                              const types::global_dof_index);  \
  template std::string    material_diagnosis(const RunView<dim, LA> &,         \
                                             const StepReport &);
  SUTURE_INSTANTIATE(2, SerialAlgebra)
  SUTURE_INSTANTIATE(3, SerialAlgebra)
  SUTURE_INSTANTIATE(2, DistributedAlgebra)
  SUTURE_INSTANTIATE(3, DistributedAlgebra)
#undef SUTURE_INSTANTIATE
} // namespace Suture
